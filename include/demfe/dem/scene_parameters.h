#ifndef demfe_dem_scene_parameters_h
#define demfe_dem_scene_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/insertion_input.h>
#include <demfe/dem/material.h>
#include <demfe/dem/periodic.h>
#include <demfe/dem/surface_mesh.h>
#include <demfe/dem/vector_ops.h>
#include <demfe/dem/walls.h>

#include <string>
#include <utility>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief The sizes that shape the prm file: dimension and the numbers of
   * materials, particles and walls. Read in a first, tolerant pass so that
   * the second, strict pass can declare one subsection per item.
   */
  struct SceneCounts
  {
    unsigned int dimension = 3;
    /// False when the file leaves 'Dimension' at its default.
    bool         dimension_set = false;
    unsigned int n_materials   = 1;
    unsigned int n_particles   = 0;
    unsigned int n_walls       = 0;
    unsigned int n_cylinders   = 0;
    unsigned int n_surfaces    = 0;

    static SceneCounts
    read (const std::string &prm_file);
  };

  enum class PrescribedMotion
  {
    free,
    velocity,
    displacement
  };

  enum class BackgroundDamping
  {
    none,
    viscous,
    local
  };

  template <int dim> struct ParticleInput
  {
    dealii::Point<dim>     position;
    double                 radius;
    dealii::Tensor<1, dim> velocity;
    AngularVector<dim>     angular_velocity;
    unsigned int           material;
    /// Muparser expressions of t, components separated by ';'.
    std::string      force;
    std::string      moment;
    PrescribedMotion motion;
    std::string      prescribed;
    bool             fixed_rotation;
    /// Initial temperature [K] and external heat source [W], a function of t.
    double      temperature;
    std::string heat_source;
  };

  /// Thermal boundary of a wall: adiabatic, or at a temperature [K] given as
  /// a function of t; @p key is the wall's prm subsection.
  struct WallThermalInput
  {
    bool        adiabatic;
    std::string temperature;
    std::string key;
  };

  /// Motion of an analytic wall as muparser functions of t: the
  /// translation velocity of its point and its angular velocity (a plane:
  /// about its point, rotation_dim components; a cylinder: the speed about
  /// its axis); "0" for a wall at rest. The keys are the prm entries they
  /// came from (the Box planes have no angular one: empty).
  struct WallMotionInput
  {
    std::string velocity;
    std::string angular_speed;
    std::string velocity_key;
    std::string angular_key;
  };

  /// A surface wall of the prm: its mesh at t = 0 and a rigid motion, the
  /// translation velocity and the angular velocity about the moving
  /// centre as muparser functions of t.
  template <int dim> struct SurfaceInput
  {
    SurfaceMesh<dim>   mesh;
    std::string        velocity;
    std::string        angular_velocity;
    dealii::Point<dim> centre;
    WallThermalInput   thermal;
  };

  /// Thermal physics of section 6, off unless enabled.
  struct ThermalInput
  {
    bool enabled = false;
    /// H = h_cont beta R*^2 (eqs. 125-126) instead of a given H (eq. 127).
    bool   conductance_from_area   = false;
    double contact_conductance     = 0.;
    double conductance_coefficient = 0.;
    double contact_area_factor     = 0.;
    /// chi of eq. 134.
    double friction_heat_fraction = 0.;
    double ambient_temperature    = 0.;
    double convection_coefficient = 0.;
    double emissivity             = 0.;
    bool   thermal_expansion      = false;
    /// Mechanical steps per thermal update; 0: the largest stable one.
    unsigned int update_interval = 0;
    /// The parameter the messages name for update_interval: a coupled run
    /// with heat sets the interval to its sub-steps when the prm gives 0.
    std::string update_interval_key       = "Thermal/Update interval";
    double      safety_factor             = 0.5;
    bool        allow_step_above_critical = false;
    /// Factors on E, mu and H as muparser functions of the contact's
    /// temperature T; "1": no temperature dependence.
    std::string youngs_modulus_factor = "1";
    std::string friction_factor       = "1";
    std::string conductance_factor    = "1";
  };

  /// A contact to probe: particle @p first with particle @p second, or with
  /// wall @p second when @p with_wall.
  struct ContactProbeInput
  {
    unsigned int first;
    unsigned int second;
    bool         with_wall;

    /// "c0_1" or "c0_w2", used in history.csv and summary.json.
    std::string
    label () const;
  };

  template <int dim> struct SceneParameters
  {
    std::string prm_file;

    double end_time;
    /// 0: automatic, safety_factor times the critical step.
    double time_step;
    double safety_factor;
    bool   allow_step_above_critical;
    /// For the critical time step of Hertz-type laws; 0: automatic.
    double impact_velocity;
    /// Shrink the step when a contact stiffens beyond the estimate, instead
    /// of stopping (StabilityMonitor).
    bool adaptive_time_step;
    /// Largest relative energy balance error before the run stops; 0: off.
    double balance_error_limit;

    std::string  output_directory;
    unsigned int history_interval;
    unsigned int snapshot_interval;
    /// Force chains with the snapshots (contacts.pvd).
    bool                           contact_network = false;
    double                         progress_interval;
    bool                           energy_balance;
    std::vector<unsigned int>      probe_particles;
    std::vector<ContactProbeInput> probe_contacts;
    /// Analytic walls (Wall k, Cylinder k, Box planes) in history.csv.
    std::vector<unsigned int> probe_walls;
    /// Steps between checkpoints (and one at the end); 0: none.
    unsigned int checkpoint_interval;
    /// Checkpoint to continue from; empty: start at t = 0.
    std::string restart_file;
    /// Particle CSV written in the output directory after the last step;
    /// empty: none.
    std::string final_particle_file;

    /// Verlet skin of the neighbour list [m] (section 9).
    double neighbour_skin;
    /// The skin of the contact pass's sub-list over neighbour_skin; 1: none.
    double inner_skin_fraction;
    /// Reorder the particles present at t = 0 by cells (spatial_order()).
    bool sort_particles;
    /// Move free particles under gravity alone within the contact pass
    /// (ContactModel::integrate_and_compute()).
    bool fused_step;
    /// Threads of the pair loop; 0: one per core.
    unsigned int threads;

    dealii::Tensor<1, dim> gravity;
    BackgroundDamping      background_damping;
    double                 background_damping_coefficient;
    /// Length of the cylinders in 2D (mass = rho pi R^2 L).
    double cylinder_length;

    ContactLawInput                 contact_law;
    std::vector<Material>           materials;
    std::vector<ParticleInput<dim>> particles;
    /// The Wall k planes, the Cylinder k, then the Box planes.
    std::vector<Wall<dim>>         walls;
    std::vector<WallThermalInput>  wall_thermal;
    std::vector<WallMotionInput>   wall_motion;
    std::vector<SurfaceInput<dim>> surfaces;
    /// The Box's periodic axes (Walls/Box periodic axes); none by default.
    PeriodicBoundaries<dim> periodic;
    ThermalInput            thermal;
    /// Particles inserted at t = 0 are in @p particles already; pouring
    /// happens during the run.
    InsertionInput<dim> insertion;
    /// Particles whose centre leaves [removal_lower, removal_upper] are
    /// removed (Removal/Box).
    bool               removal = false;
    dealii::Point<dim> removal_lower;
    dealii::Point<dim> removal_upper;
  };

  /// Declare every key of the DEM application for the given counts.
  void
  declare_scene_parameters (dealii::ParameterHandler &prm,
                            const SceneCounts        &counts);

  /**
   * Read and check every value: any physically invalid value stops here with
   * a message naming the key, its value and the allowed range.
   */
  template <int dim>
  SceneParameters<dim>
  parse_scene_parameters (dealii::ParameterHandler &prm,
                          const SceneCounts        &counts,
                          const std::string        &prm_file);

  /**
   * Read @p prm_file (two passes, see SceneCounts), then apply @p overrides,
   * pairs of "Section/Subsection/Key" and value, as a caller that sweeps a
   * parameter needs them.
   */
  template <int dim>
  SceneParameters<dim>
  read_scene_parameters (
    const std::string                                      &prm_file,
    const std::vector<std::pair<std::string, std::string>> &overrides = {});
} // namespace demfe::dem

#endif
