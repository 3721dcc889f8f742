// The Verlet list built by linked cells (neighbour_list.h) must give exactly
// the contact set of the brute-force all-pairs search, step after step,
// while random polydisperse particles (size ratios 1, 1:10, 1:100, log-
// uniform) move and grow, so that the list is reused between rebuilds and
// rebuilt many times. Reference: all pairs i < j with |x_i - x_j| < r_i +
// r_j, the same expression the contact loop evaluates; tolerance: none,
// the sets must be identical and in the same (i, j) order. The contact
// loop fed by the list must count the same contacts as the brute force.
// With periodic boundaries (periodic.h; all axes, or x only with the other
// axes bounded) the reference is the same search over minimum images,
// particles that leave the box re-entering at the opposite face.
// A second list told each step's largest displacement (bound_motion) must
// rebuild at exactly the same steps as the one that checks every particle,
// while most of its checks are spared; every 50th step it is told nothing
// and must fall back to the check until its next build.
// A list with a sub-list of a quarter of the skin, in the same runs, must
// give the same contact sets, rows within those of the one-level list,
// first rows that are the lowest rows listing each particle, and rebuild at
// the same steps; in a fast gas only its first list may have a sub-list.
// The walls in reach (wall_reach.h) must, at every step, include every wall
// a particle touches (reference: all particle-wall pairs with
// closest_point distance < r; tolerance: none) for the box faces, an
// oblique plane, a fixed cylinder and a translating one, while leaving most
// particle-wall tests out.
#include <demfe/dem/contact_model.h>
#include <demfe/dem/neighbour_list.h>
#include <demfe/dem/periodic.h>
#include <demfe/dem/wall_reach.h>

#include "../test_tools.h"

#include <algorithm>
#include <random>

using namespace demfe;
using namespace demfe::dem;

namespace
{
  using Pairs = std::vector<std::pair<unsigned int, unsigned int>>;

  template <int dim>
  Pairs
  brute_force_contacts (const Particles<dim>          &p,
                        const PeriodicBoundaries<dim> &periodic = {})
  {
    Pairs result;
    for (unsigned int i = 0; i < p.size (); ++i)
      for (unsigned int j = i + 1; j < p.size (); ++j)
      {
        const double reach = p.radius[i] + p.radius[j];
        if (periodic.minimum_image (p.position[j] - p.position[i])
              .norm_square () < reach * reach)
          result.emplace_back (i, j);
      }
    return result;
  }

  /// Contacts among the list's candidates; false in @p well_formed if a
  /// row is not strictly increasing or holds a j <= i.
  template <int dim>
  Pairs
  listed_contacts (const Particles<dim>          &p,
                   const NeighbourList<dim>      &list,
                   bool                          &well_formed,
                   const PeriodicBoundaries<dim> &periodic = {})
  {
    Pairs result;
    for (unsigned int i = 0; i < p.size (); ++i)
      for (std::size_t c = list.row_begin (i); c < list.row_end (i); ++c)
      {
        const unsigned int j = list.neighbours ()[c];
        if (j <= i ||
            (c > list.row_begin (i) && list.neighbours ()[c - 1] >= j))
          well_formed = false;
        const double reach = p.radius[i] + p.radius[j];
        if (periodic.minimum_image (p.position[j] - p.position[i])
              .norm_square () < reach * reach)
          result.emplace_back (i, j);
      }
    return result;
  }

  struct Case
  {
    unsigned int n;
    double       size_ratio;
    /// Relative radius growth per step (thermal expansion).
    double       growth;
    unsigned int steps;
  };

  /// Random particles in a box of solid fraction 0.3 (overlaps allowed),
  /// radii log-uniform in [r_min, ratio r_min].
  template <int dim>
  Particles<dim>
  random_particles (const Case &c, std::mt19937 &rng, double &side)
  {
    const double                           r_min = 1e-3;
    std::uniform_real_distribution<double> unit (0., 1.);
    std::vector<double>                    radii;
    double                                 volume = 0.;
    for (unsigned int i = 0; i < c.n; ++i)
    {
      radii.push_back (r_min * std::pow (c.size_ratio, unit (rng)));
      volume += dim == 2 ? M_PI * std::pow (radii.back (), 2)
                         : 4. / 3. * M_PI * std::pow (radii.back (), 3);
    }
    side = std::pow (volume / 0.3, 1. / dim);
    Particles<dim> p;
    for (const double r : radii)
    {
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = side * unit (rng);
      p.add (x, r, 1000., 1., 0, {}, {});
    }
    return p;
  }

  /// Whether first_row (k) is the lowest row listing k, or k: the first
  /// row that lists k in a scan from row 0 up.
  template <int dim>
  bool
  first_rows_match (const NeighbourList<dim> &list)
  {
    const unsigned int        unseen = dealii::numbers::invalid_unsigned_int;
    std::vector<unsigned int> lowest (list.n_rows (), unseen);
    for (unsigned int i = 0; i < list.n_rows (); ++i)
      for (std::size_t c = list.row_begin (i); c < list.row_end (i); ++c)
        if (lowest[list.neighbours ()[c]] == unseen)
          lowest[list.neighbours ()[c]] = i;
    for (unsigned int k = 0; k < list.n_rows (); ++k)
      if (list.first_row (k) != (lowest[k] == unseen ? k : lowest[k]))
        return false;
    return true;
  }

  /// Whether every row of @p sub is within the same row of @p whole.
  template <int dim>
  bool
  rows_within (const NeighbourList<dim> &sub, const NeighbourList<dim> &whole)
  {
    if (sub.n_rows () != whole.n_rows ())
      return false;
    for (unsigned int i = 0; i < sub.n_rows (); ++i)
      if (!std::includes (whole.neighbours ().begin () + whole.row_begin (i),
                          whole.neighbours ().begin () + whole.row_end (i),
                          sub.neighbours ().begin () + sub.row_begin (i),
                          sub.neighbours ().begin () + sub.row_end (i)))
        return false;
    return true;
  }

  /// The faces of the box [0, side]^dim, an oblique plane through its
  /// centre, a cylinder (a circle in 2D) holding the particles, and a post
  /// that the caller translates, last.
  template <int dim>
  std::vector<Wall<dim>>
  test_walls (const double side)
  {
    std::vector<Wall<dim>> walls;
    for (unsigned int d = 0; d < dim; ++d)
      for (const double direction : {1., -1.})
      {
        Wall<dim> face;
        face.point[d]  = direction > 0. ? 0. : side;
        face.normal[d] = direction;
        walls.push_back (face);
      }
    Wall<dim> oblique;
    for (unsigned int d = 0; d < dim; ++d)
    {
      oblique.point[d]  = 0.5 * side;
      oblique.normal[d] = 1. / std::sqrt (double (dim));
    }
    walls.push_back (oblique);
    Wall<dim> drum;
    drum.shape           = WallShape::cylinder;
    drum.point           = oblique.point;
    drum.normal[dim - 1] = 1.;
    drum.radius          = 0.45 * side;
    walls.push_back (drum);
    Wall<dim> post = drum;
    post.radius    = 0.1 * side;
    post.inside    = false;
    walls.push_back (post);
    return walls;
  }

  /// Particle-wall tests of one case for WallReach.
  struct WallTally
  {
    std::size_t tests    = 0;
    std::size_t skipped  = 0;
    std::size_t touching = 0;
    /// Touching, but not in reach: must stay 0.
    std::size_t missed = 0;
    /// The post left out after it moved since the build: must stay 0.
    std::size_t moving_skipped = 0;
  };

  template <int dim>
  void
  tally_walls (const Particles<dim>         &p,
               const std::vector<Wall<dim>> &walls,
               const WallReach<dim>         &reach,
               const bool                    rebuilt,
               WallTally                    &t)
  {
    for (unsigned int i = 0; i < p.size (); ++i)
      for (unsigned int w = 0; w < walls.size (); ++w)
      {
        const bool touching =
          closest_point (walls[w], p.position[i]).distance < p.radius[i];
        const bool in_reach = WallReach<dim>::includes (reach.of (i), w);
        ++t.tests;
        t.touching += touching;
        t.skipped += !in_reach;
        t.missed += touching && !in_reach;
        t.moving_skipped += !rebuilt && w + 1 == walls.size () && !in_reach;
      }
  }

  /// Periodic along the axes of @p axes (none: all bounded) on the box
  /// [0, side)^dim.
  template <int dim>
  void
  check_case (testing::Checker  &check,
              const Case        &c,
              const unsigned int seed,
              const unsigned int n_periodic_axes = 0)
  {
    std::mt19937                           rng (seed);
    std::uniform_real_distribution<double> unit (-1., 1.);
    double                                 side = 0.;
    Particles<dim>          p    = random_particles<dim> (c, rng, side);
    const double            skin = 0.5e-3; // half of r_min
    PeriodicBoundaries<dim> periodic;
    for (unsigned int d = 0; d < n_periodic_axes; ++d)
    {
      periodic.axis[d]   = true;
      periodic.length[d] = side;
    }
    // Steps of up to 1.7 % of the skin, every 97th particle three times
    // faster: rebuilds every few tens of steps.
    for (unsigned int i = 0; i < p.size (); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        p.velocity[i][d] = (i % 97 == 0 ? 0.03 : 0.01) * skin * unit (rng);

    NeighbourList<dim> list (skin);
    list.set_periodic (periodic);
    list.keep_first_rows (true);
    // Radii that grow are outside what a motion bound covers.
    const bool         bounded = c.growth == 0.;
    NeighbourList<dim> bounded_list (skin);
    bounded_list.set_periodic (periodic);
    unsigned int different_builds = 0;
    // A list with a sub-list of a quarter of the skin, told the motion
    // bound as bounded_list is.
    NeighbourList<dim> inner_list (skin, 0.25);
    inner_list.set_periodic (periodic);
    inner_list.keep_first_rows (true);
    unsigned int           inner_mismatched       = 0;
    unsigned int           inner_different_builds = 0;
    unsigned int           inner_not_within       = 0;
    unsigned int           inner_wrong_first_rows = 0;
    std::size_t            inner_candidates = 0, candidates = 0;
    std::vector<Wall<dim>> walls = test_walls<dim> (side);
    WallReach<dim>         reach;
    WallTally              wall_tally;
    unsigned int           mismatched_steps = 0;
    unsigned int           wrong_first_rows = 0;
    bool                   well_formed      = true;
    std::size_t            contacts         = 0;
    std::size_t            across           = 0;
    for (unsigned int step = 0; step < c.steps; ++step)
    {
      const bool rebuilt = list.update (p, {});
      if (bounded && bounded_list.update (p, {}) != rebuilt)
        ++different_builds;
      inner_different_builds += inner_list.update (p, {}) != rebuilt;
      reach.update (p, walls, skin, rebuilt, periodic, false);
      tally_walls (p, walls, reach, rebuilt, wall_tally);
      walls.back ().point[0] += 0.01 * skin;
      const Pairs reference = brute_force_contacts (p, periodic);
      if (listed_contacts (p, list, well_formed, periodic) != reference)
        ++mismatched_steps;
      inner_mismatched +=
        listed_contacts (p, inner_list, well_formed, periodic) != reference;
      inner_not_within += !rows_within (inner_list, list);
      inner_wrong_first_rows += !first_rows_match (inner_list);
      inner_candidates += inner_list.neighbours ().size ();
      candidates += list.neighbours ().size ();
      if (rebuilt && !first_rows_match (list))
        ++wrong_first_rows;
      contacts += reference.size ();
      for (const auto &[i, j] : reference)
        if ((p.position[j] - p.position[i]).norm () > 0.5 * side)
          ++across;
      double fastest = 0.;
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        fastest = std::max (fastest, p.velocity[i].norm ());
        p.radius[i] *= 1. + c.growth;
        for (unsigned int d = 0; d < dim; ++d)
        {
          p.position[i][d] += p.velocity[i][d];
          if (!periodic.axis[d] &&
              (p.position[i][d] < 0. || p.position[i][d] > side))
            p.velocity[i][d] = -p.velocity[i][d]; // bounce back into the box
        }
        periodic.wrap (p.position[i]);
      }
      if (bounded && step % 50 != 49)
      {
        bounded_list.bound_motion (fastest);
        inner_list.bound_motion (fastest);
      }
    }
    std::ostringstream name;
    name << dim << "D, N = " << c.n << ", size ratio 1:" << c.size_ratio
         << ", growth " << c.growth << "/step, " << c.steps << " steps";
    if (n_periodic_axes > 0)
      name << ", periodic along " << (n_periodic_axes == 1 ? "x" : "all axes");
    std::cout << "  " << name.str () << ": " << list.n_builds ()
              << " builds, mean contacts per step "
              << double (contacts) / c.steps << ", across a periodic face "
              << double (across) / c.steps << std::endl;
    if (n_periodic_axes > 0)
      check.is_true (name.str () + ": contacts across a periodic face were "
                                   "found",
                     across > 0);
    check.absolute (name.str () + ": steps whose contact set differs from "
                                  "brute force",
                    mismatched_steps,
                    0.,
                    0.);
    check.is_true (name.str () + ": rows strictly increasing, j > i",
                   well_formed);
    check.absolute (name.str () + ": builds with a first row (threaded "
                                  "loop) other than the lowest row listing "
                                  "the particle",
                    wrong_first_rows,
                    0.,
                    0.);
    check.is_true (name.str () + ": contacts were found", contacts > 0);
    std::cout << "    walls: " << wall_tally.touching << " touching of "
              << wall_tally.tests << " particle-wall tests, "
              << wall_tally.skipped << " left out" << std::endl;
    check.absolute (
      name.str () + ": touching walls out of reach", wall_tally.missed, 0., 0.);
    check.absolute (name.str () + ": post left out after it moved",
                    wall_tally.moving_skipped,
                    0.,
                    0.);
    check.is_true (name.str () + ": walls touched", wall_tally.touching > 0);
    // Without periodic axes the faces, the oblique plane and the drum are
    // within r + skin of only a few per cent of the particles; with them
    // most walls are shifted by a period and tested by every particle.
    if (n_periodic_axes == 0)
      check.is_true (name.str () + ": more than half the wall tests left out",
                     2 * wall_tally.skipped > wall_tally.tests);
    if (bounded)
    {
      std::cout << "    motion bound: " << bounded_list.n_spared_checks ()
                << " of " << c.steps << " checks spared" << std::endl;
      check.absolute (name.str () + ": steps where the list told the motion "
                                    "bound rebuilt differently",
                      different_builds,
                      0.,
                      0.);
      check.is_true (name.str () + ": the motion bound spared checks",
                     bounded_list.n_spared_checks () > 0);
    }
    std::cout << "    sub-list of a quarter of the skin: "
              << inner_list.n_filters () << " filters, "
              << double (inner_candidates) / candidates << " of the candidates"
              << std::endl;
    const std::pair<const char *, unsigned int> sub_list_failures[] = {
      {"steps whose contact set differs from brute force", inner_mismatched},
      {"steps with a row not within the one-level list's row",
       inner_not_within},
      {"steps whose first rows are not the lowest rows listing the particle",
       inner_wrong_first_rows},
      {"steps where it rebuilt differently from the one-level list",
       inner_different_builds}};
    for (const auto &[what, count] : sub_list_failures)
      check.absolute (name.str () + ", sub-list: " + what, count, 0., 0.);
    // Reused between builds, yet rebuilt often enough to test rebuilds.
    check.is_true (name.str () + ": rebuilt more than 5 times, fewer than "
                                 "half the steps",
                   list.n_builds () > 5 && 2 * list.n_builds () < c.steps);
  }

  /// A fast gas (steps of up to a sixth of the skin): every list lives a
  /// few updates, fewer than 3 / fraction = 12, so only the first has a
  /// sub-list, and the contact set stays that of brute force.
  template <int dim>
  void
  check_fast_flow (testing::Checker &check)
  {
    std::mt19937                           rng (11);
    std::uniform_real_distribution<double> unit (-1., 1.);
    double                                 side = 0.;
    Particles<dim> p    = random_particles<dim> ({1500, 1., 0., 1}, rng, side);
    const double   skin = 0.5e-3;
    for (unsigned int i = 0; i < p.size (); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        p.velocity[i][d] = 0.1 * skin * unit (rng);
    NeighbourList<dim> list (skin, 0.25);
    unsigned int       mismatched               = 0;
    std::size_t        filters_at_first_rebuild = 0;
    bool               well_formed              = true;
    for (unsigned int step = 0; step < 100; ++step)
    {
      if (list.update (p, {}) && step > 0 && filters_at_first_rebuild == 0)
        filters_at_first_rebuild = list.n_filters ();
      mismatched +=
        listed_contacts (p, list, well_formed) != brute_force_contacts (p);
      for (unsigned int i = 0; i < p.size (); ++i)
        p.position[i] += p.velocity[i];
    }
    const std::string name =
      std::to_string (dim) + "D fast gas, sub-list of a quarter of the skin";
    std::cout << "  " << name << ": " << list.n_builds () << " builds, "
              << list.n_filters () << " filters (" << filters_at_first_rebuild
              << " by the first rebuild)" << std::endl;
    check.absolute (name + ": steps whose contact set differs from brute "
                           "force",
                    mismatched,
                    0.,
                    0.);
    check.is_true (name + ": rebuilt more than 20 times",
                   list.n_builds () > 20);
    check.absolute (name + ": filters after the first rebuild",
                    list.n_filters () - filters_at_first_rebuild,
                    0.,
                    0.);
  }

  /// A periodic box only 2.2 cell edges across: two cells per axis, which
  /// the search takes whole (fewer than three), so no pair may be listed
  /// twice.
  template <int dim>
  void
  check_two_cells (testing::Checker &check)
  {
    std::mt19937                           rng (5);
    std::uniform_real_distribution<double> unit (0., 1.);
    const double r = 1e-3, skin = 0.5e-3, side = 2.2 * (2. * r + skin);
    PeriodicBoundaries<dim> periodic;
    for (unsigned int d = 0; d < dim; ++d)
    {
      periodic.axis[d]   = true;
      periodic.length[d] = side;
    }
    Particles<dim> p;
    for (unsigned int k = 0; k < (dim == 2 ? 12u : 40u); ++k)
    {
      dealii::Point<dim>     x;
      dealii::Tensor<1, dim> v;
      for (unsigned int d = 0; d < dim; ++d)
      {
        x[d] = side * unit (rng);
        v[d] = 0.02 * skin * (2. * unit (rng) - 1.);
      }
      p.add (x, r, 1000., 1., 0, v, {});
    }
    NeighbourList<dim> list (skin);
    list.set_periodic (periodic);
    unsigned int mismatched_steps = 0;
    bool         well_formed      = true;
    std::size_t  across           = 0;
    for (unsigned int step = 0; step < 300; ++step)
    {
      list.update (p, {});
      const Pairs reference = brute_force_contacts (p, periodic);
      if (listed_contacts (p, list, well_formed, periodic) != reference)
        ++mismatched_steps;
      for (const auto &[i, j] : reference)
        if ((p.position[j] - p.position[i]).norm () > 0.5 * side)
          ++across;
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        p.position[i] += p.velocity[i];
        periodic.wrap (p.position[i]);
      }
    }
    const std::string name =
      std::to_string (dim) + "D periodic box of two cells per axis";
    check.absolute (name + ": steps whose contact set differs from brute "
                           "force",
                    mismatched_steps,
                    0.,
                    0.);
    check.is_true (name + ": rows strictly increasing, j > i (no pair twice)",
                   well_formed);
    check.is_true (name + ": contacts across a periodic face (" +
                     std::to_string (across) + " contact-steps)",
                   across > 0);
  }

  /// The worst cases of the rebuild rule: pairs that start just beyond the
  /// skin and close their gap head-on (both particles moving, some pairs
  /// 1:100) or, in a second scene, by radius growth alone (thermal
  /// expansion). A rule that ignores either share, or allows more than the
  /// skin, misses a contact (checked by breaking the rule on purpose).
  template <int dim>
  void
  check_worst_cases (testing::Checker &check, const bool growing)
  {
    const double        skin = 0.5e-3;
    Particles<dim>      p;
    std::vector<double> growth;
    for (unsigned int k = 0; k < 40; ++k)
    {
      const bool         grows = growing;
      const double       r_a   = 1e-3;
      const double       r_b   = k % 4 == 2 ? 1e-5 : 1e-3;
      const double       gap   = skin * (1. + 0.013 * k);
      dealii::Point<dim> a, b;
      a[1] = b[1] = 0.01 * k; // pairs far apart from each other
      b[0]        = r_a + r_b + gap;
      dealii::Tensor<1, dim> v;
      v[0] = grows ? 0. : skin / 40.; // per step
      p.add (a, r_a, 1000., 1., 0, v, {});
      p.add (b, r_b, 1000., 1., 0, -v, {});
      growth.insert (growth.end (), 2, grows ? skin / 40. : 0.);
    }
    NeighbourList<dim> list (skin);
    unsigned int       mismatched_steps = 0;
    bool               well_formed      = true;
    std::size_t        contacts         = 0;
    for (unsigned int step = 0; step < 200; ++step)
    {
      list.update (p, {});
      const Pairs reference = brute_force_contacts (p);
      if (listed_contacts (p, list, well_formed) != reference)
        ++mismatched_steps;
      contacts += reference.size ();
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        p.position[i] += p.velocity[i];
        p.radius[i] += growth[i];
      }
    }
    const std::string name = std::to_string (dim) + "D " +
                             (growing ? "growing" : "head-on") +
                             " pairs from just beyond the skin";
    std::cout << "  " << name << ": " << list.n_builds ()
              << " builds, mean contacts per step " << contacts / 200.
              << std::endl;
    check.absolute (name + ": steps whose contact set differs from brute "
                           "force",
                    mismatched_steps,
                    0.,
                    0.);
    check.is_true (name + ": contacts were found", contacts > 0);
  }

  /// Extra pairs (bonds) are listed whatever their distance, once.
  void
  check_extra_pairs (testing::Checker &check)
  {
    Particles<3> p;
    for (unsigned int i = 0; i < 4; ++i)
      p.add (dealii::Point<3> (0.0015 * i, 0., 0.), 1e-3, 1000., 1., 0, {}, {});
    NeighbourList<3> list (1e-4);
    list.build (p, {{0, 1}, {0, 3}});
    const std::vector<unsigned int> row0 (
      list.neighbours ().begin () + list.row_begin (0),
      list.neighbours ().begin () + list.row_end (0));
    check.is_true ("extra pair (0, 3) beyond reach is listed, (0, 1) once: "
                   "row 0 = {1, 3}",
                   row0 == std::vector<unsigned int> ({1, 3}));

    // Rows are built in blocks of 512 particles (on the threads): pairs
    // whose first particle opens, closes or lies past a block still land
    // in their own row, and only there. 1200 spheres 3 mm apart, none in
    // reach of another.
    Particles<3> line;
    for (unsigned int i = 0; i < 1200; ++i)
      line.add (
        dealii::Point<3> (0.003 * i, 0., 0.), 1e-3, 1000., 1., 0, {}, {});
    const Pairs extra = {
      {0, 1100}, {0, 1199}, {511, 512}, {512, 513}, {1023, 1199}, {1024, 1025}};
    list.build (line, extra);
    Pairs listed;
    for (unsigned int i = 0; i < line.size (); ++i)
      for (std::size_t c = list.row_begin (i); c < list.row_end (i); ++c)
        listed.emplace_back (i, list.neighbours ()[c]);
    check.is_true ("extra pairs across row blocks of 512: exactly the six "
                   "pairs, each in its own row",
                   listed == extra);
  }

  /// The contact loop, fed by the list, against the brute-force count.
  template <int dim>
  void
  check_contact_loop (testing::Checker &check, const bool periodic_box = false)
  {
    std::mt19937   rng (7);
    double         side = 0.;
    Particles<dim> p    = random_particles<dim> ({800, 10., 0., 1}, rng, side);
    PeriodicBoundaries<dim> periodic;
    if (periodic_box)
      for (unsigned int d = 0; d < dim; ++d)
      {
        periodic.axis[d]   = true;
        periodic.length[d] = side;
      }
    const std::vector<Material> materials = {{1000., 1e6, 0.3, 1.}};
    ContactLawInput             input;
    input.choice.normal  = NormalForceModel::linear;
    input.choice.damping = NormalDampingModel::none;
    std::unique_ptr<ContactModel<dim>> model =
      make_contact_model<dim> (materials, input);
    model->set_neighbour_skin (0.5e-3, 0.25);
    model->set_periodic (periodic);
    std::uniform_real_distribution<double> unit (-1., 1.);
    unsigned int                           mismatched = 0;
    for (unsigned int step = 0; step < 100; ++step)
    {
      model->compute (p, {}, 1e-6);
      if (model->n_pair_contacts () !=
          brute_force_contacts (p, periodic).size ())
        ++mismatched;
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        for (unsigned int d = 0; d < dim; ++d)
          p.position[i][d] += 2.5e-5 * unit (rng);
        periodic.wrap (p.position[i]);
      }
    }
    const std::string name = std::to_string (dim) + "D contact loop" +
                             (periodic_box ? ", periodic box" : "");
    check.absolute (name + ": steps whose contact count differs "
                           "from brute force",
                    mismatched,
                    0.,
                    0.);
    check.is_true (name + ": rebuilt between 2 and 99 times",
                   model->n_neighbour_builds () > 1 &&
                     model->n_neighbour_builds () < 100);
  }
} // namespace

int
main ()
{
  return testing::guarded_main (
    []
    {
      testing::Checker check;
      for (const Case &c : {Case{1500, 1., 0., 300},
                            Case{1500, 10., 0., 300},
                            Case{1500, 100., 0., 300},
                            Case{1500, 10., 2e-4, 300}})
      {
        check_case<2> (check, c, 1);
        check_case<3> (check, c, 2);
      }
      for (const unsigned int axes : {1u, 3u})
        for (const Case &c :
             {Case{1500, 1., 0., 300}, Case{1500, 10., 2e-4, 300}})
        {
          check_case<2> (check, c, 3, std::min (axes, 2u));
          check_case<3> (check, c, 4, axes);
        }
      for (const bool growing : {false, true})
      {
        check_worst_cases<2> (check, growing);
        check_worst_cases<3> (check, growing);
      }
      check_fast_flow<2> (check);
      check_fast_flow<3> (check);
      check_two_cells<2> (check);
      check_two_cells<3> (check);
      check_extra_pairs (check);
      for (const bool periodic_box : {false, true})
      {
        check_contact_loop<2> (check, periodic_box);
        check_contact_loop<3> (check, periodic_box);
      }
      return check.exit_code ();
    });
}
