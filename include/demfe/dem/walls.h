#ifndef demfe_dem_walls_h
#define demfe_dem_walls_h

#include <deal.II/base/point.h>

namespace demfe::dem
{
  /// @brief A fixed plane wall: infinite radius and mass. Particles live on
  /// the side its unit normal points to.
  template <int dim> struct PlaneWall
  {
    dealii::Point<dim>     point;
    dealii::Tensor<1, dim> normal;
    unsigned int           material;
  };
} // namespace demfe::dem

#endif
