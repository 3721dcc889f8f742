// A sphere (3D) or cylinder (2D) launched along a plane without spin under
// gravity: regularized Coulomb friction (eqs. 40-43) slows it down and spins
// it up until it rolls without slipping. Rigid-body theory: the slip ends at
// t = 2 v0 / (7 mu g) with v = 5 v0 / 7 for a sphere (J = 2/5 m R^2) and at
// t = v0 / (3 mu g) with v = 2 v0 / 3 for a cylinder (J = 1/2 m R^2). The
// tangential force never exceeds mu |F_n|. Checked for the linear law with
// regularized Coulomb friction and for Hertz-Mindlin.
#include "../test_tools.h"

using namespace demfe;

namespace
{
  template <int dim>
  void
  check_sliding (testing::Checker         &check,
                 const std::string        &prm,
                 const std::string        &out,
                 const std::string        &law,
                 const testing::Overrides &overrides = {})
  {
    const double v0 = 1., mu = 0.3, g = 9.81, R = 0.01;
    const double j = dim == 3 ? 0.4 : 0.5; // J / (m R^2)
    // m dv/dt = -mu m g, J domega/dt = mu m g R; rolling when v = omega R.
    const double t_roll = v0 / (mu * g * (1. + 1. / j));
    const double v_roll = v0 - mu * g * t_roll;

    const nlohmann::json  s   = testing::run_scene<dim> (prm, out, overrides);
    const nlohmann::json &c   = s["contacts"]["c0_w0"];
    const std::string     tag = std::to_string (dim) + "D " + law + ": ";
    check.relative (tag + "time at which slipping ends",
                    c["slip_end_time"].get<double> (),
                    t_roll,
                    1e-3);
    check.relative (tag + "rolling velocity",
                    s["particles"]["0"]["velocity"][0].get<double> (),
                    v_roll,
                    1e-3);
    const double omega =
      s["particles"]["0"]["angular_velocity"][dim == 3 ? 1 : 0].get<double> ();
    check.relative (tag + "rolling without slipping: |omega| R = v",
                    std::abs (omega) * R,
                    v_roll,
                    1e-3);
    check.at_most (tag + "max |F_t| / |F_n| over the run <= mu (to round-off)",
                   c["max_tangential_to_normal_force_ratio"].get<double> (),
                   mu * (1. + 1e-12));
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
      check_sliding<3> (check,
                        prm + "/sliding_sphere_linear.prm",
                        out + "/sliding_sphere",
                        "linear-Coulomb");
      check_sliding<2> (check,
                        prm + "/sliding_disc_linear_2d.prm",
                        out + "/sliding_disc",
                        "linear-Coulomb");
      // Hertz-Mindlin (section 4.2): the same rigid-body result holds for any
      // tangential law with the Coulomb limit (eq. 74).
      for (const std::string two_thirds : {"false", "true"})
        check_sliding<3> (
          check,
          prm + "/sliding_sphere_linear.prm",
          out + "/sliding_sphere_hertz_mindlin_" + two_thirds,
          "Hertz-Mindlin (2/3 factor " + two_thirds + ")",
          {{"Contact law/Normal force", "hertz"},
           {"Contact law/Normal damping", "hunt_crossley"},
           {"Contact law/Tangential force", "mindlin"},
           {"Contact law/Mindlin two-thirds factor", two_thirds}});
    });
}
