#ifndef demfe_dem_wall_reach_h
#define demfe_dem_wall_reach_h

#include <demfe/dem/particles.h>
#include <demfe/dem/periodic.h>
#include <demfe/dem/walls.h>

#include <cstdint>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief The analytic walls each particle can reach before the next
   * neighbour-list build, so that a step tests only those (doc/engine.md).
   *
   * At a build, particle i keeps wall w when its centre is closer than
   * r_i + skin to it. Until the next build a particle's displacement plus
   * its radius growth stays below the skin (neighbour_list.h), and the
   * distance to a plane or a cylinder changes no faster than the centre
   * moves, so a wall left out cannot be touched. Tested by every particle:
   * walls whose geometry differs from the one at the build (a translating
   * cylinder), walls a periodic shift moves relative to the particles, all
   * walls when @p every_wall (wall bonds act beyond contact), and walls past
   * the 64th. The set is a superset of the touching walls, visited in
   * increasing w: the results are those of testing every wall.
   */
  template <int dim> class WallReach
  {
  public:
    /// Call once per step after the neighbour update; @p rebuilt: the list
    /// was rebuilt in this step.
    void
    update (const Particles<dim>          &p,
            const std::vector<Wall<dim>>  &walls,
            const double                   skin,
            const bool                     rebuilt,
            const PeriodicBoundaries<dim> &periodic,
            const bool                     every_wall);

    /// Bit w set: particle @p i may touch wall w in this step.
    std::uint64_t
    of (const unsigned int i) const
    {
      return near[i] | everyone;
    }

    /// Whether wall @p w is in the reach @p r of a particle.
    static bool
    includes (const std::uint64_t r, const unsigned int w)
    {
      return w >= max_walls || ((r >> w) & 1u) != 0;
    }

    /// Whether the reach @p r of a particle holds none of @p n_walls walls:
    /// most particles of a bed, which then skip the walls' loop.
    static bool
    reaches_none (const std::uint64_t r, const std::size_t n_walls)
    {
      return r == 0 && n_walls <= max_walls;
    }

  private:
    static constexpr unsigned int max_walls = 64;

    std::vector<std::uint64_t> near;
    std::vector<Wall<dim>>     walls_at_build;
    /// Walls tested whatever the distance at the build.
    std::uint64_t untracked = 0;
    /// untracked and the walls that moved since the build.
    std::uint64_t everyone = 0;
  };
} // namespace demfe::dem

#endif
