#ifndef demfe_dem_laws_hunt_crossley_h
#define demfe_dem_laws_hunt_crossley_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/laws/linear_dashpot.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /**
   * @brief Damping slot: the nonlinear dashpot of Hunt and Crossley,
   * F_n^d = eta_n h^p v_rn^q (eq. 67), with Tsuji's p = 1/4, q = 1 (eq. 68)
   * by default, and eta_n = sqrt(5) sqrt(m* K_nHz) alpha (eq. 69) where
   * alpha = |ln e| / sqrt(pi^2 + ln^2 e), or alpha = zeta when the damping
   * ratio is given. Eq. 69 prints ln e (negative) and the chapter's sign
   * convention makes compressive forces negative: the dashpot opposes v_rn,
   * so |eta_n| is used and v_rn^q is read as sign(v_rn) |v_rn|^q. Eq. 69 is
   * calibrated for Tsuji's exponents; other p, q keep its eta_n.
   */
  struct HuntCrossleyDashpot
  {
    struct Parameters
    {
      double alpha;
      double p;
      double q;
    };

    static Parameters
    make (const Material &, const Material &, const ContactLawInput &input)
    {
      return {input.damping_input == DampingInput::restitution
                ? damping_ratio_from_restitution (input.restitution)
                : input.damping_ratio,
              input.hunt_crossley_p,
              input.hunt_crossley_q};
    }

    template <int dim>
    static double
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              const NormalElasticResult    &elastic)
    {
      // eta_n h^p with eta_n of eq. 69.
      const double eta_h_p =
        p.p == 0.25
          ? tsuji_coefficient (k, p, elastic)
          : p.alpha *
              (std::sqrt (5. * k.effective_mass * elastic.law_stiffness) *
               std::pow (k.overlap, p.p));
      const double v = k.normal_velocity;
      const double v_q =
        p.q == 1. ? v : std::copysign (std::pow (std::abs (v), p.q), v);
      return eta_h_p * v_q; // eq. 67
    }

    /// eta_n h^(1/4) for Tsuji's p = 1/4, as alpha sqrt(5 m* K sqrt(h)): a
    /// root less than sqrt(5 m* K) h^(1/4).
    template <int dim>
    static double
    tsuji_coefficient (const ContactKinematics<dim> &k,
                       const Parameters             &p,
                       const NormalElasticResult    &elastic)
    {
      const double m_k = 5. * k.effective_mass * elastic.law_stiffness;
      return p.alpha * std::sqrt (m_k * std::sqrt (k.overlap));
    }

    /// With Hertz and Tsuji's exponents the dashpot is a fixed fraction of
    /// critical damping at every overlap: eta h^(1/4) / (2 sqrt(m* 3/2 K
    /// sqrt(h))) = sqrt(5/6) alpha / 2.
    static double
    damping_ratio (const Parameters &p)
    {
      return 0.5 * std::sqrt (5. / 6.) * p.alpha;
    }
  };

  /**
   * @brief Damping slot: Hunt-Crossley with Tsuji's exponents p = 1/4,
   * q = 1 (eqs. 67-69), which the registry takes when the input has them.
   * The same arithmetic as HuntCrossleyDashpot without the branches on p
   * and q, whose arms call std::pow: a batch of contacts then vectorizes.
   */
  struct TsujiDashpot : HuntCrossleyDashpot
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    template <int dim>
    static double
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              const NormalElasticResult    &elastic)
    {
      return tsuji_coefficient (k, p, elastic) * k.normal_velocity; // eq. 67
    }
  };
} // namespace demfe::dem::laws

#endif
