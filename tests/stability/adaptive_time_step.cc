// Adaptive time step (issue 8): the Hertz collision of
// tests/stability/contact_stiffens.prm, whose step is estimated for a far
// slower impact, runs to the end when the monitor may shrink the step. The
// variable-step central difference (u'^{n+1/2} = u'^{n-1/2} + (dt_old +
// dt_new)/2 F^n/m) must keep the elastic collision's COR 1, the Hertz
// largest overlap and the energy balance.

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
      const nlohmann::json &c = s["contacts"]["c0_1"];
      check.relative ("COR of the elastic collision",
                      c["coefficient_of_restitution"].get<double> (),
                      1.,
                      1e-3);
      // Hertz: h_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), v = 20 m/s.
      const double R = 0.01, m_star = 8000. * 4. / 3. * M_PI * R * R * R / 2.;
      const double e_star = 200e9 / (2. * (1. - 0.3 * 0.3));
      const double h_max  = std::pow (
        15. * m_star * 400. / (16. * e_star * std::sqrt (R / 2.)), 0.4);
      check.relative ("largest overlap against Hertz",
                      c["max_overlap"].get<double> (),
                      h_max,
                      1e-2);
      check.at_most (
        "relative energy balance error",
        s["energy"]["relative_energy_balance_error"].get<double> (),
        1e-3);
    });
}
