#ifndef demfe_dem_material_h
#define demfe_dem_material_h

#include <cmath>

namespace demfe::dem
{
  /// @brief Properties of one particle or wall material.
  struct Material
  {
    double density;
    double youngs_modulus;
    double poisson_ratio;
    /// alpha of eq. 46: the fraction of the particle cross-section that the
    /// equivalent bar of the linear stiffness model (eqs. 45-55) carries.
    double stiffness_area_fraction;
    /// Thermal properties (section 6): c [J/(kg K)], lambda [W/(m K)], the
    /// linear expansion coefficient [1/K] and the internal heat generation
    /// per volume [W/m^3].
    double specific_heat        = 0.;
    double thermal_conductivity = 0.;
    double thermal_expansion    = 0.;
    double heat_generation      = 0.;

    /// e = sqrt(lambda rho c) (eq. 138).
    double
    effusivity () const
    {
      return std::sqrt (thermal_conductivity * density * specific_heat);
    }
  };
} // namespace demfe::dem

#endif
