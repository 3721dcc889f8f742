#ifndef demfe_coupling_fe_surface_h
#define demfe_coupling_fe_surface_h

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <demfe/dem/surface_mesh.h>

#include <set>
#include <vector>

namespace demfe::coupling
{
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  /// The cell of @p dofs that is @p cell of a mesh with the same cells.
  template <int dim>
  typename dealii::DoFHandler<dim>::active_cell_iterator
  dof_cell (
    const dealii::DoFHandler<dim>                                   &dofs,
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell);

  /**
   * @brief The faces of an FE body's coupling boundary ids as a DEM surface
   * (DESIGN.md section 6): each face becomes one segment (2D) or two
   * triangles (3D) through its vertices, at reference position plus FE
   * displacement. Every rank holds the whole surface in the same order (the
   * DEM runs identically on every rank); each facet remembers the rank that
   * owns its cell and the facet's vertices in that cell's unit coordinates,
   * so that a contact's barycentric weights give the unit-cell point at
   * which the owning rank evaluates the shape functions.
   */
  template <int dim> class FeSurface
  {
  public:
    FeSurface (const dealii::Triangulation<dim> &triangulation,
               const std::set<unsigned int>     &boundary_ids,
               const unsigned int                material,
               const MPI_Comm                    comm);

    dem::SurfaceMesh<dim> &
    mesh ();

    const dem::SurfaceMesh<dim> &
    mesh () const;

    std::size_t
    n_facets () const;

    /// The FE boundary id of the face @p facet lies on.
    unsigned int
    boundary_id (const unsigned int facet) const;

    /// Vertex displacement @p u and velocity @p v of a vector-valued field
    /// on @p dofs (ghosted vectors), gathered on every rank; then the
    /// surface at interpolate (0).
    void
    set_motion (const dealii::DoFHandler<dim> &dofs,
                const VectorType              &u,
                const VectorType              &v);

    /// Vertices at X + u + s v with velocity v: the boundary a time @p s
    /// after the last set_motion() under constant velocity (the linear
    /// interpolation of the staggered scheme).
    void
    interpolate (const double s);

    /// Vertex temperatures of a scalar field on @p dofs (ghosted vector)
    /// at @p time; each must be above 0 K (absolute, as the DEM's).
    void
    set_temperatures (const dealii::DoFHandler<dim> &dofs,
                      const VectorType              &temperature,
                      const double                   time);

    /// Where a facet point lies in the FE mesh.
    struct Location
    {
      /// False on ranks that do not own the facet's cell.
      bool                                                      owned;
      typename dealii::Triangulation<dim>::active_cell_iterator cell;
      dealii::Point<dim>                                        unit_point;
    };

    /// The cell and unit-cell point of the point of @p facet with
    /// barycentric @p weights (exact for parallelogram faces).
    Location
    locate (const unsigned int facet, const double *weights) const;

    /// Reference (undeformed) position of the point of @p facet with
    /// barycentric @p weights.
    dealii::Point<dim>
    reference_point (const unsigned int facet, const double *weights) const;

  private:
    struct Facet
    {
      unsigned int owner;
      /// Index into owned_cells on the owner.
      unsigned int                  local;
      unsigned int                  boundary_id;
      std::array<unsigned int, dim> cell_vertex;
    };

    /// Values per facet vertex of the owned facets, gathered into
    /// vertex-indexed arrays of @p components values.
    std::vector<double>
    gather_vertex_values (const dealii::DoFHandler<dim> &dofs,
                          const VectorType              &field,
                          const unsigned int             components) const;

    MPI_Comm           comm;
    unsigned int       rank;
    std::vector<Facet> facets;
    std::vector<typename dealii::Triangulation<dim>::active_cell_iterator>
                                        owned_cells;
    std::vector<dealii::Point<dim>>     reference;
    std::vector<dealii::Tensor<1, dim>> displacement;
    dem::SurfaceMesh<dim>               surface;
  };
} // namespace demfe::coupling

#endif
