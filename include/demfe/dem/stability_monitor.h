#ifndef demfe_dem_stability_monitor_h
#define demfe_dem_stability_monitor_h

#include <demfe/dem/checkpoint.h>
#include <demfe/dem/contact_model.h>
#include <demfe/dem/energy_balance.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/walls.h>

#include <nlohmann/json.hpp>

#include <vector>

namespace demfe::dem
{
  /**
   * @brief Runtime checks of a run's stability, after each step's forces.
   * The estimate of eqs. 14-16 before the run bounds the stiffness of
   * Hertz-type laws by an impact at `Time/Impact velocity`; a contact that
   * grows stiffer (a static load, a faster impact) lowers its own critical
   * step. The monitor evaluates that step for the stiffest contact of the
   * step and keeps the step within Safety factor of it (`Time/Adaptive
   * time step`), or stops with a message when it falls below the step. A
   * growing energy balance error, the other signature of a blow-up, stops the
   * run too.
   */
  template <int dim> class StabilityMonitor
  {
  public:
    StabilityMonitor (const SceneParameters<dim> &parameters,
                      const double                impact_velocity);

    /// The step to take after time @p t. With adaptive stepping, at most
    /// Safety factor times the stiffest contact's critical step; otherwise
    /// @p dt, and throws when that critical step fell below @p dt.
    double
    next_time_step (const double                  t,
                    const double                  dt,
                    const ContactModel<dim>      &contacts,
                    const Particles<dim>         &p,
                    const std::vector<Wall<dim>> &walls);

    /// Throws when the relative balance error stays above the prm's limit
    /// for several steps in a row.
    void
    check_energy (const double t, const EnergyBalance<dim> &energy);

    nlohmann::json
    summary () const;

    /// The counters (time step reductions, steps in a row above the balance
    /// error limit) and the smallest contact critical step so far.
    void
    save (CheckpointWriter &out) const;

    void
    load (CheckpointReader &in);

  private:
    bool         stiffness_check;
    bool         adaptive;
    double       safety_factor;
    double       impact_velocity;
    double       balance_error_limit;
    unsigned int n_reductions      = 0;
    unsigned int steps_above_limit = 0;
    double       smallest_contact_critical_step;
  };

  /**
   * Change the step of the staggered central-difference scheme at t_n from
   * @p dt_old to @p dt_new: u'^{n+1/2} = u'^{n-1/2} + (dt_old + dt_new)/2
   * F^n/m. The next central_difference_step() adds dt_new F^n/m, so this
   * adds the difference, (dt_old - dt_new)/2 F^n/m (omega likewise).
   */
  template <int dim>
  void
  change_time_step (Particles<dim> &p,
                    const double    dt_old,
                    const double    dt_new);
} // namespace demfe::dem

#endif
