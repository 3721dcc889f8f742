#ifndef demfe_coupling_coupled_parameters_h
#define demfe_coupling_coupled_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace demfe::coupling
{
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  /**
   * @brief Input of `demfe-coupled`: the DEM scene and the FE body are two
   * ordinary prm files (each runnable on its own by demfe-dem / demfe-fem);
   * this file names them and says how they meet. The FE problem chooses the
   * scheme: elastodynamics gives the staggered explicit scheme, dynamic
   * relaxation the damped pseudo-dynamics to equilibrium, elasticity the
   * staggered static iteration; a heat file adds conduction.
   */
  struct CoupledParameters
  {
    std::string  prm_file;
    unsigned int dimension;
    /// The DEM scene, the FE mechanics problem, the FE heat problem (an
    /// empty name: that side is absent; mechanics or heat must be given).
    std::string dem_file;
    std::string mechanics_file;
    std::string heat_file;
    /// Applied after reading each file (keys of that file, e.g. from tests).
    Overrides dem_overrides;
    Overrides mechanics_overrides;
    Overrides heat_overrides;

    std::set<unsigned int> boundary_ids;
    /// DEM material index of the FE body's surface.
    unsigned int surface_material;
    /// DEM steps per FE step; 0: as many as the FE critical step allows.
    unsigned int sub_steps;
    double       end_time;

    // Quasi-static (dynamic relaxation and static iteration).
    double        tolerance;
    unsigned long max_fe_steps;
    bool          mass_scaling;
    /// The external loads (the particles' gravity and prescribed forces,
    /// the FE body force and tractions) applied in this many equal steps,
    /// each relaxed to the tolerance.
    unsigned int load_increments;

    std::string         output_directory;
    unsigned int        snapshot_interval;
    unsigned int        history_interval;
    std::vector<double> probe_point;
  };

  void
  declare_coupled_parameters (dealii::ParameterHandler &prm);

  /// Read and check @p prm_file. Overrides whose path starts with "DEM/",
  /// "Mechanics/" or "Heat/" go to that file (the prefix removed), the
  /// others to this one.
  CoupledParameters
  read_coupled_parameters (const std::string &prm_file,
                           const Overrides   &overrides = {});
} // namespace demfe::coupling

#endif
