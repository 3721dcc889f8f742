#include <demfe/dem/energy_balance.h>

#include <algorithm>
#include <cmath>

namespace demfe::dem
{
  template <int dim>
  void
  EnergyBalance<dim>::update (const double                               time,
                              const Particles<dim>                      &p,
                              const std::vector<dealii::Tensor<1, dim>> &v,
                              const std::vector<AngularVector<dim>>     &omega,
                              const ForceSplit<dim>                     &split,
                              const PrescribedMotions<dim> &prescribed,
                              const ContactModel<dim>      &contacts)
  {
    Powers now;
    now.contact  = contacts.contact_power (v, omega);
    now.external = now.contact.surfaces;
    kinetic      = 0.;
    // Powers of the particles inserted now (indices from first_inserted on,
    // not overlapping: no contact power): the sums up to them, subtracted
    // from the totals below.
    Powers fresh;
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      if (started && i == first_inserted)
      {
        fresh         = now;
        fresh.contact = ContactPower ();
        inserted -= kinetic;
      }
      if (p.inverse_inertia[i] > 0.)
      {
        kinetic += 0.5 * omega[i].norm_square () / p.inverse_inertia[i];
        now.external += split.load_torque[i] * omega[i];
        now.background -= (p.torque[i] - split.undamped_torque[i]) * omega[i];
      }
      if (prescribed.is_driven (i))
      {
        // The driver moves the particle against what the others exert on
        // it; its own inertia and loads are the driver's business.
        now.external -= (split.undamped_force[i] - split.load_force[i]) * v[i];
        continue;
      }
      if (p.inverse_mass[i] > 0.)
        kinetic += 0.5 * v[i].norm_square () / p.inverse_mass[i];
      now.external += split.load_force[i] * v[i];
      now.background -= (p.force[i] - split.undamped_force[i]) * v[i];
    }
    if (started && first_inserted < p.size ())
    {
      inserted += kinetic;
      fresh.external   = now.external - fresh.external;
      fresh.background = now.background - fresh.background;
    }
    first_inserted = std::numeric_limits<unsigned int>::max ();
    stored         = contacts.stored_energy ();
    if (!started)
    {
      kinetic_0 = kinetic;
      stored_0  = stored;
      started   = true;
    }
    else
    {
      // Trapezoidal rule over [previous_time, time].
      const double half_dt = 0.5 * (time - previous_time);
      const auto   add     = [half_dt] (double &total, double a, double b)
      { total += half_dt * (a + b); };
      add (work.normal_elastic,
           previous.contact.normal_elastic,
           now.contact.normal_elastic);
      add (work.normal_damping,
           previous.contact.normal_damping,
           now.contact.normal_damping);
      add (
        work.tangential, previous.contact.tangential, now.contact.tangential);
      add (work.rolling, previous.contact.rolling, now.contact.rolling);
      add (work.bond, previous.contact.bond, now.contact.bond);
      add (work.external, previous.external, now.external - fresh.external);
      add (work.surfaces, previous.contact.surfaces, now.contact.surfaces);
      add (work.background,
           previous.background,
           now.background - fresh.background);
    }
    slip_work += contacts.slip_dissipation ();
    previous       = now;
    previous_time  = time;
    largest_energy = std::max (
      {largest_energy,
       kinetic + stored.total (),
       kinetic_0 + stored_0.total () + std::abs (work.external) + inserted});
  }

  template <int dim>
  void
  EnergyBalance<dim>::note_inserted (const unsigned int first)
  {
    first_inserted = std::min (first_inserted, first);
  }

  template <int dim>
  void
  EnergyBalance<dim>::remove (const Particles<dim>         &p,
                              const std::vector<bool>      &removed,
                              const PrescribedMotions<dim> &prescribed,
                              const StoredEnergy           &stored_leaving)
  {
    unsigned int kept_before_inserted = 0;
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      if (!removed[i])
      {
        kept_before_inserted += i < first_inserted;
        continue;
      }
      // Before the first update, and for particles inserted since the last
      // one, nothing was booked.
      if (!started || i >= first_inserted)
        continue;
      if (p.inverse_inertia[i] > 0.)
        removed_kinetic +=
          0.5 * p.angular_velocity[i].norm_square () / p.inverse_inertia[i];
      if (!prescribed.is_driven (i) && p.inverse_mass[i] > 0.)
        removed_kinetic +=
          0.5 * p.velocity[i].norm_square () / p.inverse_mass[i];
    }
    if (first_inserted != std::numeric_limits<unsigned int>::max ())
      first_inserted = kept_before_inserted;
    if (started)
      removed_stored += stored_leaving;
  }

  template <int dim>
  double
  EnergyBalance<dim>::dissipated () const
  {
    return work.normal_damping + work.background +
           dissipated_by (work.normal_elastic, &StoredEnergy::normal) +
           dissipated_by (work.tangential, &StoredEnergy::tangential) +
           dissipated_by (work.rolling, &StoredEnergy::rolling) +
           dissipated_by (work.bond, &StoredEnergy::bond);
  }

  template <int dim>
  double
  EnergyBalance<dim>::balance_error () const
  {
    return kinetic + stored.total () + dissipated () + removed_kinetic +
           removed_stored.total () -
           (kinetic_0 + stored_0.total () + work.external + inserted);
  }

  template <int dim>
  double
  EnergyBalance<dim>::relative_balance_error () const
  {
    return largest_energy > 0. ? std::abs (balance_error ()) / largest_energy
                               : 0.;
  }

  template <int dim>
  std::vector<std::string>
  EnergyBalance<dim>::columns ()
  {
    return {"energy_kinetic",
            "energy_stored",
            "dissipated_damping",
            "dissipated_friction",
            "dissipated_plastic",
            "dissipated_rolling",
            "dissipated_bond_breakage",
            "dissipated_background",
            "work_external",
            "energy_balance_error",
            "energy_inserted",
            "energy_removed"};
  }

  template <int dim>
  std::vector<double>
  EnergyBalance<dim>::row () const
  {
    return {kinetic,
            stored.total (),
            work.normal_damping,
            dissipated_by (work.tangential, &StoredEnergy::tangential),
            dissipated_by (work.normal_elastic, &StoredEnergy::normal),
            dissipated_by (work.rolling, &StoredEnergy::rolling),
            dissipated_by (work.bond, &StoredEnergy::bond),
            work.background,
            work.external,
            balance_error (),
            inserted,
            removed_kinetic + removed_stored.total ()};
  }

  template <int dim>
  nlohmann::json
  EnergyBalance<dim>::summary () const
  {
    const std::vector<std::string> names  = columns ();
    const std::vector<double>      values = row ();
    nlohmann::json                 j;
    for (unsigned int c = 0; c < names.size (); ++c)
      j[names[c]] = values[c];
    j["energy_kinetic_initial"]        = kinetic_0;
    j["energy_stored_initial"]         = stored_0.total ();
    j["energy_stored_normal"]          = stored.normal;
    j["energy_stored_tangential"]      = stored.tangential;
    j["energy_stored_rolling"]         = stored.rolling;
    j["energy_stored_bond"]            = stored.bond;
    j["slip_work_of_return_mapping"]   = slip_work;
    j["work_moving_surfaces"]          = work.surfaces;
    j["energy_removed_kinetic"]        = removed_kinetic;
    j["energy_removed_stored"]         = removed_stored.total ();
    j["relative_energy_balance_error"] = relative_balance_error ();
    return j;
  }

  template <int dim>
  void
  EnergyBalance<dim>::save (CheckpointWriter &out) const
  {
    out.put (started);
    out.put (previous_time);
    out.put (previous);
    out.put (work);
    out.put (slip_work);
    out.put (kinetic);
    out.put (kinetic_0);
    out.put (stored);
    out.put (stored_0);
    out.put (largest_energy);
    out.put (inserted);
    out.put (first_inserted);
    out.put (removed_kinetic);
    out.put (removed_stored);
  }

  template <int dim>
  void
  EnergyBalance<dim>::load (CheckpointReader &in)
  {
    in.get (started);
    in.get (previous_time);
    in.get (previous);
    in.get (work);
    in.get (slip_work);
    in.get (kinetic);
    in.get (kinetic_0);
    in.get (stored);
    in.get (stored_0);
    in.get (largest_energy);
    in.get (inserted);
    in.get (first_inserted);
    in.get (removed_kinetic);
    in.get (removed_stored);
  }

  template class EnergyBalance<2>;
  template class EnergyBalance<3>;
} // namespace demfe::dem
