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
// from its removal on, and so must contact probes of a bed pair and of a
// launched pair; a run of A + B to the middle, checkpointed and
// restarted, must end identical to the uninterrupted one (one A leaves after
// the restart); with thermal physics the bed's temperatures end as without A,
// the heat balance closes with the removed heat booked, a restart across a
// removal continues bit for bit, and the removed heat equals what the heat
// sources gave the launched spheres until they left (ballistic exit times);
// a driven and a point-loaded sphere numbered after the launched ones keep
// their motion and load through the removals and a restart (analytic
// heights);
// the energy balance books the removed spheres' kinetic energy and their
// contacts' stored energy, so that its error is exactly the trapezoidal
// remainders the spheres kept (with and without contacts to survivors at
// the removal, and across a restart just before it);
// a scene that starts with particles outside the box removes them before
// the first step; and in a shortened run of hopper_outlet.prm the inserted
// spheres are those left plus those removed, none below the outlet.
#include "../test_tools.h"

#include <filesystem>
#include <limits>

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

  /// Entry @p what of the energy balance in the summary of @p s.
  double
  energy_of (const State &s, const std::string &what)
  {
    return s.summary["energy"][what].get<double> ();
  }

  /// dt^2 (|F|^2 / m + |T|^2 / I) / 8 of probed sphere @p p (radius 1 mm,
  /// rho 2500) in row @p row of @p history: what the trapezoidal rule of
  /// the energy balance lacks against the kinetic energy of the half-step
  /// velocities (the remainder of energy_balance's test).
  double
  trapezoidal_remainder (
    const std::map<std::string, std::vector<double>> &history,
    const std::string                                &p,
    const std::size_t                                 row,
    const double                                      dt)
  {
    const double mass    = 2500. * 4. / 3. * M_PI * 1e-9;
    const double inertia = 0.4 * mass * 1e-6;
    const auto   squared = [&] (const std::string &q)
    {
      double sum = 0.;
      for (const std::string c : {"x", "y", "z"})
        sum += std::pow (history.at (p + q + c)[row], 2);
      return sum;
    };
    return dt * dt / 8. *
           (squared ("f") / mass + squared ("torque_") / inertia);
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
      // Contact probes may name any particle present at t = 0, as probe
      // particles do, here two of the particle file's.
      {
        const auto probes_of = [&] (const std::string &list)
        {
          return dem::read_scene_parameters<3> (
                   prm_b,
                   {{"Removal/Box", ""}, {"Output/Probe contacts", list}})
            .probe_contacts;
        };
        const auto probes = probes_of ("148-149");
        check.is_true ("a contact probe of particle-file spheres 148-149 is "
                       "accepted",
                       probes.size () == 1 && probes[0].first == 148 &&
                         probes[0].second == 149);
        std::string message;
        try
        {
          probes_of ("149-150");
        }
        catch (const std::exception &e)
        {
          message = e.what ();
        }
        check.is_true ("contact probe 149-150 is refused, naming the bound "
                       "150",
                       message.find ("below 150") != std::string::npos);
      }
      // The bed alone at the automatic step; every run then takes that
      // step, printed exactly.
      // Probes: bed sphere 40 (48 with the launched spheres numbered
      // before it, 40 again once they are gone) and launched sphere 0.
      const State        b = run (prm_b,
                           out + "/b",
                           {{"Time/End time", "0.06"},
                                   {"Output/History interval", "50"},
                                   {"Output/Probe particles", "40"},
                                   {"Output/Probe contacts", "40-41"}});
      std::ostringstream dt;
      dt << std::setprecision (17) << b.summary["time_step"].get<double> ();
      const std::string        step   = dt.str ();
      const testing::Overrides end    = {{"Time/End time", "0.06"},
                                         {"Time/Time step", step}};
      testing::Overrides       probed = end;
      probed.emplace_back ("Output/History interval", "50");
      probed.emplace_back ("Output/Probe particles",
                           "0, 1, 2, 3, 4, 5, 6, 7, 48");
      probed.emplace_back ("Output/Probe contacts", "0-1, 48-49");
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
      // Whether the cells of @p columns hold values up to a row, @p gone,
      // and are empty from it on.
      const auto empty_from_removal =
        [&] (const std::vector<std::string> &columns, std::size_t &gone)
      {
        const std::vector<double> &first = history_ab.at (columns[0]);
        gone                             = std::find_if (first.begin (),
                             first.end (),
                             [] (const double x) { return std::isnan (x); }) -
               first.begin ();
        bool filled_then_empty = gone > 0 && gone < first.size ();
        for (const std::string &c : columns)
          for (std::size_t r = 0; r < first.size (); ++r)
            filled_then_empty =
              filled_then_empty &&
              std::isnan (history_ab.at (c)[r]) == (r >= gone);
        return filled_then_empty;
      };
      std::vector<std::string> probe_0;
      for (const std::string &q : quantities)
        probe_0.push_back ("p0_" + q);
      std::size_t gone        = 0;
      const bool  empty_after = empty_from_removal (probe_0, gone);
      check.is_true ("probe 0 (a launched sphere) has values up to row " +
                       std::to_string (gone) +
                       " and empty cells from its removal on; summary says "
                       "removed",
                     empty_after &&
                       ab.summary["particles"]["0"].value ("removed", false));

      // So does a contact probe: 48-49 is bed pair 40-41, 0-1 a launched pair.
      bool same_contact_rows = true;
      for (const std::string q : {"gap", "vrn", "fn", "ft"})
        same_contact_rows =
          same_contact_rows &&
          history_b.at ("c40_41_" + q) == history_ab.at ("c48_49_" + q);
      check.is_true ("contact probe 48-49 records bed pair 40-41 in every row, "
                     "as probe 40-41 of the bed alone does",
                     same_contact_rows);
      std::size_t pair_gone = 0;
      const bool  pair_empty_after =
        empty_from_removal ({"c0_1_gap", "c0_1_fn"}, pair_gone);
      check.is_true (
        "contact probe 0-1 (a launched pair) has values up to row " +
          std::to_string (pair_gone) +
          " and empty cells from its removal on; summary says "
          "removed",
        pair_empty_after &&
          ab.summary["contacts"]["c0_1"].value ("removed", false));

      // The energy balance books what the launched spheres take away: A
      // never touches B, so the balance errors differ by what A leaves in
      // it, which is exact algebra of the central difference and the
      // trapezoidal rule (energy_balance's remainder): each removed sphere
      // keeps dt^2 (|F^0|^2 / m + |T^0|^2 / I) / 8 of its first step's force
      // and moment (contacts within the pairs, sliding on the wall, gravity),
      // none of what came after.
      {
        const double dt_value = b.summary["time_step"].get<double> ();
        const double mass     = 2500. * 4. / 3. * M_PI * 1e-9;
        double       kept     = 0.;
        for (unsigned int k = 0; k < launched.size (); ++k)
          kept += trapezoidal_remainder (
            history_ab, "p" + std::to_string (k) + "_", 0, dt_value);
        double launched_kinetic = 0.;
        for (const Launched &l : launched)
          launched_kinetic += 0.5 * mass * l.speed * l.speed;
        std::cout << "  energy: balance errors " << std::setprecision (17)
                  << energy_of (ab, "energy_balance_error") << " (A + B), "
                  << energy_of (b, "energy_balance_error")
                  << " (B), remainder of A " << kept << ", removed "
                  << energy_of (ab, "energy_removed_kinetic") << " + "
                  << energy_of (ab, "energy_removed_stored") << " J"
                  << std::endl;
        check.relative ("energy: the launched spheres brought their kinetic "
                        "energy in [J]",
                        energy_of (ab, "energy_kinetic_initial") -
                          energy_of (b, "energy_kinetic_initial"),
                        launched_kinetic,
                        1e-12);
        // Round-off: eps times the energy in play (7.6e-5 J) per step.
        // Without the removed spheres' kinetic energy the difference would
        // be 5.8e-5 J, without their first moments 1.4e-11 J less.
        check.absolute (
          "energy: balance error of A + B minus B's = the 8 removed spheres' "
          "remainders of their first step [J]",
          energy_of (ab, "energy_balance_error") -
            energy_of (b, "energy_balance_error"),
          kept,
          ab.summary["steps"].get<double> () *
            std::numeric_limits<double>::epsilon () * launched_kinetic);
      }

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
                               {"Output/Probe contacts", "0-1, 48-49"},
                               {"Output/Checkpoint interval", "1000000"}});
      const State restarted =
        run (prm_ab,
             out + "/restarted",
             {{"Time/End time", "0.06"},
              {"Time/Time step", step},
              {"Output/Probe contacts", "0-1, 48-49"},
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
      const auto history_restarted =
        testing::read_history (out + "/restarted/history.csv");
      bool same_last_row = true;
      for (const std::string q : {"gap", "vrn", "fn", "ft"})
        same_last_row =
          same_last_row && history_restarted.at ("c48_49_" + q).back () ==
                             history_ab.at ("c48_49_" + q).back ();
      check.is_true ("after the restart contact probe 48-49 (bed pair 41-42 at "
                     "the checkpoint) ends as in the uninterrupted run",
                     same_last_row &&
                       std::isnan (history_restarted.at ("c0_1_gap").back ()));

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
      // The bound of verification.pouring; the removed spheres took about a
      // fifth of the largest energy in play, so unbooked they would make the
      // relative error about 0.2.
      const nlohmann::json &hopper_energy = hopper.summary["energy"];
      std::cout << "  hopper outlet: removed kinetic energy "
                << hopper_energy["energy_removed_kinetic"] << " J, inserted "
                << hopper_energy["energy_inserted"] << " J, balance error "
                << hopper_energy["energy_balance_error"] << " J" << std::endl;
      check.at_most (
        "hopper outlet: relative energy balance error with "
        "pouring and removal",
        hopper_energy["relative_energy_balance_error"].get<double> (),
        1e-4);

      // @p prm_file with @p o to 0.03 s, checkpointed there, and restarted
      // from it to the end.
      const auto run_restarted = [&] (const std::string        &prm_file,
                                      const std::string        &name,
                                      const testing::Overrides &o)
      {
        testing::Overrides half = o;
        half.emplace_back ("Time/End time", "0.03");
        half.emplace_back ("Output/Checkpoint interval", "1000000");
        run (prm_file, out + "/" + name + "_half", half);
        testing::Overrides again = o;
        again.emplace_back ("Restart/File",
                            out + "/" + name + "_half/checkpoint.bin");
        return run (prm_file, out + "/" + name + "_restarted", again);
      };

      // Thermal physics through removals. The launched pairs start at 500 /
      // 400 K and 450 / 350 K and conduct within each pair, sphere 4 heats
      // by sliding on the wall, spheres 5 and 7 carry heat sources of 2 W and
      // 0.5 W; the bed at 293.15 K conducts within itself. Since A never
      // touches B, the bed's temperatures end as without A, bit for bit.
      const unsigned int thermal_interval = 10;
      testing::Overrides hot              = end;
      for (const auto &[key, value] :
           std::vector<std::pair<std::string, std::string>>{
             {"Thermal/Enabled", "true"},
             {"Thermal/Contact conductance", "1e-3"},
             {"Thermal/Update interval", std::to_string (thermal_interval)},
             {"Particles/Particle 0/Temperature", "500"},
             {"Particles/Particle 1/Temperature", "400"},
             {"Particles/Particle 2/Temperature", "450"},
             {"Particles/Particle 3/Temperature", "350"},
             {"Particles/Particle 5/Heat source", "2"},
             {"Particles/Particle 7/Heat source", "0.5"}})
        hot.emplace_back (key, value);
      testing::Overrides rubbing = hot;
      rubbing.emplace_back ("Thermal/Friction heat fraction", "1");
      const State b_hot =
        run (prm_b,
             out + "/b_thermal",
             {{"Time/End time", "0.06"},
              {"Time/Time step", step},
              {"Thermal/Enabled", "true"},
              {"Thermal/Contact conductance", "1e-3"},
              {"Thermal/Update interval", std::to_string (thermal_interval)},
              {"Thermal/Friction heat fraction", "1"}});
      const State ab_hot = run (prm_ab, out + "/ab_thermal", rubbing);
      const auto  heat   = [] (const State &s, const std::string &what)
      { return s.summary["thermal"][what].get<double> (); };
      check.is_true ("thermal: the bed's temperatures end bit for bit as "
                     "without the removed spheres",
                     ab_hot.id == bed_ids && !ab_hot.temperature.empty () &&
                       ab_hot.temperature == b_hot.temperature);
      check.is_true ("thermal: the removed spheres carried heat (> 0 J)",
                     heat (ab_hot, "heat_removed") > 0.);
      // Round-off: each of the ~500 updates rounds 158 temperatures near
      // 300 K (C theta eps ~ 2e-16 J each), at most ~1e-11 J in all, against
      // ~0.04 J of sources and friction; unbooked, the error is the heat
      // removed, of the order of the sources.
      check.absolute ("thermal: heat balance with the removed heat booked [J]",
                      heat (ab_hot, "heat_balance_error"),
                      0.,
                      1e-9 * (heat (ab_hot, "heat_sources") +
                              heat (ab_hot, "heat_friction_particles")));
      const State hot_restarted = run_restarted (prm_ab, "thermal", rubbing);
      check.is_true (
        "thermal: restarted before sphere 7 (heat source, renumbered by the "
        "removals) leaves, the run ends bit for bit as the uninterrupted one "
        "(temperatures, removed heat, balance)",
        hot_restarted.temperature == ab_hot.temperature &&
          heat (hot_restarted, "heat_removed") ==
            heat (ab_hot, "heat_removed") &&
          heat (hot_restarted, "heat_balance_error") ==
            heat (ab_hot, "heat_balance_error"));
      // Without frictional heat the removed heat is what the sources gave
      // spheres 5 and 7 until they left (conduction within a pair moves
      // heat, it does not make any): Q t_exit, with the ballistic exit
      // through z = 0.07 m, z0 + v t - g t^2 / 2 = 0.07, and forward Euler
      // over whole thermal intervals (up to one interval and step late).
      const State ab_cool   = run (prm_ab, out + "/ab_thermal_sources", hot);
      const auto  exit_time = [] (const Launched &l)
      {
        const double g = 9.81, rise = 0.07 - l.z;
        return (l.speed - std::sqrt (l.speed * l.speed - 2. * g * rise)) / g;
      };
      const double dt_value = b.summary["time_step"].get<double> ();
      check.absolute ("thermal: heat removed = 2 W t_5 + 0.5 W t_7 [J]",
                      heat (ab_cool, "heat_removed"),
                      2. * exit_time (launched[5]) +
                        0.5 * exit_time (launched[7]),
                      2.5 * (thermal_interval + 1) * dt_value);

      // Point loads and prescribed motions follow their particle's global
      // id through the removals (and a restart): two more spheres above the
      // bed, numbered after the launched ones, sphere 8 driven up at
      // 0.1 m/s and sphere 9 pushed up by a point force of twice its
      // weight, so that both move as in free space while the 8 spheres
      // before them leave.
      std::vector<Launched> with_driven = launched;
      with_driven.push_back ({0.0105, 0.0105, 0.04, 0.});
      with_driven.push_back ({0.0015, 0.0015, 0.033, 0.});
      const std::string prm_driven =
        write_prm (out + "/driven.prm", base, bed, with_driven);
      const double       mass_9 = 2500. * 4. / 3. * M_PI * 1e-9;
      std::ostringstream push;
      push << std::setprecision (17) << "0; 0; " << 2. * mass_9 * 9.81;
      testing::Overrides driving = end;
      driving.emplace_back ("Particles/Particle 8/Motion", "velocity");
      driving.emplace_back ("Particles/Particle 8/Prescribed motion",
                            "0; 0; 0.1");
      driving.emplace_back ("Particles/Particle 9/Force", push.str ());
      const State  driven = run (prm_driven, out + "/driven", driving);
      const double t_end  = driven.summary["steps"].get<double> () *
                           b.summary["time_step"].get<double> ();
      check.is_true ("driven and loaded spheres survive as the first two, "
                     "ids 8 and 9",
                     driven.id.size () == n_bed + 2 && driven.id[0] == 8 &&
                       driven.id[1] == 9);
      check.absolute ("driven sphere (index 8, then 0): z = 0.04 m + 0.1 m/s t",
                      driven.position[0][2],
                      0.04 + 0.1 * t_end,
                      1e-12);
      check.absolute (
        "loaded sphere (index 9, then 1): z = 0.033 m + g t^2 / 2 "
        "(force 2 m g)",
        driven.position[1][2],
        0.033 + 0.5 * 9.81 * t_end * t_end,
        1e-12);
      const State driven_restarted =
        run_restarted (prm_driven, "driven", driving);
      check.is_true ("driven and loaded: restarted with one launched sphere "
                     "left, the run ends bit for bit as the uninterrupted one",
                     testing::same_motion (driven_restarted, driven) &&
                       driven_restarted.id == driven.id);

      // Removal with contacts (removal_push_3d.prm): sphere 1 pushes sphere 0
      // out of the box along the floor, and sphere 0 goes with its contacts
      // to sphere 1 (which stays) and to the floor. The balance error is
      // then the remainder each sphere keeps (see above): that of the first
      // step of both, minus that of the last step of sphere 1.
      {
        const std::string push =
          std::string (DEMFE_TEST_SCENES) + "/removal_push_3d.prm";
        const State  pushed = run (push, out + "/push", {});
        const auto   rows   = testing::read_history (out + "/push/history.csv");
        const double dt_value = pushed.summary["time_step"].get<double> ();
        const double kept =
          trapezoidal_remainder (rows, "p0_", 0, dt_value) +
          trapezoidal_remainder (rows, "p1_", 0, dt_value) -
          trapezoidal_remainder (
            rows, "p1_", rows.at ("time").size () - 1, dt_value);
        // The last row before sphere 0 went: the contact to sphere 1 still
        // compressed.
        const std::vector<double> &gap = rows.at ("c0_1_gap");
        const std::size_t          last =
          std::find_if (gap.begin (),
                        gap.end (),
                        [] (const double x) { return std::isnan (x); }) -
          gap.begin () - 1;
        std::cout << "  push: sphere 0 removed after step " << last
                  << ", gap to sphere 1 then " << gap[last] << " m, F_n "
                  << rows.at ("c0_1_fn")[last] << " N; balance error "
                  << std::setprecision (17)
                  << energy_of (pushed, "energy_balance_error")
                  << " J, remainder " << kept << " J, removed "
                  << energy_of (pushed, "energy_removed_kinetic") << " + "
                  << energy_of (pushed, "energy_removed_stored")
                  << " J, plastic " << energy_of (pushed, "dissipated_plastic")
                  << " J" << std::endl;
        check.is_true ("push: sphere 0 is removed while it presses on sphere "
                       "1 (overlap, F_n < 0), which stays",
                       pushed.summary["removed_particles"] == 1 &&
                         pushed.id == std::vector<std::uint64_t>{1} &&
                         last > 0 && gap[last] < 0. &&
                         rows.at ("c0_1_fn")[last] < 0.);
        // Round-off: eps times the energy in play per step.
        check.absolute ("push: balance error = the spheres' remainders [J]",
                        energy_of (pushed, "energy_balance_error"),
                        kept,
                        pushed.summary["steps"].get<double> () *
                          std::numeric_limits<double>::epsilon () *
                          energy_of (pushed, "energy_removed_kinetic"));
        // What is left is the trapezoidal rule's error of the slot's work,
        // of the order of the balance remainder; had the removal's stored
        // energy counted as dissipated, it would be that energy.
        check.absolute ("push: the Hertz springs dissipate nothing, with the "
                        "energy the removed contacts stored booked as "
                        "removed [J]",
                        energy_of (pushed, "dissipated_plastic"),
                        0.,
                        1e-3 * energy_of (pushed, "energy_removed_stored"));
        // A restart from the step before the removal: the contacts' stored
        // energies of that step come from the checkpoint.
        std::ostringstream before;
        before << std::setprecision (17) << last * dt_value;
        for (const std::string half : {"/push_half", "/push_half_again"})
          run (push,
               out + half,
               {{"Time/End time", before.str ()},
                {"Output/Checkpoint interval", "1000000"}});
        const auto bytes_of = [&] (const std::string &half)
        { return testing::file_bytes (out + half + "/checkpoint.bin"); };
        check.is_true (
          "push: two runs to the step before the removal write "
          "the same checkpoint bytes, the contacts' stored "
          "energies included (" +
            std::to_string (bytes_of ("/push_half").size ()) + " B)",
          !bytes_of ("/push_half").empty () &&
            bytes_of ("/push_half") == bytes_of ("/push_half_again"));
        const State again =
          run (push,
               out + "/push_restarted",
               {{"Restart/File", out + "/push_half/checkpoint.bin"}});
        check.is_true ("push: restarted at the step before the removal, the "
                       "run ends bit for bit as the uninterrupted one "
                       "(motion and energy account)",
                       testing::same_motion (again, pushed) &&
                         again.summary["energy"] == pushed.summary["energy"]);
      }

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
