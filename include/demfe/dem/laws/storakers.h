#ifndef demfe_dem_laws_storakers_h
#define demfe_dem_laws_storakers_h

#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/contact_side.h>
#include <demfe/dem/laws/hertz.h>
#include <demfe/dem/material.h>

#include <algorithm>
#include <cmath>

namespace demfe::dem::laws
{
  /**
   * @brief Normal slot: Storakers' plastic loading for a Hollomon material
   * sigma = sigma_0 eps^m (eq. 83),
   * F = -2^(1-m/2) 3^(1-m) pi c^(2+m) sigma_0 R*^(1-m/2) h^(1+m/2) (eq. 84),
   * c^2 = 1.43 exp(-0.97 m) (eq. 85), which is 6 pi c^2 sigma_Y R* h for
   * m = 0 (eq. 86); Hertz unloading and reloading from the residual overlap,
   * F = -4/3 E* sqrt(R*) (h - h0)^(3/2) with h0 from F_max at h_max
   * (Olsson and Larsson, eq. 88).
   *
   * sigma_0 is given, or follows from the chapter's calibration rule that
   * the Hollomon curve passes through the yield point (sigma_Y / E, sigma_Y):
   * sigma_0 = sigma_Y (E / sigma_Y)^m (with the smaller E of the pair).
   *
   * Below the crossover overlap h_c = (C / K)^(2 / (1 - m)), C and K the
   * coefficients of eqs. 84 and 65, the plastic curve lies above the Hertz
   * curve and eq. 88 gives h0 < 0: such a load reversal is refused.
   */
  struct StorakersSpring
  {
    struct Parameters
    {
      double effective_modulus;
      double hardening_exponent;
      double hollomon_constant;
    };

    template <int dim> struct History
    {
      double max_overlap      = 0.;
      double residual_overlap = 0.;
    };

    static double
    c_squared (const double m)
    {
      return 1.43 * std::exp (-0.97 * m); // eq. 85
    }

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &input)
    {
      const double m = input.hardening_exponent;
      const double e = std::min (a.youngs_modulus, b.youngs_modulus);
      return {effective_youngs_modulus (a, b),
              m,
              input.hollomon_constant > 0.
                ? input.hollomon_constant
                : input.yield_stress * std::pow (e / input.yield_stress, m)};
    }

    /// C of F = C h^(1+m/2) (eq. 84).
    static double
    plastic_coefficient (const double r_star, const Parameters &p)
    {
      const double m = p.hardening_exponent;
      return std::pow (2., 1. - m / 2.) * std::pow (3., 1. - m) * M_PI *
             std::pow (c_squared (m), 1. + m / 2.) * p.hollomon_constant *
             std::pow (r_star, 1. - m / 2.);
    }

    /// Overlap below which the plastic curve exceeds the Hertz curve.
    static double
    crossover_overlap (const double r_star, const Parameters &p)
    {
      const double K = 4. / 3. * p.effective_modulus * std::sqrt (r_star);
      return std::pow (plastic_coefficient (r_star, p) / K,
                       2. / (1. - p.hardening_exponent));
    }

    template <int dim>
    static NormalElasticResult
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              History<dim>                 &h)
    {
      const double K =
        4. / 3. * p.effective_modulus * std::sqrt (k.effective_radius);
      if (k.overlap >= h.max_overlap) // plastic loading, eq. 84
      {
        const double exponent = 1. + p.hardening_exponent / 2.;
        const double force    = plastic_coefficient (k.effective_radius, p) *
                             std::pow (k.overlap, exponent);
        h.max_overlap = k.overlap;
        h.residual_overlap =
          k.overlap - std::pow (force / K, 2. / 3.); // eq. 88 at (h_max, F_max)

        return {-force, exponent * force / k.overlap, K};
      }
      AssertThrow (
        h.residual_overlap >= 0.,
        dealii::ExcMessage (
          "Storakers law: unloading from the overlap " +
          core::format_number (h.max_overlap) +
          " m, where the plastic force of eq. 84 exceeds the Hertz force, so "
          "eq. 88 gives the negative residual overlap " +
          core::format_number (h.residual_overlap) +
          " m; the Hollomon parameters (sigma_0 = " +
          core::format_number (p.hollomon_constant) +
          " Pa, m = " + core::format_number (p.hardening_exponent) +
          ") are invalid below the crossover overlap " +
          core::format_number (crossover_overlap (k.effective_radius, p)) +
          " m"));
      const double d = k.overlap - h.residual_overlap;
      if (d <= 0.)
        return {0., 0., K};
      return {-K * d * std::sqrt (d), 1.5 * K * std::sqrt (d), K}; // eq. 88
    }

    /// Refuse a parameter set whose plastic curve lies above the Hertz curve
    /// over the expected overlaps (up to the impact overlap at @p v, or 1 %
    /// of R* without a speed): eq. 88 would give h0 < 0.
    static void
    validate (const ContactSide &i,
              const ContactSide &j,
              const Parameters  &p,
              const double       v)
    {
      const double r_star = effective_radius (i, j);
      const double m_star = effective_mass (i, j);
      const double h =
        v > 0. ? hertz_impact_overlap (m_star, p.effective_modulus, r_star, v)
               : 0.01 * r_star;
      const double h_c = crossover_overlap (r_star, p);
      AssertThrow (
        h >= h_c,
        dealii::ExcMessage (
          "Storakers law: parameter 'Contact law/Hollomon constant' (sigma_0 "
          "= " +
          core::format_number (p.hollomon_constant) +
          " Pa) with 'Hardening exponent' m = " +
          core::format_number (p.hardening_exponent) +
          " puts the plastic loading curve (eq. 84) above the Hertz curve up "
          "to "
          "the overlap " +
          core::format_number (h_c) + " m, beyond the expected overlap " +
          core::format_number (h) +
          " m; eq. 88 would give a negative residual overlap. Allowed: sigma_0 "
          "small enough that the crossover lies below the expected overlap"));
    }

    /// Elastic energy stored: what unloading along eq. 88 gives back,
    /// (2/5) |F| (h - h_p); the rest of the loading work is plastic.
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &k,
                   const Parameters &,
                   const History<dim>        &h,
                   const NormalElasticResult &elastic)
    {
      return hertzian_unloading_energy (
        elastic.force, k.overlap, h.residual_overlap);
    }

    /// Stiffest tangent: the Hertz unloading tangent at the impact overlap
    /// (the plastic loading is softer than Hertz beyond the crossover).
    static ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const Parameters  &p,
             const double       v)
    {
      const double r_star = effective_radius (i, j);
      const double m_star = effective_mass (i, j);
      const double h      = v > 0.
                              ? std::max (hertz_impact_overlap (
                                       m_star, p.effective_modulus, r_star, v),
                                     crossover_overlap (r_star, p))
                              : 0.01 * r_star;
      return {h, 2. * p.effective_modulus * std::sqrt (r_star * h)};
    }
  };
} // namespace demfe::dem::laws

#endif
