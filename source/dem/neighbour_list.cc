#include <deal.II/base/exceptions.h>
#include <deal.II/base/parallel.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/neighbour_list.h>
#include <demfe/dem/particle_blocks.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace demfe::dem
{
  namespace
  {
    /// Rows 0 to n into the CSR @p offsets (n + 1 zeros) and @p list (empty)
    /// by @p fill_rows (first, last, rows), which writes the rows [first,
    /// last) into rows and each row's end relative to rows into
    /// offsets[i + 1]. Blocks of rows on the threads, each into its own
    /// list, joined in block order: the list is the same on any number of
    /// threads.
    template <typename FillRows>
    void
    rows_in_blocks (const unsigned int         n,
                    const FillRows            &fill_rows,
                    std::vector<std::size_t>  &offsets,
                    std::vector<unsigned int> &list)
    {
      constexpr unsigned int                 block = 512;
      std::vector<std::vector<unsigned int>> block_rows (
        n_particle_blocks (n, block));
      for_each_particle_block (n,
                               block,
                               [&] (const unsigned int b,
                                    const unsigned int first,
                                    const unsigned int last)
                               { fill_rows (first, last, block_rows[b]); });
      for (unsigned int b = 0; b < block_rows.size (); ++b)
      {
        const std::size_t base = list.size ();
        list.insert (list.end (), block_rows[b].begin (), block_rows[b].end ());
        for (unsigned int i = b * block; i < std::min ((b + 1) * block, n); ++i)
          offsets[i + 1] += base;
      }
    }
  } // namespace

  template <int dim>
  NeighbourList<dim>::NeighbourList (const double skin,
                                     const double inner_fraction)
      : skin_distance (skin)
      , inner_fraction (inner_fraction)
  {
    AssertThrow (skin >= 0. && std::isfinite (skin),
                 dealii::ExcMessage ("internal: negative neighbour skin"));
    AssertThrow (inner_fraction > 0. && inner_fraction <= 1.,
                 dealii::ExcMessage ("internal: inner skin fraction " +
                                     core::format_number (inner_fraction) +
                                     " outside (0, 1]"));
    built.skin    = skin;
    filtered.skin = inner_fraction * skin;
    offsets.push_back (0);
  }

  template <int dim>
  void
  NeighbourList<dim>::Reference::take (const Particles<dim> &p)
  {
    position      = p.position;
    radius        = p.radius;
    motion_bound  = 0.;
    bounded_steps = 0;
    bounded       = true;
  }

  template <int dim>
  bool
  NeighbourList<dim>::within_gap (const Particles<dim> &p,
                                  const unsigned int    i,
                                  const unsigned int    j,
                                  const double          gap) const
  {
    const double reach = p.radius[i] + p.radius[j] + gap;
    return periodic.minimum_image (p.position[j] - p.position[i])
             .norm_square () < reach * reach;
  }

  template <int dim>
  double
  NeighbourList<dim>::skin () const
  {
    return skin_distance;
  }

  template <int dim>
  void
  NeighbourList<dim>::set_periodic (const PeriodicBoundaries<dim> &b)
  {
    periodic      = b;
    builds        = 0; // rebuild at the next update
    built.bounded = false;
    built.position.clear ();
  }

  template <int dim>
  bool
  NeighbourList<dim>::needs_rebuild (const Particles<dim> &p,
                                     const Reference      &r,
                                     double               &largest_share) const
  {
    // The two largest shares bound what any pair can have closed. Blocks
    // of particles in parallel; their top two merge exactly.
    struct Largest
    {
      double first = 0., second = 0.;

      void
      add (const double share)
      {
        if (share > second)
        {
          second = std::min (share, first);
          first  = std::max (share, first);
        }
      }
    };
    constexpr unsigned int block = 4096;
    std::vector<Largest>   largest (n_particle_blocks (p.size (), block));
    for_each_particle_block (
      p.size (),
      block,
      [&] (
        const unsigned int b, const unsigned int begin, const unsigned int end)
      {
        Largest l;
        for (unsigned int i = begin; i < end; ++i)
          // A particle wrapped across a periodic face moved by its image.
          l.add (
            periodic.minimum_image (p.position[i] - r.position[i]).norm () +
            std::max (0., p.radius[i] - r.radius[i]));
        largest[b] = l;
      });
    Largest all;
    for (const Largest &l : largest)
    {
      all.add (l.first);
      all.add (l.second);
    }
    const double first = all.first, second = all.second;
    largest_share = first;
    // A relative margin for the round-off of the distances; with a zero
    // skin any motion rebuilds.
    return first + second > r.skin * (1. - 1e-10);
  }

  template <int dim>
  void
  NeighbourList<dim>::bound_motion (const double distance)
  {
    AssertThrow (distance >= 0.,
                 dealii::ExcMessage ("internal: negative motion bound"));
    for (Reference *r : {&built, &filtered})
    {
      r->motion_bound += distance;
      ++r->bounded_steps;
    }
    bound_given = true;
  }

  template <int dim>
  bool
  NeighbourList<dim>::within_motion_bound (const Reference &r) const
  {
    return within_motion_bound (r.motion_bound, r.bounded_steps, r.skin);
  }

  template <int dim>
  bool
  NeighbourList<dim>::within_motion_bound (const double       motion_bound,
                                           const unsigned int bounded_steps,
                                           const double       skin) const
  {
    // A drift rounds each coordinate by up to half an ulp of its value,
    // which the bound of the speeds does not see; the sum of the bounds
    // rounds too.
    const double eps = std::numeric_limits<double>::epsilon ();
    const double round_off =
      4. * eps * bounded_steps * (coordinate_scale + motion_bound) +
      1e-9 * motion_bound;
    return 2. * (motion_bound + round_off) < skin * (1. - 1e-10);
  }

  template <int dim>
  double
  NeighbourList<dim>::spared_motion (const Reference &r) const
  {
    if (!r.bounded)
      return -1.;
    // within_motion_bound() is linear in the bound: solve it, and keep a
    // relative margin for the rounding of the solution, checked.
    const double       eps   = std::numeric_limits<double>::epsilon ();
    const unsigned int steps = r.bounded_steps + 1;
    const double       slope = 1. + 4. * eps * steps + 1e-9;
    const double       d =
      ((0.5 * r.skin * (1. - 1e-10) - 4. * eps * steps * coordinate_scale) /
         slope -
       r.motion_bound) *
      (1. - 1e-9);
    return d > 0. && within_motion_bound (r.motion_bound + d, steps, r.skin)
             ? d
             : -1.;
  }

  template <int dim>
  double
  NeighbourList<dim>::spared_motion (const unsigned int n) const
  {
    if (stale || builds == 0 || n != built.position.size ())
      return -1.;
    const double d = spared_motion (built);
    return with_inner ? std::min (d, spared_motion (filtered)) : d;
  }

  template <int dim>
  bool
  NeighbourList<dim>::still_in_reach (const Particles<dim> &p,
                                      Reference            &r) const
  {
    // A settled bed moves far less than the skin between builds: the
    // bound then spares the pass over every particle.
    if (r.bounded && within_motion_bound (r))
    {
      ++r.spared_checks;
      return true;
    }
    double largest_share = 0.;
    if (needs_rebuild (p, r, largest_share))
      return false;
    // The pass measured every share: the largest bounds every displacement
    // from now on (its own round-off is in the 1e-9).
    r.motion_bound  = largest_share;
    r.bounded_steps = 0;
    r.bounded       = true;
    return true;
  }

  template <int dim>
  bool
  NeighbourList<dim>::update (
    const Particles<dim>                                     &p,
    const std::vector<std::pair<unsigned int, unsigned int>> &extra_pairs)
  {
    // The list still describes these particles.
    const bool current =
      !stale && builds > 0 && p.size () == built.position.size ();
    built.bounded    = built.bounded && bound_given;
    filtered.bounded = filtered.bounded && bound_given;
    bound_given      = false;
    ++updates;
    if (!current)
    {
      build (p, extra_pairs);
      return true;
    }
    if (!still_in_reach (p, built))
    {
      // A sub-list renewed every step or two costs more than it saves.
      inner_wanted = updates >= 3. / inner_fraction;
      build (p, extra_pairs);
      return true;
    }
    if (with_inner && !still_in_reach (p, filtered))
      filter (p);
    return false;
  }

  template <int dim>
  void
  NeighbourList<dim>::build (
    const Particles<dim>                                     &p,
    const std::vector<std::pair<unsigned int, unsigned int>> &extra_pairs)
  {
    ++builds;
    stale       = false;
    bound_given = false;
    updates     = 0;
    built.take (p);
    with_inner = inner_fraction < 1. && skin_distance > 0. &&
                 extra_pairs.empty () && inner_wanted;
    const unsigned int n = p.size ();
    built_offsets.assign (n + 1, 0);
    built_list.clear ();
    if (n == 0)
    {
      offsets.swap (built_offsets);
      list.swap (built_list);
      with_inner = false;
      if (with_first_rows)
        build_first_rows ();
      return;
    }

    dealii::Point<dim> lower = p.position[0], upper = p.position[0];
    double             largest_radius = 0.;
    for (unsigned int i = 0; i < n; ++i)
    {
      for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = std::min (lower[d], p.position[i][d]);
        upper[d] = std::max (upper[d], p.position[i][d]);
      }
      largest_radius = std::max (largest_radius, p.radius[i]);
    }
    // Component by component: the norm of a finite span overflowed for
    // particles 1e154 m apart.
    for (unsigned int d = 0; d < dim; ++d)
      AssertThrow (std::isfinite (upper[d] - lower[d]),
                   dealii::ExcMessage (
                     "the particles span [" + core::format_number (lower[d]) +
                     ", " + core::format_number (upper[d]) + "] m along axis " +
                     std::to_string (d) +
                     ", beyond the range of a double (a position that is "
                     "not finite, or loads that threw a particle that far)"));

    coordinate_scale = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      coordinate_scale = std::max (
        {coordinate_scale,
         std::abs (lower[d]),
         std::abs (upper[d]),
         periodic.axis[d] ? std::abs (periodic.lower[d]) + periodic.length[d]
                          : 0.});

    // Any pair in reach is within one cell edge of each other.
    double edge = 2. * largest_radius + skin_distance;
    // A few particles far apart would ask for a huge grid: coarser cells
    // stay correct, only slower.
    const double            max_cells = std::max (64. * n, 4096.);
    std::array<double, 3>   extent{};
    std::array<unsigned, 3> n_cells{{1, 1, 1}};
    for (;;)
    {
      double total = 1.;
      for (unsigned int d = 0; d < dim; ++d)
      {
        // A periodic axis: whole cells of at least the edge over the
        // extent, which wrap.
        extent[d] = periodic.axis[d] ? periodic.length[d] : upper[d] - lower[d];
        n_cells[d] = periodic.axis[d]
                       ? std::max (1u,
                                   static_cast<unsigned int> (std::min (
                                     std::floor (extent[d] / edge), 1e6)))
                       : static_cast<unsigned int> (
                           std::min (std::floor (extent[d] / edge), 1e6)) +
                           1;
        total *= n_cells[d];
      }
      if (total <= max_cells)
        break;
      edge *= 2.;
    }
    const unsigned int    n_total = n_cells[0] * n_cells[1] * n_cells[2];
    std::array<double, 3> cell_size{{edge, edge, edge}};
    for (unsigned int d = 0; d < dim; ++d)
      if (periodic.axis[d])
      {
        lower[d]     = periodic.lower[d];
        cell_size[d] = extent[d] / n_cells[d];
      }

    const auto cell_coordinate = [&] (const double x, const unsigned int d)
    {
      // max: a position a round-off below a periodic lower face.
      return std::min (static_cast<unsigned int> (
                         std::max (0., (x - lower[d]) / cell_size[d])),
                       n_cells[d] - 1);
    };

    // Counting sort of the particles by cell.
    cell_of.resize (n);
    cell_start.assign (n_total + 1, 0);
    for (unsigned int i = 0; i < n; ++i)
    {
      unsigned int c = 0;
      for (int d = dim - 1; d >= 0; --d)
        c = c * n_cells[d] + cell_coordinate (p.position[i][d], d);
      cell_of[i] = c;
      ++cell_start[c + 1];
    }
    for (unsigned int c = 0; c < n_total; ++c)
      cell_start[c + 1] += cell_start[c];
    by_cell.resize (n);
    {
      std::vector<unsigned int> cursor (cell_start.begin (),
                                        cell_start.end () - 1);
      for (unsigned int i = 0; i < n; ++i)
        by_cell[cursor[cell_of[i]]++] = i;
    }

    // The rows of particles [first, last) into @p rows, each row's end
    // (relative to rows) in offsets[i + 1].
    const auto fill_rows = [&] (const unsigned int         first,
                                const unsigned int         last,
                                std::vector<unsigned int> &rows)
    {
      rows.clear ();
      std::size_t extra = std::lower_bound (extra_pairs.begin (),
                                            extra_pairs.end (),
                                            std::make_pair (first, 0u)) -
                          extra_pairs.begin ();
      for (unsigned int i = first; i < last; ++i)
      {
        const std::size_t  row = rows.size ();
        std::array<int, 3> c{};
        for (unsigned int d = 0; d < dim; ++d)
          c[d] = cell_coordinate (p.position[i][d], d);
        // The neighbour cell range per axis; a periodic one wraps (an axis
        // of fewer than three cells is taken whole).
        std::array<int, 3> lo{}, hi{};
        for (unsigned int d = 0; d < dim; ++d)
        {
          const int n_d = n_cells[d];
          if (periodic.axis[d] && n_d >= 3)
          {
            lo[d] = c[d] - 1;
            hi[d] = c[d] + 1;
          }
          else if (periodic.axis[d])
          {
            lo[d] = 0;
            hi[d] = n_d - 1;
          }
          else
          {
            lo[d] = std::max (c[d] - 1, 0);
            hi[d] = std::min (c[d] + 1, n_d - 1);
          }
        }
        const auto wrapped = [&] (const int k, const unsigned int d)
        {
          const int n_d = n_cells[d];
          return static_cast<unsigned int> ((k + n_d) % n_d);
        };
        // Cells next to each other along x are next to each other in
        // by_cell: the x range of a (y, z) row of cells is one run of
        // candidates, or two where it wraps across a periodic face.
        std::array<std::array<unsigned int, 2>, 2> x_runs{};
        unsigned int                               n_x_runs = 1;
        if (lo[0] >= 0 && hi[0] < static_cast<int> (n_cells[0]))
          x_runs[0] = {{static_cast<unsigned int> (lo[0]),
                        static_cast<unsigned int> (hi[0])}};
        else if (lo[0] < 0)
        {
          x_runs[0] = {{0, static_cast<unsigned int> (hi[0])}};
          x_runs[1] = {{wrapped (lo[0], 0), n_cells[0] - 1}};
          n_x_runs  = 2;
        }
        else
        {
          x_runs[0] = {{static_cast<unsigned int> (lo[0]), n_cells[0] - 1}};
          x_runs[1] = {{0, wrapped (hi[0], 0)}};
          n_x_runs  = 2;
        }
        for (int cz = lo[2]; cz <= hi[2]; ++cz)
          for (int cy = lo[1]; cy <= hi[1]; ++cy)
          {
            const unsigned int row_of_cells =
              (wrapped (cz, 2) * n_cells[1] + wrapped (cy, 1)) * n_cells[0];
            for (unsigned int r = 0; r < n_x_runs; ++r)
              for (unsigned int k = cell_start[row_of_cells + x_runs[r][0]];
                   k < cell_start[row_of_cells + x_runs[r][1] + 1];
                   ++k)
              {
                const unsigned int j = by_cell[k];
                if (j <= i)
                  continue;
                if (within_gap (p, i, j, skin_distance))
                  rows.push_back (j);
              }
          }
        bool with_extra = false;
        for (; extra < extra_pairs.size () && extra_pairs[extra].first == i;
             ++extra)
        {
          AssertThrow (extra_pairs[extra].second > i &&
                         extra_pairs[extra].second < n,
                       dealii::ExcMessage ("internal: bad extra pair"));
          rows.push_back (extra_pairs[extra].second);
          with_extra = true;
        }
        std::sort (rows.begin () + row, rows.end ());
        if (with_extra)
          rows.erase (std::unique (rows.begin () + row, rows.end ()),
                      rows.end ());
        built_offsets[i + 1] = rows.size ();
      }
    };
    rows_in_blocks (n, fill_rows, built_offsets, built_list);
    if (with_inner)
      filter (p);
    else
    {
      offsets.swap (built_offsets);
      list.swap (built_list);
      if (with_first_rows)
        build_first_rows ();
    }
  }

  template <int dim>
  void
  NeighbourList<dim>::filter (const Particles<dim> &p)
  {
    ++filters;
    filtered.take (p);
    const unsigned int n = p.size ();
    offsets.assign (n + 1, 0);
    list.clear ();
    const auto fill_rows = [&] (const unsigned int         first,
                                const unsigned int         last,
                                std::vector<unsigned int> &rows)
    {
      rows.clear ();
      for (unsigned int i = first; i < last; ++i)
      {
        for (std::size_t c = built_offsets[i]; c < built_offsets[i + 1]; ++c)
        {
          const unsigned int j = built_list[c];
          if (within_gap (p, i, j, filtered.skin))
            rows.push_back (j);
        }
        offsets[i + 1] = rows.size ();
      }
    };
    rows_in_blocks (n, fill_rows, offsets, list);
    if (with_first_rows)
      build_first_rows ();
  }

  template <int dim>
  void
  NeighbourList<dim>::keep_first_rows (const bool on)
  {
    with_first_rows = on;
    builds          = 0; // rebuild at the next update
  }

  template <int dim>
  void
  NeighbourList<dim>::build_first_rows ()
  {
    const unsigned int n = n_rows ();
    first_rows.resize (n);
    for (unsigned int k = 0; k < n; ++k)
      first_rows[k] = k;
    // Rows in increasing i: the first to list k sets it.
    for (unsigned int i = n; i-- > 0;)
      for (std::size_t c = offsets[i]; c < offsets[i + 1]; ++c)
        first_rows[list[c]] = i;
  }

  template class NeighbourList<2>;
  template class NeighbourList<3>;
} // namespace demfe::dem
