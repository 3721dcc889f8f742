#include <deal.II/base/bounding_box.h>
#include <deal.II/base/exceptions.h>

#include <demfe/dem/spatial_order.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace demfe::dem
{
  template <int dim>
  std::array<unsigned int, dim>
  axes_by_extent (const Particles<dim> &p)
  {
    const dealii::BoundingBox<dim> box (p.position);
    std::array<unsigned int, dim>  axes;
    std::iota (axes.begin (), axes.end (), 0u);
    std::stable_sort (axes.begin (),
                      axes.end (),
                      [&] (const unsigned int a, const unsigned int b)
                      { return box.side_length (a) > box.side_length (b); });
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
