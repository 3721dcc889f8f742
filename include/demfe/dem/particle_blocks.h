#ifndef demfe_dem_particle_blocks_h
#define demfe_dem_particle_blocks_h

#include <deal.II/base/parallel.h>

#include <algorithm>

namespace demfe::dem
{
  /// The number of blocks of @p block_size consecutive particles of n.
  inline unsigned int
  n_particle_blocks (const unsigned int n, const unsigned int block_size)
  {
    return (n + block_size - 1) / block_size;
  }

  /**
   * Call @p f (b, begin, end) for each block b of @p block_size consecutive
   * particles [begin, end) of [0, n), on the threads. One thread visits a
   * block's particles in order, so a result kept per block (in a local,
   * stored once: neighbouring blocks share cache lines) does not depend on
   * the thread count.
   */
  template <typename Function>
  void
  for_each_particle_block (const unsigned int n,
                           const unsigned int block_size,
                           const Function    &f)
  {
    dealii::parallel::apply_to_subranges (
      0u,
      n_particle_blocks (n, block_size),
      [&] (const unsigned int first, const unsigned int last)
      {
        for (unsigned int b = first; b < last; ++b)
          f (b, b * block_size, std::min ((b + 1) * block_size, n));
      },
      1);
  }
} // namespace demfe::dem

#endif
