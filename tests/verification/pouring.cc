// Pouring (issue 4): pour_box.prm shortened to 600 particles in batches of
// 100 every 10 ms; every batch arrives (exact count), the energy balance
// E_kin + E_stored + E_dissipated = E^0 + W_gravity + E_inserted still
// closes (the kinetic energy each batch brings is counted as inserted, and
// its powers start at its insertion), the snapshots follow the growing
// particle count, and the same pour runs with thermal physics on (inserted
// particles get their thermal state).
#include "../test_tools.h"

#include <filesystem>

using namespace demfe;

namespace
{
  /// Number of points of a VTU snapshot (its NumberOfPoints attribute).
  unsigned int
  points_in (const std::string &vtu)
  {
    std::ifstream in (vtu);
    std::string   line;
    while (std::getline (in, line))
    {
      const std::size_t k = line.find ("NumberOfPoints=\"");
      if (k != std::string::npos)
        return std::stoul (line.substr (k + 16));
    }
    return 0;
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
      const testing::Overrides pour = {
        {"Time/End time", "0.08"},
        {"Insertion/Number of particles", "600"},
        {"Insertion/Particles per insertion", "100"},
        {"Insertion/Insertion interval", "0.01"}};
      const nlohmann::json s =
        testing::run_scene<3> (prm + "/pour_box.prm", out + "/pour", pour);
      check.absolute ("particles at the end",
                      s["number_of_particles"].get<double> (),
                      600.,
                      0.);
      check.absolute (
        "particles inserted", s["inserted_particles"].get<double> (), 600., 0.);
      const nlohmann::json &e = s["energy"];
      check.is_true ("inserted kinetic energy is counted",
                     e["energy_inserted"].get<double> () > 0.);
      check.at_most ("relative energy balance error with pouring",
                     e["relative_energy_balance_error"].get<double> (),
                     1e-4);
      std::cout << "  energy: inserted " << e["energy_inserted"]
                << " J, gravity work " << e["work_external"] << " J, kinetic "
                << e["energy_kinetic"] << " J, damping "
                << e["dissipated_damping"] << " J, friction "
                << e["dissipated_friction"] << " J, balance error "
                << e["energy_balance_error"] << " J" << std::endl;

      // Snapshots every 500 steps; the count grows batch by batch.
      testing::Overrides with_snapshots = pour;
      with_snapshots.emplace_back ("Output/Snapshot interval", "500");
      with_snapshots.emplace_back ("Output/Directory", out + "/snapshots");
      with_snapshots.emplace_back ("Output/Progress interval", "0");
      with_snapshots.emplace_back ("Thermal/Enabled", "true");
      with_snapshots.emplace_back ("Insertion/Temperature", "350");
      dem::Simulation<3> simulation (
        dem::read_scene_parameters<3> (prm + "/pour_box.prm", with_snapshots));
      const nlohmann::json      t = simulation.run ();
      std::vector<unsigned int> counts;
      for (unsigned int k = 0;; ++k)
      {
        std::ostringstream vtu;
        vtu << out << "/snapshots/particles_" << std::setw (6)
            << std::setfill ('0') << k << ".vtu";
        if (!std::filesystem::exists (vtu.str ()))
          break;
        counts.push_back (points_in (vtu.str ()));
      }
      check.is_true ("snapshots written (" + std::to_string (counts.size ()) +
                       ")",
                     counts.size () > 3);
      check.is_true ("the first snapshot has the first batch, the last all",
                     !counts.empty () && counts.front () == 100 &&
                       counts.back () == 600);
      check.is_true ("the count never falls between snapshots",
                     std::is_sorted (counts.begin (), counts.end ()));
      check.absolute ("thermal pour: particles at the end",
                      t["number_of_particles"].get<double> (),
                      600.,
                      0.);
      check.absolute ("thermal pour: heat stored (all inserted at 350 K, "
                      "adiabatic walls: nothing flows) [J]",
                      t["thermal"]["heat_stored"].get<double> (),
                      0.,
                      1e-15);
    });
}
