#include <demfe/dem/wall_reach.h>

#include <algorithm>

namespace demfe::dem
{
  namespace
  {
    template <int dim>
    bool
    same_geometry (const Wall<dim> &a, const Wall<dim> &b)
    {
      return a.shape == b.shape && a.point == b.point && a.normal == b.normal &&
             a.radius == b.radius && a.inside == b.inside;
    }

    /// Whether shifting a particle by a period leaves its distance to @p w
    /// unchanged: a plane parallel to the periodic axes, a cylinder (3D)
    /// along its only periodic axis.
    template <int dim>
    bool
    shift_invariant (const Wall<dim> &w, const PeriodicBoundaries<dim> &b)
    {
      for (unsigned int k = 0; k < dim; ++k)
      {
        if (!b.axis[k])
          continue;
        if (w.shape == WallShape::plane)
        {
          if (w.normal[k] != 0.)
            return false;
          continue;
        }
        if (dim == 2)
          return false;
        for (unsigned int l = 0; l < dim; ++l)
          if (l != k && w.normal[l] != 0.)
            return false;
      }
      return true;
    }
  } // namespace

  template <int dim>
  void
  WallReach<dim>::update (const Particles<dim>          &p,
                          const std::vector<Wall<dim>>  &walls,
                          const double                   skin,
                          const bool                     rebuilt,
                          const PeriodicBoundaries<dim> &periodic,
                          const bool                     every_wall)
  {
    const unsigned int n_tracked =
      std::min<unsigned int> (walls.size (), max_walls);
    const bool same_walls = walls.size () == walls_at_build.size ();
    if (!rebuilt && same_walls && near.size () == p.size ())
    {
      everyone = untracked;
      for (unsigned int w = 0; w < n_tracked; ++w)
        if (!same_geometry (walls[w], walls_at_build[w]))
          everyone |= std::uint64_t (1) << w;
    }
    else
    {
      walls_at_build = walls;
      untracked      = 0;
      for (unsigned int w = 0; w < n_tracked; ++w)
        if (!shift_invariant (walls[w], periodic))
          untracked |= std::uint64_t (1) << w;
      near.assign (p.size (), 0);
      for (unsigned int i = 0; i < p.size (); ++i)
        for (unsigned int w = 0; w < n_tracked; ++w)
          if (closest_point (walls[w], p.position[i]).distance <
              p.radius[i] + skin)
            near[i] |= std::uint64_t (1) << w;
      everyone = untracked;
    }
    if (every_wall)
      everyone = ~std::uint64_t (0);
  }

  template class WallReach<2>;
  template class WallReach<3>;
} // namespace demfe::dem
