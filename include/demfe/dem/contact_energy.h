#ifndef demfe_dem_contact_energy_h
#define demfe_dem_contact_energy_h

namespace demfe::dem
{
  /// Elastic energy the contacts store now, per slot.
  struct StoredEnergy
  {
    double normal     = 0.;
    double tangential = 0.;
    double rolling    = 0.;
    double bond       = 0.;

    StoredEnergy &
    operator+= (const StoredEnergy &o)
    {
      normal += o.normal;
      tangential += o.tangential;
      rolling += o.rolling;
      bond += o.bond;
      return *this;
    }

    StoredEnergy &
    operator*= (const double s)
    {
      normal *= s;
      tangential *= s;
      rolling *= s;
      bond *= s;
      return *this;
    }

    double
    total () const
    {
      return normal + tangential + rolling + bond;
    }
  };

  /**
   * Power the contacts absorb from the particles, per force component:
   * F_n^e v_rn, F_n^d v_rn, F_t . v_rt and -T . omega_r with the force and
   * moment on i (eqs. 25-26, 109), and the bonds' F . v_r. It is minus the
   * power the contact delivers to its two sides. Integrated over time, a
   * component's work minus what it stores is what it dissipated.
   */
  /// What the thermal model needs of a contact evaluated this step.
  struct HeatRecord
  {
    unsigned int i;
    /// Partner particle, or wall index when @p wall.
    unsigned int j;
    bool         wall;
    /// R* (eq. 56), for A_cont of eq. 126.
    double effective_radius;
    /// Slip work of this step (eqs. 41-43), the source of eq. 134.
    double slip_work;

    /// The members for a checkpoint, without the padding after wall.
    template <typename Archive, typename Record>
    static void
    checkpoint_fields (Archive &a, Record &r)
    {
      a.fields (r.i, r.j, r.wall, r.effective_radius, r.slip_work);
    }
  };

  struct ContactPower
  {
    double normal_elastic = 0.;
    double normal_damping = 0.;
    double tangential     = 0.;
    double rolling        = 0.;
    double bond           = 0.;
    /// Power moving surfaces deliver through their contacts, F_i . v_wall
    /// with F_i the force on the particle (part of the external work).
    double surfaces = 0.;
  };
} // namespace demfe::dem

#endif
