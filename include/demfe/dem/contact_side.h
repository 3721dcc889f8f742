#ifndef demfe_dem_contact_side_h
#define demfe_dem_contact_side_h

namespace demfe::dem
{
  /// Translational and rotational inertia of one side of a contact, as the
  /// critical time step needs them; a wall has infinite radius and zero
  /// inverse masses.
  struct ContactSide
  {
    double radius;
    double inverse_mass;
    /// R^2 / J: how a force at the surface accelerates the surface by rotation.
    double inverse_rotational_mass;
  };

  /// R* of eq. 56 (R_i for a wall).
  inline double
  effective_radius (const ContactSide &i, const ContactSide &j)
  {
    return 1. / (1. / i.radius + 1. / j.radius);
  }

  /// m* of eq. 61 (m_i for a wall).
  inline double
  effective_mass (const ContactSide &i, const ContactSide &j)
  {
    return 1. / (i.inverse_mass + j.inverse_mass);
  }
} // namespace demfe::dem

#endif
