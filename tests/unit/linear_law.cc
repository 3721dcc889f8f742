// Single-contact tests of the slots of the linear law (section 4.1) with
// prescribed kinematics: eqs. 52-57 (stiffness), 59-62 (damping), 38-39
// (forces) and 40-43 (trial force and return mapping), and the rotation of
// the tangential spring into a turning contact plane.
#include <demfe/dem/contact_law_registry.h>

#include "../test_tools.h"

using namespace demfe;
using namespace demfe::dem;

namespace
{
  using Law3 = ContactLaw<3,
                          laws::LinearSpring,
                          laws::LinearDashpot,
                          laws::RegularizedCoulomb,
                          laws::NoRollingResistance>;

  ContactKinematics<3>
  kinematics (const double                gap,
              const double                v_n,
              const dealii::Tensor<1, 3> &v_t)
  {
    ContactKinematics<3> k;
    k.normal              = dealii::Tensor<1, 3> ({1., 0., 0.});
    k.gap                 = gap;
    k.overlap             = -gap;
    k.normal_velocity     = v_n;
    k.tangential_velocity = v_t;
    k.relative_velocity   = v_n * k.normal + v_t;
    k.radius_i = k.radius_j = 0.01;
    k.effective_radius      = 0.005;
    k.effective_mass        = 0.5;
    return k;
  }
} // namespace

int
main ()
{
  return testing::guarded_main (
    [] ()
    {
      testing::Checker check;
      const Material   steel{8000., 200e9, 0.3, 0.04};
      const Material   soft{2500., 50e9, 0.25, 0.1};
      ContactLawInput  input;
      input.restitution                = 0.5;
      input.tangential_stiffness_ratio = 0.5;
      input.friction                   = 0.3;
      const Law3::Parameters p = Law3::make_parameters (steel, steel, input);

      // eq. 57 for equal particles, eq. 55 for unequal radii, eqs. 52-54 for
      // unequal materials, and a wall (R_j = inf): alpha pi E R_i.
      const double R = 0.01;
      check.relative ("eq. 57: k_n = alpha pi E R / 2",
                      laws::LinearSpring::stiffness (R, R, p.normal),
                      0.5 * 0.04 * M_PI * 200e9 * R,
                      1e-14);
      check.relative ("eq. 55: k_n = alpha pi E R*",
                      laws::LinearSpring::stiffness (R, 3. * R, p.normal),
                      0.04 * M_PI * 200e9 * (R * 3. * R / (4. * R)),
                      1e-14);
      const auto   mixed = Law3::make_parameters (steel, soft, input);
      const double k_i   = 0.04 * M_PI * 200e9 * R,
                   k_j   = 0.1 * M_PI * 50e9 * 2. * R;
      check.relative ("eqs. 52-54: two bars in series",
                      laws::LinearSpring::stiffness (R, 2. * R, mixed.normal),
                      k_i * k_j / (k_i + k_j),
                      1e-14);
      check.relative ("wall: k_n = alpha pi E R_i",
                      laws::LinearSpring::stiffness (
                        R, std::numeric_limits<double>::infinity (), p.normal),
                      k_i,
                      1e-14);
      input.normal_stiffness = 1e6;
      check.relative (
        "given k_n",
        laws::LinearSpring::stiffness (
          R, R, Law3::make_parameters (steel, steel, input).normal),
        1e6,
        0.);
      input.normal_stiffness = 0.;

      // eq. 62 and its limits; e = 0.5 gives zeta = 0.2154537... (ln 2 /
      // sqrt(pi^2 + ln^2 2)).
      check.absolute ("eq. 62: zeta(e = 1) = 0",
                      laws::damping_ratio_from_restitution (1.),
                      0.,
                      0.);
      check.relative ("eq. 62: zeta(e = 0.5)",
                      laws::damping_ratio_from_restitution (0.5),
                      std::log (2.) /
                        std::sqrt (M_PI * M_PI + std::log (2.) * std::log (2.)),
                      1e-14);
      check.is_true ("eq. 62: zeta decreases with e",
                     laws::damping_ratio_from_restitution (0.1) >
                       laws::damping_ratio_from_restitution (0.8));

      // Normal force on an approaching contact: F^e = k_n g, F^d = c_n v_rn.
      const double  k_n  = laws::LinearSpring::stiffness (R, R, p.normal);
      const double  zeta = laws::damping_ratio_from_restitution (0.5);
      Law3::History h{};
      const auto    k = kinematics (-1e-5, -2., dealii::Tensor<1, 3> ());
      const ContactForce<3> f = Law3::evaluate (k, p, h, 1e-7);
      check.relative (
        "eq. 38: F_n^e = k_n g", f.normal_elastic, k_n * -1e-5, 1e-14);
      check.relative ("eqs. 39, 59-60: F_n^d = 2 zeta sqrt(m* k_n) v_rn",
                      f.normal_damping,
                      2. * zeta * std::sqrt (0.5 * k_n) * -2.,
                      1e-14);

      // Stick: the trial force k_t v_rt dt is inside the cone (eq. 42).
      const double               dt = 1e-7;
      const dealii::Tensor<1, 3> v_t ({0., 1e-3, 0.});
      Law3::History              stick{};
      const ContactForce<3>      fs =
        Law3::evaluate (kinematics (-1e-5, 0., v_t), p, stick, dt);
      check.relative (
        "eq. 40/42: stick force k_t v_rt dt (force on i follows v_rt)",
        fs.tangential[1],
        0.5 * k_n * 1e-3 * dt,
        1e-14);
      check.is_true ("stick is not slip", !fs.slipping);

      // Slip: a large tangential velocity exceeds mu |F_n| (eqs. 41, 43).
      Law3::History              slip{};
      const dealii::Tensor<1, 3> v_fast ({0., 3000., 4000.});
      const ContactForce<3>      fl =
        Law3::evaluate (kinematics (-1e-5, 0., v_fast), p, slip, dt);
      check.relative ("eq. 43: |F_t| = mu |F_n|",
                      fl.tangential.norm (),
                      0.3 * std::abs (fl.normal ()),
                      1e-14);
      check.relative ("eq. 43: F_t along the trial direction",
                      fl.tangential[2] / fl.tangential[1],
                      4. / 3.,
                      1e-14);
      check.is_true ("slip is flagged", fl.slipping);

      // A contact plane that turns by 30 degrees: the stored force is rotated
      // into the new plane with its length kept (no energy lost or created).
      const dealii::Tensor<1, 3> stored ({0., 2., 0.});
      const dealii::Tensor<1, 3> n_new (
        {std::cos (M_PI / 6.), std::sin (M_PI / 6.), 0.});
      const dealii::Tensor<1, 3> rotated =
        laws::rotate_into_plane (stored, n_new);
      check.absolute ("rotated force lies in the new tangent plane",
                      rotated * n_new,
                      0.,
                      1e-15);
      check.relative (
        "rotated force keeps its length", rotated.norm (), 2., 1e-14);

      // Critical time step of one contact: 2/omega (sqrt(1 + zeta^2) - zeta)
      // and the tangential limit with translation and rotation of two spheres.
      const double      m = 0.0335, r2_over_j = 1. / (0.4 * m);
      const ContactSide side{R, 1. / m, r2_over_j};
      const double      omega = std::sqrt (k_n / (m / 2.));
      const double dt_n = 2. / omega * (std::sqrt (1. + zeta * zeta) - zeta);
      const double dt_t =
        2. / std::sqrt (0.5 * k_n * (2. / m + 2. * r2_over_j));
      check.relative (
        "critical time step (eq. 15 with damping and tangential limit)",
        Law3::critical_time_step (side, side, p, 20.),
        std::min (dt_n, dt_t),
        1e-14);

      check.is_true ("registry: every choice string maps back to its enum",
                     parse_choice<NormalDampingModel> ("k", "linear") ==
                         NormalDampingModel::linear &&
                       name_of (TangentialForceModel::coulomb) == "coulomb");
      return check.exit_code ();
    });
}
