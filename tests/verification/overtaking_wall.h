// A wall of infinite mass moving at u overtakes a particle at rest, elastic
// and frictionless (verification.cylinders: a ring; verification.
// moving_planes: a plane). In the wall's frame an impact on a fixed wall:
// COR 1 up to the central-difference energy error of an oscillator,
// (omega_crit dt)^2 / 4 = f^2 at dt = f dt_crit; the particle then leaves at
// u (1 + e) along the motion, with nothing across it, and the wall has done
// the work 2 m u^2 (within f^2). The point's path is checked by the caller.
#ifndef demfe_tests_overtaking_wall_h
#define demfe_tests_overtaking_wall_h

#include "../test_tools.h"

namespace demfe::testing
{
  /// The checks above on the summary @p s of the run, wall 0 and particle
  /// 0; @p wall and @p particle name them in the checks. Returns the
  /// particle's final speed along @p along.
  inline double
  check_overtaking_wall (Checker              &check,
                         const std::string    &tag,
                         const std::string    &wall,
                         const std::string    &particle,
                         const nlohmann::json &s,
                         const double          u,
                         const double          f,
                         const double          m,
                         const unsigned int    along,
                         const unsigned int    across)
  {
    const double e =
      s["contacts"]["c0_w0"]["coefficient_of_restitution"].get<double> ();
    check.relative (tag + ": COR in the " + wall +
                      "'s frame = 1 within (omega_crit dt)^2 / 4",
                    e,
                    1.,
                    f * f);
    const double v = s["particles"]["0"]["velocity"][along].get<double> ();
    check.relative (tag + ": the " + particle + " leaves at u (1 + e)",
                    v,
                    u * (1. + e),
                    1e-12);
    check.absolute (tag + ": no sideways velocity",
                    s["particles"]["0"]["velocity"][across].get<double> (),
                    0.,
                    0.);
    check.relative (tag + ": work of the " + wall +
                      " = 2 m u^2 within (omega_crit dt)^2 / 4",
                    s["energy"]["work_moving_surfaces"].get<double> (),
                    2. * m * u * u,
                    f * f);
    return v;
  }
} // namespace demfe::testing

#endif
