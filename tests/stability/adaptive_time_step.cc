// Adaptive time step (issue 8): the Hertz contact of
// tests/stability/contact_stiffens.prm, pressed far beyond the overlap its
// step was estimated for, runs to the end when the monitor may shrink the
// step. The variable-step central difference (u'^{n+1/2} = u'^{n-1/2} +
// (dt_old + dt_new)/2 F^n/m) must keep the Hertz static overlap and the
// energy balance.

#include "test_tools.h"

#include <cmath>

using namespace demfe;

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &, const std::string &out, testing::Checker &check)
    {
      const nlohmann::json s = testing::run_scene<3> (
        DEMFE_TEST_SCENES "/contact_stiffens_adaptive.prm", out);
      const nlohmann::json &monitor = s["stability_monitor"];
      check.is_true ("run completed", s["status"] == "completed");
      check.is_true ("the step was shrunk at least once",
                     monitor["time_step_reductions"].get<unsigned int> () >= 1);
      check.at_most (
        "final step / smallest contact critical step",
        s["final_time_step"].get<double> () /
          monitor["smallest_contact_critical_time_step"].get<double> (),
        0.5 + 1e-12);
      // Hertz under the final 400 kN: h = (F / K)^(2/3), K = 4/3 E* sqrt(R*).
      const double e_star = 200e9 / (2. * (1. - 0.3 * 0.3));
      const double K      = 4. / 3. * e_star * std::sqrt (0.005);
      check.relative ("static overlap under 400 kN against Hertz",
                      -s["contacts"]["c0_1"]["final_gap"].get<double> (),
                      std::pow (4e5 / K, 2. / 3.),
                      1e-3);
      check.at_most (
        "relative energy balance error",
        s["energy"]["relative_energy_balance_error"].get<double> (),
        1e-3);
    });
}
