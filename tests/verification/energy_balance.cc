// Energy accounting per contact (contacts-law issue): in each two-body test
// kinetic + stored + dissipated = initial energy + external work, and each
// mechanism dissipates what the analytic solution says.
//  - Balance: powers at the integer steps, trapezoidal rule. For a contact
//    that starts and ends force-free the balance closes to round-off, and
//    during it the imbalance is -sum_i dt^2 / (8 m_i) |F_i|^2 (the
//    telescoping remainder of the trapezoidal rule against u'^n).
//  - Linear and Hertz-Tsuji collisions with COR e: damping dissipates
//    (1 - e^2) E_kin^0; the elastic springs dissipate nothing.
//  - Walton-Braun (eq. 81) and Thornton (closed form): plastic work
//    (1 - e^2) E_kin^0, no damping.
//  - Sphere launched without spin on a plane: friction dissipates
//    (2/7) (m v0^2 / 2) before it rolls (v = 5 v0 / 7); the return mapping's
//    own slip work agrees.
//  - Bond pulled apart: its breakage releases R_n^2 / (2 k_n).
#include "../test_tools.h"

using namespace demfe;

namespace
{
  double
  energy (const nlohmann::json &s, const std::string &key)
  {
    return s["energy"][key].get<double> ();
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
      const double R = 0.01, rho = 8000., m = rho * 4. / 3. * M_PI * R * R * R;
      const double e_kin = 2. * 0.5 * m * 10. * 10.; // two balls at 10 m/s

      // Linear, COR = 1: balance to round-off, imbalance during contact.
      {
        const std::string    dir = out + "/linear_cor_1";
        const nlohmann::json s   = testing::run_scene<3> (
          prm + "/collision_linear_cor_1.prm",
          dir,
          {{"Time/Safety factor", "1e-3"}, {"Output/Probe particles", "0, 1"}});
        check.relative ("linear COR 1: initial kinetic energy [J]",
                        energy (s, "energy_kinetic_initial"),
                        e_kin,
                        1e-12);
        check.absolute ("linear COR 1: balance after the collision [J]",
                        energy (s, "energy_balance_error"),
                        0.,
                        1e-12 * e_kin);
        check.absolute ("linear COR 1: spring dissipates nothing [J]",
                        energy (s, "dissipated_plastic"),
                        0.,
                        1e-5 * e_kin);
        check.absolute ("linear COR 1: final kinetic energy [J]",
                        energy (s, "energy_kinetic"),
                        e_kin,
                        1e-5 * e_kin);
        const double dt      = s["time_step"].get<double> ();
        const auto   h       = testing::read_history (dir + "/history.csv");
        double       largest = 0., worst = 0.;
        for (unsigned int r = 0; r < h.at ("time").size (); ++r)
        {
          const double f2 = h.at ("p0_fx")[r] * h.at ("p0_fx")[r] +
                            h.at ("p1_fx")[r] * h.at ("p1_fx")[r];
          const double remainder = -dt * dt / (8. * m) * f2;
          largest                = std::max (largest, std::abs (remainder));
          worst                  = std::max (
            worst, std::abs (h.at ("energy_balance_error")[r] - remainder));
        }
        check.is_true ("linear COR 1: the contact loads the balance",
                       largest > 1e-9 * e_kin);
        check.absolute ("linear COR 1: imbalance during contact against "
                        "-sum dt^2 |F|^2 / (8 m), relative to its largest",
                        worst / largest,
                        0.,
                        1e-6);
      }

      // Damped collisions: the dashpot dissipates (1 - e^2) E_kin^0.
      for (const std::string law : {"linear", "hertz"})
      {
        const nlohmann::json s =
          testing::run_scene<3> (prm + "/collision_" + law + "_cor_0.5.prm",
                                 out + "/" + law + "_cor_0.5",
                                 {{"Time/Safety factor", "1e-3"}});
        check.relative (law + " COR 0.5: damping dissipation [J]",
                        energy (s, "dissipated_damping"),
                        0.75 * e_kin,
                        1e-3);
        check.absolute (law + " COR 0.5: spring dissipates nothing [J]",
                        energy (s, "dissipated_plastic"),
                        0.,
                        1e-5 * e_kin);
        check.absolute (law + " COR 0.5: balance [J]",
                        energy (s, "energy_balance_error"),
                        0.,
                        1e-12 * e_kin);
      }

      // Walton-Braun at 10 m/s: eq. 81 with F_max = v_rel sqrt(m* k_L).
      {
        const nlohmann::json s =
          testing::run_scene<3> (prm + "/collision_walton_braun.prm",
                                 out + "/walton_braun",
                                 {{"Time/Safety factor", "1e-3"}});
        const double k_l =
          s["contacts"]["c0_1"]["normal_stiffness"].get<double> ();
        const double k_l_loading = 0.04 * M_PI * 200e9 * R / 2.; // eq. 57
        const double f_max       = 20. * std::sqrt (0.5 * m * k_l_loading);
        const double e = std::sqrt (k_l_loading / (k_l_loading + 1e5 * f_max));
        check.is_true ("Walton-Braun: unloading stiffer than loading",
                       k_l > k_l_loading);
        check.relative ("Walton-Braun: plastic dissipation (1 - e^2) E [J]",
                        energy (s, "dissipated_plastic"),
                        (1. - e * e) * e_kin,
                        1e-4);
        check.absolute ("Walton-Braun: balance [J]",
                        energy (s, "energy_balance_error"),
                        0.,
                        1e-12 * e_kin);
      }

      // Thornton at 0.5 m/s against the closed-form COR (eqs. 94-98).
      {
        const nlohmann::json s =
          testing::run_scene<3> (prm + "/collision_thornton.prm",
                                 out + "/thornton",
                                 {{"Time/Safety factor", "2e-3"}});
        const double E = 200e9, nu = 0.3, sigma_y = 1.61 * 200e6, v0 = 0.5;
        const double e_star = E / (2. * (1. - nu * nu)), r_star = R / 2.;
        const double f_y = std::pow (M_PI, 3) * r_star * r_star *
                           std::pow (sigma_y, 3) / (6. * e_star * e_star);
        const double h_y =
          M_PI * M_PI * r_star * sigma_y * sigma_y / (4. * e_star * e_star);
        const double v_y = std::sqrt (4. * f_y * h_y / (5. * 0.5 * m));
        const double x   = v_y / (2. * v0);
        const double e =
          std::sqrt (6. * std::sqrt (3.) / 5.) * std::sqrt (1. - x * x / 6.) *
          std::pow (x / (x + 2. * std::sqrt (1.2 - 0.2 * x * x)), 0.25);
        const double e0 = m * v0 * v0;
        check.relative ("Thornton: plastic dissipation (1 - e^2) E [J]",
                        energy (s, "dissipated_plastic"),
                        (1. - e * e) * e0,
                        1e-3);
        check.absolute ("Thornton: balance [J]",
                        energy (s, "energy_balance_error"),
                        0.,
                        1e-12 * e0);
      }

      // Sliding to rolling: friction takes 2/7 of m v0^2 / 2.
      {
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/sliding_sphere_linear.prm", out + "/sliding_sphere", {});
        const double loss = 2. / 7. * 0.5 * m;
        check.relative ("sliding sphere: friction dissipation [J]",
                        energy (s, "dissipated_friction"),
                        loss,
                        1e-3);
        check.relative ("sliding sphere: slip work of the return mapping [J]",
                        energy (s, "slip_work_of_return_mapping"),
                        loss,
                        1e-3);
        check.absolute ("sliding sphere: balance [J]",
                        energy (s, "energy_balance_error"),
                        0.,
                        1e-6 * 0.5 * m);
      }

      // Bond pulled apart at 0.01 m/s: breakage releases R_n^2 / (2 k_n).
      {
        const nlohmann::json s =
          testing::run_scene<3> (prm + "/bond_linear.prm", out + "/bond", {});
        const double k_n = 0.04 * M_PI * 200e9 * R / 2.;
        check.relative ("bond: energy released at breakage [J]",
                        energy (s, "dissipated_bond_breakage"),
                        1000. * 1000. / (2. * k_n),
                        2e-3);
        check.relative ("bond: work of the driver = breakage energy [J]",
                        energy (s, "work_external"),
                        energy (s, "dissipated_bond_breakage"),
                        1e-9);
      }
    });
}
