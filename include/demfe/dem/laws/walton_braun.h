#ifndef demfe_dem_laws_walton_braun_h
#define demfe_dem_laws_walton_braun_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/contact_side.h>
#include <demfe/dem/laws/linear_spring.h>
#include <demfe/dem/material.h>

#include <algorithm>
#include <cmath>

namespace demfe::dem::laws
{
  /// c^2 of eq. 85 for m = 0: 1.43.
  constexpr double storakers_c2_ideal_plastic = 1.43;

  /**
   * @brief Normal slot: the Walton-Braun elastoplastic spring (eq. 76):
   * loading -k_L h while h >= h_max, unloading and reloading -k_U (h - h0)
   * for h0 < h < h_max, no force for h <= h0, with the residual overlap
   * h0 = h_max (1 - k_L / k_U) (eq. 77). k_U is constant (COR sqrt(k_L/k_U),
   * eq. 78) or grows with the largest force, k_U = k_L + S F_max (eq. 79),
   * or with the largest overlap, k_U = k_L + B h_max (eq. 80). k_L is given,
   * or the linear bar stiffness of eqs. 52-54, or Storakers' ideal-plastic
   * stiffness 6 pi c^2 sigma_Y R* (eq. 87).
   */
  struct WaltonBraunSpring
  {
    struct Parameters
    {
      LinearSpring::Parameters bar;
      /// > 0: k_L = 6 pi c^2 sigma_Y R* (eq. 87).
      double               plastic_yield_stress;
      WaltonBraunUnloading unloading;
      double               unloading_stiffness;
      double               s;
      double               b;
    };

    template <int dim> struct History
    {
      double max_overlap         = 0.;
      double residual_overlap    = 0.;
      double unloading_stiffness = 0.;
    };

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &input)
    {
      return {LinearSpring::make (a, b, input),
              input.walton_braun_eq87 ? input.yield_stress : 0.,
              input.walton_braun_unloading,
              input.walton_braun_unloading_stiffness,
              input.walton_braun_s,
              input.walton_braun_b};
    }

    static double
    loading_stiffness (const double      r_i,
                       const double      r_j,
                       const double      r_star,
                       const Parameters &p)
    {
      if (p.plastic_yield_stress > 0.)
        return 6. * M_PI * storakers_c2_ideal_plastic * p.plastic_yield_stress *
               r_star; // eq. 87
      return LinearSpring::stiffness (r_i, r_j, p.bar);
    }

    static double
    unloading_stiffness (const double      k_l,
                         const double      max_overlap,
                         const Parameters &p)
    {
      switch (p.unloading)
      {
      case WaltonBraunUnloading::force:
        return k_l + p.s * k_l * max_overlap; // eq. 79, F_max = k_L h_max
      case WaltonBraunUnloading::overlap:
        return k_l + p.b * max_overlap; // eq. 80
      case WaltonBraunUnloading::constant:
        break;
      }
      return p.unloading_stiffness;
    }

    template <int dim>
    static NormalElasticResult
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              History<dim>                 &h)
    {
      const double k_l =
        loading_stiffness (k.radius_i, k.radius_j, k.effective_radius, p);
      if (k.overlap >= h.max_overlap) // loading branch of eq. 76
      {
        h.max_overlap         = k.overlap;
        h.unloading_stiffness = unloading_stiffness (k_l, k.overlap, p);
        h.residual_overlap =
          k.overlap * (1. - k_l / h.unloading_stiffness); // eq. 77
        return {-k_l * k.overlap, k_l, k_l};
      }
      if (k.overlap > h.residual_overlap) // unloading / reloading
        return {-h.unloading_stiffness * (k.overlap - h.residual_overlap),
                h.unloading_stiffness,
                h.unloading_stiffness};
      return {0., 0., h.unloading_stiffness}; // h <= h0: apart
    }

    /// Elastic energy stored: what unloading along k_U would give back,
    /// F^2 / (2 k_U); the rest of the loading work is plastic dissipation.
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &,
                   const Parameters &,
                   const History<dim>        &h,
                   const NormalElasticResult &elastic)
    {
      return elastic.force == 0.
               ? 0.
               : 0.5 * elastic.force * elastic.force / h.unloading_stiffness;
    }

    /// Stiffest tangent: k_U after an undamped loading at @p v.
    static ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const Parameters  &p,
             const double       v)
    {
      const double r_star = effective_radius (i, j);
      const double k_l    = loading_stiffness (i.radius, j.radius, r_star, p);
      const double h      = v * std::sqrt (effective_mass (i, j) / k_l);
      return {h, std::max (k_l, unloading_stiffness (k_l, h, p))};
    }
  };
} // namespace demfe::dem::laws

#endif
