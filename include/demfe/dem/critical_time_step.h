#ifndef demfe_dem_critical_time_step_h
#define demfe_dem_critical_time_step_h

#include <demfe/dem/contact_law.h>
#include <demfe/dem/particles.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace demfe::dem
{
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
  template <int dim, typename Law, typename ParameterLookup>
  double
  estimate_critical_time_step (const Particles<dim>         &p,
                               const std::set<unsigned int> &wall_materials,
                               const ParameterLookup        &parameters,
                               const double                  impact_velocity)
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

    double     dt = std::numeric_limits<double>::infinity ();
    const auto contact =
      [&] (const ContactSide &i, const ContactSide &j, const auto &law)
    {
      Law::validate (i, j, law, impact_velocity);
      dt = std::min (dt, Law::critical_time_step (i, j, law, impact_velocity));
    };
    for (auto a = kinds.begin (); a != kinds.end (); ++a)
    {
      const auto [mat_a, r_a, m_a] = a->first;
      for (auto b = (a->second > 1 ? a : std::next (a)); b != kinds.end (); ++b)
      {
        const auto [mat_b, r_b, m_b] = b->first;
        contact (side (r_a, m_a), side (r_b, m_b), parameters (mat_a, mat_b));
      }
      for (const unsigned int mat_w : wall_materials)
        contact (side (r_a, m_a), wall, parameters (mat_a, mat_w));
    }
    return dt;
  }
} // namespace demfe::dem

#endif
