#ifndef demfe_dem_application_h
#define demfe_dem_application_h

#include <string>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief The DEM application: `demfe-dem file.prm` runs the scene,
   * `demfe-dem --print-parameters [2|3]` prints every key with its default
   * and documentation. Throws on any error (see core::run_guarded).
   */
  void
  run_application (const std::vector<std::string> &arguments);
} // namespace demfe::dem

#endif
