// Removal of particles (Removal/Box, issue 4). The settling bed of
// restart_settling_bed.prm (150 polydisperse spheres, Hertz-Mindlin with
// history, rolling resistance, a five-wall box) runs alone (B), and again
// with 8 more spheres (A) numbered before it: launched upwards from above
// the bed, in touching pairs and one sliding up a wall, they leave the box
// through its top at different steps and are removed, with their
// contacts, while the bed's contacts renumber under them. A never touches
// B, so the bed must end identical bit for bit to the run without A:
// positions, half-step velocities, angular velocities, forces and
// torques, on one thread and on two; the survivors must be B's global ids
// in order; a probe of a bed sphere must record the same rows as in B
// while removals renumber it, and a probe of a launched sphere empty cells
// from its removal on; a run of A + B to the middle, checkpointed and
// restarted, must end identical to the uninterrupted one (one A leaves after
// the restart); a scene that starts with particles outside the box removes them
// before the first step; and in a shortened run of hopper_outlet.prm the
// inserted spheres are those left plus those removed, none below the outlet.
#include "../test_tools.h"

#include <filesystem>

using namespace demfe;

namespace
{
  using State = testing::FinalState;

  State
  run (const std::string &prm, const std::string &out, testing::Overrides o)
  {
    o.emplace_back ("Output/Directory", out);
    o.emplace_back ("Output/Progress interval", "0");
    const State s = testing::run_to_final_state (prm, o);
    std::cout << "  " << prm << ": " << s.summary["steps"] << " steps, "
              << s.id.size () << " particles left, "
              << s.summary.value ("removed_particles", 0) << " removed"
              << std::endl;
    return s;
  }

  /// The launched spheres: position, radius 1 mm, upward speed.
  struct Launched
  {
    double x, y, z, speed;
  };

  /// A prm around restart_settling_bed.prm whose bed is @p bed_csv, with
  /// @p launched as Particle k subsections and the removal box up to
  /// z = 0.07 m.
  std::string
  write_prm (const std::string           &file,
             const std::string           &base,
             const std::string           &bed_csv,
             const std::vector<Launched> &launched)
  {
    std::ofstream f (file);
    f << "include " << base << "\n"
      << "subsection Insertion\n  set Method = none\nend\n"
      << "subsection Output\n  set Energy balance = false\nend\n"
      << "subsection Removal\n  set Box = -1, -1, -1; 1, 1, 0.07\nend\n"
      << "subsection Particles\n"
      << "  set Number of particles = " << launched.size () << "\n"
      << "  set Particle file = " << bed_csv << "\n";
    for (unsigned int k = 0; k < launched.size (); ++k)
      f << "  subsection Particle " << k << "\n"
        << "    set Position = " << launched[k].x << ", " << launched[k].y
        << ", " << launched[k].z << "\n"
        << "    set Radius = 0.001\n"
        << "    set Velocity = 0, 0, " << launched[k].speed << "\n"
        << "  end\n";
    f << "end\n";
    return file;
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm, const std::string &out, testing::Checker &check)
    {
      std::filesystem::create_directories (out);
      const std::string base = prm + "/restart_settling_bed.prm";
      // The bed of the random insertion, as a particle file (at rest).
      const std::string bed = out + "/bed.csv";
      {
        std::ofstream f (bed);
        f << std::setprecision (17);
        for (const auto &in : dem::read_scene_parameters<3> (base).particles)
          f << in.position[0] << ", " << in.position[1] << ", "
            << in.position[2] << ", " << in.radius << "\n";
      }
      // Two touching pairs (overlap 10 um), one sphere touching the wall
      // x = 0, and singles; the last one is slow and leaves at about
      // 0.034 s, after the restart below.
      const std::vector<Launched> launched = {{0.004, 0.006, 0.045, 1.5},
                                              {0.00599, 0.006, 0.045, 1.5},
                                              {0.006, 0.004, 0.05, 1.4},
                                              {0.006, 0.00599, 0.05, 1.4},
                                              {0.00099, 0.009, 0.048, 1.2},
                                              {0.009, 0.009, 0.055, 1.6},
                                              {0.009, 0.003, 0.052, 1.1},
                                              {0.003, 0.003, 0.045, 0.9}};
      const std::string prm_b = write_prm (out + "/b.prm", base, bed, {});
      const std::string prm_ab =
        write_prm (out + "/ab.prm", base, bed, launched);
      // The bed alone at the automatic step; every run then takes that
      // step, printed exactly.
      // Probes: bed sphere 40 (48 with the launched spheres numbered
      // before it, 40 again once they are gone) and launched sphere 0.
      const State        b = run (prm_b,
                           out + "/b",
                           {{"Time/End time", "0.06"},
                                   {"Output/History interval", "50"},
                                   {"Output/Probe particles", "40"}});
      std::ostringstream dt;
      dt << std::setprecision (17) << b.summary["time_step"].get<double> ();
      const std::string        step   = dt.str ();
      const testing::Overrides end    = {{"Time/End time", "0.06"},
                                         {"Time/Time step", step}};
      testing::Overrides       probed = end;
      probed.emplace_back ("Output/History interval", "50");
      probed.emplace_back ("Output/Probe particles", "0, 48");
      const State       ab    = run (prm_ab, out + "/ab", probed);
      const std::size_t n_bed = b.position.size ();
      check.is_true ("the bed alone loses no particle",
                     b.summary["removed_particles"].get<std::size_t> () == 0 &&
                       n_bed == 150);
      check.is_true ("all 8 launched spheres are removed",
                     ab.summary["removed_particles"].get<std::size_t> () == 8 &&
                       ab.position.size () == n_bed);
      std::vector<std::uint64_t> bed_ids (n_bed);
      for (std::size_t k = 0; k < n_bed; ++k)
        bed_ids[k] = launched.size () + k;
      check.is_true ("the survivors keep the bed's global ids, in order",
                     ab.id == bed_ids);
      check.is_true ("the bed ends bit for bit as without the removed "
                     "spheres (1 thread)",
                     testing::same_motion (ab, b));
      const std::size_t bed_contacts =
        ab.summary["final_contacts"]["particle_particle"].get<std::size_t> ();
      check.is_true ("the bed ends with " + std::to_string (bed_contacts) +
                       " pair contacts (> 100), whose tangential and rolling "
                       "histories crossed the removals",
                     bed_contacts > 100);

      // A probe follows its particle's global id through the removals.
      const auto history_b  = testing::read_history (out + "/b/history.csv");
      const auto history_ab = testing::read_history (out + "/ab/history.csv");
      const std::vector<std::string> quantities = {
        "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "wx", "wy", "wz"};
      bool same_rows = history_b.at ("time") == history_ab.at ("time");
      for (const std::string &q : quantities)
        same_rows =
          same_rows && history_b.at ("p40_" + q) == history_ab.at ("p48_" + q);
      check.is_true ("probe 48 records bed sphere 40 in each of the " +
                       std::to_string (history_b.at ("time").size ()) +
                       " rows, as probe 40 of the bed alone does, across "
                       "the removals that renumber it to 40",
                     same_rows);
      const std::vector<double> &z0 = history_ab.at ("p0_z");
      const std::size_t          gone =
        std::find_if (z0.begin (),
                      z0.end (),
                      [] (const double z) { return std::isnan (z); }) -
        z0.begin ();
      bool empty_after = gone > 0 && gone < z0.size ();
      for (const std::string &q : quantities)
        for (std::size_t r = 0; r < z0.size (); ++r)
          empty_after =
            empty_after &&
            std::isnan (history_ab.at ("p0_" + q)[r]) == (r >= gone);
      check.is_true ("probe 0 (a launched sphere) has values up to row " +
                       std::to_string (gone) +
                       " and empty cells from its removal on; summary says "
                       "removed",
                     empty_after &&
                       ab.summary["particles"]["0"].value ("removed", false));

      testing::Overrides two = end;
      two.emplace_back ("Parallel/Threads", "2");
      const State ab2 = run (prm_ab, out + "/ab_threads", two);
      check.is_true ("the same on two threads",
                     testing::same_motion (ab2, b) && ab2.id == bed_ids);

      // To the middle with a checkpoint at its end, then a restart.
      const State half = run (prm_ab,
                              out + "/half",
                              {{"Time/End time", "0.03"},
                               {"Time/Time step", step},
                               {"Output/Checkpoint interval", "1000000"}});
      const State restarted =
        run (prm_ab,
             out + "/restarted",
             {{"Time/End time", "0.06"},
              {"Time/Time step", step},
              {"Restart/File", out + "/half/checkpoint.bin"}});
      check.is_true ("one launched sphere is still there at the checkpoint",
                     half.summary["removed_particles"].get<std::size_t> () ==
                       7);
      check.is_true ("the restarted run ends bit for bit as the "
                     "uninterrupted one, with the same ids and count",
                     testing::same_motion (restarted, ab) &&
                       restarted.id == ab.id &&
                       restarted.summary["removed_particles"] ==
                         ab.summary["removed_particles"]);

      // The outlet example, shortened: spheres that fell out of the funnel
      // are gone, the rest are above the outlet plane z = 0.
      const State       hopper = run (prm + "/hopper_outlet.prm",
                                out + "/hopper_outlet",
                                {{"Time/End time", "0.08"},
                                       {"Insertion/Number of particles", "400"},
                                       {"Output/Snapshot interval", "0"}});
      const std::size_t inserted =
        hopper.summary["inserted_particles"].get<std::size_t> ();
      const std::size_t removed =
        hopper.summary["removed_particles"].get<std::size_t> ();
      double lowest = 1.;
      for (const dealii::Point<3> &x : hopper.position)
        lowest = std::min (lowest, x[2]);
      check.is_true ("hopper outlet: " + std::to_string (inserted) +
                       " inserted = " + std::to_string (hopper.id.size ()) +
                       " left + " + std::to_string (removed) + " removed",
                     inserted == 400 && removed > 0 &&
                       inserted == hopper.id.size () + removed);
      check.is_true ("hopper outlet: no sphere below the outlet plane (lowest "
                     "centre at z = " +
                       core::format_number (lowest) + " m)",
                     lowest >= 0.);

      // Particles outside the box at t = 0 never take a step.
      const State early = run (prm_ab,
                               out + "/early",
                               {{"Time/End time", "0.001"},
                                {"Time/Time step", step},
                                {"Removal/Box", "-1, -1, -1; 1, 1, 0.047"}});
      check.is_true (
        "spheres above z = 0.047 m at t = 0 are removed before the first step",
        early.summary["removed_particles"].get<std::size_t> () == 5 &&
          early.id.size () == 3 + n_bed && early.id[0] == 0 &&
          early.id[1] == 1 && early.id[2] == 7);
    });
}
