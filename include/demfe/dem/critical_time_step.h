#ifndef demfe_dem_critical_time_step_h
#define demfe_dem_critical_time_step_h

#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/contact_law.h>
#include <demfe/dem/laws/brittle_bond.h>
#include <demfe/dem/laws/linear_spring.h>
#include <demfe/dem/particles.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace demfe::dem
{
  /// Largest overlap, relative to the smaller radius, of a contact: beyond
  /// it the soft-contact assumption (small local deformation, section 3.3)
  /// no longer holds. An impact expected to go deeper is refused before the
  /// run, a contact that does so stops it.
  constexpr double max_relative_overlap = 0.5;

  /**
   * @brief Critical time step of eqs. 14-16 before the run: the smallest
   * Law::critical_time_step over every pair of particle kinds (material,
   * radius, mass) and every kind against every wall material, for laws
   * that stiffen with overlap at the overlap of an impact at
   * @p impact_velocity. Each pair is first checked by Law::validate, so
   * that a parameter set a law cannot serve is refused before the run. The
   * bound of eq. 16 takes one contact at a time; a particle with several
   * contacts vibrates faster, which the safety factor of the prm has to cover.
   */
  /// Critical step of an intact bond (eqs. 14-15 for the springs of
  /// eqs. 105-106): 2/omega of the normal spring and of the tangential one
  /// on translation and rotation of both sides.
  inline double
  bond_critical_time_step (const ContactSide                   &i,
                           const ContactSide                   &j,
                           const laws::BrittleBond::Parameters &b)
  {
    const double k_n =
      laws::LinearSpring::stiffness (i.radius, j.radius, b.stiffness);
    double dt = 2. / std::sqrt (k_n / effective_mass (i, j));
    if (b.tangential_ratio > 0.)
      dt = std::min (dt,
                     2. / std::sqrt (b.tangential_ratio * k_n *
                                     (i.inverse_mass + j.inverse_mass +
                                      i.inverse_rotational_mass +
                                      j.inverse_rotational_mass)));
    return dt;
  }

  /// With @p bonds (the bond parameters of a material pair, or null when
  /// the scene has no bonds), the bonds' limit enters the estimate too.
  template <int dim, typename Law, typename ParameterLookup>
  double
  estimate_critical_time_step (
    const Particles<dim>           &p,
    const std::set<unsigned int>   &wall_materials,
    const ParameterLookup          &parameters,
    const double                    impact_velocity,
    const std::function<const laws::BrittleBond::Parameters *(
      unsigned int, unsigned int)> &bonds = nullptr)
  {
    // Each kind with the number of its particles: a kind meets itself only
    // when it has two.
    std::map<std::tuple<unsigned int, double, double>, unsigned int> kinds;
    for (unsigned int i = 0; i < p.size (); ++i)
      ++kinds[{p.material[i], p.radius[i], p.mass[i]}];

    const auto side = [] (const double r, const double m) {
      return ContactSide{r, 1. / m, 1. / (inertia_factor<dim> * m)};
    };
    const ContactSide wall{std::numeric_limits<double>::infinity (), 0., 0.};

    double dt = std::numeric_limits<double>::infinity ();
    // j is a particle kind or, with infinite radius, a wall or STL surface
    // of material @p partner_material.
    const auto contact = [&] (const ContactSide &i,
                              const ContactSide &j,
                              const auto        &law,
                              const unsigned int partner_material)
    {
      Law::validate (i, j, law, impact_velocity);
      const double h =
        Law::NormalSlot::extreme (i, j, law.normal, impact_velocity).overlap;
      const double r = std::min (i.radius, j.radius);
      AssertThrow (
        h <= max_relative_overlap * r,
        dealii::ExcMessage (
          "an impact at the relative speed " +
          core::format_number (impact_velocity) +
          " m/s ('Time/Impact velocity', 0: twice the largest initial "
          "speed) between particles of radius " +
          core::format_number (i.radius) + " m and " +
          (std::isfinite (j.radius) ? core::format_number (j.radius) + " m"
                                    : "a wall or surface of material " +
                                        std::to_string (partner_material)) +
          " would overlap by " + core::format_number (h / r) +
          " of the smaller radius (limit " +
          core::format_number (max_relative_overlap) +
          "): the contact law is too soft for this speed (soft-contact "
          "assumption, section 3.3); raise the stiffness or lower the speed"));
      dt = std::min (dt, Law::critical_time_step (i, j, law, impact_velocity));
    };
    const auto bond = [&] (const ContactSide &i,
                           const ContactSide &j,
                           const unsigned int mat_i,
                           const unsigned int mat_j)
    {
      if (bonds)
        if (const laws::BrittleBond::Parameters *b = bonds (mat_i, mat_j))
          dt = std::min (dt, bond_critical_time_step (i, j, *b));
    };
    for (auto a = kinds.begin (); a != kinds.end (); ++a)
    {
      const auto [mat_a, r_a, m_a] = a->first;
      for (auto b = (a->second > 1 ? a : std::next (a)); b != kinds.end (); ++b)
      {
        const auto [mat_b, r_b, m_b] = b->first;
        contact (
          side (r_a, m_a), side (r_b, m_b), parameters (mat_a, mat_b), mat_b);
        bond (side (r_a, m_a), side (r_b, m_b), mat_a, mat_b);
      }
      for (const unsigned int mat_w : wall_materials)
      {
        contact (side (r_a, m_a), wall, parameters (mat_a, mat_w), mat_w);
        bond (side (r_a, m_a), wall, mat_a, mat_w);
      }
    }
    return dt;
  }
} // namespace demfe::dem

#endif
