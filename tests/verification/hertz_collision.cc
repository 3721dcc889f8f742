// Chapter section 4.2: collision of two balls with the Hertz spring
// (eqs. 64-66) and the Tsuji dashpot (eqs. 67-69).
//  - COR = 1: contact duration and largest force of Hertz's theory,
//    t_c = 2 (h_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx
//        = 2 (h_max / v) (2/5) B(2/5, 1/2), h_max = (15 m* v^2 / (16 E*
//        sqrt(R*)))^(2/5),
//    and the 2.87 (m*^2 / (R* E*^2 v))^(1/5), within 1 %;
//  - COR = 0.1, 0.5, 0.8: with eq. 69 and tension allowed (the chapter's
//    reading) the measured COR equals the requested one (1e-3); it does not
//    depend on the impact speed (Tsuji's h^(1/4) makes the law
//    self-similar); the dashpot force starts from zero (continuous, Fig. 17b:
//    bounded by the law at the first step's overlap)
//    and the total force is tensile at the end; with the force clipped at
//    zero the COR is higher and no tension occurs.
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
      const std::string scene = prm + "/collision_hertz.prm";
      const double      R = 0.01, rho = 8000., E = 200e9, nu = 0.3, v = 20.;
      const double      m_star = 0.5 * rho * 4. / 3. * M_PI * R * R * R;
      const double      r_star = 0.5 * R;
      const double      e_star = E / (2. * (1. - nu * nu)); // eq. 66
      const double      K      = 4. / 3. * e_star * std::sqrt (r_star);
      const double      h_max  = std::pow (
        15. * m_star * v * v / (16. * e_star * std::sqrt (r_star)), 0.4);
      const double beta =
        std::tgamma (0.4) * std::tgamma (0.5) / std::tgamma (0.9);
      const double t_c = 2. * h_max / v * 0.4 * beta;

      {
        const nlohmann::json s = testing::run_scene<3> (
          scene,
          out + "/elastic",
          {{"Contact law/Coefficient of restitution", "1"},
           {"Time/Safety factor", "1e-3"}});
        const nlohmann::json &c = s["contacts"]["c0_1"];
        check.relative ("COR 1: contact duration (Hertz, exact integral)",
                        c["contact_duration"].get<double> (),
                        t_c,
                        1e-2);
        check.relative (
          "COR 1: contact duration 2.87 (m*^2 / (R* E*^2 v))^(1/5)",
          c["contact_duration"].get<double> (),
          2.87 *
            std::pow (m_star * m_star / (r_star * e_star * e_star * v), 0.2),
          1e-2);
        check.relative ("COR 1: largest force K h_max^(3/2)",
                        c["max_compressive_force"].get<double> (),
                        K * std::pow (h_max, 1.5),
                        1e-2);
        check.relative ("COR 1: largest overlap h_max",
                        c["max_overlap"].get<double> (),
                        h_max,
                        1e-2);
        check.relative ("COR 1: restitution",
                        c["coefficient_of_restitution"].get<double> (),
                        1.,
                        1e-3);
      }

      for (const double e : {0.1, 0.5, 0.8})
      {
        const std::string cor = core::format_number (e);
        const auto        run = [&] (const std::string &name,
                              const std::string &speed,
                              const std::string &clip)
        {
          return testing::run_scene<3> (
            scene,
            out + "/" + name + "_cor_" + cor,
            {{"Contact law/Coefficient of restitution", cor},
             {"Contact law/Clip tensile normal force", clip},
             {"Particles/Particle 0/Velocity", speed + ", 0, 0"},
             {"Particles/Particle 1/Velocity", "-" + speed + ", 0, 0"},
             {"Time/End time", "1e-3"},
             {"Time/Safety factor", "3e-4"}});
        };
        const nlohmann::json fast_run = run ("tension", "10", "false");
        const nlohmann::json fast     = fast_run["contacts"]["c0_1"];
        const nlohmann::json slow =
          run ("slow", "0.5", "false")["contacts"]["c0_1"];
        const nlohmann::json clipped =
          run ("clipped", "10", "true")["contacts"]["c0_1"];
        const std::string name = "COR " + cor + ": ";
        const double      measured =
          fast["coefficient_of_restitution"].get<double> ();
        check.relative (name +
                          "measured COR (eq. 63) with eq. 69, tension allowed",
                        measured,
                        e,
                        1e-3);
        check.relative (name + "COR independent of impact speed (1 vs 20 m/s)",
                        slow["coefficient_of_restitution"].get<double> (),
                        measured,
                        1e-3);
        // Continuity: at first touch the overlap is at most v dt, so the
        // dashpot force is at most eta (v dt)^(1/4) v, which vanishes with
        // dt (the linear dashpot starts at c_n v whatever the step).
        const double log_e = std::log (e);
        const double eta   = std::sqrt (5. * m_star * K) * -log_e /
                           std::sqrt (M_PI * M_PI + log_e * log_e); // eq. 69
        const double dt = fast_run["time_step"].get<double> ();
        check.at_most (name +
                         "damping force at first touch <= eta (v dt)^(1/4) v",
                       std::abs (fast["damping_force_at_start"].get<double> ()),
                       eta * std::pow (v * dt, 0.25) * v);
        check.is_true (name +
                         "total force tensile at the end (tension allowed)",
                       fast["total_normal_force_at_end"].get<double> () > 0.);
        check.absolute (name + "no tension when clipped",
                        clipped["max_tensile_force"].get<double> (),
                        0.,
                        0.);
        check.is_true (
          name + "clipping raises the COR (reported: " +
            core::format_number (
              clipped["coefficient_of_restitution"].get<double> ()) +
            ")",
          clipped["coefficient_of_restitution"].get<double> () > e);
      }
    });
}
