// The particles' spatial order (spatial_order.h) and what must survive it.
//
// - spatial_order() on random polydisperse sets in flat boxes (2D, 3D):
//   a permutation; the axes from the longest extent to the shortest; the
//   cells of the sorted particles lexicographic in that axis order, the
//   particles of one cell by index.
// - Particles::reorder() moves every field with its particle and keeps
//   index_of() pointing at it, also after a removal; index_ids() rejects
//   ids that repeat or reach next_id (a crafted checkpoint); messages name
//   a moved particle by its global id too (particle_label.h).
// - A scene with 'Sort particles' on (sorted_drivers.prm): the sort stores
//   its three particles in reverse, and each keeps its prescribed motion,
//   its damping and its temperature by global id (closed forms).

#include <demfe/dem/particle_label.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/simulation.h>
#include <demfe/dem/spatial_order.h>

#include "../test_tools.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{
  using namespace demfe;

  /// N particles of radii in [r, 10 r] with centres uniform in [0, extent].
  template <int dim>
  dem::Particles<dim>
  random_set (const unsigned int             n,
              const std::array<double, dim> &extent,
              std::mt19937                  &random)
  {
    std::uniform_real_distribution<double> unit (0., 1.);
    dem::Particles<dim>                    p;
    for (unsigned int i = 0; i < n; ++i)
    {
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = extent[d] * unit (random);
      p.add (x,
             1e-3 * (1. + 9. * unit (random)),
             2500.,
             1.,
             i % 3,
             dealii::Tensor<1, dim> (),
             dem::AngularVector<dim> ());
    }
    return p;
  }

  template <int dim>
  void
  check_order (testing::Checker                    &check,
               const std::array<double, dim>       &extent,
               const std::array<unsigned int, dim> &expected_axes)
  {
    const std::string         name = std::to_string (dim) + "D: ";
    std::mt19937              random (17 + dim);
    const double              cell = 5e-3;
    const dem::Particles<dim> p    = random_set<dim> (3000, extent, random);
    const std::array<unsigned int, dim> axes  = dem::axes_by_extent (p);
    const std::vector<unsigned int>     order = dem::spatial_order (p, cell);
    check.is_true (name + "the axes from the longest extent to the shortest",
                   axes == expected_axes);

    std::vector<bool> seen (p.size (), false);
    bool              permutation = order.size () == p.size ();
    for (const unsigned int i : order)
    {
      permutation = permutation && i < p.size () && !seen[i];
      if (i < p.size ())
        seen[i] = true;
    }
    check.is_true (name + "the order is a permutation", permutation);

    const auto cell_of = [&] (const unsigned int i)
    {
      std::array<double, dim> c;
      for (unsigned int k = 0; k < dim; ++k)
        c[k] = std::floor (p.position[i][expected_axes[k]] / cell);
      return c;
    };
    bool         ordered = permutation;
    unsigned int changes = 0;
    for (unsigned int k = 1; ordered && k < order.size (); ++k)
    {
      const auto a = cell_of (order[k - 1]), b = cell_of (order[k]);
      ordered = a < b || (a == b && order[k - 1] < order[k]);
      changes += a != b;
    }
    check.is_true (name + "cells lexicographic, the longest axis slowest; "
                          "one cell's particles by index",
                   ordered);
    // Most of the 3000 random particles lie in cells of their own: the sort
    // moved them (the identity order would pass the check above only if
    // the input were already sorted).
    unsigned int moved = 0;
    for (unsigned int k = 0; k < order.size (); ++k)
      moved += order[k] != k;
    std::cout << "  " << name << changes + 1 << " cells, " << moved << " of "
              << p.size () << " particles moved" << std::endl;
    check.is_true (name + "the sort moved most particles",
                   moved > p.size () / 2);
  }

  void
  check_reorder (testing::Checker &check)
  {
    std::mt19937            random (3);
    const dem::Particles<3> original =
      random_set<3> (500, {{1., 1., 1.}}, random);
    dem::Particles<3>         p = original;
    std::vector<unsigned int> order (p.size ());
    for (unsigned int k = 0; k < order.size (); ++k)
      order[k] = (7 * k + 3) % order.size (); // 7 and 500 are coprime
    p.reorder (order);
    bool moved = true;
    for (unsigned int k = 0; k < p.size (); ++k)
    {
      const unsigned int i = order[k];
      moved                = moved && p.position[k] == original.position[i] &&
              p.radius[k] == original.radius[i] &&
              p.mass[k] == original.mass[i] &&
              p.inverse_inertia[k] == original.inverse_inertia[i] &&
              p.material[k] == original.material[i] && p.id[k] == i &&
              p.index_of (i) == std::optional<unsigned int> (k);
    }
    check.is_true ("reorder: every field moves with its id, and index_of "
                   "finds it",
                   moved);
    // Messages name a moved particle by its id as well.
    const std::string label = dem::particle_label (p, 0);
    const std::string wall  = dem::partner_label (p, dem::Partner::wall, 2);
    std::cout << "  labels: '" << label << "', '" << wall << "', '"
              << dem::particle_label (original, 0) << "'" << std::endl;
    check.is_true ("messages: 'particle 0 (global id 3)' once moved, "
                   "'particle 0' in place, 'wall 2'",
                   label == "particle 0 (global id 3)" &&
                     dem::particle_label (original, 0) == "particle 0" &&
                     wall == "wall 2");

    std::vector<bool> removed (p.size (), false);
    for (unsigned int k = 0; k < p.size (); k += 4)
      removed[k] = true;
    const dem::Particles<3> before = p;
    p.remove (removed);
    bool found = p.next_id == original.size ();
    for (unsigned int k = 0; k < before.size (); ++k)
    {
      const std::optional<unsigned int> i = p.index_of (before.id[k]);
      found = found && (removed[k] ? !i.has_value ()
                                   : i && p.id[*i] == before.id[k] &&
                                       p.position[*i] == before.position[k]);
    }
    check.is_true ("reorder, then remove: index_of finds the kept particles "
                   "by id and none of the removed",
                   found);

    dem::Particles<3> twice = original;
    twice.id[1]             = twice.id[0];
    bool rejected           = false;
    try
    {
      twice.index_ids ();
    }
    catch (const dealii::ExceptionBase &)
    {
      rejected = true;
    }
    dem::Particles<3> beyond = original;
    beyond.id.back ()        = beyond.next_id;
    bool rejected_beyond     = false;
    try
    {
      beyond.index_ids ();
    }
    catch (const dealii::ExceptionBase &)
    {
      rejected_beyond = true;
    }
    check.is_true ("index_ids rejects a repeated id and an id of next_id",
                   rejected && rejected_beyond);
  }

  void
  check_sorted_scene (testing::Checker  &check,
                      const std::string &prm,
                      const std::string &output)
  {
    dem::Simulation<3> simulation (
      dem::read_scene_parameters<3> (prm,
                                     {{"Output/Snapshot interval", "0"},
                                      {"Output/Directory", output},
                                      {"Output/Progress interval", "0"}}));
    check.is_true ("sorted scene: stored by x as ids 2, 1, 0",
                   simulation.particle_data ().id ==
                     std::vector<std::uint64_t>{2, 1, 0});
    const nlohmann::json  d = simulation.run ();
    const nlohmann::json &q = d["particles"];
    const double          T = d["end_time"].get<double> ();
    check.relative ("sorted scene: particle 0, prescribed displacement: "
                    "x = 2 + u(T)",
                    q["0"]["position"][0].get<double> (),
                    2. + 0.01 * T * T,
                    1e-12);
    check.relative ("sorted scene: particle 1, prescribed velocity: "
                    "x = 1 + 2 T",
                    q["1"]["position"][0].get<double> (),
                    1. + 2. * T,
                    1e-12);
    check.relative ("sorted scene: particle 2, viscous background damping: "
                    "v = v0 exp(-c T)",
                    q["2"]["velocity"][0].get<double> (),
                    std::exp (-10. * T),
                    1e-4);
    // Lumped convection of a sphere: h A / (m c) = 3 h / (r rho c). Forward
    // Euler over T is off by (rate T) (rate dt) / 2 = 2.8e-7.
    const double                rate = 3. * 1e4 / (0.01 * 8000. * 500.);
    const std::array<double, 3> start{{400., 350., 320.}};
    for (unsigned int k = 0; k < 3; ++k)
      check.relative ("sorted scene: particle " + std::to_string (k) +
                        " cools as (theta0 - 300 K) exp(-t h A / (m c))",
                      q[std::to_string (k)]["temperature"].get<double> () -
                        300.,
                      (start[k] - 300.) * std::exp (-rate * T),
                      1e-6);
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::guarded_main (
    [&]
    {
      AssertThrow (
        argc == 3,
        dealii::ExcMessage ("usage: test_spatial_order <sorted_drivers.prm> "
                            "<output directory>"));
      testing::Checker check;
      check_order<3> (check, {{0.2, 0.1, 0.03}}, {{0, 1, 2}});
      check_order<3> (check, {{0.03, 0.05, 0.2}}, {{2, 1, 0}});
      check_order<2> (check, {{0.05, 0.2}}, {{1, 0}});
      check_reorder (check);
      check_sorted_scene (check, argv[1], argv[2]);
      return check.exit_code ();
    });
}
