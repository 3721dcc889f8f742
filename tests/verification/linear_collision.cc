// Chapter section 4.1: collision of two balls (3D) or discs (2D) with the
// linear Kelvin-Voigt law, for COR = 0.1, 0.5, 0.8, 1. Checks k_n of eq. 57
// against the chapter's 1.26e8 N/m, the measured COR (eq. 63) against the
// requested one, the contact duration against pi / (omega sqrt(1 - zeta^2)),
// and the chapter's observations on the damping force (Fig. 12).
#include "../test_tools.h"

using namespace demfe;

namespace
{
  template <int dim>
  void
  check_collisions (testing::Checker  &check,
                    const std::string &prm,
                    const std::string &out)
  {
    const double R = 0.01, rho = 8000., E = 200e9, alpha = 0.04;
    const double mass =
      dim == 3 ? rho * 4. / 3. * M_PI * R * R * R : rho * M_PI * R * R;
    const double      m_star = mass / 2.;
    const double      k_n    = 0.5 * alpha * M_PI * E * R; // eq. 57
    const double      v_rel  = 20.;
    const std::string tag    = std::to_string (dim) + "D ";

    for (const double e : {0.1, 0.5, 0.8, 1.})
    {
      const std::string cor = core::format_number (e);
      // 2e-4 of the critical step: the sweep test shows COR and duration
      // errors below 1e-3 from there on for every COR.
      const nlohmann::json s = testing::run_scene<dim> (
        prm,
        out + "_cor_" + cor,
        {{"Contact law/Coefficient of restitution", cor},
         {"Time/Safety factor", "2e-4"}});
      const nlohmann::json &c    = s["contacts"]["c0_1"];
      const std::string     name = tag + "COR " + cor + ": ";

      const double log_e = std::log (e);
      const double zeta =
        -log_e / std::sqrt (M_PI * M_PI + log_e * log_e); // eq. 62
      const double omega = std::sqrt (k_n / m_star);
      const double t_c   = M_PI / (omega * std::sqrt (1. - zeta * zeta));
      const double c_n   = 2. * zeta * std::sqrt (m_star * k_n); // eqs. 59-60

      check.relative (name + "k_n against the chapter's 1.26e8 N/m (3 digits)",
                      c["normal_stiffness"].get<double> (),
                      1.26e8,
                      0.005);
      check.relative (name + "k_n against eq. 57",
                      c["normal_stiffness"].get<double> (),
                      k_n,
                      1e-12);
      check.relative (name + "relative velocity before impact",
                      -c["relative_normal_velocity_before"].get<double> (),
                      v_rel,
                      1e-12);
      check.relative (name + "coefficient of restitution (eq. 63)",
                      c["coefficient_of_restitution"].get<double> (),
                      e,
                      1e-3);
      check.relative (name + "contact duration pi / (omega sqrt(1 - zeta^2))",
                      c["contact_duration"].get<double> (),
                      t_c,
                      1e-3);
      check.is_true (name + "one contact event",
                     c["number_of_contact_starts"].get<int> () == 1);
      if (e < 1.)
      {
        // Fig. 12b: the dashpot force jumps to c_n v_rn at first touch.
        check.relative (
          name + "damping force at the start = c_n v_rn0 (discontinuous)",
          -c["damping_force_at_start"].get<double> (),
          c_n * v_rel,
          1e-2);
        check.is_true (
          name + "damping force at the end is non-zero (discontinuous)",
          c["damping_force_at_end"].get<double> () > 0.1 * c_n * e * v_rel);
        check.is_true (name + "total force at the end is tensile (cohesive)",
                       c["total_normal_force_at_end"].get<double> () > 0.);
      }
      else
        check.absolute (name + "no damping force",
                        c["max_tensile_force"].get<double> (),
                        0.,
                        0.);
    }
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
      check_collisions<3> (
        check, prm + "/collision_linear.prm", out + "/collision_3d");
      check_collisions<2> (
        check, prm + "/collision_linear_2d.prm", out + "/collision_2d");
    });
}
