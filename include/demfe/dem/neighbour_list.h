#ifndef demfe_dem_neighbour_list_h
#define demfe_dem_neighbour_list_h

#include <deal.II/base/point.h>

#include <demfe/dem/particles.h>
#include <demfe/dem/periodic.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief Verlet neighbour list built by linked cells (DESIGN.md section 9).
   *
   * Row i lists, in increasing order, every j > i with
   * |x_i - x_j| < r_i + r_j + skin at the last build (CSR: offsets and
   * neighbours), so a loop over the rows visits each candidate pair once and
   * in (i, j) order, the order the contact loop's history merge needs.
   *
   * The list stays complete while no pair can have closed its gap by more
   * than the skin: a particle's share is its displacement since the build
   * plus its radius growth (thermal expansion), and update() rebuilds when
   * the two largest shares add up to the skin. The cell edge is the largest
   * diameter plus the skin, so neighbours are in the 3^dim adjacent cells
   * for any size ratio; small particles then share a cell by the hundreds
   * at 1:100, correct but slower. The rows are built in blocks of 512
   * particles on the threads, each block into its own list, and joined in
   * block order: the list does not depend on the thread count.
   *
   * With an inner skin fraction f < 1 the rows hold a sub-list: the pairs of
   * the list above within f times the skin at the last filtering, taken
   * from that list without a cell search and renewed when a pair may have
   * closed f times the skin, by the same test. A bed that barely moves then
   * reads about one candidate per contact instead of two (d = 2 mm, skin
   * 0.5 mm: (2.5 / 2)^3 = 1.95, f = 1/4: 1.2), while the cells are searched
   * as rarely as the skin allows. A list that follows one that lived fewer
   * than 3 / f updates (a fast flow, where the sub-list would be renewed
   * every step or two) and a list with extra pairs have no sub-list.
   *
   * With periodic boundaries the cells tile the periodic extent and wrap
   * around it, and distances and displacements are minimum images
   * (periodic.h); an axis of fewer than three cells is searched whole, so
   * no pair is listed twice.
   *
   * On request (keep_first_rows) the build also keeps, for each particle
   * k, the first row whose candidates include k (or k itself when no lower
   * row does): the first row whose contacts can act on k, which a threaded
   * contact loop needs to add a particle's forces in the serial order.
   */
  template <int dim> class NeighbourList
  {
  public:
    /// @p inner_fraction in (0, 1]: the sub-list's skin over @p skin; 1:
    /// no sub-list.
    explicit NeighbourList (const double skin           = 0.,
                            const double inner_fraction = 1.);

    double
    skin () const;

    /// Search across the periodic faces of @p b from the next build on.
    void
    set_periodic (const PeriodicBoundaries<dim> &b);

    /// Rebuild if a pair may have come into reach since the last build;
    /// else renew the sub-list if a pair may have come into its reach since
    /// it was filtered. @p extra_pairs, (i, j)-sorted with i < j, are added to
    /// the list on a rebuild whatever their distance (bonds that act beyond
    /// contact). Returns true when it rebuilt (not when it renewed the
    /// sub-list).
    bool
    update (
      const Particles<dim>                                     &p,
      const std::vector<std::pair<unsigned int, unsigned int>> &extra_pairs);

    /// Every centre moved by at most @p distance since the last update()
    /// (the drift's largest speed times the step) and no radius changed.
    /// While the largest share at the last check (or 0 at the build) plus
    /// the bounds given since add up to less than half the skin, update()
    /// needs no particle-by-particle check: no two shares can then reach
    /// the skin. An update() with no bound before it checks every particle.
    void
    bound_motion (const double distance);

    /// The largest distance d such that, with every centre of the @p n
    /// particles moved by at most d and no radius changed since the last
    /// update(), an update() after bound_motion (d) keeps the list (and the
    /// sub-list) without a check, a rebuild or a filtering; negative when
    /// none is (the next update() checks or builds). A step can then use
    /// the list while it moves the particles, if none moves farther.
    double
    spared_motion (const unsigned int n) const;

    /// Rebuild now.
    void
    build (
      const Particles<dim>                                     &p,
      const std::vector<std::pair<unsigned int, unsigned int>> &extra_pairs);

    /// First and one-past-last index into neighbours() of row @p i.
    std::size_t
    row_begin (const unsigned int i) const
    {
      return offsets[i];
    }

    std::size_t
    row_end (const unsigned int i) const
    {
      return offsets[i + 1];
    }

    /// The first row from @p first on that starts at index @p candidate of
    /// neighbours() or later; n_rows() if none does.
    unsigned int
    first_row_from (const std::size_t candidate, const unsigned int first) const
    {
      return std::lower_bound (
               offsets.begin () + first, offsets.end () - 1, candidate) -
             offsets.begin ();
    }

    const std::vector<unsigned int> &
    neighbours () const
    {
      return list;
    }

    std::size_t
    n_rows () const
    {
      return offsets.empty () ? 0 : offsets.size () - 1;
    }

    std::size_t
    n_builds () const
    {
      return builds;
    }

    /// Updates that the motion bound spared the check of every particle
    /// against the last build.
    std::size_t
    n_spared_checks () const
    {
      return built.spared_checks;
    }

    /// Sub-lists filtered from the list, one per build that has one and one
    /// per renewal.
    std::size_t
    n_filters () const
    {
      return filters;
    }

    /// Keep first_row () from the next build on.
    void
    keep_first_rows (const bool on);

    /// Rebuild at the next update: the particles were renumbered.
    void
    invalidate ()
    {
      stale = true;
    }

    /// The lowest i whose row lists k, or k when no row below k lists it.
    unsigned int
    first_row (const unsigned int k) const
    {
      return first_rows[k];
    }

  private:
    /// The state a list was made from (the build, or the sub-list's
    /// filtering) and a bound of every centre's displacement since: the
    /// largest share at the last check plus the bounds given since, and
    /// their number; valid while every update() since had one (bounded).
    struct Reference
    {
      double                          skin = 0.;
      std::vector<dealii::Point<dim>> position;
      std::vector<double>             radius;
      double                          motion_bound  = 0.;
      unsigned int                    bounded_steps = 0;
      bool                            bounded       = false;
      /// Checks that the bound spared.
      std::size_t spared_checks = 0;

      void
      take (const Particles<dim> &p);
    };

    /// Whether no pair can have closed the skin of @p r since it was taken:
    /// by its motion bound, else by a check of every particle, which then
    /// sets the bound.
    bool
    still_in_reach (const Particles<dim> &p, Reference &r) const;

    /// Whether a pair may have closed the skin of @p r; @p largest_share:
    /// the largest displacement plus radius growth since it was taken.
    bool
    needs_rebuild (const Particles<dim> &p,
                   const Reference      &r,
                   double               &largest_share) const;

    /// Whether the motion bound of @p r keeps every pair's closing below
    /// its skin, round-off included.
    bool
    within_motion_bound (const Reference &r) const;

    /// Whether a bound of @p motion_bound over @p bounded_steps keeps every
    /// pair's closing below @p skin, round-off included.
    bool
    within_motion_bound (const double       motion_bound,
                         const unsigned int bounded_steps,
                         const double       skin) const;

    /// spared_motion() of @p r alone.
    double
    spared_motion (const Reference &r) const;

    /// Whether the surfaces of particles i and j are closer than @p gap (a
    /// list's test of a pair: the build's and the sub-list's).
    bool
    within_gap (const Particles<dim> &p,
                const unsigned int    i,
                const unsigned int    j,
                const double          gap) const;

    /// The sub-list of the built rows into the rows, from the current
    /// positions.
    void
    filter (const Particles<dim> &p);

    void
    build_first_rows ();

    double                  skin_distance;
    double                  inner_fraction;
    PeriodicBoundaries<dim> periodic;

    Reference built;
    Reference filtered;

    /// CSR rows of the list that the accessors give: the sub-list when the
    /// list has one, else the built list itself.
    std::vector<std::size_t>  offsets;
    std::vector<unsigned int> list;
    /// The built rows while there is a sub-list (else swapped into
    /// offsets and list, and only their storage is reused).
    std::vector<std::size_t>  built_offsets;
    std::vector<unsigned int> built_list;
    bool                      with_inner = false;
    /// Whether the next build that follows from motion has a sub-list: the
    /// list before it lived long enough. Updates since the last build.
    bool         inner_wanted = true;
    unsigned int updates      = 0;

    /// Linked cells, reused between builds: particles sorted by cell, and
    /// where each cell starts in that order.
    std::vector<unsigned int> cell_of;
    std::vector<unsigned int> cell_start;
    std::vector<unsigned int> by_cell;

    bool                      with_first_rows = false;
    std::vector<unsigned int> first_rows;

    std::size_t builds  = 0;
    std::size_t filters = 0;
    bool        stale   = false;

    bool bound_given = false;
    /// The largest coordinate magnitude at the build, which sets the
    /// round-off of a drift.
    double coordinate_scale = 0.;
  };
} // namespace demfe::dem

#endif
