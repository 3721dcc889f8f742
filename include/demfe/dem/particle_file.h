#ifndef demfe_dem_particle_file_h
#define demfe_dem_particle_file_h

#include <demfe/dem/particles.h>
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

  /**
   * @brief Write particles @p p to @p file in the form read_particle_file()
   * reads: a header x, y[, z], r, vx, vy[, vz], wx, wy, wz (wz only in 2D),
   * material, then one line per particle in the order of the global ids.
   * The velocities are @p velocity and @p angular_velocity, one per index
   * of @p p (a run passes the synchronized u'^n and omega^n, not the
   * staggered half-step values it keeps). 17 significant digits, so reading
   * the file back gives the same doubles. Written to "<file>.tmp" and
   * renamed: a failed write leaves no partial file under the name.
   */
  template <int dim>
  void
  write_particle_file (const std::string                         &file,
                       const Particles<dim>                      &p,
                       const std::vector<dealii::Tensor<1, dim>> &velocity,
                       const std::vector<AngularVector<dim>> &angular_velocity);
} // namespace demfe::dem

#endif
