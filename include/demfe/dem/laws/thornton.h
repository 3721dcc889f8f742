#ifndef demfe_dem_laws_thornton_h
#define demfe_dem_laws_thornton_h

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
   * @brief Normal slot: Thornton's elastic-perfectly plastic spheres
   * (section 4.5). Hertz loading (eq. 89) up to the yield force and overlap
   * F_y = pi^3 R*^2 sigma_y^3 / (6 E*^2), h_y = pi^2 R* sigma_y^2 / (4 E*^2)
   * (eqs. 94-95), then the linear plastic loading
   * F = F_y + pi sigma_y R* (h - h_y) (eq. 100); elastic Hertz unloading with
   * the flattened curvature R_p* = R* F_e / F_max, F_e = 4/3 E* sqrt(R*)
   * h_max^(3/2) (eqs. 101-103), from the residual overlap
   * h0 = h_max - (3 F_max / (4 E* sqrt(R_p*)))^(2/3) (eq. 104). The contact
   * yield stress sigma_y is given, or A_Y sigma_Y (eq. 98).
   */
  struct ThorntonSpring
  {
    struct Parameters
    {
      double effective_modulus;
      double contact_yield_stress;
    };

    template <int dim> struct History
    {
      double max_overlap      = 0.;
      double residual_overlap = 0.;
      double unloading_radius = 0.;
    };

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &input)
    {
      return {effective_youngs_modulus (a, b),
              input.contact_yield_stress > 0.
                ? input.contact_yield_stress
                : input.yield_stress_factor * input.yield_stress}; // eq. 98
    }

    /// h_y of eq. 95.
    static double
    yield_overlap (const double r_star, const Parameters &p)
    {
      const double s = p.contact_yield_stress / p.effective_modulus;
      return M_PI * M_PI * r_star * s * s / 4.;
    }

    /// F_y of eq. 94.
    static double
    yield_force (const double r_star, const Parameters &p)
    {
      const double s = p.contact_yield_stress / p.effective_modulus;
      return std::pow (M_PI, 3) * r_star * r_star * p.contact_yield_stress * s *
             s / 6.;
    }

    template <int dim>
    static NormalElasticResult
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              History<dim>                 &h)
    {
      const double r = k.effective_radius;
      const double e = p.effective_modulus;
      if (k.overlap >= h.max_overlap) // loading
      {
        const double K   = 4. / 3. * e * std::sqrt (r);
        const double h_y = yield_overlap (r, p);
        double       force, stiffness;
        if (k.overlap <= h_y) // eq. 89
        {
          force     = K * k.overlap * std::sqrt (k.overlap);
          stiffness = 1.5 * K * std::sqrt (k.overlap);
        }
        else // eq. 100
        {
          stiffness = M_PI * p.contact_yield_stress * r;
          force     = yield_force (r, p) + stiffness * (k.overlap - h_y);
        }
        const double f_elastic =
          K * k.overlap * std::sqrt (k.overlap); // eq. 101
        h.max_overlap      = k.overlap;
        h.unloading_radius = r * f_elastic / force; // eq. 102
        h.residual_overlap =
          k.overlap -
          std::pow (3. * force / (4. * e * std::sqrt (h.unloading_radius)),
                    2. / 3.); // eq. 104
        return {-force, stiffness, K};
      }
      const double d = k.overlap - h.residual_overlap;
      if (d <= 0.)
        return {0., 0., 0.};
      const double K_p = 4. / 3. * e * std::sqrt (h.unloading_radius);
      return {
        -K_p * d * std::sqrt (d), 1.5 * K_p * std::sqrt (d), K_p}; // eq. 103
    }

    /// Elastic energy stored: what unloading along eq. 103 gives back,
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

    /// Largest overlap of an impact at the relative speed @p v: the kinetic
    /// energy m* v^2 / 2 against the loading work. Below the yield work
    /// W_y = (2/5) F_y h_y (eq. 89 integrated to h_y) the contact stays
    /// elastic and this is Hertz's (15 m* v^2 / (16 E* sqrt(R*)))^(2/5);
    /// above it the plastic branch (eq. 100) takes the rest,
    /// F_y d + pi sigma_y R* d^2 / 2 = m* v^2 / 2 - W_y, h = h_y + d.
    static double
    impact_overlap (const double      m_star,
                    const double      r_star,
                    const Parameters &p,
                    const double      v)
    {
      const double h_y = yield_overlap (r_star, p);
      const double f_y = yield_force (r_star, p);
      const double w   = 0.5 * m_star * v * v - 0.4 * f_y * h_y;
      if (w <= 0.)
        return hertz_impact_overlap (m_star, p.effective_modulus, r_star, v);
      const double k_p = M_PI * p.contact_yield_stress * r_star;
      return h_y + 2. * w / (f_y + std::sqrt (f_y * f_y + 2. * k_p * w));
    }

    /// Stiffest tangent: the unloading tangent 2 E* sqrt(R* h_max) (equal
    /// contact area, eq. 102) at the impact overlap at @p v.
    static ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const Parameters  &p,
             const double       v)
    {
      const double r_star = effective_radius (i, j);
      const double h      = v > 0.
                              ? impact_overlap (effective_mass (i, j), r_star, p, v)
                              : 0.01 * r_star;
      return {h, 2. * p.effective_modulus * std::sqrt (r_star * h)};
    }
  };
} // namespace demfe::dem::laws

#endif
