// Chapter section 4.1: two balls pressed together by equal and opposite
// forces (m* = m/2 governs the relative motion).
//  - step load F = 20 kN: period 2 pi sqrt(m*/k_n) = 72.6 us for COR = 1,
//    static overlap F/k_n = 159.1 um reached by the damped cases;
//  - ramp 0 -> 20 kN over 0.5 s, then constant: the contact force tracks the
//    applied force. In the quasi-static ramp the total force lags the applied
//    one by the dashpot force c_n dh/dt = c_n F'/k_n; the sudden start of
//    the ramp adds a free oscillation of amplitude F'/omega. Their sum bounds
//    |F_contact - F_applied| for every COR (bound checked with 10 % margin).
#include <demfe/core/csv_writer.h>

#include "../test_tools.h"

using namespace demfe;

namespace
{
  const double R = 0.01, rho = 8000., E = 200e9, alpha = 0.04, F = 20e3;
  const double mass   = rho * 4. / 3. * M_PI * R * R * R;
  const double m_star = mass / 2.;
  const double k_n    = 0.5 * alpha * M_PI * E * R;

  double
  damping_coefficient (const double e)
  {
    const double log_e = std::log (e);
    const double zeta  = -log_e / std::sqrt (M_PI * M_PI + log_e * log_e);
    return 2. * zeta * std::sqrt (m_star * k_n);
  }

  /// Largest |F_n + F_applied(t)| over the rows of history.csv.
  double
  ramp_tracking_error (const std::string &history_file)
  {
    const auto h     = testing::read_history (history_file);
    double     worst = 0.;
    for (std::size_t r = 0; r < h.at ("time").size (); ++r)
    {
      const double t       = h.at ("time")[r];
      const double applied = t < 0.5 ? 40000. * t : F;
      worst = std::max (worst, std::abs (h.at ("c0_1_fn")[r] + applied));
    }
    return worst;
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
      const double period = 2. * M_PI * std::sqrt (m_star / k_n);
      check.relative (
        "analytic period against the chapter's 72.6 us", period, 72.6e-6, 1e-3);
      check.relative ("analytic static overlap against the chapter's 159.1 um",
                      F / k_n,
                      159.1e-6,
                      1e-3);

      for (const double e : {0.05, 0.5, 0.8, 1.})
      {
        const std::string    cor = core::format_number (e);
        const nlohmann::json s   = testing::run_scene<3> (
          prm + "/step_load_linear.prm",
          out + "/step_load_cor_" + cor,
          {{"Contact law/Coefficient of restitution", cor}});
        const nlohmann::json &c = s["contacts"]["c0_1"];
        if (e == 1.)
          check.relative ("step load COR 1: period of the overlap oscillation",
                          c["overlap_oscillation_period"].get<double> (),
                          period,
                          1e-3);
        else
          check.relative ("step load COR " + cor +
                            ": static overlap F/k_n at t = 3 ms",
                          -c["final_gap"].get<double> (),
                          F / k_n,
                          1e-3);
      }

      const double rate = 40000.; // F' [N/s]
      for (const double e : {0.1, 0.5, 1.})
      {
        const std::string    cor = core::format_number (e);
        const std::string    dir = out + "/ramp_load_cor_" + cor;
        const nlohmann::json s   = testing::run_scene<3> (
          prm + "/ramp_load_linear.prm",
          dir,
          {{"Contact law/Coefficient of restitution", cor},
             {"Output/History interval", "50"}});
        const double bound = 1.1 * (damping_coefficient (e) * rate / k_n +
                                    rate / std::sqrt (k_n / m_star));
        const double worst = ramp_tracking_error (dir + "/history.csv");
        check.at_most (
          "ramp COR " + cor +
            ": max |F_contact - F_applied| [N] (bound c_n F'/k_n + F'/omega)",
          worst,
          bound);
        check.relative ("ramp COR " + cor + ": final overlap F/k_n",
                        -s["contacts"]["c0_1"]["final_gap"].get<double> (),
                        F / k_n,
                        1e-3);
      }
    });
}
