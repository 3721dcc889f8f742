// Chapter section 4.5: Thornton's elastic-perfectly plastic law.
//  - Single contact with prescribed overlaps: at h_y the force is F_y of
//    eqs. 94-95 (evaluated here from E*, R*, sigma_y), beyond it the force
//    follows eq. 100, and unloading reaches zero force at h0 of eq. 104.
//  - Collisions of two equal balls (R = 10 mm, rho = 8000 kg/m^3,
//    E = 200 GPa, nu = 0.3) at v0 = 0.005 ... 1.5 m/s: the COR (eq. 63)
//    reproduces Table 2 to 3 significant digits with sigma_y = A_Y sigma_Y =
//    1.61 x 200 MPa (eq. 98), and Thornton's (1997) closed-form COR to 1e-3.
#include <demfe/dem/laws/thornton.h>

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
      const double R = 0.01, E = 200e9, nu = 0.3, sigma_y = 1.61 * 200e6;
      const double e_star = E / (2. * (1. - nu * nu)), r_star = R / 2.;
      const double m_star = 0.5 * 8000. * 4. / 3. * M_PI * R * R * R;
      // eqs. 94-95
      const double f_y = std::pow (M_PI, 3) * r_star * r_star *
                         std::pow (sigma_y, 3) / (6. * e_star * e_star);
      const double h_y =
        M_PI * M_PI * r_star * sigma_y * sigma_y / (4. * e_star * e_star);

      // Single contact.
      dem::ContactLawInput input;
      input.yield_stress = 200e6;
      const dem::Material                         steel{8000., E, nu, 0.04};
      const dem::laws::ThorntonSpring::Parameters p =
        dem::laws::ThorntonSpring::make (steel, steel, input);
      dem::laws::ThorntonSpring::History<3> history;
      dem::ContactKinematics<3>             k{};
      k.effective_radius = r_star;
      const auto force   = [&] (const double h)
      {
        k.overlap = h;
        k.gap     = -h;
        return -dem::laws::ThorntonSpring::evaluate (k, p, history).force;
      };
      check.relative ("F at h_y = F_y (eqs. 94-95)", force (h_y), f_y, 1e-12);
      const double h_max = 100. * h_y;
      const double f_max = force (h_max);
      check.relative ("plastic loading F_y + pi sigma_y R* (h - h_y) (eq. 100)",
                      f_max,
                      f_y + M_PI * sigma_y * r_star * (h_max - h_y),
                      1e-12);
      const double f_e =
        4. / 3. * e_star * std::sqrt (r_star) * std::pow (h_max, 1.5);
      const double r_p = r_star * f_e / f_max;
      const double h_0 =
        h_max -
        std::pow (3. * f_max / (4. * e_star * std::sqrt (r_p)), 2. / 3.);
      check.relative ("unloading just below h_max (eq. 103)",
                      force (h_max * (1. - 1e-9)),
                      f_max,
                      1e-6);
      check.absolute ("no force at the residual overlap h0 (eq. 104) [N]",
                      force (h_0 * (1. + 1e-12)),
                      0.,
                      1e-9 * f_max);
      check.is_true ("no force below h0", force (0.5 * h_0) == 0.);

      // Collisions, Table 2.
      const std::vector<std::pair<double, double>> table_2 = {{0.005, 0.7060},
                                                              {0.010, 0.5987},
                                                              {0.015, 0.5424},
                                                              {0.5, 0.2269},
                                                              {1.0, 0.1908},
                                                              {1.5, 0.1724}};
      const double                                 v_y     = std::sqrt (
        4. * f_y * h_y / (5. * m_star)); // 1/2 m* v_y^2 = 2/5 F_y h_y
      for (const auto &[v0, e_table] : table_2)
      {
        const std::string    v = core::format_number (v0);
        const nlohmann::json s = testing::run_scene<3> (
          prm + "/collision_thornton.prm",
          out + "/v0_" + v,
          {{"Particles/Particle 0/Velocity", v + ", 0, 0"},
           {"Particles/Particle 1/Velocity", "-" + v + ", 0, 0"},
           {"Time/End time", core::format_number (2e-5 / v0 + 1e-3)},
           {"Time/Safety factor", "2e-3"}});
        const double e =
          s["contacts"]["c0_1"]["coefficient_of_restitution"].get<double> ();
        const double digit =
          0.5 * std::pow (10., std::floor (std::log10 (e_table)) - 2);
        check.absolute (
          "v0 = " + v + ": COR against Table 2 (3 digits)", e, e_table, digit);
        const double x = v_y / (2. * v0);
        const double closed =
          std::sqrt (6. * std::sqrt (3.) / 5.) * std::sqrt (1. - x * x / 6.) *
          std::pow (x / (x + 2. * std::sqrt (1.2 - 0.2 * x * x)), 0.25);
        check.relative ("v0 = " + v + ": COR against Thornton's closed form",
                        e,
                        closed,
                        1e-3);
      }

      // The text's reading, sigma_y = 200 MPa as the contact yield stress,
      // gives 0.1685 at v0 = 0.5 m/s instead of Table 2's 0.2269.
      const double e_200 =
        testing::run_scene<3> (
          prm + "/collision_thornton.prm",
          out + "/contact_yield_200MPa",
          {{"Contact law/Contact yield stress", "200e6"},
           {"Time/Safety factor",
            "2e-3"}})["contacts"]["c0_1"]["coefficient_of_restitution"]
          .get<double> ();
      check.absolute (
        "sigma_y = 200 MPa, v0 = 0.5: COR 0.1685 (not Table 2's 0.2269)",
        e_200,
        0.1685,
        5e-4);
    });
}
