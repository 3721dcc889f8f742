#ifndef demfe_dem_particle_file_h
#define demfe_dem_particle_file_h

#include <demfe/dem/scene_parameters.h>

#include <string>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief Read particles from a CSV file, one per line (comma, semicolon,
   * tab or blank separated; lines starting with '#' are skipped). Scenes of
   * tens of thousands of particles need this: a prm subsection per particle
   * parses too slowly.
   *
   * A first line that is not numeric is a header naming the columns, in
   * any order: x, y[, z], r (or radius) are required; vx, vy[, vz] the
   * velocity, wx, wy, wz the angular velocity (wz only in 2D) and material
   * the material index are optional and default to zero. Without a header
   * the number of values on a line tells its columns: x, y[, z], r
   * [, material], or x, y[, z], r, vx, vy[, vz], wx, wy, wz (wz in 2D)
   * [, material]. The other fields take the defaults of a 'Particle k'
   * subsection (free, no loads, @p temperature).
   *
   * Every bad value stops with the file, line, value and allowed range, an
   * unknown or repeated column with the allowed names (@p key names the prm
   * key that gave the file).
   */
  template <int dim>
  std::vector<ParticleInput<dim>>
  read_particle_file (const std::string &file,
                      const std::string &key,
                      const unsigned int n_materials,
                      const double       temperature);
} // namespace demfe::dem

#endif
