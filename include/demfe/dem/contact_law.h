#ifndef demfe_dem_contact_law_h
#define demfe_dem_contact_law_h

#include <demfe/dem/contact_energy.h>
#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/contact_side.h>
#include <demfe/dem/laws/rolling_resistance.h>
#include <demfe/dem/material.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace demfe::dem
{

  /// Whether a normal slot checks its parameters against the scene.
  template <typename Slot, typename = void>
  struct has_validate : std::false_type
  {
  };

  template <typename Slot>
  struct has_validate<Slot, std::void_t<decltype (&Slot::validate)>>
      : std::true_type
  {
  };

  /// Whether a slot declares that a batch of contacts vectorizes with it.
  template <typename Slot, typename = void> struct is_batched : std::false_type
  {
  };

  template <typename Slot>
  struct is_batched<Slot, std::void_t<decltype (Slot::batched)>>
      : std::bool_constant<Slot::batched>
  {
  };

  /**
   * @brief A contact law composed of a normal elastic slot, a normal damping
   * slot, a tangential slot and a rolling/twisting moment slot (DESIGN.md
   * section 4). The contact loop is a template over this type: no virtual call
   * and no branch on the law per contact, and a slot that keeps no history
   * stores nothing.
   */
  template <int dim,
            typename Normal,
            typename Damping,
            typename Tangential,
            typename Rolling>
  struct ContactLaw
  {
    using NormalSlot     = Normal;
    using DampingSlot    = Damping;
    using TangentialSlot = Tangential;
    using RollingSlot    = Rolling;

    /// Whether the contact loop evaluates the law in vectorized batches:
    /// only when every slot vectorizes there. The others keep the
    /// contact-by-contact loop; Thornton's plastic branches in a batch cost
    /// 104 against 83 ns per contact (doc/benchmarks_log.md).
    static constexpr bool batched =
      is_batched<Normal>::value && is_batched<Damping>::value &&
      is_batched<Tangential>::value && is_batched<Rolling>::value;

    /// Per material pair, computed once at set-up.
    struct Parameters
    {
      // No room for an empty slot's parameters, so that the slots' words
      // end where clip_tension starts (ContactLoop::evaluate_batch).
      [[no_unique_address]] typename Normal::Parameters     normal;
      [[no_unique_address]] typename Damping::Parameters    damping;
      [[no_unique_address]] typename Tangential::Parameters tangential;
      [[no_unique_address]] typename Rolling::Parameters    rolling;
      bool                                                  clip_tension;
    };

    /// Per contact, carried from step to step while the contact lasts.
    struct History
    {
      // An empty slot history takes no room (and leaves no padding, which
      // the contact lists and checkpoints would carry): 24 B, not 40, for
      // Hertz-Mindlin.
      using NormalHistory     = typename Normal::template History<dim>;
      using TangentialHistory = typename Tangential::template History<dim>;
      using RollingHistory    = typename Rolling::template History<dim>;
      [[no_unique_address]] NormalHistory     normal;
      [[no_unique_address]] TangentialHistory tangential;
      [[no_unique_address]] RollingHistory    rolling;
    };

    static Parameters
    make_parameters (const Material        &a,
                     const Material        &b,
                     const ContactLawInput &input)
    {
      return {Normal::make (a, b, input),
              Damping::make (a, b, input),
              Tangential::make (a, b, input),
              Rolling::make (a, b, input),
              input.clip_tension};
    }

    /// Force on i for an overlapping contact (k.gap < 0); updates @p history
    /// and, when given, keeps the normal slot's result in @p normal_result
    /// (for stored_energy()).
    static ContactForce<dim>
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              History                      &history,
              const double                  dt,
              NormalElasticResult          *normal_result = nullptr)
    {
      const NormalElasticResult elastic =
        Normal::evaluate (k, p.normal, history.normal);
      if (normal_result)
        *normal_result = elastic;
      double damping = Damping::evaluate (k, p.damping, elastic);
      if (p.clip_tension && elastic.force + damping > 0.)
        damping = -elastic.force;
      const TangentialResult<dim> t =
        Tangential::evaluate (k,
                              p.tangential,
                              elastic,
                              elastic.force + damping,
                              history.tangential,
                              dt);
      const AngularVector<dim> moment = Rolling::evaluate (
        k, p.rolling, elastic, elastic.force + damping, history.rolling, dt);
      // Member by member: GCC keeps an aggregate copy of a Tensor in memory,
      // and a batch of contacts then does not vectorize.
      ContactForce<dim> f;
      f.normal_elastic = elastic.force;
      f.normal_damping = damping;
      for (unsigned int d = 0; d < dim; ++d)
        f.tangential[d] = t.force[d];
      f.slipping         = t.slipping;
      f.slip_dissipation = t.dissipation;
      for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
        f.moment[d] = moment[d];
      return f;
    }

    /// Elastic energy the contact stores in its current state: @p history
    /// and @p elastic as evaluate() left and returned them.
    static StoredEnergy
    stored_energy (const ContactKinematics<dim> &k,
                   const Parameters             &p,
                   const History                &history,
                   const NormalElasticResult    &elastic)
    {
      return {Normal::stored_energy (k, p.normal, history.normal, elastic),
              Tangential::stored_energy (
                k, p.tangential, elastic, history.tangential),
              Rolling::stored_energy (k, p.rolling, elastic, history.rolling),
              0.};
    }

    /// Refuse, before the run, parameters that the normal slot cannot
    /// serve for a contact between @p i and @p j at @p impact_velocity.
    static void
    validate (const ContactSide &i,
              const ContactSide &j,
              const Parameters  &p,
              const double       impact_velocity)
    {
      if constexpr (has_validate<Normal>::value)
        Normal::validate (i, j, p.normal, impact_velocity);
    }

    /**
     * Critical time step of one contact (eqs. 14-15) with the stiffest
     * tangent of the law, reached in an impact at @p impact_velocity:
     * 2/omega for the normal oscillator, reduced by damping to
     * (2/omega)(sqrt(1 + zeta^2) - zeta), and 2/omega_t for the tangential
     * spring acting on translation and rotation of both sides.
     */
    static double
    critical_time_step (const ContactSide &i,
                        const ContactSide &j,
                        const Parameters  &p,
                        const double       impact_velocity)
    {
      return critical_time_step_at (
        i, j, p, Normal::extreme (i, j, p.normal, impact_velocity));
    }

    /// The same limits at the state @p e: the stiffest expected one before
    /// the run, or a contact's current one (the runtime monitor).
    static double
    critical_time_step_at (const ContactSide    &i,
                           const ContactSide    &j,
                           const Parameters     &p,
                           const ContactExtreme &e)
    {
      const double m_star  = effective_mass (i, j);
      const double zeta    = Damping::damping_ratio (p.damping);
      const double omega_n = std::sqrt (e.normal_stiffness / m_star);
      // 2/omega_n (sqrt(1 + zeta^2) - zeta) without its cancellation
      // (exactly 0 from zeta = 1e8 on) or the overflow of zeta^2 (inf from
      // 1.3e154 on, which left the tangential limit alone in charge).
      double       dt     = 2. / omega_n / (std::hypot (1., zeta) + zeta);
      const double r_star = effective_radius (i, j);
      const double k_t    = Tangential::max_stiffness (e, r_star, p.tangential);
      if (k_t > 0.)
      {
        const double inverse_mass_t = i.inverse_mass + j.inverse_mass +
                                      i.inverse_rotational_mass +
                                      j.inverse_rotational_mass;
        dt = std::min (dt, 2. / std::sqrt (k_t * inverse_mass_t));
      }
      // Rotational springs of section 5 on the rotation of both sides:
      // 1/J = (R^2/J) / R^2 (zero for a wall).
      const double k_r = Rolling::max_stiffness (e, r_star, p.rolling);
      if (k_r > 0.)
      {
        const double inverse_inertia =
          i.inverse_rotational_mass / (i.radius * i.radius) +
          (std::isfinite (j.radius)
             ? j.inverse_rotational_mass / (j.radius * j.radius)
             : 0.);
        dt = std::min (dt, 2. / std::sqrt (k_r * inverse_inertia));
      }
      return dt;
    }
  };
} // namespace demfe::dem

#endif
