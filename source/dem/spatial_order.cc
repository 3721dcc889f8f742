#include <deal.II/base/exceptions.h>

#include <demfe/dem/spatial_order.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace demfe::dem
{
  template <int dim>
  std::array<unsigned int, dim>
  axes_by_extent (const Particles<dim> &p)
  {
    std::array<double, dim> lo, hi;
    lo.fill (std::numeric_limits<double>::infinity ());
    hi.fill (-std::numeric_limits<double>::infinity ());
    for (const dealii::Point<dim> &x : p.position)
      for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = std::min (lo[d], x[d]);
        hi[d] = std::max (hi[d], x[d]);
      }
    std::array<unsigned int, dim> axes;
    std::iota (axes.begin (), axes.end (), 0u);
    if (!p.position.empty ())
      std::stable_sort (axes.begin (),
                        axes.end (),
                        [&] (const unsigned int a, const unsigned int b)
                        { return hi[a] - lo[a] > hi[b] - lo[b]; });
    return axes;
  }

  template <int dim>
  std::vector<unsigned int>
  spatial_order (const Particles<dim> &p, const double cell)
  {
    AssertThrow (cell > 0. && std::isfinite (cell),
                 dealii::ExcMessage ("internal: a sorting cell of " +
                                     std::to_string (cell) + " m"));
    const std::array<unsigned int, dim> axes = axes_by_extent (p);
    // Cell indices as doubles: far-flung centres cannot overflow them.
    std::vector<std::array<double, dim>> key (p.size ());
    for (unsigned int i = 0; i < p.size (); ++i)
      for (unsigned int k = 0; k < dim; ++k)
        key[i][k] = std::floor (p.position[i][axes[k]] / cell);
    std::vector<unsigned int> order (p.size ());
    std::iota (order.begin (), order.end (), 0u);
    std::stable_sort (order.begin (),
                      order.end (),
                      [&] (const unsigned int a, const unsigned int b)
                      { return key[a] < key[b]; });
    return order;
  }

  template std::array<unsigned int, 2>
  axes_by_extent<2> (const Particles<2> &);
  template std::array<unsigned int, 3>
  axes_by_extent<3> (const Particles<3> &);
  template std::vector<unsigned int>
  spatial_order (const Particles<2> &, double);
  template std::vector<unsigned int>
  spatial_order (const Particles<3> &, double);
} // namespace demfe::dem
