// Moving plane walls (doc/walls.md, issue 4): a plane translates with its
// Velocity and turns about its Pivot with its Angular velocity, through the
// same wall loop as the fixed planes.
//  - piston: a plane moving at u overtakes a ball at rest (elastic,
//    frictionless, infinite mass; the checks of overtaking_wall.h); the
//    plane's point is at z0 + u t (n eps).
//    The same plane as the bottom face of a Box moving as a whole (Box
//    velocity) gives the same ball velocity, bit for bit.
//  - turntable: the plane turning about its normal under a ball held at
//    x = L (centre and rotation fixed): its surface moves at Omega L along
//    +y at the contact point, so the friction on the ball is mu N along +y
//    (Mindlin's radial return) and nothing along x; the plane's work equals
//    the friction dissipation and mu N Omega L t; the normal stays (0, 0, 1)
//    exactly.
//  - tilting box: a Box turning about x through its floor's centre (Box
//    pivot) under a non-rotating ball on the floor: the ball starts to
//    slide when tan (Omega t) = mu and slides from then on; the floor's
//    corner point turns about the pivot (n eps); the x faces keep their
//    normal exactly.
//  - tilt: the plane turning about x at Omega: after t its normal is
//    (0, -sin Omega t, cos Omega t) within n eps (a rotation per step by
//    Omega dt about the same axis); in 2D the line y = 0 turning about z,
//    (-sin Omega t, cos Omega t).
#include "overtaking_wall.h"

using namespace demfe;

namespace
{
  /// The normal of wall 0 at the end of run @p s against the exact rotation
  /// by Omega t: component @p sine is -sin (Omega t), @p cosine cos (Omega
  /// t), within 10 n eps (one rotation by Omega dt per step).
  void
  check_turned_normal (testing::Checker     &check,
                       const std::string    &tag,
                       const nlohmann::json &s,
                       const double          omega,
                       const unsigned int    sine,
                       const unsigned int    cosine)
  {
    const char *const axis[] = {"x", "y", "z"};
    const double      theta  = omega * s["end_time"].get<double> ();
    const double      tol =
      10. * s["steps"].get<double> () * std::numeric_limits<double>::epsilon ();
    const auto &normal = s["walls"]["0"]["normal"];
    check.absolute (tag + ": normal " + axis[sine] +
                      " = -sin (Omega t) (10 n eps)",
                    normal[sine].get<double> (),
                    -std::sin (theta),
                    tol);
    check.absolute (tag + ": normal " + axis[cosine] +
                      " = cos (Omega t) (10 n eps)",
                    normal[cosine].get<double> (),
                    std::cos (theta),
                    tol);
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::verification_main (
    argc,
    argv,
    [] (const std::string &, const std::string &out, testing::Checker &check)
    {
      const std::string scenes = std::string (DEMFE_TEST_SCENES);
      constexpr double  rho = 8000., R = 0.01;
      const double      m = rho * 4. / 3. * M_PI * R * R * R;

      {
        const double         u = 0.5, f = 0.05, z0 = -0.02;
        const nlohmann::json s = testing::run_scene<3> (
          scenes + "/plane_piston_3d.prm", out + "/piston");
        const double v = testing::check_overtaking_wall (
          check, "piston", "plane", "ball", s, u, f, m, 2, 0);
        // The point is z0 plus a sum of n steps dt u: round-off up to n eps.
        check.absolute ("piston: the plane's point at z0 + u t_end (n eps)",
                        s["walls"]["0"]["point"][2].get<double> (),
                        z0 + u * s["end_time"].get<double> (),
                        s["steps"].get<double> () *
                          std::numeric_limits<double>::epsilon () * 0.01);
        // The wall probe: at every row the plane's point and the force on
        // it, the ball's only contact force with the opposite sign.
        const auto   h = testing::read_history (out + "/piston/history.csv");
        const double n_eps =
          s["steps"].get<double> () * std::numeric_limits<double>::epsilon ();
        unsigned int off_point = 0, off_force = 0, pressed = 0;
        for (unsigned int r = 0; r < h.at ("time").size (); ++r)
        {
          if (std::abs (h.at ("w0_z")[r] - (z0 + u * h.at ("time")[r])) >
              0.01 * n_eps)
            ++off_point;
          if (h.at ("w0_fz")[r] != -h.at ("p0_fz")[r] ||
              h.at ("w0_fx")[r] != 0. || h.at ("w0_fy")[r] != 0.)
            ++off_force;
          if (h.at ("w0_fz")[r] < 0.)
            ++pressed;
        }
        check.absolute ("piston probe: rows whose plane point is off z0 + u t "
                        "(n eps)",
                        off_point,
                        0.,
                        0.);
        check.absolute ("piston probe: rows whose force on the plane is not "
                        "minus the ball's (exact)",
                        off_force,
                        0.,
                        0.);
        check.is_true ("piston probe: rows during the impact (" +
                         std::to_string (pressed) + ")",
                       pressed > 0);
        check.at_most (
          "piston: relative energy balance error (as pouring)",
          std::abs (
            s["energy"]["relative_energy_balance_error"].get<double> ()),
          1e-4);

        // Wall 0 at rest far below; the Box's faces follow it: xmin, xmax,
        // ymin, ymax, zmin (5), zmax (6).
        const nlohmann::json b = testing::run_scene<3> (
          scenes + "/plane_piston_3d.prm",
          out + "/piston_box",
          {{"Walls/Wall 0/Point", "0, 0, -1"},
           {"Walls/Wall 0/Velocity", "0; 0; 0"},
           {"Walls/Box", "-0.05, -0.05, -0.02; 0.05, 0.05, 0.1"},
           {"Walls/Box velocity", "0; 0; 0.5"},
           {"Output/Probe contacts", ""}});
        check.absolute ("piston as a moving Box face: the same ball velocity "
                        "(bit for bit)",
                        b["particles"]["0"]["velocity"][2].get<double> (),
                        v,
                        0.);
        check.absolute ("piston as a moving Box face: its top face moved "
                        "with it (n eps)",
                        b["walls"]["6"]["point"][2].get<double> (),
                        0.1 + u * b["end_time"].get<double> (),
                        b["steps"].get<double> () *
                          std::numeric_limits<double>::epsilon () * 0.1);
      }

      {
        const double   mu    = 0.3;
        const double   omega = 2., L = 0.1;
        const auto     dir = out + "/turntable";
        nlohmann::json s =
          testing::run_scene<3> (scenes + "/plane_turntable_3d.prm", dir);
        const auto   h   = testing::read_history (dir + "/history.csv");
        const auto  &fn  = h.at ("c0_w0_fn");
        const auto  &fx  = h.at ("c0_w0_ft_x");
        const auto  &fy  = h.at ("c0_w0_ft_y");
        const auto   end = fn.size () - 1;
        const double n   = std::abs (fn[end]);
        // history.csv prints 12 significant digits.
        check.relative ("turntable: friction on the ball along +y = mu N "
                        "(sliding; history.csv's 12 digits)",
                        fy[end],
                        mu * n,
                        1e-11);
        double largest_x = 0.;
        for (const double v : fx)
          largest_x = std::max (largest_x, std::abs (v));
        check.absolute ("turntable: no friction along x (the surface "
                        "velocity at the contact point is along y)",
                        largest_x,
                        0.,
                        0.);
        // Sliding from the first step on (one step's trial force k_t Omega L
        // dt = 7 N exceeds mu N = 4.4 N): the work Omega L mu N t goes into
        // friction.
        const nlohmann::json &e = s["energy"];
        check.relative ("turntable: work of the plane = friction dissipation",
                        e["work_moving_surfaces"].get<double> (),
                        e["dissipated_friction"].get<double> (),
                        1e-4);
        check.relative ("turntable: work of the plane = mu N Omega L t_end "
                        "(history.csv's 12 digits of N)",
                        e["work_moving_surfaces"].get<double> (),
                        mu * n * omega * L * s["end_time"].get<double> (),
                        1e-11);
        check.absolute (
          "turntable: the normal stays (0, 0, 1)",
          std::abs (s["walls"]["0"]["normal"][0].get<double> ()) +
            std::abs (s["walls"]["0"]["normal"][1].get<double> ()) +
            std::abs (s["walls"]["0"]["normal"][2].get<double> () - 1.),
          0.,
          0.);
      }

      {
        const double         omega = 2.;
        const nlohmann::json s     = testing::run_scene<3> (
          scenes + "/plane_turntable_3d.prm",
          out + "/tilt",
          {{"Walls/Wall 0/Angular velocity", "2; 0; 0"},
               {"Particles/Particle 0/Position", "0.1, 0, 0.05"}});
        check_turned_normal (check, "tilt", s, omega, 1, 2);
        check.absolute ("tilt: normal x = 0",
                        s["walls"]["0"]["normal"][0].get<double> (),
                        0.,
                        0.);
      }
      {
        // A box tilting about the x axis through its floor's centre at
        // Omega: the ball on the floor (rotation fixed) sticks until
        // tan (Omega t) = mu. While it sticks it turns with the floor about
        // the pivot at the distance R: the centrifugal acceleration
        // Omega^2 R is 1.3e-4 g, which bounds the shift of the onset.
        const double         mu = 0.3, omega = 0.5;
        const std::string    dir = out + "/tilting_box";
        const nlohmann::json s =
          testing::run_scene<3> (scenes + "/plane_tilting_box_3d.prm", dir);
        const auto   h     = testing::read_history (dir + "/history.csv");
        const auto  &time  = h.at ("time");
        const auto  &slip  = h.at ("c0_w4_slip");
        unsigned int onset = 0;
        while (onset < slip.size () && slip[onset] == 0.)
          ++onset;
        const double expected = std::atan (mu) / omega;
        const double row      = time[1] - time[0];
        check.relative (
          "tilting box: the ball starts to slide at tan (Omega t) "
          "= mu, t = " +
            core::format_number (expected) + " s (rows every " +
            core::format_number (row) + " s; 2e-3)",
          onset < slip.size () ? time[onset] : 0.,
          expected,
          2e-3);
        unsigned int stuck_after = 0;
        for (unsigned int r = onset; r < slip.size (); ++r)
          if (slip[r] == 0.)
            ++stuck_after;
        check.absolute ("tilting box: rows after the onset without slip",
                        stuck_after,
                        0.,
                        0.);
        // The floor's point, the corner (-L, -L, 0), turned about x.
        const double theta = omega * s["end_time"].get<double> ();
        const double tol   = 10. * s["steps"].get<double> () *
                           std::numeric_limits<double>::epsilon () * 0.05;
        const auto &floor = s["walls"]["4"];
        check.absolute ("tilting box: floor point y = -L cos (Omega t)",
                        floor["point"][1].get<double> (),
                        -0.05 * std::cos (theta),
                        tol);
        check.absolute ("tilting box: floor point z = -L sin (Omega t)",
                        floor["point"][2].get<double> (),
                        -0.05 * std::sin (theta),
                        tol);
        check.absolute (
          "tilting box: the x faces keep their normal (1, 0, 0)",
          std::abs (s["walls"]["0"]["normal"][0].get<double> () - 1.) +
            std::abs (s["walls"]["0"]["normal"][1].get<double> ()) +
            std::abs (s["walls"]["0"]["normal"][2].get<double> ()),
          0.,
          0.);
        check.at_most (
          "tilting box: relative energy balance error (as pouring)",
          std::abs (
            s["energy"]["relative_energy_balance_error"].get<double> ()),
          1e-4);
      }

      {
        // The same in 2D: the line y = 0 turning about z.
        check_turned_normal (check,
                             "2D tilt",
                             testing::run_scene<2> (
                               scenes + "/plane_tilt_2d.prm", out + "/tilt_2d"),
                             2.,
                             0,
                             1);
      }
      return check.exit_code ();
    });
}
