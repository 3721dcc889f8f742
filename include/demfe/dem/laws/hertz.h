#ifndef demfe_dem_laws_hertz_h
#define demfe_dem_laws_hertz_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/contact_side.h>
#include <demfe/dem/material.h>

#include <cmath>

namespace demfe::dem::laws
{
  /// E* of eq. 66: 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j.
  inline double
  effective_youngs_modulus (const Material &a, const Material &b)
  {
    return 1. / ((1. - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                 (1. - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  }

  /// Largest overlap of an undamped Hertzian impact at relative speed v:
  /// h = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (energy balance with eq. 64).
  inline double
  hertz_impact_overlap (const double m_star,
                        const double e_star,
                        const double r_star,
                        const double v)
  {
    return std::pow (15. * m_star * v * v / (16. * e_star * std::sqrt (r_star)),
                     0.4);
  }

  /// Elastic energy a Hertzian branch F = K (h - h_p)^(3/2) gives back on
  /// unloading from force @p force: (2/5) |F| (h - h_p) (eqs. 64, 88, 103).
  inline double
  hertzian_unloading_energy (const double force,
                             const double overlap,
                             const double residual_overlap)
  {
    return 0.4 * std::abs (force) * (overlap - residual_overlap);
  }

  /**
   * @brief Normal slot: Hertz's elastic spheres, F_n^e = -K_nHz h^(3/2)
   * (eq. 64) with K_nHz = 4/3 E* sqrt(R*) (eqs. 65-66), tangent stiffness
   * 3/2 K_nHz sqrt(h). A wall contributes its material to E* and no
   * curvature (R* = R_i).
   */
  struct HertzSpring
  {
    /// GCC vectorizes it in a batch of contacts (ContactLoop::evaluate_batch).
    static constexpr bool batched = true;

    struct Parameters
    {
      double effective_modulus;
    };

    template <int dim> struct History
    {
    };

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &)
    {
      return {effective_youngs_modulus (a, b)};
    }

    template <int dim>
    static NormalElasticResult
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              History<dim> &)
    {
      const double K = 4. / 3. * p.effective_modulus *
                       std::sqrt (k.effective_radius); // eq. 65
      const double root_h = std::sqrt (k.overlap);
      return {-K * k.overlap * root_h, 1.5 * K * root_h, K}; // eq. 64
    }

    /// Elastic energy stored: the integral of eq. 64, (2/5) |F| h.
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &k,
                   const Parameters &,
                   const History<dim> &,
                   const NormalElasticResult &elastic)
    {
      return hertzian_unloading_energy (elastic.force, k.overlap, 0.);
    }

    /// Stiffest tangent: at the overlap of an impact at @p v; without a
    /// speed to go by, at an overlap of 1 % of R*.
    static ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const Parameters  &p,
             const double       v)
    {
      const double r_star = effective_radius (i, j);
      const double m_star = effective_mass (i, j);
      const double h =
        v > 0. ? hertz_impact_overlap (m_star, p.effective_modulus, r_star, v)
               : 0.01 * r_star;
      return {h, 2. * p.effective_modulus * std::sqrt (r_star * h)};
    }
  };
} // namespace demfe::dem::laws

#endif
