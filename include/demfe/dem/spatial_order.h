#ifndef demfe_dem_spatial_order_h
#define demfe_dem_spatial_order_h

#include <demfe/dem/particles.h>

#include <array>
#include <vector>

namespace demfe::dem
{
  /// The axes of the particle centres' bounding box from the longest extent
  /// to the shortest (ties: the lower axis first).
  template <int dim>
  std::array<unsigned int, dim>
  axes_by_extent (const Particles<dim> &p);

  /**
   * An order of the particles by cells of side @p cell: lexicographic in
   * the cell indices along axes_by_extent(), the longest axis slowest;
   * within a cell, by index. Returns the old index of each new position,
   * for Particles::reorder().
   *
   * Why: the contact pass visits rows in index order and reads each
   * partner's state. In this order a row's partners lie in the same
   * column of cells, the neighbouring columns and the next slab of the
   * longest axis, so the state it touches is a few slabs of cells, a
   * share of 3 / (cells along the longest axis) of all particles. With the
   * shortest axis slowest instead (the layers of a settled bed) that share
   * is 3 / (cells along the shortest axis): for the 200,000-particle bed of
   * the packing bench 7 times larger, and more than the 2 MB L2 cache
   * (doc/benchmarks_log.md).
   */
  template <int dim>
  std::vector<unsigned int>
  spatial_order (const Particles<dim> &p, const double cell);
} // namespace demfe::dem

#endif
