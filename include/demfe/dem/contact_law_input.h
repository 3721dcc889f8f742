#ifndef demfe_dem_contact_law_input_h
#define demfe_dem_contact_law_input_h

namespace demfe::dem
{
  /// The slots a contact law is composed of (DESIGN.md section 4). Each
  /// choice has one string <-> enum mapping, in contact_law_registry.h.
  enum class NormalForceModel
  {
    linear,
    hertz,
    walton_braun,
    thornton,
    storakers
  };

  /// Unloading stiffness of the Walton-Braun law (eqs. 78-80).
  enum class WaltonBraunUnloading
  {
    constant,
    force,
    overlap
  };

  enum class NormalDampingModel
  {
    none,
    linear,
    hunt_crossley
  };

  enum class TangentialForceModel
  {
    none,
    coulomb,
    mindlin
  };

  enum class RollingResistanceModel
  {
    none,
    elastic_plastic
  };

  /// How the damping of the normal dashpot is given.
  enum class DampingInput
  {
    restitution,
    ratio
  };

  struct ContactLawChoice
  {
    NormalForceModel       normal     = NormalForceModel::linear;
    NormalDampingModel     damping    = NormalDampingModel::linear;
    TangentialForceModel   tangential = TangentialForceModel::coulomb;
    RollingResistanceModel rolling    = RollingResistanceModel::none;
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
    /// Exponents p (overlap) and q (velocity) of the Hunt-Crossley dashpot
    /// (eq. 67); Tsuji's p = 1/4, q = 1 (eq. 68) by default.
    double hunt_crossley_p = 0.25;
    double hunt_crossley_q = 1.;
    /// Scale the Mindlin stiffness by 2/3 (Di Renzo and Di Maio, eq. 75).
    bool mindlin_two_thirds = false;
    /// Cut the total normal force at zero instead of letting the dashpot
    /// pull the particles together at the end of a collision.
    bool clip_tension = false;
    /// Uniaxial yield stress sigma_Y (eqs. 86-87, 98).
    double yield_stress = 200e6;
    /// Thornton: contact yield stress sigma_y, or 0 for A_Y sigma_Y (eq. 98).
    double contact_yield_stress = 0.;
    double yield_stress_factor  = 1.61;
    /// Storakers: Hollomon exponent m and constant sigma_0 (eq. 83); 0 for
    /// sigma_0 from the yield point (sigma_Y / E, sigma_Y).
    double hardening_exponent = 0.;
    double hollomon_constant  = 0.;
    /// Rolling and twisting resistance (section 5): a_s (eq. 119), a_n
    /// (eq. 116), and the rotational springs as factors of k_n R*^2.
    /// Cohesive bonds (section 4.6): created at t = 0 between particles
    /// whose gap is at most bond_gap; stiffness (0: eqs. 52-54), k_t / k_n,
    /// strengths R_n (eq. 107) and R_t (eq. 108).
    bool   bonds                           = false;
    double bond_gap                        = 0.;
    double bond_normal_stiffness           = 0.;
    double bond_tangential_stiffness_ratio = 1.;
    double bond_normal_strength            = 0.;
    double bond_tangential_strength        = 0.;
    double rolling_resistance_length       = 0.;
    double twisting_resistance_length      = 0.;
    double rolling_stiffness_factor        = 1.;
    double twisting_stiffness_factor       = 1.;
    /// Walton-Braun: k_L from eq. 87 instead of k_n, the unloading rule,
    /// the constant k_U and S, B of eqs. 79-80.
    bool                 walton_braun_eq87      = false;
    WaltonBraunUnloading walton_braun_unloading = WaltonBraunUnloading::force;
    double               walton_braun_unloading_stiffness = 0.;
    double               walton_braun_s                   = 0.;
    double               walton_braun_b                   = 0.;
  };
} // namespace demfe::dem

#endif
