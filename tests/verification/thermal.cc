// Thermal DEM (chapter section 6) against analytic solutions:
//  - two balls of different m c, constant H (eq. 127): the temperature
//    difference decays as exp(-t / tau), tau = C_i C_j / (H (C_i + C_j)),
//    both end at eq. 124;
//  - a chain of four balls between walls at 400 K and 300 K: the transient
//    is the sine-mode solution of the chain's conductance matrix, exact for
//    forward Euler as (1 - dt lambda_k)^n and within O(dt) of exp(-lambda_k
//    t); the steady state is linear;
//  - frictional heating of a ball pushed along a wall (eqs. 134-139):
//    chi mu F_n (slip) split by effusivity, heat balance to round-off;
//  - thermal expansion of two balls between fixed walls: F = 4/3 k dR.
#include <demfe/core/csv_writer.h>

#include "../test_tools.h"

using namespace demfe;

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm, const std::string &out, testing::Checker &check)
    {
      const double R = 0.01, m = 8000. * 4. / 3. * M_PI * R * R * R;

      // Two balls.
      {
        const std::string    dir = out + "/pair";
        const nlohmann::json s   = testing::run_scene<3> (
          prm + "/thermal_pair.prm",
          dir,
          {{"Time/Time step", "2e-7"}, {"Time/End time", "0.12"}});
        const double c_i = m * 500., c_j = m * 900., H = 1000.;
        const double tau   = c_i * c_j / (H * (c_i + c_j));
        const double mean  = (c_i * 400. + c_j * 300.) / (c_i + c_j); // eq. 124
        const auto   h     = testing::read_history (dir + "/history.csv");
        double       worst = 0.;
        for (std::size_t r = 0; r < h.at ("time").size (); ++r)
        {
          const double t = h.at ("time")[r];
          if (t > 5. * tau)
            break;
          const double d = h.at ("p0_T")[r] - h.at ("p1_T")[r];
          worst =
            std::max (worst, std::abs (d / (100. * std::exp (-t / tau)) - 1.));
        }
        check.at_most ("pair: theta_i - theta_j against 100 K exp(-t/tau), "
                       "t <= 5 tau, largest rel. error",
                       worst,
                       1e-4);
        for (const std::string i : {"0", "1"})
          check.relative ("pair: particle " + i + " ends at eq. 124 [K]",
                          s["particles"][i]["temperature"].get<double> (),
                          mean,
                          1e-4);
        check.absolute ("pair: heat balance [J]",
                        s["thermal"]["heat_balance_error"].get<double> (),
                        0.,
                        1e-9 * c_i * 100.);
      }

      // Chain of four between walls at 400 K and 300 K.
      {
        const unsigned int  n = 4;
        const double        H = 1e4, C = m * 500., dt = 5e-9;
        std::vector<double> lambda (n + 1), coefficient (n + 1, 0.);
        const auto          steady = [&] (const unsigned int i)
        { return 400. - 100. * i / (n + 1.); };
        for (unsigned int k = 1; k <= n; ++k)
        {
          lambda[k] = H / C * (2. - 2. * std::cos (k * M_PI / (n + 1.)));
          for (unsigned int i = 1; i <= n; ++i)
            coefficient[k] += 2. / (n + 1.) * (300. - steady (i)) *
                              std::sin (i * k * M_PI / (n + 1.));
        }
        const std::string dir = out + "/chain_transient";
        testing::run_scene<3> (
          prm + "/thermal_chain.prm",
          dir,
          {{"Time/Time step", "5e-9"},
           {"Time/End time", core::format_number (1. / lambda[1])},
           {"Thermal/Update interval", "1"},
           {"Output/History interval", "20000"}});
        const auto h        = testing::read_history (dir + "/history.csv");
        double     discrete = 0., continuous = 0.;
        for (std::size_t r = 0; r < h.at ("time").size (); ++r)
        {
          const double t     = h.at ("time")[r];
          const double steps = std::round (t / dt);
          for (unsigned int i = 1; i <= n; ++i)
          {
            double euler = steady (i), exact = steady (i);
            for (unsigned int k = 1; k <= n; ++k)
            {
              const double mode =
                coefficient[k] * std::sin (i * k * M_PI / (n + 1.));
              euler += mode * std::pow (1. - dt * lambda[k], steps);
              exact += mode * std::exp (-lambda[k] * t);
            }
            const double theta = h.at ("p" + std::to_string (i - 1) + "_T")[r];
            discrete   = std::max (discrete, std::abs (theta / euler - 1.));
            continuous = std::max (continuous, std::abs (theta / exact - 1.));
          }
        }
        check.at_most ("chain: against the forward-Euler modes (1 - dt "
                       "lambda_k)^n, largest rel. error",
                       discrete,
                       1e-11);
        check.at_most ("chain: against the exact modes exp(-lambda_k t), "
                       "largest rel. error",
                       continuous,
                       1e-6);

        // Error against run time: particle 0 at t = 1 / lambda_1 for
        // thermal steps 1e-7 ... 1e-4 s (mechanical step 1e-7 s).
        core::CsvWriter     sweep (out + "/chain_time_step_sweep.csv",
                               {"thermal_time_step", "error", "wall_time"});
        std::vector<double> chain_errors;
        for (const unsigned int interval :
             {1000u, 300u, 100u, 30u, 10u, 3u, 1u})
        {
          const double        dt_th = interval * 1e-7;
          const unsigned long steps =
            static_cast<unsigned long> (std::round (1. / lambda[1] / dt_th));
          const double         t = steps * dt_th;
          const nlohmann::json c = testing::run_scene<3> (
            prm + "/thermal_chain.prm",
            out + "/chain_sweep",
            {{"Time/Time step", "1e-7"},
             {"Time/End time", core::format_number (t)},
             {"Thermal/Update interval", std::to_string (interval)},
             {"Output/History interval", "100000000"},
             {"Output/Energy balance", "false"}});
          double exact = steady (1);
          for (unsigned int k = 1; k <= n; ++k)
            exact += coefficient[k] * std::sin (k * M_PI / (n + 1.)) *
                     std::exp (-lambda[k] * t);
          const double error =
            c["particles"]["0"]["temperature"].get<double> () / exact - 1.;
          chain_errors.push_back (std::abs (error));
          sweep.write_row (
            {dt_th, error, c["stepping_wall_time"].get<double> ()});
          std::cout << "chain sweep: dt_th = " << dt_th << " s, rel. error "
                    << error << ", stepping wall time "
                    << c["stepping_wall_time"].get<double> () << " s\n";
        }
        check.relative ("chain sweep: error ratio over a 1000x smaller step",
                        chain_errors.front () / chain_errors.back (),
                        1000.,
                        0.1);
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/thermal_chain.prm", out + "/chain_steady", {});
        check.is_true ("chain: automatic update interval > 1",
                       s["thermal"]["update_interval"].get<unsigned int> () >
                         1);
        for (unsigned int i = 1; i <= n; ++i)
          check.relative ("chain: steady temperature of particle " +
                            std::to_string (i - 1) + " [K]",
                          s["particles"][std::to_string (i - 1)]["temperature"]
                            .get<double> (),
                          steady (i),
                          1e-9);
        check.relative ("chain: heat from the walls = heat stored",
                        s["thermal"]["heat_from_walls"].get<double> (),
                        s["thermal"]["heat_stored"].get<double> (),
                        1e-12);
      }

      // Frictional heating against a copper wall.
      {
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/thermal_friction_wall.prm", out + "/friction", {});
        const double k_n = 0.04 * M_PI * 200e9 * R, f_n = k_n * 1e-6, mu = 0.3;
        const double dt = s["time_step"].get<double> ();
        // The spring is advanced at every evaluation, t = 0 included.
        const double slip =
          0.1 * (s["steps"].get<double> () + 1.) * dt - mu * f_n / k_n;
        const double q     = 0.8 * mu * f_n * slip; // eq. 134
        const double e_st  = std::sqrt (50. * 8000. * 500.);
        const double e_cu  = std::sqrt (400. * 8900. * 385.);
        const double alpha = e_st / (e_st + e_cu); // eq. 139
        check.relative ("friction: heat to the ball, alpha chi mu F_n s [J]",
                        s["thermal"]["heat_friction_particles"].get<double> (),
                        alpha * q,
                        1e-9);
        check.relative (
          "friction: heat to the wall, (1 - alpha) chi mu F_n s [J]",
          s["thermal"]["heat_friction_walls"].get<double> (),
          (1. - alpha) * q,
          1e-9);
        check.relative ("friction: temperature rise of the ball [K]",
                        s["particles"]["0"]["temperature"].get<double> () -
                          293.15,
                        alpha * q / (m * 500.),
                        1e-6);
        // Round-off of the stored heat sum m c (theta - theta_0), theta ~ 293
        // K.
        check.absolute ("friction: heat balance [J]",
                        s["thermal"]["heat_balance_error"].get<double> (),
                        0.,
                        1e-13 * m * 500. * 293.15);
      }

      // Temperature-dependent contact parameters: a ball at 393.15 K
      // pushed along the wall with E halved and mu(T) = 0.3 (1 - 0.002
      // (T - 293.15)) = 0.24; the pair with H doubled decays twice as fast.
      {
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/thermal_friction_wall.prm",
          out + "/friction_hot",
          {{"Particles/Particle 0/Temperature", "393.15"},
           {"Thermal/Young modulus factor", "0.5"},
           {"Thermal/Friction factor", "1 - 0.002 * (T - 293.15)"}});
        const double f_n = 0.5 * 0.04 * M_PI * 200e9 * R * 1e-6;
        const auto  &f   = s["walls"]["0"]["force"];
        check.relative ("hot ball: normal force with E(T) = E / 2 [N]",
                        -f[2].get<double> (),
                        f_n,
                        1e-9);
        check.relative ("hot ball: sliding force mu(T) F_n [N]",
                        f[0].get<double> (),
                        0.24 * f_n,
                        1e-5);
        const double         c_i = m * 500., c_j = m * 900.;
        const double         tau = c_i * c_j / (1000. * (c_i + c_j));
        const nlohmann::json p   = testing::run_scene<3> (
          prm + "/thermal_pair.prm",
          out + "/pair_h_factor",
          {{"Thermal/Conductance factor", "2"},
             {"Time/Time step", "2e-7"},
             {"Time/End time", core::format_number (tau)}});
        check.relative ("pair with H(T) = 2 H: theta_i - theta_j at tau [K]",
                        p["particles"]["0"]["temperature"].get<double> () -
                          p["particles"]["1"]["temperature"].get<double> (),
                        100. * std::exp (-2.),
                        1e-4);
      }

      // Convective cooling, 3D and 2D, and radiative cooling (3D).
      {
        const double C = m * 500.;
        for (const int dim : {3, 2})
        {
          const double area =
            dim == 3 ? 4. * M_PI * R * R : 2. * M_PI * R * (4. * R / 3.);
          const double      tau = C / (1e4 * area);
          const std::string prm_file =
            dim == 3 ? prm + "/thermal_cooling.prm"
                     : std::string (DEMFE_TEST_SCENES) + "/cooling_2d.prm";
          const nlohmann::json s =
            dim == 3
              ? testing::run_scene<3> (prm_file, out + "/cooling_3d", {})
              : testing::run_scene<2> (prm_file, out + "/cooling_2d", {});
          const double t = s["end_time"].get<double> ();
          check.relative (
            std::to_string (dim) +
              "D convection: theta - theta_inf = 100 K exp(-t h A / (m c))",
            s["particles"]["0"]["temperature"].get<double> () - 300.,
            100. * std::exp (-t / tau),
            1e-4);
          check.relative (std::to_string (dim) +
                            "D convection: heat convected = heat lost",
                          s["thermal"]["heat_convected"].get<double> (),
                          -s["thermal"]["heat_stored"].get<double> (),
                          1e-12);
        }
        // Radiation: d theta / dt = -k (theta^4 - theta_inf^4) integrates to
        // t = F(theta) - F(theta_0), F = (ln((theta + ti) / (theta - ti)) +
        // 2 atan(theta / ti)) / (4 k ti^3).
        const double eps = 0.8, ti = 300.,
                     k         = eps * 5.670374419e-8 * 4. * M_PI * R * R / C;
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/thermal_cooling.prm",
          out + "/radiation",
          {{"Thermal/Convection coefficient", "0"},
           {"Thermal/Emissivity", core::format_number (eps)},
           {"Particles/Particle 0/Temperature", "1000"},
           {"Time/End time", "10"},
           {"Time/Time step", "1e-3"}});
        const auto F = [&] (const double theta)
        {
          return (std::log ((theta + ti) / (theta - ti)) +
                  2. * std::atan (theta / ti)) /
                 (4. * k * ti * ti * ti);
        };
        const double theta = s["particles"]["0"]["temperature"].get<double> ();
        check.relative ("radiation: time to cool from 1000 K to theta_end",
                        s["end_time"].get<double> (),
                        F (theta) - F (1000.),
                        1e-4);
      }

      // Error against run time: the pair's temperature difference at t = tau
      // for thermal steps dt_th = 1e-6 ... 1e-3 s (forward Euler: first order).
      {
        const double        c_i = m * 500., c_j = m * 900., H = 1000.;
        const double        tau = c_i * c_j / (H * (c_i + c_j));
        core::CsvWriter     table (out + "/thermal_time_step_sweep.csv",
                               {"thermal_time_step", "error", "wall_time"});
        std::vector<double> errors;
        std::cout << "thermal step [s]  rel. error of dtheta(tau)  stepping "
                     "wall time [s]\n";
        for (const unsigned int interval :
             {1000u, 300u, 100u, 30u, 10u, 3u, 1u})
        {
          const double        dt_th = interval * 1e-6;
          const unsigned long n =
            static_cast<unsigned long> (std::round (tau / dt_th));
          const nlohmann::json s = testing::run_scene_timed<3> (
            prm + "/thermal_pair.prm",
            out + "/sweep",
            {{"Thermal/Update interval", std::to_string (interval)},
             {"Time/End time", core::format_number (n * dt_th)},
             {"Output/History interval", "100000000"},
             {"Output/Energy balance", "false"}});
          const double d = s["particles"]["0"]["temperature"].get<double> () -
                           s["particles"]["1"]["temperature"].get<double> ();
          const double error =
            d / (100. * std::exp (-static_cast<double> (n) * dt_th / tau)) - 1.;
          errors.push_back (std::abs (error));
          table.write_row (
            {dt_th, error, s["stepping_wall_time"].get<double> ()});
          std::cout << std::setw (16) << dt_th << ' ' << std::setw (26) << error
                    << ' ' << std::setw (12)
                    << s["stepping_wall_time"].get<double> () << '\n';
        }
        // First order: 1000x smaller step, about 1000x smaller error.
        check.relative ("sweep: error ratio over a 1000x smaller thermal step",
                        errors.front () / errors.back (),
                        1000.,
                        0.1);
      }

      // Thermal expansion between fixed walls.
      {
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/thermal_expansion.prm", out + "/expansion", {});
        const double dt_th  = s["thermal"]["thermal_time_step"].get<double> ();
        const double t_heat = 0.016755160819145562, C = m * 500.;
        const double heated = std::ceil (t_heat / dt_th) * dt_th * 1e5 / C;
        const double theta  = s["particles"]["0"]["temperature"].get<double> ();
        check.relative ("expansion: temperature rise P t / (m c) [K]",
                        theta - 293.15,
                        heated,
                        1e-9);
        const double d_r = R * 1.2e-5 * (theta - 293.15);
        check.relative ("expansion: radius R (1 + alpha dtheta) [m]",
                        s["particles"]["0"]["radius"].get<double> (),
                        R + d_r,
                        1e-12);
        check.relative ("expansion: wall force 4/3 k dR [N]",
                        -s["walls"]["0"]["force"][0].get<double> (),
                        4. / 3. * 1e6 * d_r,
                        1e-3);
      }
    });
}
