// Checkpoint and restart (issue 4). Each scene runs to the end, and again
// to the middle (checkpoints every third of the way, the last at the
// middle) plus a restart from that checkpoint to the end; the final
// particle arrays of the two ways (positions, half-step velocities, forces
// and torques, radii, ...) must be identical byte for byte, and so must the
// energy and heat balances (JSON doubles round-trip exactly). Contact
// histories, bonds and the insertion's random-number state act through
// them. Scenes: a settling
// bed with Hertz-Mindlin friction and rolling resistance (also with the
// particles in spatial order, 'Sort particles'), a bonded block
// that breaks on impact, a pour with thermal physics restarted between
// batches, and a pour into the STL hopper of pour_hopper.prm while it turns
// about its axis and shakes sideways, its vertices at a rising temperature
// conducting to the particles, with frictional heat: there the surface
// vertices and vertex velocities must be identical too, and the whole heat
// balance (surface terms included) and the stability monitor's record; and
// the rotating drum of rotating_drum.prm turning at 3 rad/s while it shakes
// sideways, where the walls' state (axis point) must be identical too; and
// the gas of periodic_gas.prm in a box periodic along x, y and z; and
// the piston of piston_compaction.prm moving down into the falling
// spheres while it tilts, where its force, point and normal must be
// identical too. A
// stale, truncated checkpoint.bin.tmp next to the checkpoint is ignored; a
// damaged, truncated, foreign, old-format or mismatching checkpoint is
// refused by name. Checkpoints on request: SIGUSR1 in the middle of the
// settling bed writes one and the run goes on, SIGTERM stops the run with
// one; a restart from either ends bit for bit as the uninterrupted run.
#include <demfe/core/run_requests.h>

#include "../test_tools.h"

#include <array>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>

using namespace demfe;

namespace
{
  void
  write_bytes (const std::string &file, const std::string &bytes)
  {
    std::ofstream out (file, std::ios::binary);
    out << bytes;
  }

  /// The particle arrays of a 3D checkpoint (after the 32-byte header and
  /// dt, step, the scene lines, snapshot count): positions, half-step
  /// velocities, angular velocities, forces, torques, radii, masses, inverse
  /// masses and inertias, materials, global ids, and the next id. The contact
  /// records that follow hold the laws' History structs, whose padding bytes
  /// (an empty slot's byte and its alignment) are indeterminate and never read,
  /// so the records are compared through their effect (the forces) and the
  /// balances.
  std::string
  particle_section (const std::string &file)
  {
    const std::string bytes  = testing::file_bytes (file);
    std::size_t       offset = 32 + 8 + 8;
    std::uint64_t     lines  = 0;
    AssertThrow (offset + 8 <= bytes.size (),
                 dealii::ExcMessage ("short checkpoint " + file));
    std::memcpy (&lines, bytes.data () + offset, 8);
    offset += 8;
    for (std::uint64_t k = 0; k < lines; ++k)
    {
      std::uint64_t length = 0;
      AssertThrow (offset + 8 <= bytes.size (),
                   dealii::ExcMessage ("short checkpoint " + file));
      std::memcpy (&length, bytes.data () + offset, 8);
      offset += 8 + length;
    }
    offset += 4; // the snapshot count
    const std::size_t  begin   = offset;
    const unsigned int sizes[] = {24, 24, 24, 24, 24, 8, 8, 8, 8, 4, 8};
    for (const unsigned int size : sizes)
    {
      std::uint64_t n = 0;
      AssertThrow (offset + 8 <= bytes.size (),
                   dealii::ExcMessage ("short checkpoint " + file));
      std::memcpy (&n, bytes.data () + offset, 8);
      offset += 8 + n * size;
    }
    offset += 8; // the next id
    AssertThrow (offset <= bytes.size (),
                 dealii::ExcMessage ("short checkpoint " + file));
    return bytes.substr (begin, offset - begin);
  }

  struct Run
  {
    nlohmann::json summary;
    /// The bytes of every surface's vertices and vertex velocities.
    std::string surfaces;
  };

  Run
  run (const std::string &prm, const std::string &dir, testing::Overrides o)
  {
    o.insert (o.begin (), {"Output/Snapshot interval", "0"});
    o.emplace_back ("Output/Directory", dir);
    o.emplace_back ("Output/Progress interval", "0");
    dem::Simulation<3> simulation (dem::read_scene_parameters<3> (prm, o));
    Run                r{simulation.run (), ""};
    for (const dem::SurfaceMesh<3> &m : simulation.surface_meshes ())
    {
      r.surfaces.append (reinterpret_cast<const char *> (m.vertices.data ()),
                         m.vertices.size () * sizeof (m.vertices[0]));
      r.surfaces.append (reinterpret_cast<const char *> (m.velocities.data ()),
                         m.velocities.size () * sizeof (m.velocities[0]));
    }
    std::cout << "  run " << prm << " -> " << dir << ": " << r.summary["steps"]
              << " steps, wall time " << r.summary["wall_time"] << " s"
              << std::endl;
    return r;
  }

  /// The message of the exception a restart from @p file throws; empty if
  /// it runs.
  std::string
  restart_error (const std::string        &prm,
                 const std::string        &dir,
                 const std::string        &file,
                 const testing::Overrides &base)
  {
    testing::Overrides o = base;
    o.emplace_back ("Restart/File", file);
    try
    {
      testing::run_scene<3> (prm, dir, o);
    }
    catch (const std::exception &e)
    {
      return core::message_of (e);
    }
    return "";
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
      struct Case
      {
        std::string        name;
        double             end_time;
        testing::Overrides overrides;
        /// The prm file's name when it is not the case's.
        std::string scene = {};
      };
      const std::vector<Case> cases = {
        {"restart_settling_bed", 0.04, {}},
        {"sorted_settling_bed",
         0.04,
         {{"Contact detection/Sort particles", "true"}},
         "restart_settling_bed"},
        {"restart_bonded_block", 0.02, {}},
        {"pour_box",
         0.06,
         {{"Insertion/Number of particles", "200"},
          {"Insertion/Particles per insertion", "50"},
          {"Insertion/Insertion interval", "0.01"},
          {"Thermal/Enabled", "true"},
          {"Thermal/Contact conductance", "1e-4"},
          {"Insertion/Temperature", "350"}}},
        {"pour_hopper",
         0.05,
         {{"Insertion/Number of particles", "150"},
          {"Insertion/Particles per insertion", "75"},
          {"Insertion/Insertion interval", "0.02"},
          {"Walls/Surface 0/Angular velocity", "0; 0; 20"},
          {"Walls/Surface 0/Velocity", "0.02 * cos(100 * t); 0; 0"},
          {"Walls/Surface 0/Thermal boundary", "temperature"},
          {"Walls/Surface 0/Temperature", "300 + 500 * t"},
          {"Thermal/Enabled", "true"},
          {"Thermal/Contact conductance", "1e-3"},
          {"Thermal/Friction heat fraction", "1"},
          {"Thermal/Update interval", "10"},
          {"Insertion/Temperature", "350"}}},
        {"rotating_drum",
         0.06,
         {{"Walls/Cylinder 0/Angular velocity", "3"},
          {"Walls/Cylinder 0/Velocity", "0.01 * cos(50 * t); 0; 0"}}},
        {"periodic_gas", 0.02, {}},
        {"piston_compaction",
         0.04,
         {{"Insertion/Number of particles", "200"},
          {"Walls/Wall 0/Velocity", "0; 0; -0.5"},
          {"Walls/Wall 0/Angular velocity", "0.5; 0; 0"}}}};
      for (const Case &c : cases)
      {
        const std::string file =
          prm + "/" + (c.scene.empty () ? c.name : c.scene) + ".prm";
        const std::string  dir  = out + "/" + c.name;
        testing::Overrides full = c.overrides;
        full.emplace_back ("Output/Checkpoint interval", "1000000");
        full.emplace_back ("Time/End time", core::format_number (c.end_time));
        const Run            full_run = run (file, dir + "/full", full);
        const nlohmann::json s_full   = full_run.summary;
        // Nothing undefined is written (no padding bytes, no addresses).
        run (file, dir + "/full_again", full);
        const std::string whole =
          testing::file_bytes (dir + "/full/checkpoint.bin");
        check.is_true (
          c.name + ": a second run writes the same " +
            std::to_string (whole.size ()) + " checkpoint bytes",
          whole == testing::file_bytes (dir + "/full_again/checkpoint.bin"));

        const unsigned long steps = s_full["steps"].get<unsigned long> ();
        testing::Overrides  half  = c.overrides;
        half.emplace_back ("Time/End time",
                           core::format_number (0.5 * c.end_time));
        half.emplace_back ("Output/Checkpoint interval",
                           std::to_string (steps / 6));
        const Run half_run = run (file, dir + "/half", half);

        // A stale temporary file, cut short, beside the good checkpoint.
        const std::string checkpoint = dir + "/half/checkpoint.bin";
        const std::string good       = testing::file_bytes (checkpoint);
        write_bytes (checkpoint + ".tmp", good.substr (0, good.size () / 2));
        testing::Overrides restart = c.overrides;
        restart.emplace_back ("Output/Checkpoint interval", "1000000");
        restart.emplace_back ("Time/End time",
                              core::format_number (c.end_time));
        restart.emplace_back ("Restart/File", checkpoint);
        const Run restarted = run (file, dir + "/restarted", restart);
        const nlohmann::json s_restart = restarted.summary;

        const std::string a = particle_section (dir + "/full/checkpoint.bin");
        const std::string b =
          particle_section (dir + "/restarted/checkpoint.bin");
        check.is_true (c.name + ": particles after a restart at step " +
                         std::to_string (steps / 2) + " of " +
                         std::to_string (steps) +
                         " are bit for bit the uninterrupted ones (" +
                         std::to_string (a.size ()) + " bytes)",
                       a == b);
        // The case ran on another order than its scene's own case (listed
        // before it), or it would test nothing new.
        if (!c.scene.empty ())
          check.is_true (
            c.name + ": the particle arrays differ from those of " + c.scene,
            a !=
              particle_section (out + "/" + c.scene + "/full/checkpoint.bin"));
        check.is_true (c.name + ": energy balance after the restart is "
                                "bit for bit the uninterrupted one",
                       s_full["energy"] == s_restart["energy"]);
        if (s_full.contains ("thermal"))
          check.is_true (c.name + ": heat balance after the restart is bit "
                                  "for bit the uninterrupted one",
                         s_full["thermal"]["heat_balance_error"] ==
                             s_restart["thermal"]["heat_balance_error"] &&
                           s_full["thermal"]["heat_stored"] ==
                             s_restart["thermal"]["heat_stored"]);
        if (s_full["number_of_surfaces"].get<unsigned int> () > 0)
        {
          check.is_true (c.name +
                           ": surface vertices and velocities after "
                           "the restart are bit for bit the "
                           "uninterrupted ones (" +
                           std::to_string (full_run.surfaces.size ()) +
                           " bytes)",
                         !full_run.surfaces.empty () &&
                           full_run.surfaces == restarted.surfaces);
          check.is_true (c.name + ": surface contacts at the end are the "
                                  "uninterrupted ones",
                         s_full["surfaces"] == s_restart["surfaces"]);
          // Surface contacts before and after the restart: the surface heat
          // terms change in both halves.
          const auto heat = [] (const nlohmann::json &s, const char *key)
          { return s["thermal"][key].get<double> (); };
          const nlohmann::json &s_half = half_run.summary;
          check.is_true (
            c.name +
              ": the surface heat terms are in play before and after "
              "the restart (conduction " +
              core::format_number (heat (s_half, "heat_from_surfaces")) +
              " then " +
              core::format_number (heat (s_full, "heat_from_surfaces")) +
              " J, friction " +
              core::format_number (heat (s_half, "heat_friction_surfaces")) +
              " then " +
              core::format_number (heat (s_full, "heat_friction_surfaces")) +
              " J)",
            heat (s_half, "heat_from_surfaces") != 0. &&
              heat (s_full, "heat_from_surfaces") !=
                heat (s_half, "heat_from_surfaces") &&
              heat (s_half, "heat_friction_surfaces") > 0. &&
              heat (s_full, "heat_friction_surfaces") >
                heat (s_half, "heat_friction_surfaces"));
        }
        if (s_full.contains ("thermal"))
          check.is_true (c.name + ": every heat balance term (and the update "
                                  "count) after the restart is bit for bit "
                                  "the uninterrupted one",
                         s_full["thermal"] == s_restart["thermal"]);
        if (c.name == "rotating_drum")
          check.is_true (c.name + ": wall forces and the drum's axis point "
                                  "after the restart are bit for bit the "
                                  "uninterrupted ones",
                         s_full["walls"] == s_restart["walls"] &&
                           s_full["walls"]["2"]["point"][0].get<double> () !=
                             0.);
        if (c.name == "piston_compaction")
          check.is_true (
            c.name + ": the piston's force, point and normal (turning) "
                     "after the restart are bit for bit the uninterrupted "
                     "ones (it pushed spheres: work != 0)",
            s_full["walls"] == s_restart["walls"] &&
              s_full["walls"]["0"]["normal"][1].get<double> () != 0. &&
              s_full["energy"]["work_moving_surfaces"].get<double> () != 0.);
        check.is_true (c.name + ": the stability monitor's record after the "
                                "restart is the uninterrupted one",
                       s_full["stability_monitor"] ==
                         s_restart["stability_monitor"]);
        check.absolute (c.name + ": particles at the end",
                        s_restart["number_of_particles"].get<double> (),
                        s_full["number_of_particles"].get<double> (),
                        0.);
        std::cout << "  " << c.name << ": " << s_full["number_of_particles"]
                  << " particles, "
                  << s_full["final_contacts"]["particle_particle"]
                  << " contacts, bonds " << s_full["bonds"] << std::endl;
      }

      // Damaged checkpoints are refused, naming the file and the reason.
      const std::string file = prm + "/restart_settling_bed.prm";
      const std::string dir  = out + "/restart_settling_bed";
      const std::string good =
        testing::file_bytes (dir + "/half/checkpoint.bin");
      const std::string  bad     = dir + "/damaged.bin";
      testing::Overrides base    = {{"Time/End time", "0.04"}};
      std::string        damaged = good;
      damaged[damaged.size () / 2] ^= 0x10;
      write_bytes (bad, damaged);
      const std::string e1 = restart_error (file, dir + "/bad", bad, base);
      check.is_true ("a flipped bit is refused: " + e1.substr (0, 200),
                     e1.find ("checksum does not match") != std::string::npos);
      write_bytes (bad, good.substr (0, good.size () - 100));
      const std::string e2 = restart_error (file, dir + "/bad", bad, base);
      check.is_true ("a truncated checkpoint is refused",
                     e2.find ("truncated") != std::string::npos);
      write_bytes (bad, "set Dimension = 3\n");
      const std::string e3 = restart_error (file, dir + "/bad", bad, base);
      check.is_true ("a foreign file is refused",
                     e3.find ("not a demfe checkpoint") != std::string::npos);
      const std::string e4 = restart_error (
        file,
        dir + "/bad",
        dir + "/half/checkpoint.bin",
        {{"Time/End time", "0.04"}, {"Time/Safety factor", "0.1"}});
      check.is_true ("a checkpoint of another time step is refused",
                     e4.find ("written with the time step") !=
                       std::string::npos);
      // A checkpoint of another scene is refused by what differs: the law
      // (its Mindlin displacements would be read as Coulomb forces), the
      // materials, the particles at t = 0 (they restarted silently before).
      const std::vector<std::array<std::string, 3>> other_scenes = {
        {{"Contact law/Tangential force",
          "coulomb",
          "written with 'Contact law/Tangential force' = mindlin, this scene "
          "has 'Contact law/Tangential force' = coulomb"}},
        {{"Insertion/Number of particles",
          "160",
          "'Insertion') = 150, this scene has particles at t = 0"}}};
      for (const auto &[key, value, expected] : other_scenes)
      {
        const std::string e =
          restart_error (file,
                         dir + "/bad",
                         dir + "/half/checkpoint.bin",
                         {{"Time/End time", "0.04"}, {key, value}});
        check.is_true ("a checkpoint restarted with '" + key + "' = " + value +
                         " is refused: " + e.substr (0, 240),
                       e.find (expected) != std::string::npos);
      }
      {
        // The number of materials is read in the first pass, from the file.
        const std::string two = dir + "/two_materials.prm";
        write_bytes (two,
                     "include " + file +
                       "\nsubsection Materials\n  set Number of materials = "
                       "2\nend\n");
        const std::string e = restart_error (two,
                                             dir + "/bad",
                                             dir + "/half/checkpoint.bin",
                                             {{"Time/End time", "0.04"}});
        check.is_true ("a checkpoint restarted with two materials is "
                       "refused: " +
                         e.substr (0, 240),
                       e.find ("written with 'Materials/Number of materials' "
                               "= 1, this scene has 'Materials/Number of "
                               "materials' = 2") != std::string::npos);
      }
      // An older format (its header says version 1) is refused by number.
      std::string old = good;
      old[8]          = 1;
      write_bytes (bad, old);
      const std::string e5 = restart_error (file, dir + "/bad", bad, base);
      check.is_true ("a checkpoint of format version 1 is refused: " +
                       e5.substr (0, 200),
                     e5.find ("format version 1, this build reads version") !=
                       std::string::npos);
      check.is_true ("a refused restart writes nothing",
                     !std::filesystem::exists (dir + "/bad"));
      // Crafted checkpoints whose checksums hold: what is inconsistent in
      // them is named with the parameter (it was named alone before).
      const auto crafted = [&good] (const std::string &payload)
      {
        std::uint64_t length = payload.size (), h = 14695981039346656037ull;
        for (const char c : payload)
        {
          h ^= static_cast<unsigned char> (c);
          h *= 1099511628211ull; // FNV-1a, as checkpoint.cc
        }
        std::string bytes = good.substr (0, 32) + payload;
        std::memcpy (&bytes[16], &length, 8);
        std::memcpy (&bytes[24], &h, 8);
        return bytes;
      };
      const std::string   payload = good.substr (32);
      std::string         lines   = payload;
      const std::uint64_t n_lines = 1000; // after dt and the step
      std::memcpy (&lines[16], &n_lines, 8);
      write_bytes (bad, crafted (lines));
      const std::string e_lines =
        restart_error (file, dir + "/bad_crafted", bad, base);
      check.is_true (
        "a crafted count of scene lines is refused naming "
        "'Restart/File': " +
          e_lines.substr (0, 200),
        e_lines.find ("parameter 'Restart/File' = '" + bad +
                      "': the checkpoint is inconsistent: 1000 scene "
                      "lines") == 0);
      write_bytes (bad, crafted (payload.substr (0, payload.size () - 8)));
      const std::string e_short =
        restart_error (file, dir + "/bad_crafted", bad, base);
      check.is_true ("a crafted checkpoint that ends early is refused naming "
                     "'Restart/File': " +
                       e_short.substr (0, 200),
                     e_short.find ("parameter 'Restart/File' = '" + bad +
                                   "': the checkpoint is inconsistent: it ends "
                                   "early") == 0);
      check.is_true ("a checkpoint refused while its state is read writes "
                     "nothing either (the output comes after the restore)",
                     !std::filesystem::exists (dir + "/bad_crafted"));
      // The hopper's checkpoint, with the hopper at rest in the scene.
      const std::string e6 =
        restart_error (prm + "/pour_hopper.prm",
                       out + "/pour_hopper/bad",
                       out + "/pour_hopper/half/checkpoint.bin",
                       {{"Time/End time", "0.05"},
                        {"Insertion/Number of particles", "150"},
                        {"Insertion/Particles per insertion", "75"},
                        {"Insertion/Insertion interval", "0.02"},
                        {"Walls/Surface 0/Thermal boundary", "temperature"},
                        {"Thermal/Enabled", "true"},
                        {"Thermal/Contact conductance", "1e-3"},
                        {"Thermal/Friction heat fraction", "1"},
                        {"Thermal/Update interval", "10"}});
      check.is_true ("a checkpoint of a moving surface is refused for a "
                     "scene where it is at rest: " +
                       e6.substr (0, 300),
                     e6.find ("surface 0 was moving in the checkpoint and is "
                              "at rest in this scene") != std::string::npos);
      // The drum's checkpoint, with the drum at rest in the scene.
      const std::string e7 =
        restart_error (prm + "/rotating_drum.prm",
                       out + "/rotating_drum/bad",
                       out + "/rotating_drum/half/checkpoint.bin",
                       {{"Time/End time", "0.06"},
                        {"Walls/Cylinder 0/Angular velocity", "0"}});
      check.is_true ("a checkpoint of a turning cylinder is refused for a "
                     "scene where it is at rest: " +
                       e7.substr (0, 300),
                     e7.find ("wall 2 was moving in the checkpoint and is at "
                              "rest in this scene ('Walls/Cylinder 0/") !=
                       std::string::npos);

      // Checkpoints on request (run_requests.h) in the settling bed: SIGUSR1
      // at step k writes one and the run goes on; SIGTERM at step k ends
      // the run after it, with one. A restart from either ends bit for bit
      // as the uninterrupted run above.
      core::install_run_request_handlers ();
      const std::string bed = prm + "/restart_settling_bed.prm";
      const std::string ref = out + "/restart_settling_bed/full/checkpoint.bin";
      const std::string here = out + "/on_request";
      const auto        signalled =
        [&] (const std::string &name, const int signal, const unsigned long at)
      {
        dem::Simulation<3> simulation (dem::read_scene_parameters<3> (
          bed,
          {{"Output/Snapshot interval", "0"},
           {"Output/Progress interval", "0"},
           {"Output/Directory", here + "/" + name},
           {"Time/End time", "0.04"}}));
        simulation.after_forces =
          [signal, at] (const unsigned long step, const double)
        {
          if (step == at)
            std::raise (signal);
          return true;
        };
        return simulation.run ();
      };
      const auto restarted_bytes = [&] (const std::string &name)
      {
        run (bed,
             here + "/" + name + "_restarted",
             {{"Time/End time", "0.04"},
              {"Output/Checkpoint interval", "1000000"},
              {"Restart/File", here + "/" + name + "/checkpoint.bin"}});
        return particle_section (here + "/" + name +
                                 "_restarted/checkpoint.bin");
      };
      const std::string    full_particles = particle_section (ref);
      const nlohmann::json usr1           = signalled ("usr1", SIGUSR1, 1000);
      check.is_true ("SIGUSR1 at step 1000: one checkpoint on request, the "
                     "run completed",
                     usr1["checkpoints_on_request"] == 1 &&
                       usr1["status"] == "completed");
      check.is_true ("SIGUSR1: a restart from its checkpoint (step 1000) "
                     "ends bit for bit as the uninterrupted run",
                     restarted_bytes ("usr1") == full_particles);
      const nlohmann::json term = signalled ("term", SIGTERM, 1500);
      check.is_true ("SIGTERM at step 1500: the run stops there, status "
                     "interrupted, stopped_by SIGTERM",
                     term["status"] == "interrupted" &&
                       term["stopped_by"] == "SIGTERM" &&
                       term["steps"] == 1500);
      check.is_true ("SIGTERM: a restart from its checkpoint ends bit for "
                     "bit as the uninterrupted run",
                     restarted_bytes ("term") == full_particles);
      // After a stop request a second SIGTERM or SIGINT is not caught: it
      // would end the run at once.
      const auto is_default = [] (const int signal)
      {
        struct sigaction action;
        sigaction (signal, nullptr, &action);
        return action.sa_handler == SIG_DFL;
      };
      check.is_true ("after the stop request SIGTERM and SIGINT take their "
                     "default action (a second one ends the run at once)",
                     is_default (SIGTERM) && is_default (SIGINT));
    });
}
