// Error against run time for the collision case of each nonlinear law:
// Hertz (COR 1, contact duration against the exact Hertz integral), the
// Tsuji dashpot (COR 0.5 against the requested one, eq. 69), Walton-Braun
// (v0 = 10 m/s, COR against eq. 81), Thornton (v0 = 0.5 m/s, COR against
// the closed form) and Storakers (v0 = 5 m/s, m = 0.2, COR from the energy
// returned by eq. 88), for dt / dt_cr = 0.2 ... 5e-4. Prints the table, writes
// it as CSV and checks each error is below 1e-3 at the smallest step and at
// least 10x below its largest value in the sweep.
#include <demfe/core/csv_writer.h>
#include <demfe/core/output_directory.h>

#include "../test_tools.h"

#include <algorithm>

using namespace demfe;

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &prm, const std::string &out, testing::Checker &check)
    {
      core::create_output_directory (out);
      core::CsvWriter table (
        out + "/law_time_step_sweeps.csv",
        {"case", "dt_over_critical", "time_step", "error", "wall_time"});
      const double R = 0.01, E = 200e9, nu = 0.3,
                   m      = 8000. * 4. / 3. * M_PI * R * R * R;
      const double m_star = m / 2., r_star = R / 2.,
                   e_star = E / (2. * (1. - nu * nu));

      // Hertz, v = 20 m/s relative.
      const double h_max = std::pow (
        15. * m_star * 400. / (16. * e_star * std::sqrt (r_star)), 0.4);
      const double t_hertz = 2. * h_max / 20. * 0.4 * std::tgamma (0.4) *
                             std::tgamma (0.5) / std::tgamma (0.9);
      // Walton-Braun, v0 = 10 m/s, S = 1e5, k_L = 1.2566e8 (eq. 81).
      const double k_l  = 0.5 * 0.04 * M_PI * E * R;
      const double w_0  = std::sqrt (2. * k_l / m);
      const double e_wb = std::sqrt (w_0 / (1e5 * 20. + w_0));
      // Thornton, v0 = 0.5 m/s, sigma_y = 1.61 x 200 MPa (closed form).
      const double sigma_y = 1.61 * 200e6;
      const double f_y     = std::pow (M_PI, 3) * r_star * r_star *
                         std::pow (sigma_y, 3) / (6. * e_star * e_star);
      const double h_y =
        M_PI * M_PI * r_star * sigma_y * sigma_y / (4. * e_star * e_star);
      const double x = std::sqrt (4. * f_y * h_y / (5. * m_star)) / 1.;
      const double e_th =
        std::sqrt (6. * std::sqrt (3.) / 5.) * std::sqrt (1. - x * x / 6.) *
        std::pow (x / (x + 2. * std::sqrt (1.2 - 0.2 * x * x)), 0.25);

      // Storakers, v0 = 5 m/s, m = 0.2, sigma_0 from the chapter's rule:
      // the loading work of eq. 84 is m* v^2 / 2, eq. 88 returns
      // (2/5) F_max^(5/3) K^(-2/3).
      const double m_h = 0.2, p_h = 1. + m_h / 2.;
      const double c_h =
        std::pow (2., 1. - m_h / 2.) * std::pow (3., 1. - m_h) * M_PI *
        std::pow (1.43 * std::exp (-0.97 * m_h), p_h) * 200e6 *
        std::pow (E / 200e6, m_h) * std::pow (r_star, 1. - m_h / 2.);
      const double e_kin_st = 0.5 * m_star * 100.;
      const double f_st =
        c_h * std::pow ((p_h + 1.) * e_kin_st / c_h, p_h / (p_h + 1.));
      const double k_hz = 4. / 3. * e_star * std::sqrt (r_star);
      const double e_st = std::sqrt (0.4 * std::pow (f_st, 5. / 3.) *
                                     std::pow (k_hz, -2. / 3.) / e_kin_st);

      struct Case
      {
        std::string        name;
        std::string        prm;
        testing::Overrides overrides;
        std::string        quantity;
        double             reference;
      };
      const std::vector<Case> cases = {
        {"Hertz COR 1: duration",
         "collision_hertz.prm",
         {{"Contact law/Coefficient of restitution", "1"}},
         "contact_duration",
         t_hertz},
        {"Tsuji COR 0.5: COR",
         "collision_hertz.prm",
         {{"Contact law/Coefficient of restitution", "0.5"},
          {"Time/End time", "1e-3"}},
         "coefficient_of_restitution",
         0.5},
        {"Walton-Braun v0 10: COR",
         "collision_walton_braun.prm",
         {},
         "coefficient_of_restitution",
         e_wb},
        {"Thornton v0 0.5: COR",
         "collision_thornton.prm",
         {},
         "coefficient_of_restitution",
         e_th},
        {"Storakers v0 5: COR",
         "collision_storakers.prm",
         {},
         "coefficient_of_restitution",
         e_st}};

      std::cout << "case                       dt/dt_cr     dt [s]       rel. "
                   "error  wall time [s]\n";
      for (unsigned int c = 0; c < cases.size (); ++c)
      {
        std::vector<double> errors;
        for (const double r : {0.2, 0.05, 0.01, 0.002, 5e-4})
        {
          testing::Overrides o = cases[c].overrides;
          o.emplace_back ("Time/Safety factor", core::format_number (r));
          o.emplace_back ("Output/History interval", "100000000");
          const nlohmann::json s = testing::run_scene_timed<3> (
            prm + "/" + cases[c].prm, out + "/run", o);
          const double error =
            s["contacts"]["c0_1"][cases[c].quantity].get<double> () /
              cases[c].reference -
            1.;
          errors.push_back (std::abs (error));
          table.write_row ({static_cast<double> (c),
                            r,
                            s["time_step"].get<double> (),
                            error,
                            s["stepping_wall_time"].get<double> ()});
          std::cout << std::setw (26) << std::left << cases[c].name
                    << std::right << ' ' << std::setw (9) << r << ' '
                    << std::setw (12) << s["time_step"].get<double> () << ' '
                    << std::setw (13) << error << ' ' << std::setw (12)
                    << s["stepping_wall_time"].get<double> () << std::endl;
        }
        check.at_most (
          cases[c].name + ": |error| at dt = 5e-4 dt_cr", errors.back (), 1e-3);
        check.at_most (cases[c].name +
                         ": |error| at the smallest step 10x below the largest",
                       10. * errors.back (),
                       *std::max_element (errors.begin (), errors.end ()));
      }
    });
}
