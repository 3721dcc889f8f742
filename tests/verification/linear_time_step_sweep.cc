// Error against run time for the linear Kelvin-Voigt collision (section
// 4.1): COR (eq. 63) and contact duration errors for time steps from 0.5 to
// 1e-4 of the critical step, for COR = 0.1, 0.5, 0.8 and 1. Prints the table,
// writes it as CSV (for scripts/plot_time_step_sweep.py and doc/) and checks
// that both errors fall below 1e-3 at the smallest steps and shrink by at
// least a factor 50 over the sweep (the damped law converges at first order:
// the dashpot sees the half-step velocity and jumps at first and last touch).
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
      const std::string scene = prm + "/collision_linear.prm";
      core::create_output_directory (out);
      core::CsvWriter table (out + "/time_step_sweep.csv",
                             {"cor",
                              "dt_over_critical",
                              "time_step",
                              "cor_error",
                              "duration_error",
                              "wall_time"});

      const double m_star              = 8000. * 4. / 3. * M_PI * 1e-6 / 2.,
                   k_n                 = 0.5 * 0.04 * M_PI * 200e9 * 0.01;
      const std::vector<double> ratios = {
        0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 5e-4, 2e-4, 1e-4};
      std::cout << "   COR  dt/dt_cr      dt [s]   COR error  duration error  "
                   "wall time [s]\n";
      for (const double e : {0.1, 0.5, 0.8, 1.})
      {
        const double log_e = std::log (e);
        const double zeta  = -log_e / std::sqrt (M_PI * M_PI + log_e * log_e);
        const double t_c =
          M_PI / (std::sqrt (k_n / m_star) * std::sqrt (1. - zeta * zeta));
        std::vector<double> cor_errors, duration_errors;
        for (const double r : ratios)
        {
          const std::string    cor = core::format_number (e);
          const nlohmann::json s   = testing::run_scene_timed<3> (
            scene,
            out + "/run",
            {{"Contact law/Coefficient of restitution", cor},
               {"Time/Safety factor", core::format_number (r)},
               {"Output/History interval", "100000000"}});
          const nlohmann::json &c = s["contacts"]["c0_1"];
          const double          cor_error =
            c["coefficient_of_restitution"].get<double> () / e - 1.;
          const double duration_error =
            c["contact_duration"].get<double> () / t_c - 1.;
          cor_errors.push_back (std::abs (cor_error));
          duration_errors.push_back (std::abs (duration_error));
          table.write_row ({e,
                            r,
                            s["time_step"].get<double> (),
                            cor_error,
                            duration_error,
                            s["stepping_wall_time"].get<double> ()});
          std::cout << std::setprecision (4) << std::setw (6) << e << ' '
                    << std::setw (9) << r << ' ' << std::setw (11)
                    << s["time_step"].get<double> () << ' ' << std::setw (11)
                    << cor_error << ' ' << std::setw (15) << duration_error
                    << ' ' << std::setw (14)
                    << s["stepping_wall_time"].get<double> () << std::endl;
        }
        const std::string name = "COR " + core::format_number (e) + ": ";
        check.at_most (
          name + "|COR error| at dt = 1e-4 dt_cr", cor_errors.back (), 1e-3);
        check.at_most (name + "|duration error| at dt = 1e-4 dt_cr",
                       duration_errors.back (),
                       1e-3);
        check.at_most (
          name +
            "|COR error| at the smallest step is 50x below the sweep's largest",
          cor_errors.back () * 50.,
          *std::max_element (cor_errors.begin (), cor_errors.end ()));
        check.at_most (
          name + "|duration error| at the smallest step is 50x below the "
                 "sweep's largest",
          duration_errors.back () * 50.,
          *std::max_element (duration_errors.begin (), duration_errors.end ()));
      }
    });
}
