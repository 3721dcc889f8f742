#ifndef demfe_dem_particle_file_h
#define demfe_dem_particle_file_h

#include <demfe/dem/scene_parameters.h>

#include <string>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief Read particles from a CSV file, one per line: x, y[, z], r and
   * optionally a material index (comma or blank separated; lines starting
   * with '#' and a header line that is not numeric are skipped). Scenes of
   * tens of thousands of particles need this: a prm subsection per particle
   * parses too slowly. The other fields take the defaults of a 'Particle k'
   * subsection (at rest, free, no loads, @p temperature).
   *
   * Every bad value stops with the file, line, value and allowed range
   * (@p key names the prm key that gave the file).
   */
  template <int dim>
  std::vector<ParticleInput<dim>>
  read_particle_file (const std::string &file,
                      const std::string &key,
                      const unsigned int n_materials,
                      const double       temperature);
} // namespace demfe::dem

#endif
