#ifndef demfe_dem_laws_regularized_coulomb_h
#define demfe_dem_laws_regularized_coulomb_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /// @brief Tangential slot without friction.
  struct Frictionless
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
    };

    template <int dim> struct History
    {
    };

    static Parameters
    make (const Material &, const Material &, const ContactLawInput &)
    {
      return {};
    }

    template <int dim>
    static TangentialResult<dim>
    evaluate (const ContactKinematics<dim> &,
              const Parameters &,
              const NormalElasticResult &,
              const double,
              History<dim> &,
              const double)
    {
      return {dealii::Tensor<1, dim> (), false, 0.};
    }

    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &,
                   const Parameters &,
                   const NormalElasticResult &,
                   const History<dim> &)
    {
      return 0.;
    }

    static double
    max_stiffness (const ContactExtreme &, const double, const Parameters &)
    {
      return 0.;
    }
  };

  /**
   * Rotate a stored tangential vector into the tangent plane of the current
   * normal @p n, keeping its length, so that a rigidly rotating contact pair
   * neither loses nor gains spring energy (a plain projection would shrink it).
   */
  template <int dim>
  inline dealii::Tensor<1, dim>
  rotate_into_plane (const dealii::Tensor<1, dim> &t,
                     const dealii::Tensor<1, dim> &n)
  {
    const dealii::Tensor<1, dim> projected = t - (t * n) * n;
    const double                 length2   = projected.norm_square ();
    // A select, not a branch (see MindlinTangential::evaluate); the unused
    // root of 0/0 is discarded.
    const double stretch = std::sqrt (t.norm_square () / length2);
    return (length2 > 0. ? stretch : 1.) * projected;
  }

  /**
   * @brief Tangential slot: regularized Coulomb friction, a spring k_t = beta
   * k_n (eq. 58) in series with a slider, integrated by the trial force and
   * radial return of eqs. 40-43 with |F_n| the total normal force.
   *
   * Sign: the chapter writes eq. 40 for the resistance to the slip,
   * F_t^trial = F_t^old - k_t v_rt dt. Here F_t is the force acting on
   * particle i, which is dragged along by its partner's relative motion,
   * hence F_t^trial = F_t^old + k_t v_rt dt; the force on j is its negative.
   */
  struct RegularizedCoulomb
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
      double stiffness_ratio;
      double friction;
    };

    template <int dim> struct History
    {
      dealii::Tensor<1, dim> force;
    };

    static Parameters
    make (const Material &, const Material &, const ContactLawInput &input)
    {
      return {input.tangential_stiffness_ratio, input.friction};
    }

    template <int dim>
    static TangentialResult<dim>
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              const NormalElasticResult    &elastic,
              const double                  normal_force,
              History<dim>                 &history,
              const double                  dt)
    {
      const double k_t = p.stiffness_ratio * elastic.stiffness; // eq. 58
      const dealii::Tensor<1, dim> trial =
        rotate_into_plane (history.force, k.normal) +
        k_t * dt * k.tangential_velocity; // eq. 40
      const double          limit = p.friction * std::abs (normal_force);
      TangentialResult<dim> r;
      // eq. 41 on squares: the root only when slipping.
      if (trial.norm_square () <= limit * limit)
      {
        r = {trial, false, 0.}; // eq. 42
      }
      else
      {
        // eq. 43; the slider takes the excess (trial_norm - limit) / k_t.
        const double trial_norm = trial.norm ();
        r                       = {trial * (limit / trial_norm),
                                   true,
                                   limit * (trial_norm - limit) / k_t};
      }
      history.force = r.force;
      return r;
    }

    /// Energy of the tangential spring, |F_t|^2 / (2 k_t) with the current
    /// k_t (which follows the normal tangent, so it can change without work).
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &,
                   const Parameters          &p,
                   const NormalElasticResult &elastic,
                   const History<dim>        &history)
    {
      const double k_t = p.stiffness_ratio * elastic.stiffness;
      return k_t > 0. ? 0.5 * history.force.norm_square () / k_t : 0.;
    }

    static double
    max_stiffness (const ContactExtreme &e, const double, const Parameters &p)
    {
      return p.stiffness_ratio * e.normal_stiffness;
    }
  };
} // namespace demfe::dem::laws

#endif
