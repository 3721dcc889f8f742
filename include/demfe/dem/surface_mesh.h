#ifndef demfe_dem_surface_mesh_h
#define demfe_dem_surface_mesh_h

#include <deal.II/base/point.h>

#include <demfe/dem/vector_ops.h>

#include <array>
#include <vector>

namespace demfe::dem
{
  /// A wall of flat facets (segments in 2D, triangles in 3D) of infinite mass
  /// whose vertices may move; the owner updates vertices/velocities/
  /// temperatures between steps.
  template <int dim> struct SurfaceMesh
  {
    std::vector<dealii::Point<dim>> vertices;
    /// Per vertex; empty = at rest.
    std::vector<dealii::Tensor<1, dim>> velocities;
    /// Per vertex [K]; empty = adiabatic.
    std::vector<double> temperatures;
    /// Vertex indices; facets sharing a vertex index are adjacent.
    std::vector<std::array<unsigned int, dim>> facets;
    unsigned int                               material;
  };

  /// One particle-facet contact of this step (after de-duplication).
  template <int dim> struct SurfaceContact
  {
    unsigned int particle;
    unsigned int surface;
    unsigned int facet;
    /// Barycentric weights of the facet's vertices at the contact point
    /// (sum 1).
    std::array<double, dim> weights;
    /// Contact point on the facet.
    dealii::Point<dim> point;
    /// Force the particle exerts on the surface (at point).
    dealii::Tensor<1, dim> force;
    /// The contact moment on the surface beyond point x force (rolling/
    /// twisting slot), minus what the particle gets.
    AngularVector<dim> moment;
    /// Slip work of this step (eqs. 41-43), the source of eq. 134.
    double slip_work;
    /// The fraction of a full contact it counts for (FacetProximity::share);
    /// force and slip work include it, the thermal conductance takes it.
    double share = 1.;

    /// The members for a checkpoint, without the padding after facet.
    template <typename Archive, typename Record>
    static void
    checkpoint_fields (Archive &a, Record &r)
    {
      a.fields (r.particle,
                r.surface,
                r.facet,
                r.weights,
                r.point,
                r.force,
                r.moment,
                r.slip_work,
                r.share);
    }
  };

  /// Heat a surface contact delivered to the surface over a thermal update
  /// [J] (conduction, and the surface's share of frictional heat); weights
  /// [0, dim) are used.
  struct SurfaceHeat
  {
    unsigned int          surface;
    unsigned int          facet;
    std::array<double, 3> weights;
    double                energy;
  };
} // namespace demfe::dem

#endif
