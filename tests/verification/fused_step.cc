// The fused step (issue 4; ContactModel::integrate_and_compute()): in a
// step of free particles under gravity alone each particle is kicked,
// drifted and its resultants started at m g just before the first contact
// that reads it, instead of in two passes before the contact pass. Every
// particle's arithmetic is the same and its forces are summed in the same
// order, so a run must end bit for bit as with `Contact detection/Fused
// step = false` (separate passes): positions, half-step velocities,
// angular velocities, forces and torques, the forces on the walls, and
// the neighbour list's builds, filters and spared checks. Checked on one
// and two threads for
// - the settling bed of restart_settling_bed.prm (150 polydisperse
//   spheres falling into a five-wall box, Hertz, Hunt-Crossley, Mindlin
//   with history, rolling resistance): its fall makes the list rebuild
//   and check, steps that are not fused;
// - the spinning drum of rotating_drum.prm (a turning cylinder wall);
// - the bed on the STL floor of surface_bed_3d.prm (surface contacts
//   after the fused pairs and walls);
// - a 2D bed of 400 discs (fused_bed_2d.prm, linear law with regularized
//   Coulomb friction and rolling resistance), compared through the final
//   particle files (%.17g, one line per particle);
// - a step given up half done (a particle faster than the list allows,
//   found when nearly all particles had moved), on the contact model
//   itself against one stepped in separate passes.
// Each fused run must have fused most of its steps. The steps that record
// the contact network are not fused (the model observes their contacts),
// the others are, and the run stays bitwise; with the energy balance the
// engine never asks for a fused step.
#include "../test_tools.h"

#include <fstream>
#include <sstream>

using namespace demfe;

namespace
{
  using State = testing::FinalState;

  std::string
  label (const bool fused, const unsigned int threads)
  {
    return std::string (fused ? "fused" : "separate") + "_" +
           std::to_string (threads);
  }

  State
  run (const std::string &prm,
       const std::string &out,
       const bool         fused,
       const unsigned int threads,
       testing::Overrides o,
       const bool         energy = false)
  {
    // The scene's overrides last: they may ask for snapshots.
    o.insert (o.begin (),
              {{"Contact detection/Fused step", fused ? "true" : "false"},
               {"Parallel/Threads", std::to_string (threads)},
               {"Output/Energy balance", energy ? "true" : "false"},
               {"Output/Snapshot interval", "0"},
               {"Output/Directory", out + "/" + label (fused, threads)},
               {"Output/Progress interval", "0"}});
    const State s = testing::run_to_final_state (prm, o);
    std::cout << "  " << label (fused, threads) << ": " << s.summary["steps"]
              << " steps, fused_steps " << s.summary["fused_steps"] << ", list "
              << s.summary["neighbour_list"] << ", wall time "
              << s.summary["wall_time"] << " s" << std::endl;
    return s;
  }

  /// The fused step's counts of a run.
  unsigned long
  count (const State &s, const char *what)
  {
    return s.summary["fused_steps"][what].get<unsigned long> ();
  }

  /// The check of one fused run against the separate passes.
  void
  compare (testing::Checker  &check,
           const std::string &scene,
           const State       &separate,
           const State       &fused,
           const unsigned int threads)
  {
    const std::string what =
      scene + ", " + std::to_string (threads) + " thread(s): ";
    const unsigned long steps = fused.summary["steps"].get<unsigned long> ();
    check.is_true (what + std::to_string (count (fused, "fused")) + " of " +
                     std::to_string (steps) + " steps fused (> half)",
                   2 * count (fused, "fused") > steps);
    check.is_true (what + "the separate run fused none",
                   count (separate, "fused") == 0 &&
                     count (separate, "given_up") == 0 &&
                     count (separate, "separate") == 0);
    check.is_true (what + "positions, velocities, angular velocities, "
                          "forces and torques bitwise those of separate "
                          "passes",
                   testing::same_motion (separate, fused));
    check.is_true (what + "forces on the walls identical",
                   separate.summary["walls"] == fused.summary["walls"]);
    check.is_true (what + "neighbour-list builds, filters and spared checks "
                          "identical",
                   separate.summary["neighbour_list"] ==
                     fused.summary["neighbour_list"]);
  }

  /// A step given up half done, on the model itself: a bed of touching
  /// spheres (Hertz, Tsuji dashpot, Mindlin) after three fused steps, whose
  /// last particle (the last row: found when nearly all are moved) is then
  /// sent faster than its list allows. The fused model must give the step
  /// up and, with ExternalLoads::apply()'s reset and compute() after it,
  /// end bitwise as a model stepped in separate passes all along.
  void
  check_given_up (testing::Checker &check, const unsigned int threads)
  {
    using namespace dem;
    const std::vector<Material> materials = {{2500., 5e6, 0.3, 1.}};
    ContactLawInput             input;
    input.choice.normal     = NormalForceModel::hertz;
    input.choice.damping    = NormalDampingModel::linear;
    input.choice.tangential = TangentialForceModel::mindlin;
    input.restitution       = 0.5;
    input.friction          = 0.5;
    Particles<3> p;
    for (unsigned int i = 0; i < 12; ++i)
      for (unsigned int j = 0; j < 12; ++j)
        for (unsigned int k = 0; k < 6; ++k)
          p.add (dealii::Point<3> (1.98e-3 * i + 1e-5 * (j % 3),
                                   1.98e-3 * j,
                                   1.98e-3 * k + 1e-5 * (i % 2)),
                 1e-3,
                 2500.,
                 1.,
                 0,
                 dealii::Tensor<1, 3> ({1e-3 * (k % 2), 0., -2e-3}),
                 AngularVector<3> ());
    Particles<3>                     q = p;
    const dealii::Tensor<1, 3>       g ({0., 0., -9.81});
    const double                     dt = 1e-5;
    std::unique_ptr<ContactModel<3>> fused =
                                       make_contact_model<3> (materials, input),
                                     separate =
                                       make_contact_model<3> (materials, input);
    for (ContactModel<3> *m : {fused.get (), separate.get ()})
    {
      m->set_neighbour_skin (5e-4, 0.25);
      m->set_threads (threads);
    }
    const auto start = [&] (Particles<3> &x)
    {
      for (unsigned int i = 0; i < x.size (); ++i)
        start_resultants (x, i, g, true);
    };
    start (p);
    fused->compute (p, {}, dt);
    start (q);
    separate->compute (q, {}, dt);
    bool accepted[4] = {}, computed[4] = {};
    for (unsigned int step = 0; step < 4; ++step)
    {
      if (step == 3)
        for (Particles<3> *x : {&p, &q})
          x->velocity.back ()[0] = 10.; // 0.1 mm a step: twice the skin / 2
      accepted[step] = fused->fuses_next_step (p);
      if (!accepted[step])
        break;
      const FusedStep f = fused->integrate_and_compute (p, {}, dt, g);
      computed[step]    = f.computed;
      if (!f.computed)
      {
        fused->bound_motion (dt * f.motion.fastest_speed);
        start (p);
        fused->compute (p, {}, dt);
      }
      double v2 = 0., sum = 0.;
      for (unsigned int i = 0; i < q.size (); ++i)
      {
        kick_particle (q, i, dt);
        drift_particle (q, i, dt, v2, sum);
      }
      separate->bound_motion (dt * std::sqrt (v2));
      start (q);
      separate->compute (q, {}, dt);
    }
    const FusedStepCounts n = fused->fused_step_counts ();
    const std::string     what =
      "bed of 864 spheres, " + std::to_string (threads) + " thread(s): ";
    check.is_true (
      what + "four steps accepted, three fused (" + std::to_string (n.fused) +
        "), the fourth given up (" + std::to_string (n.given_up) + ")",
      accepted[0] && accepted[1] && accepted[2] && accepted[3] && computed[0] &&
        computed[1] && computed[2] && !computed[3] && n.fused == 3 &&
        n.given_up == 1 && n.separate == 0);
    check.is_true (what + std::to_string (fused->n_pair_contacts ()) +
                     " contacts (> 1000), as many as in separate passes",
                   fused->n_pair_contacts () > 1000 &&
                     fused->n_pair_contacts () == separate->n_pair_contacts ());
    check.is_true (
      what + "positions, velocities, angular velocities, forces "
             "and torques after the given-up step bitwise those "
             "of separate passes",
      testing::same_bits (p.position, q.position) &&
        testing::same_bits (p.velocity, q.velocity) &&
        testing::same_bits (p.angular_velocity, q.angular_velocity) &&
        testing::same_bits (p.force, q.force) &&
        testing::same_bits (p.torque, q.torque));
    check.is_true (
      what + "neighbour-list builds and spared checks as in "
             "separate passes",
      fused->n_neighbour_builds () == separate->n_neighbour_builds () &&
        fused->n_spared_neighbour_checks () ==
          separate->n_spared_neighbour_checks () &&
        fused->n_neighbour_filters () == separate->n_neighbour_filters ());
  }

  std::string
  file_text (const std::string &path)
  {
    std::ifstream in (path);
    AssertThrow (in, dealii::ExcMessage ("cannot read " + path));
    std::ostringstream text;
    text << in.rdbuf ();
    return text.str ();
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm_dir,
        const std::string &out,
        testing::Checker  &check)
    {
      const std::string scenes = DEMFE_TEST_SCENES;
      struct Scene
      {
        std::string        name;
        std::string        prm;
        testing::Overrides overrides;
      };
      const std::vector<Scene> scenes_3d{
        {"settling bed",
         prm_dir + "/restart_settling_bed.prm",
         {{"Time/End time", "0.12"}}},
        {"drum", prm_dir + "/rotating_drum.prm", {{"Time/End time", "0.25"}}},
        {"bed on an STL floor",
         scenes + "/surface_bed_3d.prm",
         {{"Contact detection/Skin", "0.0002"}}}};
      for (const Scene &scene : scenes_3d)
      {
        const std::string dir =
          out + "/" + scene.prm.substr (scene.prm.find_last_of ('/') + 1);
        for (const unsigned int threads : {1u, 2u})
        {
          const State separate =
            run (scene.prm, dir, false, threads, scene.overrides);
          const State fused =
            run (scene.prm, dir, true, threads, scene.overrides);
          compare (check, scene.name, separate, fused, threads);
        }
      }
      for (const unsigned int threads : {1u, 2u})
        check_given_up (check, threads);

      // The steps that record the contact network observe every contact:
      // the model does not fuse them, and the run stays bitwise.
      const Scene &bed = scenes_3d.front ();
      State separate = run (bed.prm, out + "/network", false, 1, bed.overrides);
      testing::Overrides network = bed.overrides;
      network.insert (network.end (),
                      {{"Output/Snapshot interval", "500"},
                       {"Output/Contact network", "true"}});
      const State recorded = run (bed.prm, out + "/network", true, 1, network);
      const unsigned long steps = recorded.summary["steps"];
      check.is_true ("settling bed, contact network every 500 steps: " +
                       std::to_string (count (recorded, "separate")) +
                       " steps not fused (>= the " +
                       std::to_string (steps / 500) + " recorded), " +
                       std::to_string (count (recorded, "fused")) +
                       " fused; motion bitwise that of separate passes",
                     count (recorded, "separate") >= steps / 500 &&
                       count (recorded, "fused") > steps / 2 &&
                       testing::same_motion (separate, recorded));
      // With the energy balance the engine does not ask.
      const State observed =
        run (bed.prm, out + "/observed", true, 1, bed.overrides, true);
      check.is_true ("settling bed with the energy balance: no step fused",
                     count (observed, "fused") == 0 &&
                       count (observed, "given_up") == 0);

      // 2D, through the final particle files.
      const std::string prm_2d = scenes + "/fused_bed_2d.prm";
      for (const unsigned int threads : {1u, 2u})
      {
        std::string text[2];
        for (const bool fused : {false, true})
        {
          const std::string dir =
            out + "/fused_bed_2d/" + label (fused, threads);
          const nlohmann::json summary = testing::run_scene<2> (
            prm_2d,
            dir,
            {{"Contact detection/Fused step", fused ? "true" : "false"},
             {"Parallel/Threads", std::to_string (threads)},
             {"Output/Energy balance", "false"},
             {"Output/Final particle file", "final.csv"}});
          std::cout << "    fused_steps " << summary["fused_steps"]
                    << std::endl;
          text[fused] = file_text (dir + "/final.csv");
          if (fused)
            check.is_true (
              "2D bed, " + std::to_string (threads) +
                " thread(s): " + summary["fused_steps"]["fused"].dump () +
                " of " + summary["steps"].dump () + " steps fused (> half)",
              2 * summary["fused_steps"]["fused"].get<unsigned long> () >
                summary["steps"].get<unsigned long> ());
        }
        check.is_true ("2D bed, " + std::to_string (threads) +
                         " thread(s): the final particle file (" +
                         std::to_string (text[1].size ()) +
                         " bytes) is byte for byte that of separate passes",
                       !text[0].empty () && text[0] == text[1]);
      }
    });
}
