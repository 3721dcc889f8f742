#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/particle_label.h>
#include <demfe/dem/stability_monitor.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace demfe::dem
{
  template <int dim>
  StabilityMonitor<dim>::StabilityMonitor (const SceneParameters<dim> &s,
                                           const double impact_velocity)
      // A step above critical by override is the user's choice: only the
      // energy balance and the state guards watch it.
      : stiffness_check (!s.allow_step_above_critical)
      , adaptive (s.adaptive_time_step)
      , safety_factor (s.safety_factor)
      , impact_velocity (impact_velocity)
      // Thermal expansion feeds heat into the contacts' stored energy, which
      // the mechanical balance does not count as work: no energy signal then.
      , balance_error_limit (s.energy_balance && !s.thermal.thermal_expansion
                               ? s.balance_error_limit
                               : 0.)
      , smallest_contact_critical_step (
          std::numeric_limits<double>::infinity ())
  {
  }

  template <int dim>
  double
  StabilityMonitor<dim>::next_time_step (const double                  t,
                                         const double                  dt,
                                         const ContactModel<dim>      &contacts,
                                         const Particles<dim>         &p,
                                         const std::vector<Wall<dim>> &walls)
  {
    const StiffestContact c = contacts.stiffest_contact (p, walls);
    if (!c.any)
      return dt;
    smallest_contact_critical_step =
      std::min (smallest_contact_critical_step, c.critical_time_step);
    // Adaptive: keep the margin of the prm; otherwise stop only when the
    // step is above the current critical one.
    if (!stiffness_check ||
        dt <= (adaptive ? safety_factor : 1.) * c.critical_time_step)
      return dt;
    const std::string where =
      "at t = " + core::format_number (t) + " s the contact of " +
      particle_label (p, c.i) + " with " + partner_label (p, c.partner, c.j) +
      " has the tangent stiffness " + core::format_number (c.normal_stiffness) +
      " N/m at the overlap " + core::format_number (c.overlap) +
      " m; its critical time step " +
      core::format_number (c.critical_time_step) +
      " s (eqs. 14-16) is below the time step " + core::format_number (dt) +
      " s";
    AssertThrow (
      adaptive,
      dealii::ExcMessage (
        where +
        ": the contact stiffened beyond the estimate for the impact "
        "velocity " +
        core::format_number (impact_velocity) +
        " m/s; raise 'Time/Impact velocity', lower the time step, or set "
        "'Time/Adaptive time step = true'"));
    ++n_reductions;
    return safety_factor * c.critical_time_step;
  }

  template <int dim>
  void
  StabilityMonitor<dim>::check_energy (const double              t,
                                       const EnergyBalance<dim> &energy)
  {
    // The trapezoidal remainder alone can reach the limit for a few steps
    // when little energy is in play yet (a load ramped from rest: exactly
    // half of W_ext after the first step); a blow-up keeps it there.
    constexpr unsigned int steps_to_stop = 5;
    // Energy created: the balance error, or a negative dissipation (a
    // contact that returned more than it took keeps the balance closed).
    const double created =
      std::abs (energy.balance_error ()) + std::max (0., -energy.dissipated ());
    const double largest  = energy.largest_energy_in_play ();
    const double relative = largest > 0. ? created / largest : 0.;
    if (balance_error_limit == 0. || !(relative > balance_error_limit))
    {
      steps_above_limit = 0;
      return;
    }
    AssertThrow (
      ++steps_above_limit < steps_to_stop,
      dealii::ExcMessage (
        "at t = " + core::format_number (t) +
        " s the energy created (balance error " +
        core::format_number (energy.balance_error ()) +
        " J, dissipated energy " + core::format_number (energy.dissipated ()) +
        " J) is " + core::format_number (relative) +
        " of the largest energy in play, above the limit 'Time/Balance error "
        "limit' = " +
        core::format_number (balance_error_limit) + " for " +
        std::to_string (steps_to_stop) +
        " steps in a row: energy is being created, the run became unstable "
        "(time step above the critical one?)"));
  }

  template <int dim>
  nlohmann::json
  StabilityMonitor<dim>::summary () const
  {
    nlohmann::json j;
    j["adaptive"]             = adaptive;
    j["time_step_reductions"] = n_reductions;
    if (std::isfinite (smallest_contact_critical_step))
      j["smallest_contact_critical_time_step"] = smallest_contact_critical_step;
    return j;
  }

  template <int dim>
  void
  StabilityMonitor<dim>::save (CheckpointWriter &out) const
  {
    out.put (n_reductions);
    out.put (steps_above_limit);
    out.put (smallest_contact_critical_step);
  }

  template <int dim>
  void
  StabilityMonitor<dim>::load (CheckpointReader &in)
  {
    in.get (n_reductions);
    in.get (steps_above_limit);
    in.get (smallest_contact_critical_step);
  }

  template <int dim>
  void
  change_time_step (Particles<dim> &p, const double dt_old, const double dt_new)
  {
    const double kick = 0.5 * (dt_old - dt_new);
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      p.velocity[i] += kick * p.inverse_mass[i] * p.force[i];
      p.angular_velocity[i] += kick * p.inverse_inertia[i] * p.torque[i];
    }
  }

  template class StabilityMonitor<2>;
  template class StabilityMonitor<3>;
  template void
  change_time_step<2> (Particles<2> &, double, double);
  template void
  change_time_step<3> (Particles<3> &, double, double);
} // namespace demfe::dem
