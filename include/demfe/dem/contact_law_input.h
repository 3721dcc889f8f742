#ifndef demfe_dem_contact_law_input_h
#define demfe_dem_contact_law_input_h

namespace demfe::dem
{
  /// The slots a contact law is composed of (DESIGN.md section 4). Each
  /// choice has one string <-> enum mapping, in contact_law_registry.h.
  enum class NormalForceModel
  {
    linear
  };

  enum class NormalDampingModel
  {
    none,
    linear
  };

  enum class TangentialForceModel
  {
    none,
    coulomb
  };

  /// How the damping of the normal dashpot is given.
  enum class DampingInput
  {
    restitution,
    ratio
  };

  struct ContactLawChoice
  {
    NormalForceModel     normal     = NormalForceModel::linear;
    NormalDampingModel   damping    = NormalDampingModel::linear;
    TangentialForceModel tangential = TangentialForceModel::coulomb;
  };

  /// @brief The contact-law values read from the prm (section "Contact law").
  struct ContactLawInput
  {
    ContactLawChoice choice;
    /// k_n given directly; 0 means "from E and alpha" (eqs. 52-54).
    double       normal_stiffness = 0.;
    DampingInput damping_input    = DampingInput::restitution;
    /// e of eq. 63, converted to the damping ratio by eq. 62.
    double restitution = 1.;
    /// zeta of eq. 59.
    double damping_ratio = 0.;
    /// beta = k_t / k_n (eq. 58).
    double tangential_stiffness_ratio = 1.;
    /// mu of eq. 27.
    double friction = 0.;
  };
} // namespace demfe::dem

#endif
