#ifndef demfe_dem_energy_balance_h
#define demfe_dem_energy_balance_h

#include <deal.II/base/tensor.h>

#include <demfe/dem/checkpoint.h>
#include <demfe/dem/contact_energy.h>
#include <demfe/dem/contact_model.h>
#include <demfe/dem/external_loads.h>
#include <demfe/dem/particles.h>

#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <vector>

namespace demfe::dem
{
  /// The forces of one step, split by origin, for the energy balance.
  template <int dim> struct ForceSplit
  {
    /// Gravity and prescribed loads (ExternalLoads::apply).
    std::vector<dealii::Tensor<1, dim>> load_force;
    std::vector<AngularVector<dim>>     load_torque;
    /// Loads plus contacts, before background damping.
    std::vector<dealii::Tensor<1, dim>> undamped_force;
    std::vector<AngularVector<dim>>     undamped_torque;
  };

  /**
   * @brief Energy bookkeeping of a run: kinetic energy, the elastic energy
   * the contacts store, the energy each mechanism dissipated (normal
   * damping, friction, plasticity, rolling resistance, bond breakage,
   * background damping) and the work of the external loads, prescribed
   * motions and moving surfaces. Powers are evaluated at the integer steps
   * with the velocities synchronized with the forces, u'^n = u'^{n-1/2} +
   * dt/2 F^n/m, and integrated by the trapezoidal rule, so the balance
   *   E_kin + E_stored + E_dissipated = E_kin^0 + E_stored^0 + W_external
   *                                     + E_inserted
   * (E_inserted: the kinetic energy particles poured in brought) holds to the
   * second order of the step. A component's dissipation is its work minus the
   * change of what it stores; the friction return mapping's own slip work is
   * summed beside it as a check. What removed particles and their contacts
   * take away, E_removed, joins the left-hand side (remove()).
   */
  template <int dim> class EnergyBalance
  {
  public:
    /// Account for the step at @p time whose forces @p p holds.
    void
    update (const double                               time,
            const Particles<dim>                      &p,
            const std::vector<dealii::Tensor<1, dim>> &v,
            const std::vector<AngularVector<dim>>     &omega,
            const ForceSplit<dim>                     &split,
            const PrescribedMotions<dim>              &prescribed,
            const ContactModel<dim>                   &contacts);

    /// Particles from index @p first on were inserted at the next update's
    /// time: their kinetic energy then counts as inserted energy, and their
    /// powers start there (no share of the interval before).
    void
    note_inserted (const unsigned int first);

    /**
     * The particles flagged in @p removed go before the forces of this step
     * are computed, and their contacts with them, which stored
     * @p stored_leaving at the last update. A particle takes the kinetic
     * energy of its half-step velocities u'^{n-1/2}, omega^{n-1/2} (for a
     * driven particle only the rotation's). The last update's powers stay
     * booked in full, the next one's lack it: the trapezoidal rule gave it
     * dt/2 F^{n-1} . u'^{n-1}, which the half-step energy exceeds by
     * dt^2 |F^{n-1}|^2 / (8 m), the remainder the balance carried for it
     * (see test energy_balance). So a particle that started force-free
     * leaves the balance as if it had never been there, and its surviving
     * partners keep theirs.
     */
    void
    remove (const Particles<dim>         &p,
            const std::vector<bool>      &removed,
            const PrescribedMotions<dim> &prescribed,
            const StoredEnergy           &stored_leaving);

    /// Column names and values of the history.csv row.
    static std::vector<std::string>
    columns ();

    std::vector<double>
    row () const;

    /// (E_kin + E_stored + E_dissipated) - (E^0 + W_external).
    double
    balance_error () const;

    /// |balance_error()| over the largest energy in play so far.
    double
    relative_balance_error () const;

    nlohmann::json
    summary () const;

    /// Accumulators and the powers of the last step, for a restart.
    void
    save (CheckpointWriter &out) const;

    void
    load (CheckpointReader &in);

    /// The largest of kinetic + stored energy, E^0 and W_external so far.
    double
    largest_energy_in_play () const
    {
      return largest_energy;
    }

    /// Energy dissipated by all mechanisms so far; negative when a contact
    /// returned more than it took (energy created, a blow-up signal).
    double
    dissipated () const;

  private:
    /// Powers of one step (W).
    struct Powers
    {
      ContactPower contact;
      double       external   = 0.;
      double       background = 0.;
    };

    struct Totals
    {
      double normal_elastic = 0.;
      double normal_damping = 0.;
      double tangential     = 0.;
      double rolling        = 0.;
      double bond           = 0.;
      double external       = 0.;
      double background     = 0.;
      /// The part of external that moving surfaces did.
      double surfaces = 0.;
    };

    bool         started = false;
    double       previous_time;
    Powers       previous;
    Totals       work;
    double       slip_work = 0.;
    double       kinetic   = 0.;
    double       kinetic_0 = 0.;
    StoredEnergy stored;
    StoredEnergy stored_0;
    double       largest_energy = 0.;
    double       inserted       = 0.;
    unsigned int first_inserted = std::numeric_limits<unsigned int>::max ();
    /// Kinetic energy removed particles took away.
    double removed_kinetic = 0.;
    /// Per slot, the energy removed contacts stored when they went.
    StoredEnergy removed_stored;

    /// What the slot of @p work dissipated: its work minus the change of what
    /// it stores, and minus what removals took out of it.
    double
    dissipated_by (const double work, double StoredEnergy::*slot) const
    {
      return work - (stored.*slot - stored_0.*slot) - removed_stored.*slot;
    }
  };
} // namespace demfe::dem

#endif
