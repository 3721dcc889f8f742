#ifndef demfe_dem_periodic_h
#define demfe_dem_periodic_h

#include <deal.II/base/point.h>

#include <array>
#include <cmath>

namespace demfe::dem
{
  /**
   * @brief Periodic boundaries of a box domain: along each periodic axis d
   * the domain [lower_d, lower_d + length_d) repeats, particles that leave
   * it re-enter at the opposite face, and two particles interact through
   * the nearest of their images (minimum image). The minimum image is the
   * only one in reach when length_d >= 2 (largest diameter + skin), which
   * the prm check enforces.
   */
  template <int dim> struct PeriodicBoundaries
  {
    std::array<bool, dim>  axis{};
    dealii::Point<dim>     lower;
    dealii::Tensor<1, dim> length;

    bool
    any () const
    {
      for (const bool a : axis)
        if (a)
          return true;
      return false;
    }

    /// The image of the separation @p d = x_j - x_i nearest to zero.
    dealii::Tensor<1, dim>
    minimum_image (dealii::Tensor<1, dim> d) const
    {
      for (unsigned int k = 0; k < dim; ++k)
        if (axis[k])
          d[k] -= length[k] * std::round (d[k] / length[k]);
      return d;
    }

    /// @p x moved into the domain along the periodic axes.
    void
    wrap (dealii::Point<dim> &x) const
    {
      for (unsigned int k = 0; k < dim; ++k)
        if (axis[k])
        {
          x[k] -= length[k] * std::floor ((x[k] - lower[k]) / length[k]);
          // Round-off of a position just below lower can land on the upper
          // face, which belongs to the next image.
          if (x[k] >= lower[k] + length[k])
            x[k] = lower[k];
        }
    }
  };
} // namespace demfe::dem

#endif
