#ifndef demfe_dem_surface_mesh_h
#define demfe_dem_surface_mesh_h

#include <deal.II/base/point.h>

#include <demfe/dem/vector_ops.h>

#include <array>
#include <vector>

namespace demfe::dem
{
  /// A wall of flat facets (segments in 2D, triangles in 3D) of infinite
  /// mass whose vertices may move; the owner updates vertices, velocities
  /// and temperatures between steps.
  template <int dim> struct SurfaceMesh
  {
    std::vector<dealii::Point<dim>>            vertices;
    std::vector<dealii::Tensor<1, dim>>        velocities;
    std::vector<double>                        temperatures;
    std::vector<std::array<unsigned int, dim>> facets;
    unsigned int                               material;
  };

  /// One particle-facet contact of this step (after de-duplication).
  template <int dim> struct SurfaceContact
  {
    unsigned int            particle;
    unsigned int            surface;
    unsigned int            facet;
    std::array<double, dim> weights;
    dealii::Point<dim>      point;
    dealii::Tensor<1, dim>  force;
    AngularVector<dim>      moment;
  };

  /// Heat a surface contact delivered to the surface over a thermal update.
  struct SurfaceHeat
  {
    unsigned int          surface;
    unsigned int          facet;
    std::array<double, 3> weights;
    double                energy;
  };
} // namespace demfe::dem

#endif
