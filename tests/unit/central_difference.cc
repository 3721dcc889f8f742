// The central-difference scheme (eqs. 8-13) through the engine: a particle
// under constant force, gravity and moment follows x = x0 + v0 t + a t^2 / 2
// and omega = omega0 + T t / J exactly (to round-off); the velocity
// reported at t is the synchronized u'^n, equal to v0 + a t. Particles with
// a prescribed displacement or velocity follow it, and viscous background
// damping decays the velocity as exp(-c t) (first order in dt). A driven
// sphere striking a free one at rest elastically sends it off at 2 V: the
// step's bound of the motion, which spares the neighbour list its check, must
// include the driven velocity. The final particle file of the free flight
// holds the same synchronized state, bit for bit once read back.
#include "../test_tools.h"

#include <demfe/dem/particle_file.h>

using namespace demfe;

int
main (int argc, char **argv)
{
  return testing::guarded_main (
    [&] ()
    {
      AssertThrow (argc == 5,
                   dealii::ExcMessage ("usage: central_difference <free flight "
                                       "prm> <drivers prm> <driven sweep prm> "
                                       "<output dir>"));
      testing::Checker     check;
      const std::string    flight = std::string (argv[4]) + "/free_flight";
      const nlohmann::json s      = testing::run_scene<3> (
        argv[1], flight, {{"Output/Final particle file", "final.csv"}});
      const double m = 8000. * 4. / 3. * M_PI * 1e-6, J = 0.4 * m * 1e-4,
                   t           = s["end_time"].get<double> ();
      const double          ax = 0.1 / m, az = -9.81;
      const nlohmann::json &p = s["particles"]["0"];
      check.relative ("end time", t, 0.1, 1e-12);
      check.relative ("x = v0 t + a t^2 / 2",
                      p["position"][0].get<double> (),
                      1. * t + 0.5 * ax * t * t,
                      1e-12);
      check.relative (
        "y = v0 t", p["position"][1].get<double> (), 2. * t, 1e-12);
      check.relative ("z = z0 - g t^2 / 2",
                      p["position"][2].get<double> (),
                      1. + 0.5 * az * t * t,
                      1e-12);
      check.relative (
        "v_x = v0 + a t", p["velocity"][0].get<double> (), 1. + ax * t, 1e-12);
      check.relative (
        "v_z = -g t", p["velocity"][2].get<double> (), az * t, 1e-12);
      check.relative ("omega_z = omega0 + T t / J",
                      p["angular_velocity"][2].get<double> (),
                      5. + 1e-6 * t / J,
                      1e-12);

      // The final particle file holds the synchronized state of the end
      // time, and reading it back gives the same doubles (17 digits).
      const auto final_file =
        dem::read_particle_file<3> (flight + "/final.csv", "test", 1, 293.15);
      check.absolute (
        "final particle file: particles", final_file.size (), 1., 0.);
      if (final_file.size () == 1)
      {
        const dem::ParticleInput<3> &f = final_file[0];
        check.relative ("final particle file: z = z0 - g t^2 / 2",
                        f.position[2],
                        1. + 0.5 * az * t * t,
                        1e-12);
        check.relative (
          "final particle file: v_z = -g t", f.velocity[2], az * t, 1e-12);
        check.relative ("final particle file: omega_z = omega0 + T t / J",
                        f.angular_velocity[2],
                        5. + 1e-6 * t / J,
                        1e-12);
        bool same = f.radius == p["radius"].get<double> () && f.material == 0;
        for (unsigned int d = 0; d < 3; ++d)
          same =
            same && f.position[d] == p["position"][d].get<double> () &&
            f.velocity[d] == p["velocity"][d].get<double> () &&
            f.angular_velocity[d] == p["angular_velocity"][d].get<double> ();
        check.is_true ("final particle file: position, velocity, angular "
                       "velocity and radius read back bit for bit",
                       same);
      }

      const nlohmann::json d =
        testing::run_scene<3> (argv[2], std::string (argv[4]) + "/drivers");
      const nlohmann::json &q = d["particles"];
      const double          T = d["end_time"].get<double> ();
      check.relative ("prescribed displacement: x = u(T)",
                      q["0"]["position"][0].get<double> (),
                      0.01 * T * T,
                      1e-12);
      check.relative ("prescribed velocity: x = x0 + 2 T",
                      q["1"]["position"][0].get<double> (),
                      1. + 2. * T,
                      1e-12);
      // The midpoint rule of the scheme integrates cos to O(dt^2).
      check.relative ("prescribed velocity: y = sin(T)",
                      q["1"]["position"][1].get<double> (),
                      std::sin (T),
                      1e-8);
      check.relative ("viscous background damping: v = v0 exp(-c T)",
                      q["2"]["velocity"][0].get<double> (),
                      std::exp (-10. * T),
                      1e-4);

      const nlohmann::json w =
        testing::run_scene<3> (argv[3], std::string (argv[4]) + "/sweep");
      const double v = w["particles"]["1"]["velocity"][0].get<double> ();
      const nlohmann::json &list = w["neighbour_list"];
      std::cout << "  driven sweep: free sphere leaves at " << v
                << " m/s; neighbour list " << list << std::endl;
      // Undamped Hertz returns a COR of 1 to about 1e-7 at fine steps
      // (doc/laws/hertz_mindlin.md); this step is 1.4 % of the critical.
      check.relative ("driven sweep: free sphere leaves at 2 V (elastic "
                      "strike by a driver)",
                      v,
                      2.,
                      1e-4);
      // The path under test ran: steps spared by the bound, and rebuilds
      // as the driver closed the gap.
      check.is_true ("driven sweep: the motion bound spared checks and the "
                     "list was rebuilt",
                     list["checks_spared_by_motion_bound"].get<unsigned> () >
                         0 &&
                       list["builds"].get<unsigned> () > 1);
      return check.exit_code ();
    });
}
