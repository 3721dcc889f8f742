#ifndef demfe_dem_laws_rolling_resistance_h
#define demfe_dem_laws_rolling_resistance_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/laws/regularized_coulomb.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /// @brief Moment slot without rolling or twisting resistance.
  struct NoRollingResistance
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
    static AngularVector<dim>
    evaluate (const ContactKinematics<dim> &,
              const Parameters &,
              const NormalElasticResult &,
              const double,
              History<dim> &,
              const double)
    {
      return AngularVector<dim> ();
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
   * @brief Moment slot: regularized elastic-plastic rolling and twisting
   * resistance (section 5). The relative angular velocity
   * omega_r = omega_i - omega_j (eq. 109) splits into twisting
   * omega_rn = omega_r . n and rolling omega_rs = omega_r - omega_rn n
   * (eqs. 110-112); each drives a rotational spring, k_s^rot and k_n^rot
   * (eqs. 120-121), limited by a_s |F_n| (rolling, eq. 119) and
   * a_n mu |F_n| (twisting, eq. 116) with the radial return of eqs. 40-43.
   * The springs are k^rot = factor k_n R*^2. In 2D the whole relative
   * rotation is rolling. The moment returned acts on i; j gets its negative.
   */
  struct RollingResistance
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
      double rolling_length;  // a_s
      double twisting_length; // a_n
      double friction;        // mu
      double rolling_factor;  // k_s^rot / (k_n R*^2)
      double twisting_factor; // k_n^rot / (k_n R*^2)
    };

    template <int dim> struct History
    {
      AngularVector<dim> rolling;
      double             twisting = 0.;
    };

    static Parameters
    make (const Material &, const Material &, const ContactLawInput &input)
    {
      return {input.rolling_resistance_length,
              input.twisting_resistance_length,
              input.friction,
              input.rolling_stiffness_factor,
              input.twisting_stiffness_factor};
    }

    /// Radial return of a moment onto |T| <= limit.
    template <typename T>
    static T
    limited (const T &trial, const double norm, const double limit)
    {
      return norm > limit ? T (trial * (limit / norm)) : trial;
    }

    template <int dim>
    static AngularVector<dim>
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              const NormalElasticResult    &elastic,
              const double                  normal_force,
              History<dim>                 &h,
              const double                  dt)
    {
      const double r2 = k.effective_radius * k.effective_radius;
      const double fn = std::abs (normal_force);
      if constexpr (dim == 2)
      {
        const AngularVector<2> trial =
          h.rolling - p.rolling_factor * elastic.stiffness * r2 * dt *
                        k.relative_angular_velocity;
        h.rolling = limited (
          trial, std::abs (trial[0]), p.rolling_length * fn); // eq. 119
        return h.rolling;
      }
      else
      {
        const dealii::Tensor<1, 3> &n = k.normal;
        const double omega_n = k.relative_angular_velocity * n; // eq. 111
        const dealii::Tensor<1, 3> omega_s =
          k.relative_angular_velocity - omega_n * n; // eq. 112
        const dealii::Tensor<1, 3> rolling =
          rotate_into_plane (h.rolling, n) -
          p.rolling_factor * elastic.stiffness * r2 * dt * omega_s; // eq. 121
        h.rolling =
          limited (rolling, rolling.norm (), p.rolling_length * fn); // eq. 119
        const double twisting = h.twisting - p.twisting_factor *
                                               elastic.stiffness * r2 * dt *
                                               omega_n; // eq. 120
        h.twisting = limited (twisting,
                              std::abs (twisting),
                              p.twisting_length * p.friction * fn); // eq. 116
        return h.rolling + h.twisting * n;                          // eq. 113
      }
    }

    /// Energy of the rolling and twisting springs, |T|^2 / (2 k^rot).
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &k,
                   const Parameters             &p,
                   const NormalElasticResult    &elastic,
                   const History<dim>           &h)
    {
      const double k_base =
        elastic.stiffness * k.effective_radius * k.effective_radius;
      // A spring of zero stiffness carries no moment and stores nothing.
      const auto spring = [k_base] (const double factor, const double moment2)
      { return factor * k_base > 0. ? 0.5 * moment2 / (factor * k_base) : 0.; };
      double energy = spring (p.rolling_factor, h.rolling.norm_square ());
      if constexpr (dim == 3)
        energy += spring (p.twisting_factor, h.twisting * h.twisting);
      return energy;
    }

    /// The stiffer rotational spring.
    static double
    max_stiffness (const ContactExtreme &e,
                   const double          effective_radius,
                   const Parameters     &p)
    {
      return std::max (p.rolling_factor, p.twisting_factor) *
             e.normal_stiffness * effective_radius * effective_radius;
    }
  };
} // namespace demfe::dem::laws

#endif
