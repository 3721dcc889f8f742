#ifndef demfe_dem_laws_brittle_bond_h
#define demfe_dem_laws_brittle_bond_h

#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/laws/linear_spring.h>
#include <demfe/dem/laws/regularized_coulomb.h>
#include <demfe/dem/material.h>

namespace demfe::dem::laws
{
  /**
   * @brief Cohesive elastic-perfectly brittle bond (section 4.6). While
   * intact, F_n = k_n g for both signs of the gap (eq. 105) and
   * F_t = k_t u_rt (eq. 106) with k_t = beta_b k_n; the bond breaks for
   * good when F_n > R_n (eq. 107) or |F_t| > R_t (eq. 108), and the pair
   * then follows the scene's cohesionless law. k_n is given or the bar
   * stiffness of eqs. 52-54. As in eq. 40 the force is the one on i.
   */
  struct BrittleBond
  {
    struct Parameters
    {
      LinearSpring::Parameters stiffness;
      double                   tangential_ratio;
      double                   normal_strength;
      double                   tangential_strength;
    };

    template <int dim> struct State
    {
      unsigned int           i;
      unsigned int           j;
      bool                   intact;
      dealii::Tensor<1, dim> displacement;

      /// The members for a checkpoint, without the padding after intact.
      template <typename Archive, typename Record>
      static void
      checkpoint_fields (Archive &a, Record &r)
      {
        a.fields (r.i, r.j, r.intact, r.displacement);
      }
    };

    static Parameters
    make (const Material &a, const Material &b, const ContactLawInput &input)
    {
      ContactLawInput bond  = input;
      bond.normal_stiffness = input.bond_normal_stiffness;
      return {LinearSpring::make (a, b, bond),
              input.bond_tangential_stiffness_ratio,
              input.bond_normal_strength,
              input.bond_tangential_strength};
    }

    /// Force of an intact bond; clears @p s.intact when it breaks (then
    /// the returned force is zero and the cohesionless law takes over).
    template <int dim>
    static ContactForce<dim>
    evaluate (const ContactKinematics<dim> &k,
              const Parameters             &p,
              State<dim>                   &s,
              const double                  dt)
    {
      const double k_n =
        LinearSpring::stiffness (k.radius_i, k.radius_j, p.stiffness);
      s.displacement = rotate_into_plane (s.displacement, k.normal) +
                       dt * k.tangential_velocity;
      const double                 f_n = k_n * k.gap; // eq. 105
      const dealii::Tensor<1, dim> f_t =
        p.tangential_ratio * k_n * s.displacement; // eq. 106
      if (f_n > p.normal_strength ||
          f_t.norm () > p.tangential_strength) // eqs. 107-108
      {
        s.intact = false;
        return {};
      }
      return {f_n, 0., f_t, false, 0., AngularVector<dim> ()};
    }

    /// Energy of an intact bond's springs, F_n^2 / (2 k_n) + |F_t|^2 / (2 k_t).
    template <int dim>
    static double
    stored_energy (const ContactKinematics<dim> &k,
                   const Parameters             &p,
                   const State<dim>             &s)
    {
      const double k_n =
        LinearSpring::stiffness (k.radius_i, k.radius_j, p.stiffness);
      return 0.5 * k_n *
             (k.gap * k.gap +
              p.tangential_ratio * s.displacement.norm_square ());
    }
  };
} // namespace demfe::dem::laws

#endif
