#ifndef demfe_dem_laws_linear_spring_h
#define demfe_dem_laws_linear_spring_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/contact_side.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /**
   * @brief Normal slot: the linear spring of the Kelvin-Voigt element,
   * F_n^e = k_n g for g < 0 (eq. 38). k_n is given, or follows from two bars
   * of length R and area alpha pi R^2 in series (eqs. 45-54):
   * 1/k_n = 1/(alpha_i pi E_i R_i) + 1/(alpha_j pi E_j R_j), which is
   * alpha pi E R* for equal materials (eq. 55) and alpha pi E R / 2 for equal
   * particles (eq. 57). A wall (R_j = infinity) contributes no compliance.
   */
  struct LinearSpring
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
      double given_stiffness;
      /// alpha pi E of each side (eqs. 53-54 divided by R).
      double bar_modulus_i;
      double bar_modulus_j;
    };

    template <int dim> struct History
    {
    };

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &input)
    {
      return {input.normal_stiffness,
              a.stiffness_area_fraction * M_PI * a.youngs_modulus,
              b.stiffness_area_fraction * M_PI * b.youngs_modulus};
    }

    static double
    stiffness (const double r_i, const double r_j, const Parameters &p)
    {
      if (p.given_stiffness > 0.)
        return p.given_stiffness;
      return 1. / (1. / (p.bar_modulus_i * r_i) +
                   1. / (p.bar_modulus_j * r_j)); // eq. 52
    }

    template <int dim>
    static NormalElasticResult
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              History<dim> &)
    {
      const double k_n = stiffness (k.radius_i, k.radius_j, p);
      return {k_n * k.gap, k_n, k_n}; // eq. 38
    }

    /// Elastic energy stored: F^2 / (2 k_n).
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &,
                   const Parameters &,
                   const History<dim> &,
                   const NormalElasticResult &elastic)
    {
      return 0.5 * elastic.force * elastic.force / elastic.law_stiffness;
    }

    /// Largest overlap of an undamped impact at @p v: h = v sqrt(m*/k_n);
    /// the stiffness is constant.
    static ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const Parameters  &p,
             const double       v)
    {
      const double k_n = stiffness (i.radius, j.radius, p);
      return {v * std::sqrt (effective_mass (i, j) / k_n), k_n};
    }
  };
} // namespace demfe::dem::laws

#endif
