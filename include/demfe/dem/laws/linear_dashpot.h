#ifndef demfe_dem_laws_linear_dashpot_h
#define demfe_dem_laws_linear_dashpot_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /// zeta from the coefficient of restitution e (eq. 62); zeta(1) = 0.
  inline double
  damping_ratio_from_restitution (const double e)
  {
    const double log_e = std::log (e);
    return -log_e / std::sqrt (M_PI * M_PI + log_e * log_e);
  }

  /// @brief Damping slot without damping (F_n^d = 0).
  struct NoDamping
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
    };

    static Parameters
    make (const Material &, const Material &, const ContactLawInput &)
    {
      return {};
    }

    template <int dim>
    static double
    evaluate (const ContactKinematics<dim> &,
              const Parameters &,
              const NormalElasticResult &)
    {
      return 0.;
    }

    static double
    damping_ratio (const Parameters &)
    {
      return 0.;
    }
  };

  /**
   * @brief Damping slot: the linear dashpot of the Kelvin-Voigt element,
   * F_n^d = c_n v_rn (eq. 39) with c_n = zeta C_cr (eq. 59),
   * C_cr = 2 sqrt(m* k_n) (eq. 60), and zeta given or from the coefficient
   * of restitution (eq. 62). It acts whenever the particles overlap, so the
   * total force jumps at the start and end of a collision and turns tensile
   * near its end, as the chapter shows in Fig. 12.
   */
  struct LinearDashpot
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
      double damping_ratio;
    };

    static Parameters
    make (const Material &, const Material &, const ContactLawInput &input)
    {
      return {input.damping_input == DampingInput::restitution
                ? damping_ratio_from_restitution (input.restitution)
                : input.damping_ratio};
    }

    template <int dim>
    static double
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              const NormalElasticResult    &elastic)
    {
      const double c_n =
        p.damping_ratio * 2. * std::sqrt (k.effective_mass * elastic.stiffness);
      return c_n * k.normal_velocity; // eq. 39
    }

    static double
    damping_ratio (const Parameters &p)
    {
      return p.damping_ratio;
    }
  };
} // namespace demfe::dem::laws

#endif
