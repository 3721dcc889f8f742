// Checkpoint and restart (issue 4). Each scene runs to the end, and again
// to the middle (checkpoints every third of the way, the last at the
// middle) plus a restart from that checkpoint to the end; the final
// particle arrays of the two ways (positions, half-step velocities, forces
// and torques, radii, ...) must be identical byte for byte, and so must the
// energy and heat balances (JSON doubles round-trip exactly). Contact
// histories, bonds and the insertion's random-number state act through
// them. Scenes: a settling
// bed with Hertz-Mindlin friction and rolling resistance, a bonded block
// that breaks on impact, and a pour with thermal physics restarted between
// batches. A stale, truncated checkpoint.bin.tmp next to the checkpoint is
// ignored; a damaged, truncated or foreign checkpoint is refused by name.
#include "../test_tools.h"

#include <cstring>
#include <filesystem>

using namespace demfe;

namespace
{
  std::string
  bytes_of (const std::string &file)
  {
    std::ifstream in (file, std::ios::binary);
    AssertThrow (in, dealii::ExcMessage ("cannot read " + file));
    return std::string ((std::istreambuf_iterator<char> (in)),
                        std::istreambuf_iterator<char> ());
  }

  void
  write_bytes (const std::string &file, const std::string &bytes)
  {
    std::ofstream out (file, std::ios::binary);
    out << bytes;
  }

  /// The particle arrays of a 3D checkpoint (after the 32-byte header and
  /// dt, step, snapshot count): positions, half-step velocities, angular
  /// velocities, forces, torques, radii, masses, inverse masses and
  /// inertias, materials. The contact records that follow hold the laws'
  /// History structs, whose padding bytes (an empty slot's byte and its
  /// alignment) are indeterminate and never read, so the records are
  /// compared through their effect (the forces) and the balances.
  std::string
  particle_section (const std::string &file)
  {
    const std::string  bytes   = bytes_of (file);
    std::size_t        offset  = 32 + 8 + 8 + 4;
    const std::size_t  begin   = offset;
    const unsigned int sizes[] = {24, 24, 24, 24, 24, 8, 8, 8, 8, 4};
    for (const unsigned int size : sizes)
    {
      std::uint64_t n = 0;
      AssertThrow (offset + 8 <= bytes.size (),
                   dealii::ExcMessage ("short checkpoint " + file));
      std::memcpy (&n, bytes.data () + offset, 8);
      offset += 8 + n * size;
    }
    AssertThrow (offset <= bytes.size (),
                 dealii::ExcMessage ("short checkpoint " + file));
    return bytes.substr (begin, offset - begin);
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
      };
      const std::vector<Case> cases = {
        {"restart_settling_bed", 0.04, {}},
        {"restart_bonded_block", 0.02, {}},
        {"pour_box",
         0.06,
         {{"Insertion/Number of particles", "200"},
          {"Insertion/Particles per insertion", "50"},
          {"Insertion/Insertion interval", "0.01"},
          {"Thermal/Enabled", "true"},
          {"Thermal/Contact conductance", "1e-4"},
          {"Insertion/Temperature", "350"}}}};
      for (const Case &c : cases)
      {
        const std::string  file = prm + "/" + c.name + ".prm";
        const std::string  dir  = out + "/" + c.name;
        testing::Overrides full = c.overrides;
        full.emplace_back ("Output/Checkpoint interval", "1000000");
        full.emplace_back ("Time/End time", core::format_number (c.end_time));
        const nlohmann::json s_full =
          testing::run_scene<3> (file, dir + "/full", full);

        const unsigned long steps = s_full["steps"].get<unsigned long> ();
        testing::Overrides  half  = c.overrides;
        half.emplace_back ("Time/End time",
                           core::format_number (0.5 * c.end_time));
        half.emplace_back ("Output/Checkpoint interval",
                           std::to_string (steps / 6));
        testing::run_scene<3> (file, dir + "/half", half);

        // A stale temporary file, cut short, beside the good checkpoint.
        const std::string checkpoint = dir + "/half/checkpoint.bin";
        const std::string good       = bytes_of (checkpoint);
        write_bytes (checkpoint + ".tmp", good.substr (0, good.size () / 2));
        testing::Overrides restart = c.overrides;
        restart.emplace_back ("Output/Checkpoint interval", "1000000");
        restart.emplace_back ("Time/End time",
                              core::format_number (c.end_time));
        restart.emplace_back ("Restart/File", checkpoint);
        const nlohmann::json s_restart =
          testing::run_scene<3> (file, dir + "/restarted", restart);

        const std::string a = particle_section (dir + "/full/checkpoint.bin");
        const std::string b =
          particle_section (dir + "/restarted/checkpoint.bin");
        check.is_true (c.name + ": particles after a restart at step " +
                         std::to_string (steps / 2) + " of " +
                         std::to_string (steps) +
                         " are bit for bit the uninterrupted ones (" +
                         std::to_string (a.size ()) + " bytes)",
                       a == b);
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
      const std::string  file    = prm + "/restart_settling_bed.prm";
      const std::string  dir     = out + "/restart_settling_bed";
      const std::string  good    = bytes_of (dir + "/half/checkpoint.bin");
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
      check.is_true ("a refused restart writes nothing",
                     !std::filesystem::exists (dir + "/bad"));
    });
}
