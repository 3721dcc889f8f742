// Pouring through the STL hopper of pour_hopper.prm (issue 4), shortened to
// 300 particles in batches of 100 every 20 ms, 0.1 s. Checked every step:
//  - no particle centre ever gets outside the funnel between orifice and
//    rim (crossing the wall), and the deepest overlap with the smooth cone
//    the 48-gon approximates (the facets are chords, inside it, so this
//    overlap bounds the one with the facets from below) stays below 0.1 R;
//  - no particle sinks into the floor by more than 0.1 R;
//  - no particle crosses the orifice plane before the free fall from the
//    lowest centre of the insertion box (v0 = 0.5 m/s down; walls only brake
//    a fall, and the first batch falls together, so none is pushed); the first
//    particle through it untouched (horizontal velocity exactly 0) crosses
//    within a step of the free fall from its own insertion height, which lies
//    between the free falls from the lowest and the highest centre, at the
//    free-fall speed v0 + g t (within g dt, the staggering of the velocities);
//  - the hopper carries particles (facet contacts in some step);
//  - every inserted particle is still there (mass conserved) and the
//    outflow has reached the floor within the run, not before the free
//    fall from the lowest insertion height;
//  - particles.pvd and surfaces.pvd list the same snapshot times (one
//    ParaView time series).
#include "../test_tools.h"

#include <cmath>
#include <filesystem>
#include <regex>

using namespace demfe;

namespace
{
  /// The timestep attributes of a PVD record.
  std::vector<double>
  times_in (const std::string &pvd)
  {
    std::ifstream       in (pvd);
    std::vector<double> t;
    std::string         line;
    const std::regex    attribute ("timestep=\"([^\"]+)\"");
    std::smatch         m;
    while (std::getline (in, line))
      if (std::regex_search (line, m, attribute))
        t.push_back (std::stod (m[1]));
    return t;
  }

  /// Time of the fall from height h above the orifice at v0 = 0.5 m/s down.
  double
  free_fall (const double h, const double g)
  {
    const double v0 = 0.5;
    return (-v0 + std::sqrt (v0 * v0 + 2. * g * h)) / g;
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
      // scripts/make_hopper_stl.py
      const double r_o = 0.005, z_o = 0.025, r_t = 0.02, z_t = 0.05;
      const double g = 9.81, z_low = 0.045, z_high = 0.058;

      const testing::Overrides o = {
        {"Time/End time", "0.1"},
        {"Insertion/Number of particles", "300"},
        {"Insertion/Particles per insertion", "100"},
        {"Output/Snapshot interval", "1000"},
        {"Output/Directory", out},
        {"Output/Progress interval", "0"}};
      dem::Simulation<3> simulation (
        dem::read_scene_parameters<3> (prm + "/pour_hopper.prm", o));
      const double dt = simulation.time_step ();

      // The meridian from (r_o, z_o) to (r_t, z_t); its inward normal.
      const double length = std::hypot (r_t - r_o, z_t - z_o);
      const double e_r = (r_t - r_o) / length, e_z = (z_t - z_o) / length;
      double       cone_overlap = 0., floor_overlap = 0.;
      unsigned int outside    = 0;
      double       exit_time  = -1.;
      double       floor_time = -1.;
      double       fall_time = -1., fall_expected = 0., fall_speed_error = 0.;
      std::size_t  most_on_hopper = 0;
      std::vector<std::pair<double, double>> inserted_at; // (t_0, z_0)
      simulation.after_forces = [&] (unsigned long, const double t)
      {
        const dem::Particles<3> &p = simulation.particle_data ();
        for (unsigned int i = 0; i < p.size (); ++i)
        {
          const double rho = std::hypot (p.position[i][0], p.position[i][1]);
          const double z   = p.position[i][2];
          const double R   = p.radius[i];
          floor_overlap    = std::max (floor_overlap, (R - z) / R);
          if (floor_time < 0. && z < R)
            floor_time = t;
          if (z >= z_o && z <= z_t &&
              rho > r_o + (z - z_o) * (r_t - r_o) / (z_t - z_o))
            ++outside;
          // Distance to the meridian segment in the (rho, z) plane.
          const double s =
            std::clamp ((rho - r_o) * e_r + (z - z_o) * e_z, 0., length);
          const double d =
            std::hypot (rho - (r_o + s * e_r), z - (z_o + s * e_z));
          cone_overlap = std::max (cone_overlap, (R - d) / R);
          if (i == inserted_at.size ())
            inserted_at.push_back ({t, z});
          if (exit_time < 0. && z < z_o)
            exit_time = t;
          // The first particle through the orifice untouched: the contacts
          // (walls, facets, particles) are the only horizontal forces, so
          // its horizontal velocity is still exactly 0.
          if (fall_time < 0. && z < z_o && p.velocity[i][0] == 0. &&
              p.velocity[i][1] == 0.)
          {
            const auto [t_0, z_0] = inserted_at[i];
            fall_time             = t - t_0;
            fall_expected         = free_fall (z_0 - z_o, g);
            // u'^{n-1/2} of a free fall from t_0.
            fall_speed_error =
              std::abs (p.velocity[i][2] + 0.5 + g * (t - t_0 - 0.5 * dt));
          }
        }
        most_on_hopper =
          std::max (most_on_hopper,
                    simulation.contact_model ().surface_contacts ().size ());
        return true;
      };
      const nlohmann::json s = simulation.run ();

      check.absolute (
        "particle centres outside the funnel wall (any step)", outside, 0., 0.);
      check.at_most ("largest overlap with the cone / R", cone_overlap, 0.1);
      check.at_most ("largest overlap with the floor / R", floor_overlap, 0.1);
      check.is_true ("the cone is touched (overlap > 0)", cone_overlap > 0.);
      const double earliest = free_fall (z_low - z_o, g);
      const double latest   = free_fall (z_high - z_o, g);
      check.is_true ("first particle below the orifice at t = " +
                       core::format_number (exit_time) +
                       " s, not before the free fall from the lowest "
                       "insertion height, " +
                       core::format_number (earliest) + " s",
                     exit_time >= earliest);
      check.is_true ("a particle fell through the orifice untouched, "
                     "within the free falls from the insertion box [" +
                       core::format_number (earliest) + ", " +
                       core::format_number (latest) + "] s",
                     fall_time >= earliest && fall_time <= latest + dt);
      check.absolute ("its time to the orifice plane vs the free fall from "
                      "its insertion height [s]",
                      fall_time,
                      fall_expected,
                      dt);
      check.at_most (
        "its vertical speed vs v0 + g t [m/s]", fall_speed_error, g * dt);
      check.absolute (
        "inserted particles", s["inserted_particles"].get<double> (), 300., 0.);
      check.absolute ("particles at the end (none lost)",
                      s["number_of_particles"].get<double> (),
                      300.,
                      0.);
      const double floor_earliest = free_fall (z_low - 0.0008, g);
      check.is_true ("the outflow reached the floor at t = " +
                       core::format_number (floor_time) +
                       " s, not before the free fall from the lowest "
                       "insertion height, " +
                       core::format_number (floor_earliest) + " s",
                     floor_time >= floor_earliest);
      check.is_true ("the hopper carried particles (most contacts in a "
                     "step: " +
                       std::to_string (most_on_hopper) + ")",
                     most_on_hopper > 0);

      const std::vector<double> particles = times_in (out + "/particles.pvd");
      const std::vector<double> surfaces  = times_in (out + "/surfaces.pvd");
      check.is_true ("particles.pvd and surfaces.pvd: the same " +
                       std::to_string (particles.size ()) + " times",
                     particles.size () > 3 && particles == surfaces);
      std::cout << "  dt " << dt << " s, first exit " << exit_time
                << " s, free fall through the orifice " << fall_time
                << " s (expected " << fall_expected << " s, speed error "
                << fall_speed_error << " m/s), most hopper contacts "
                << most_on_hopper << ", cone overlap " << cone_overlap
                << " R, floor overlap " << floor_overlap << " R, floor reached "
                << floor_time << " s, contacts " << s["final_contacts"]
                << ", wall time " << s["wall_time"] << " s" << std::endl;
    });
}
