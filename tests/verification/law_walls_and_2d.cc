// Every normal law against a plane wall (3D and 2D) and between two
// cylinders (2D), through the same engine as the pair tests, against the
// analytic results with the wall's effective quantities: R* = R, m* = m and
// a wall that adds no compliance to the linear spring (eqs. 52-57), or the
// pair's R* = R/2, m* = m/2. The 2D cylinders are 4R/3 long, so that each
// is as heavy as the 3D ball and the same formulas apply.
//  - linear + dashpot (eqs. 38-39, 62): COR e = 0.5 and duration pi/omega_d
//  - Hertz (eq. 64): max overlap (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) and
//    duration 2 h_max/v int_0^1 (1 - x^(5/2))^(-1/2) dx
//  - Hertz + Tsuji (eqs. 67-69): COR 0.5
//  - Walton-Braun (eqs. 79, 81): COR sqrt(k_L / (k_L + S v sqrt(m* k_L)))
//  - Thornton (eqs. 94-98): Thornton's closed-form COR
#include "../test_tools.h"

using namespace demfe;

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &, const std::string &out, testing::Checker &check)
    {
      const std::string scenes = std::string (DEMFE_TEST_SCENES);
      const double      R = 0.01, E = 200e9, nu = 0.3, alpha = 0.04;
      const double      m      = 8000. * 4. / 3. * M_PI * R * R * R;
      const double      e_star = E / (2. * (1. - nu * nu));
      struct Geometry
      {
        std::string name;
        std::string prm;
        int         dim;
        std::string contact;
        double      r_star, m_star, v, k_linear;
      };
      const std::vector<Geometry> geometries = {
        {"3D wall", "wall_3d", 3, "c0_w0", R, m, 10., alpha * M_PI * E * R},
        {"2D wall", "wall_2d", 2, "c0_w0", R, m, 10., alpha * M_PI * E * R},
        {"2D pair",
         "pair_2d",
         2,
         "c0_1",
         R / 2.,
         m / 2.,
         20.,
         alpha * M_PI * E * R / 2.}};

      for (const Geometry &g : geometries)
      {
        const auto run =
          [&] (const std::string                               &law,
               std::vector<std::pair<std::string, std::string>> overrides)
        {
          const std::string    prm = scenes + "/" + g.prm + ".prm";
          const std::string    dir = out + "/" + g.prm + "_" + law;
          const nlohmann::json s =
            g.dim == 2 ? testing::run_scene<2> (prm, dir, overrides)
                       : testing::run_scene<3> (prm, dir, overrides);
          return s["contacts"][g.contact];
        };
        const std::string at = g.name + ": ";

        // Linear spring and dashpot.
        {
          const nlohmann::json c =
            run ("linear",
                 {{"Contact law/Normal force", "linear"},
                  {"Contact law/Normal damping", "linear"},
                  {"Contact law/Coefficient of restitution", "0.5"},
                  {"Time/Safety factor", "2e-4"}});
          const double zeta =
            -std::log (0.5) /
            std::sqrt (M_PI * M_PI + std::log (0.5) * std::log (0.5));
          const double omega_d =
            std::sqrt (g.k_linear / g.m_star) * std::sqrt (1. - zeta * zeta);
          check.relative (at + "linear k_n (wall adds no compliance)",
                          c["normal_stiffness"].get<double> (),
                          g.k_linear,
                          1e-12);
          check.relative (at + "linear COR",
                          c["coefficient_of_restitution"].get<double> (),
                          0.5,
                          1e-3);
          check.relative (at + "linear duration pi / omega_d",
                          c["contact_duration"].get<double> (),
                          M_PI / omega_d,
                          1e-3);
        }

        // Hertz, elastic.
        {
          const nlohmann::json c =
            run ("hertz",
                 {{"Contact law/Normal force", "hertz"},
                  {"Contact law/Normal damping", "none"}});
          const double h_max = std::pow (
            15. * g.m_star * g.v * g.v / (16. * e_star * std::sqrt (g.r_star)),
            0.4);
          const double integral =
            0.4 * std::tgamma (0.4) * std::tgamma (0.5) / std::tgamma (0.9);
          check.relative (at + "Hertz max overlap",
                          c["max_overlap"].get<double> (),
                          h_max,
                          1e-4);
          check.relative (at + "Hertz duration",
                          c["contact_duration"].get<double> (),
                          2. * h_max / g.v * integral,
                          1e-3);
          check.relative (at + "Hertz COR 1",
                          c["coefficient_of_restitution"].get<double> (),
                          1.,
                          1e-4);
        }

        // Hertz with Tsuji's dashpot.
        {
          const nlohmann::json c =
            run ("tsuji",
                 {{"Contact law/Normal force", "hertz"},
                  {"Contact law/Normal damping", "hunt_crossley"},
                  {"Contact law/Damping input", "restitution"},
                  {"Contact law/Coefficient of restitution", "0.5"}});
          check.relative (at + "Hertz-Tsuji COR",
                          c["coefficient_of_restitution"].get<double> (),
                          0.5,
                          1e-3);
        }

        // Walton-Braun, k_U = k_L + S F_max.
        {
          const nlohmann::json c =
            run ("walton_braun",
                 {{"Contact law/Normal force", "walton_braun"},
                  {"Contact law/Normal damping", "none"},
                  {"Contact law/Walton-Braun unloading", "force"},
                  {"Contact law/Walton-Braun S", "1e5"}});
          const double f_max = g.v * std::sqrt (g.m_star * g.k_linear);
          check.relative (at + "Walton-Braun COR (eq. 81)",
                          c["coefficient_of_restitution"].get<double> (),
                          std::sqrt (g.k_linear / (g.k_linear + 1e5 * f_max)),
                          1e-4);
        }

        // Thornton, sigma_y = 1.61 x 200 MPa (eq. 98).
        {
          const nlohmann::json c =
            run ("thornton",
                 {{"Contact law/Normal force", "thornton"},
                  {"Contact law/Normal damping", "none"},
                  {"Contact law/Yield stress", "200e6"},
                  {"Contact law/Yield stress factor", "1.61"},
                  {"Contact law/Contact yield stress", "0"},
                  {"Time/Safety factor", "2e-3"},
                  {"Time/End time", "1.2e-3"}});
          const double sigma_y = 1.61 * 200e6, r = g.r_star;
          const double f_y = std::pow (M_PI, 3) * r * r *
                             std::pow (sigma_y, 3) / (6. * e_star * e_star);
          const double h_y =
            M_PI * M_PI * r * sigma_y * sigma_y / (4. * e_star * e_star);
          const double v_y = std::sqrt (4. * f_y * h_y / (5. * g.m_star));
          const double x   = v_y / g.v;
          check.relative (
            at + "Thornton COR (closed form)",
            c["coefficient_of_restitution"].get<double> (),
            std::sqrt (6. * std::sqrt (3.) / 5.) * std::sqrt (1. - x * x / 6.) *
              std::pow (x / (x + 2. * std::sqrt (1.2 - 0.2 * x * x)), 0.25),
            1e-3);
        }

        // Storakers (eqs. 83-88, m = 0.2, sigma_0 from the chapter's rule),
        // pressed into the wall to h = 0.1 mm and back: the largest force
        // is eq. 84, and the driver's work splits into the plastic work
        // int F dh - (2/5) F_max (h_max - h0) and nothing stored at the end.
        if (g.contact == "c0_w0")
        {
          const double m_h = 0.2, sigma_0 = 200e6 * std::pow (E / 200e6, m_h);
          const std::string position = g.dim == 2 ? "-0.01, 0" : "-0.01, 0, 0";
          const std::string motion =
            "if(t < 1e-3, 0.1 * t, 0.1 * (2e-3 - t)); 0" +
            std::string (g.dim == 2 ? "" : "; 0");
          const nlohmann::json c = run (
            "storakers",
            {{"Contact law/Normal force", "storakers"},
             {"Contact law/Normal damping", "none"},
             {"Contact law/Yield stress", "200e6"},
             {"Contact law/Hardening exponent", "0.2"},
             {"Contact law/Hollomon constant", "0"},
             {"Particles/Particle 0/Position", position},
             {"Particles/Particle 0/Velocity", g.dim == 2 ? "0, 0" : "0, 0, 0"},
             {"Particles/Particle 0/Motion", "displacement"},
             {"Particles/Particle 0/Prescribed motion", motion},
             {"Time/Safety factor", "0.1"},
             {"Time/End time", "2e-3"}});
          const double c2 = 1.43 * std::exp (-0.97 * m_h); // eq. 85
          const double C  = std::pow (2., 1. - m_h / 2.) *
                           std::pow (3., 1. - m_h) * M_PI *
                           std::pow (c2, 1. + m_h / 2.) * sigma_0 *
                           std::pow (g.r_star, 1. - m_h / 2.);
          const double h_max = c["max_overlap"].get<double> ();
          const double f_max = C * std::pow (h_max, 1. + m_h / 2.);
          const double K     = 4. / 3. * e_star * std::sqrt (g.r_star);
          const double h_0   = h_max - std::pow (f_max / K, 2. / 3.);
          check.relative (at + "Storakers largest force (eq. 84)",
                          c["max_compressive_force"].get<double> (),
                          f_max,
                          1e-6);
          const nlohmann::json s = nlohmann::json::parse (
            std::ifstream (out + "/" + g.prm + "_storakers/summary.json"));
          const double plastic =
            C * std::pow (h_max, 2. + m_h / 2.) / (2. + m_h / 2.) -
            0.4 * f_max * (h_max - h_0);
          check.relative (at + "Storakers plastic work",
                          s["energy"]["dissipated_plastic"].get<double> (),
                          plastic,
                          1e-3);
          check.relative (at + "Storakers driver work = plastic work",
                          s["energy"]["work_external"].get<double> (),
                          plastic,
                          1e-3);
        }
      }
    });
}
