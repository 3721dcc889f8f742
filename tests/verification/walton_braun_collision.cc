// Chapter section 4.3: Walton-Braun collisions of two equal balls
// (R = 10 mm, rho = 8000 kg/m^3), Table 1: k_U = k_L + S F_max (eq. 79) with
// k_L = 1.2566e8 N/m and S = 1e5 1/N, v0 = 5, 10, 15, 20 m/s. The COR by
// eq. 63 must match eq. 81, e = sqrt(omega_0 / (S v_r0 + omega_0)),
// omega_0 = sqrt(2 k_L / m) (eq. 82), and Table 1's eq. 63 column, to 4
// significant digits. The printed "S = 101/m" (read as 10) would give a COR
// near 0.999, not Table 1. A constant k_U gives e = sqrt(k_L / k_U) (eq. 78)
// at every speed.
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
      const std::string scene   = prm + "/collision_walton_braun.prm";
      const double      m       = 8000. * 4. / 3. * M_PI * 1e-6;
      const double      k_l     = 0.5 * 0.04 * M_PI * 200e9 * 0.01;
      const double      omega_0 = std::sqrt (2. * k_l / m); // eq. 82
      const auto        run     = [&] (const double              v0,
                            const testing::Overrides &extra,
                            const std::string        &name)
      {
        testing::Overrides o = {{"Particles/Particle 0/Velocity",
                                 core::format_number (v0) + ", 0, 0"},
                                {"Particles/Particle 1/Velocity",
                                 core::format_number (-v0) + ", 0, 0"},
                                {"Time/Safety factor", "1e-3"},
                                {"Time/End time", "5e-4"}};
        o.insert (o.end (), extra.begin (), extra.end ());
        return testing::run_scene<3> (
                 scene,
                 out + "/" + name,
                 o)["contacts"]["c0_1"]["coefficient_of_restitution"]
          .get<double> ();
      };

      const std::vector<std::pair<double, double>> table_1 = {
        {5., 0.28230}, {10., 0.20373}, {15., 0.16750}, {20., 0.14557}};
      for (const auto &[v0, e_table] : table_1)
      {
        const std::string v = core::format_number (v0);
        const double      e = run (v0, {}, "table_1_v0_" + v);
        const double e_81   = std::sqrt (omega_0 / (1e5 * 2. * v0 + omega_0));
        check.absolute (
          "v0 = " + v + ": COR (eq. 63) against eq. 81", e, e_81, 5e-5);
        check.absolute (
          "v0 = " + v + ": COR against Table 1", e, e_table, 5e-5);
      }
      const double e_misprint =
        run (10., {{"Contact law/Walton-Braun S", "10"}}, "misprint_s_10");
      check.is_true ("S = 10 gives COR " + core::format_number (e_misprint) +
                       " > 0.99, not Table 1's 0.20373",
                     e_misprint > 0.99);
      for (const double v0 : {1., 20.})
        check.relative (
          "constant k_U = 4 k_L, v0 = " + core::format_number (v0) +
            ": COR sqrt(k_L / k_U) = 0.5 (eq. 78)",
          run (v0,
               {{"Contact law/Walton-Braun unloading", "constant"},
                {"Contact law/Walton-Braun unloading stiffness",
                 core::format_number (4. * k_l)}},
               "constant_v0_" + core::format_number (v0)),
          0.5,
          1e-4);
    });
}
