#ifndef demfe_fem_mesh_h
#define demfe_fem_mesh_h

#include <deal.II/distributed/tria.h>

#include <demfe/fem/fem_parameters.h>

#include <string>

namespace demfe::fem
{
  /**
   * @brief Build the coarse mesh named in @p mesh (GridGenerator shape or
   * Gmsh file) into @p triangulation and refine it globally. Boundary ids:
   * box 0/1 x min/max, 2/3 y min/max, 4/5 z min/max; cylinder 0 hull,
   * 1 and 2 the end faces; disc 0.
   */
  template <int dim>
  void
  make_mesh (const MeshParameters                              &mesh,
             dealii::parallel::distributed::Triangulation<dim> &triangulation);

  /// The boundary ids of the faces of the whole (distributed) mesh, "0, 1,
  /// 2" (sorted): what a message lists as allowed. Collective.
  template <int dim>
  std::string
  boundary_id_list (const dealii::Triangulation<dim> &triangulation,
                    MPI_Comm                          comm);

  /// Refuses a boundary condition on an id that no boundary face of the
  /// mesh carries (its load or constraint would be silently lost).
  template <int dim>
  void
  check_boundary_ids (const dealii::Triangulation<dim>     &triangulation,
                      const std::vector<BoundaryCondition> &conditions,
                      MPI_Comm                              comm);
} // namespace demfe::fem

#endif
