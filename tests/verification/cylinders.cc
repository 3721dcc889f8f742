// Cylinder walls (doc/walls.md, issue 4) against closed-form results,
// through the same engine and contact loop as the plane walls. E* = E /
// (2 (1 - nu^2)) (eq. 64), R* of the wall's curvature (wall_effective_radius):
// 3D r sqrt(Rc / (Rc -+ r)), 2D r Rc / (Rc -+ r), - inside, + outside.
//  - rest: a ball settled at the bottom of a drum, on top of a pillar, and
//    a disc at the bottom of a ring: the wall carries m g (to round-off) at
//    the Hertz overlap (3 m g / (4 E* sqrt(R*)))^(2/3) (eq. 64).
//  - spin-up: a ball with a fixed centre pressed into a drum turning at
//    omega_c; friction mu N (N of eq. 64 at the fixed overlap) spins it up
//    to rolling, omega_p R = omega_c Rc, at t = J omega_p / (mu N R) =
//    2 m omega_c Rc / (5 mu N); the drum does the work 2/5 m V^2
//    (V = omega_c Rc), half of it dissipated by slip.
//  - elastic gas of one: an undamped frictionless ball (3D) and disc (2D)
//    bouncing inside a cylinder keep E_kin + E_stored within a relative
//    error that shrinks as dt^2 (at least 3x per halving, as
//    energy_conservation). The whole energy passes through each contact, so
//    the bound is the one of central differences on an oscillator,
//    (omega dt)^2 / 4, with omega <= omega_crit = 2 / dt_crit (eqs. 14-16):
//    f^2 at dt = f dt_crit. The axial velocity (3D) never changes, the
//    normal being radial.
//  - a moving ring overtakes a disc at rest: elastic, frictionless, infinite
//    mass: COR 1 in the ring's frame and the work 2 m u^2 (both within the
//    oscillator bound above), the disc leaving at u (1 + e), the ring's
//    centre at u t.
//  - parameter_files/rotating_drum.prm for 0.5 s: every bead inside the
//    drum within the soft-contact overlap limit, relative energy balance
//    error below 1e-4 (as pouring), and the walls.pvd time series written.
#include <demfe/dem/critical_time_step.h>

#include "overtaking_wall.h"

#include <filesystem>

using namespace demfe;

namespace
{
  constexpr double E = 200e9, nu = 0.3, rho = 8000., R = 0.01, Rc = 0.05;
  constexpr double g = 9.81;

  double
  e_star (const double youngs_modulus)
  {
    return youngs_modulus / (2. * (1. - nu * nu));
  }

  /// R* of a particle of radius r against the cylinder (see above).
  double
  r_star (const int dim, const bool inside, const double r)
  {
    const double ratio = Rc / (inside ? Rc - r : Rc + r);
    return dim == 2 ? r * ratio : r * std::sqrt (ratio);
  }

  template <int dim>
  void
  check_rest (testing::Checker         &check,
              const std::string        &prm,
              const std::string        &dir,
              const bool                inside,
              const testing::Overrides &overrides)
  {
    // The 2D disc is 4R/3 long: the ball's mass.
    const double m  = rho * 4. / 3. * M_PI * R * R * R;
    const double rs = r_star (dim, inside, R);
    const double h =
      std::pow (3. * m * g / (4. * e_star (E) * std::sqrt (rs)), 2. / 3.);
    const double flat =
      std::pow (3. * m * g / (4. * e_star (E) * std::sqrt (R)), 2. / 3.);
    const nlohmann::json s = testing::run_scene<dim> (prm, dir, overrides);
    const std::string    tag =
      std::to_string (dim) + "D, " + (inside ? "inside" : "outside") + ": ";
    check.relative (tag + "force on the cylinder = -m g",
                    s["walls"]["0"]["force"][dim - 1].get<double> (),
                    -m * g,
                    1e-9);
    check.relative (tag + "settled overlap = Hertz overlap with R* = " +
                      core::format_number (rs) +
                      " m (flat wall: " + core::format_number (flat) + " m)",
                    -s["contacts"]["c0_w0"]["final_gap"].get<double> (),
                    h,
                    1e-6);
  }

  template <int dim>
  double
  worst_energy_error (const std::string &dir)
  {
    const auto   h     = testing::read_history (dir + "/history.csv");
    const auto  &kin   = h.at ("energy_kinetic");
    const auto  &sto   = h.at ("energy_stored");
    const double e0    = kin[0] + sto[0];
    double       worst = 0.;
    for (unsigned int r = 0; r < kin.size (); ++r)
      worst = std::max (worst, std::abs (kin[r] + sto[r] - e0) / e0);
    return worst;
  }

  template <int dim>
  void
  check_gas (testing::Checker  &check,
             const std::string &prm,
             const std::string &out)
  {
    const std::string   tag = std::to_string (dim) + "D elastic bouncing: ";
    std::vector<double> errors;
    for (const std::string factor : {"0.2", "0.1", "0.05"})
    {
      const std::string    dir = out + "/safety_" + factor;
      const nlohmann::json s =
        testing::run_scene<dim> (prm, dir, {{"Time/Safety factor", factor}});
      errors.push_back (worst_energy_error<dim> (dir));
      const unsigned int bounces =
        s["contacts"]["c0_w0"]["number_of_contact_starts"].get<unsigned int> ();
      std::cout << "  " << tag << "dt = " << factor << " x critical, "
                << bounces << " bounces: max |E - E0| / E0 = " << errors.back ()
                << std::endl;
      if (factor == "0.2")
        check.is_true (tag + std::to_string (bounces) +
                         " bounces on the wall (at least 8)",
                       bounces >= 8);
      if constexpr (dim == 3)
        check.relative (tag + "axial velocity unchanged (dt = " + factor +
                          " x critical)",
                        s["particles"]["0"]["velocity"][2].get<double> (),
                        0.3,
                        1e-12);
    }
    const double factors[] = {0.2, 0.1, 0.05};
    for (unsigned int k = 0; k < errors.size (); ++k)
      check.at_most (tag + "max relative energy error at " +
                       core::format_number (factors[k]) +
                       " x critical <= (omega_crit dt)^2 / 4",
                     errors[k],
                     factors[k] * factors[k]);
    for (unsigned int k = 0; k + 1 < errors.size (); ++k)
      check.at_most (tag +
                       "error ratio per halving of dt, inverted (>= 3 "
                       "wanted; measured " +
                       core::format_number (errors[k] / errors[k + 1]) + ")",
                     errors[k + 1] / errors[k],
                     1. / 3.);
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
      const std::string scenes = std::string (DEMFE_TEST_SCENES);

      check_rest<3> (
        check, scenes + "/cylinder_rest_3d.prm", out + "/rest_drum", true, {});
      check_rest<3> (check,
                     scenes + "/cylinder_rest_3d.prm",
                     out + "/rest_pillar",
                     false,
                     {{"Walls/Cylinder 0/Side", "outside"},
                      {"Particles/Particle 0/Position", "0, 0, 0.06"}});
      check_rest<2> (
        check, scenes + "/cylinder_rest_2d.prm", out + "/rest_ring", true, {});

      {
        // Spin-up to rolling inside a turning drum.
        const double m = rho * 4. / 3. * M_PI * R * R * R, mu = 0.3;
        const double omega_c = 10., overlap = 1e-7, V = omega_c * Rc;
        const double N = 4. / 3. * e_star (E) *
                         std::sqrt (r_star (3, true, R)) *
                         std::pow (overlap, 1.5);
        const double         t_roll = 2. * m * V / (5. * mu * N);
        const nlohmann::json s      = testing::run_scene<3> (
          scenes + "/cylinder_spin_3d.prm", out + "/spin_up");
        const nlohmann::json &c = s["contacts"]["c0_w0"];
        check.relative ("spin-up: normal force = Hertz at the fixed overlap "
                        "with the drum's R*",
                        c["max_compressive_force"].get<double> (),
                        N,
                        1e-6);
        check.relative ("spin-up: time at which slipping ends = 2 m V / "
                        "(5 mu N)",
                        c["slip_end_time"].get<double> (),
                        t_roll,
                        1e-3);
        // After the slip ends the Mindlin spring oscillates about rolling
        // with the amplitude mu N / sqrt(k_t J / R^2) = 1.0e-3 V (k_t =
        // 8 G* sqrt(R* overlap), eq. 71): the tolerance covers it.
        check.relative (
          "spin-up: rolling on the drum, omega_p = omega_c Rc "
          "/ R",
          s["particles"]["0"]["angular_velocity"][0].get<double> (),
          V / R,
          3e-3);
        const nlohmann::json &e = s["energy"];
        check.relative ("spin-up: work of the drum = 2/5 m V^2",
                        e["work_moving_surfaces"].get<double> (),
                        0.4 * m * V * V,
                        3e-3);
        check.relative ("spin-up: slip dissipation = 1/5 m V^2",
                        e["dissipated_friction"].get<double> (),
                        0.2 * m * V * V,
                        3e-3);
        check.at_most (
          "spin-up: relative energy balance error (as pouring)",
          std::abs (e["relative_energy_balance_error"].get<double> ()),
          1e-4);
      }

      check_gas<3> (check, scenes + "/cylinder_gas_3d.prm", out + "/gas_3d");
      check_gas<2> (check, scenes + "/cylinder_gas_2d.prm", out + "/gas_2d");

      {
        // A moving ring overtakes a disc at rest (overtaking_wall.h), at
        // dt = 0.05 dt_crit.
        const double         u = 0.5, f = 0.05;
        const double         m = rho * M_PI * R * R * 4. / 3. * R;
        const nlohmann::json s = testing::run_scene<2> (
          scenes + "/cylinder_moving_2d.prm", out + "/moving_ring");
        testing::check_overtaking_wall (
          check, "moving ring", "ring", "disc", s, u, f, m, 0, 1);
        // The centre is a sum of n steps dt u: round-off up to n eps.
        check.relative ("moving ring: centre at u t_end (n eps)",
                        s["walls"]["0"]["point"][0].get<double> (),
                        u * s["end_time"].get<double> (),
                        s["steps"].get<double> () *
                          std::numeric_limits<double>::epsilon ());
      }

      {
        // The example: containment, energy balance, walls output.
        const double      end = 0.5;
        const std::string dir = out + "/rotating_drum";
        auto              p   = dem::read_scene_parameters<3> (
          prm + "/rotating_drum.prm",
          {{"Time/End time", core::format_number (end)},
                          {"Output/Directory", dir},
                          {"Output/Progress interval", "0"}});
        dem::Simulation<3>   simulation (p);
        const nlohmann::json s = simulation.run ();
        std::cout << "  rotating_drum: " << s["steps"] << " steps, wall time "
                  << s["wall_time"] << " s" << std::endl;
        const dem::Particles<3> &beads = simulation.particle_data ();
        double                   worst = 0.;
        for (unsigned int i = 0; i < beads.size (); ++i)
        {
          const dealii::Tensor<1, 3> x = beads.position[i];
          const double               d = std::hypot (x[0], x[1]);
          worst =
            std::max (worst, (d + beads.radius[i] - Rc) / beads.radius[i]);
        }
        check.at_most ("rotating_drum: largest overlap with the drum / R "
                       "(every bead inside)",
                       worst,
                       dem::max_relative_overlap);
        check.absolute ("rotating_drum: beads", beads.size (), 300., 0.);
        const nlohmann::json &e = s["energy"];
        check.at_most (
          "rotating_drum: relative energy balance error",
          std::abs (e["relative_energy_balance_error"].get<double> ()),
          1e-4);
        check.is_true (
          "rotating_drum: the drum turned the bed (work of the "
          "drum " +
            core::format_number (e["work_moving_surfaces"].get<double> ()) +
            " J > 0)",
          e["work_moving_surfaces"].get<double> () > 0.);
        std::ifstream     pvd (dir + "/walls.pvd");
        const std::string text ((std::istreambuf_iterator<char> (pvd)),
                                std::istreambuf_iterator<char> ());
        std::size_t       n = 0;
        for (std::size_t at = text.find ("<DataSet"); at != std::string::npos;
             at             = text.find ("<DataSet", at + 1))
          ++n;
        check.absolute ("rotating_drum: walls.pvd lists one drum per snapshot",
                        n,
                        s["steps"].get<double> () / 1000. + 1.,
                        1.);
      }
    });
}
