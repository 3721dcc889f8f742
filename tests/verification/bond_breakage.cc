// Section 4.6: a bonded pair (eqs. 105-106) pulled apart breaks when the
// tensile force reaches R_n (eq. 107), and sheared when |F_t| reaches R_t
// (eq. 108); afterwards the pair transmits no tensile force. The force
// grows by k v dt per step, so its largest value lies in (R - k v dt, R].
// Tension and shear run through the engine (bond_linear.prm; for shear
// with fixed rotations), a ball bonded to a wall is pulled off it, and
// shear is also checked at the single-contact level.
#include <demfe/dem/laws/brittle_bond.h>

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
      const std::string scene = prm + "/bond_linear.prm";
      const double      k_n = 0.5 * 0.04 * M_PI * 200e9 * 0.01, v = 0.01;
      const double      r_n = 1000., r_t = 500.;

      const auto run =
        [&] (const std::string                               &name,
             const std::string                               &velocity,
             std::vector<std::pair<std::string, std::string>> overrides = {})
      {
        const std::string dir = out + "/" + name;
        overrides.emplace_back ("Particles/Particle 1/Prescribed motion",
                                velocity);
        const nlohmann::json s = testing::run_scene<3> (scene, dir, overrides);
        return std::make_pair (s, testing::read_history (dir + "/history.csv"));
      };

      {
        const auto [s, h]   = run ("tension", "0.01; 0; 0");
        const double dt     = s["time_step"].get<double> ();
        double       max_fn = 0., fn_after = 0.;
        for (std::size_t r = 0; r < h.at ("time").size (); ++r)
        {
          max_fn = std::max (max_fn, h.at ("c0_1_fn")[r]);
          if (h.at ("c0_1_gap")[r] > 1.01 * r_n / k_n)
            fn_after = std::max (fn_after, std::abs (h.at ("c0_1_fn")[r]));
        }
        check.is_true ("tension: one bond created, one broken",
                       s["bonds"]["created"] == 1 && s["bonds"]["broken"] == 1);
        check.at_most ("tension: largest tensile force <= R_n", max_fn, r_n);
        check.at_most ("tension: largest tensile force > R_n - k_n v dt",
                       r_n - k_n * v * dt,
                       max_fn);
        check.absolute ("tension: no force after breaking", fn_after, 0., 0.);
      }
      {
        // Shear through the engine: ball 0 held, ball 1 driven sideways,
        // both with fixed rotation (free balls would roll on each other and
        // take up the shear). The gap stays within (v t)^2 / (4 R).
        const auto [s, h]   = run ("shear",
                                 "0; 0.01; 0",
                                 {{"Particles/Particle 0/Rotation", "fixed"},
                                    {"Particles/Particle 1/Rotation", "fixed"},
                                    {"Time/End time", "1e-3"}});
        const double dt     = s["time_step"].get<double> ();
        double       max_ft = 0., ft_after = 0., t_break = 0.;
        for (std::size_t r = 0; r < h.at ("time").size (); ++r)
        {
          const double ft = h.at ("c0_1_ft")[r];
          if (ft > max_ft)
          {
            max_ft  = ft;
            t_break = h.at ("time")[r];
          }
          if (h.at ("time")[r] > t_break + 2. * dt && max_ft > 0.9 * r_t)
            ft_after = std::max (ft_after, ft);
        }
        check.is_true ("shear (engine): one bond created, one broken",
                       s["bonds"]["created"] == 1 && s["bonds"]["broken"] == 1);
        check.at_most ("shear (engine): largest |F_t| <= R_t", max_ft, r_t);
        check.at_most ("shear (engine): largest |F_t| > R_t - k_t v dt",
                       r_t - k_n * v * dt,
                       max_ft);
        check.absolute (
          "shear (engine): no force after breaking", ft_after, 0., 0.);
        check.relative ("shear (engine): energy released R_t^2 / (2 k_t)",
                        s["energy"]["dissipated_bond_breakage"].get<double> (),
                        r_t * r_t / (2. * k_n),
                        2. * k_n * v * dt / r_t);
      }
      {
        // Ball bonded to a wall (the wall adds no compliance: k = 2 k_n)
        // and pulled off it.
        const std::string    dir = out + "/wall";
        const nlohmann::json s =
          testing::run_scene<3> (prm + "/bond_wall_linear.prm", dir, {});
        const auto   h      = testing::read_history (dir + "/history.csv");
        const double dt     = s["time_step"].get<double> ();
        const double k_wall = 2. * k_n;
        double       max_fn = 0.;
        for (std::size_t r = 0; r < h.at ("time").size (); ++r)
          max_fn = std::max (max_fn, h.at ("c0_w0_fn")[r]);
        check.is_true ("wall: one bond created, one broken",
                       s["bonds"]["created"] == 1 && s["bonds"]["broken"] == 1);
        check.at_most ("wall: largest tensile force <= R_n", max_fn, r_n);
        check.at_most ("wall: largest tensile force > R_n - k v dt",
                       r_n - k_wall * v * dt,
                       max_fn);
        check.relative ("wall: energy released R_n^2 / (2 k)",
                        s["energy"]["dissipated_bond_breakage"].get<double> (),
                        r_n * r_n / (2. * k_wall),
                        2. * k_wall * v * dt / r_n);
      }
      {
        // Shear at the single-contact level: in the two-body scene the free
        // rotations of the balls would take up the shear (no prescribed
        // rotation yet), so the kinematics are prescribed here.
        dem::ContactLawInput input;
        input.bond_normal_strength     = r_n;
        input.bond_tangential_strength = r_t;
        const dem::Material steel{8000., 200e9, 0.3, 0.04};
        const auto p = dem::laws::BrittleBond::make (steel, steel, input);
        dem::laws::BrittleBond::State<3> bond{
          0, 1, true, dealii::Tensor<1, 3> ()};
        dem::ContactKinematics<3> k{};
        k.normal   = dealii::Tensor<1, 3> ({1., 0., 0.});
        k.radius_i = k.radius_j = 0.01;
        k.tangential_velocity   = dealii::Tensor<1, 3> ({0., v, 0.});
        const double dt         = 1e-7;
        double       max_ft     = 0.;
        unsigned int steps      = 0;
        while (bond.intact && steps < 10000000)
        {
          max_ft = std::max (max_ft,
                             dem::laws::BrittleBond::evaluate (k, p, bond, dt)
                               .tangential.norm ());
          ++steps;
        }
        check.is_true ("shear: the bond breaks", !bond.intact);
        check.at_most ("shear: largest tangential force <= R_t", max_ft, r_t);
        check.at_most ("shear: largest tangential force > R_t - k_t v dt",
                       r_t - k_n * v * dt,
                       max_ft);
        check.relative (
          "shear: breaks at u_rt = R_t / k_t", steps * v * dt, r_t / k_n, 1e-3);
      }
    });
}
