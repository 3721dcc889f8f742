#ifndef demfe_dem_laws_mindlin_h
#define demfe_dem_laws_mindlin_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/laws/regularized_coulomb.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /// G* of eq. 72: 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j, G = E / (2 (1 +
  /// nu)).
  inline double
  effective_shear_modulus (const Material &a, const Material &b)
  {
    const double g_a = a.youngs_modulus / (2. * (1. + a.poisson_ratio));
    const double g_b = b.youngs_modulus / (2. * (1. + b.poisson_ratio));
    return 1. / ((2. - a.poisson_ratio) / g_a + (2. - b.poisson_ratio) / g_b);
  }

  /**
   * @brief Tangential slot: Mindlin-Deresiewicz after Tsuji, F_t = k_t u_rt
   * (eq. 70) with k_t = 8 G* sqrt(R* h) (eqs. 71-72), optionally scaled by
   * 2/3 (Di Renzo and Di Maio, eq. 75), limited by |F_t| <= mu |F_n|
   * (eq. 74) with the radial return of section 4.1.
   *
   * The history is the elastic tangential displacement u_rt (eq. 73), not
   * the force: k_t changes with the overlap, and the force follows the
   * current stiffness. On slip the displacement is cut back to the one the
   * limit force needs. As in eq. 40 the force is the one on particle i.
   */
  struct MindlinTangential
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
      double stiffness_coefficient; // 8 G* (times 2/3 with eq. 75)
      double friction;
    };

    template <int dim> struct History
    {
      dealii::Tensor<1, dim> displacement;
    };

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &input)
    {
      return {(input.mindlin_two_thirds ? 2. / 3. : 1.) * 8. *
                effective_shear_modulus (a, b),
              input.friction};
    }

    template <int dim>
    static TangentialResult<dim>
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              const NormalElasticResult &,
              const double  normal_force,
              History<dim> &history,
              const double  dt)
    {
      const double k_t = p.stiffness_coefficient *
                         std::sqrt (k.effective_radius * k.overlap); // eq. 71
      const dealii::Tensor<1, dim> u =
        rotate_into_plane (history.displacement, k.normal) +
        dt * k.tangential_velocity;                 // eq. 73
      const dealii::Tensor<1, dim> trial = k_t * u; // eq. 70
      const double                 limit = p.friction * std::abs (normal_force);
      // eq. 74 on squares, as selects rather than a branch, so that a batch
      // of contacts vectorizes (ContactLoop::evaluate_batch); a sticking
      // contact scales by exactly 1.
      const bool   sticks    = trial.norm_square () <= limit * limit;
      const double scale     = sticks ? 1. : limit / trial.norm ();
      const double slip_work = limit * (1. - scale) * u.norm ();
      history.displacement   = scale * u;
      return {scale * trial, !sticks, sticks ? 0. : slip_work};
    }

    /// Energy of the tangential spring, k_t |u_rt|^2 / 2 (eqs. 70-71).
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &k,
                   const Parameters             &p,
                   const NormalElasticResult &,
                   const History<dim> &history)
    {
      return 0.5 * p.stiffness_coefficient *
             std::sqrt (k.effective_radius * k.overlap) *
             history.displacement.norm_square ();
    }

    static double
    max_stiffness (const ContactExtreme &e,
                   const double          effective_radius,
                   const Parameters     &p)
    {
      return p.stiffness_coefficient * std::sqrt (effective_radius * e.overlap);
    }
  };
} // namespace demfe::dem::laws

#endif
