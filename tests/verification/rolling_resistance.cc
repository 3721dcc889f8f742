// Section 5: rolling and twisting resistance on a sphere (3D) or cylinder
// (2D) on a plane under gravity (the scenes of the sliding-friction test).
//  - Rolling without slipping at v0 = 1 m/s with a_s = 1 mm: the rolling
//    moment a_s m g (eq. 119) decelerates it at a = a_s g / (R (1 + J/(m R^2)))
//    (m a = F_t, J dw/dt = -F_t R - a_s m g, v = w R);
//  - 3D, spinning about the normal at 50 rad/s with a_n = 1 mm: the twisting
//    moment a_n mu m g (eq. 116) stops it at the rate a_n mu m g / J.
#include "../test_tools.h"

using namespace demfe;

namespace
{
  const double R = 0.01, g = 9.81, mu = 0.3, a = 1e-3;

  template <int dim>
  void
  check_rolling (testing::Checker  &check,
                 const std::string &prm,
                 const std::string &out)
  {
    const double         j_factor = dim == 3 ? 0.4 : 0.5;
    const double         decel    = a * g / (R * (1. + j_factor));
    const double         t        = 0.5;
    const std::string    omega    = dim == 3 ? "0, 100, 0" : "-100";
    const nlohmann::json s        = testing::run_scene<dim> (
      prm,
      out,
      {{"Particles/Particle 0/Angular velocity", omega},
              {"Contact law/Rolling resistance", "elastic_plastic"},
              {"Contact law/Rolling resistance length", core::format_number (a)},
              {"Time/End time", core::format_number (t)},
              {"Output/History interval", "100000"}});
    const std::string tag = std::to_string (dim) + "D rolling: ";
    check.relative (tag + "v(0.5 s) = v0 - a_s g t / (R (1 + J/(m R^2)))",
                    s["particles"]["0"]["velocity"][0].get<double> (),
                    1. - decel * t,
                    1e-3);
    check.is_true (tag + "no slip (friction force below mu |F_n|)",
                   !s["contacts"]["c0_w0"].contains ("slip_end_time"));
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
      check_rolling<3> (
        check, prm + "/sliding_sphere_linear.prm", out + "/rolling_sphere");
      check_rolling<2> (
        check, prm + "/sliding_disc_linear_2d.prm", out + "/rolling_disc");

      const double         omega0 = 50., t = 0.3;
      const double         rate = a * mu * g / (0.4 * R * R); // a_n mu m g / J
      const nlohmann::json s    = testing::run_scene<3> (
        prm + "/sliding_sphere_linear.prm",
        out + "/spinning_sphere",
        {{"Particles/Particle 0/Velocity", "0, 0, 0"},
            {"Particles/Particle 0/Angular velocity",
             "0, 0, " + core::format_number (omega0)},
            {"Contact law/Rolling resistance", "elastic_plastic"},
            {"Contact law/Twisting resistance length", core::format_number (a)},
            {"Time/End time", core::format_number (t)},
            {"Output/History interval", "100000"}});
      check.relative ("3D twisting: omega(0.3 s) = omega0 - a_n mu m g t / J",
                      s["particles"]["0"]["angular_velocity"][2].get<double> (),
                      omega0 - rate * t,
                      1e-3);
    });
}
