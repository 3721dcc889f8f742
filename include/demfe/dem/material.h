#ifndef demfe_dem_material_h
#define demfe_dem_material_h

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
  };
} // namespace demfe::dem

#endif
