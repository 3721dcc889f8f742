#ifndef demfe_dem_simulation_h
#define demfe_dem_simulation_h

#include <demfe/dem/contact_model.h>
#include <demfe/dem/external_loads.h>
#include <demfe/dem/insertion.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/surface_mesh.h>
#include <demfe/dem/surface_motion.h>
#include <demfe/dem/thermal_model.h>
#include <demfe/dem/wall_motion.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>

namespace demfe::dem
{
  /**
   * @brief A DEM scene set up from its parameters and run with the composed
   * contact law the prm selects. Construction checks everything that can be
   * checked before the run (including the time step against the critical
   * one) and writes nothing; run() creates the output directory, steps to the
   * end time and writes history.csv, summary.json and the VTU/PVD snapshots.
   *
   * A coupling drives it through the accessors and the two hooks: each step
   * (step 0 included) the surfaces are moved to the step time, then
   * before_forces(step, t) runs, the forces are computed, and
   * after_forces(step, t) runs; when it returns false, the run ends after
   * this step (status "completed", end time t).
   */
  template <int dim> class Simulation
  {
  public:
    /// @p extra_surfaces follow the prm's (a coupling's FE boundaries);
    /// they count for the critical time step.
    explicit Simulation (
      const SceneParameters<dim>          &parameters,
      const std::vector<SurfaceMesh<dim>> &extra_surfaces = {});

    /// As above, taking over @p parameters: the particle input list (about
    /// 240 B per particle) is then not copied, so that it and a copy do not
    /// both count in the peak memory of a large bed.
    explicit Simulation (
      SceneParameters<dim>               &&parameters,
      const std::vector<SurfaceMesh<dim>> &extra_surfaces = {});

    /// The scene's parameters, without the particle input list, which the
    /// particles replace.
    const SceneParameters<dim> &
    scene () const;

    /// Run; returns the content of summary.json. The output directory is
    /// made once the state at t = 0 (or the restored one) passed its checks.
    nlohmann::json
    run ();

    double
    critical_time_step () const;

    double
    time_step () const;

    /// Scale the external loads (gravity, prescribed forces and moments)
    /// by @p factor from the next step on: load increments.
    void
    set_load_factor (const double factor);

    unsigned long
    n_steps () const;

    /// A one-line description of the scene and its time step.
    std::string
    description () const;

    /// The surface walls (the prm's first, then any the owner appends
    /// before run(); the contact and thermal models keep a pointer to it).
    std::vector<SurfaceMesh<dim>> &
    surface_meshes ();

    ContactModel<dim> &
    contact_model ();

    Particles<dim> &
    particle_data ();

    /// nullptr unless the scene enables thermal physics.
    ThermalModel<dim> *
    thermal_model ();

    std::function<void (unsigned long step, double time)> before_forces;
    std::function<bool (unsigned long step, double time)> after_forces;

    /// Whether run() answers the requests of core/run_requests.h (stop,
    /// checkpoint). An owner whose state a DEM checkpoint does not hold (a
    /// coupling, whose ranks must also agree on the step) answers them
    /// itself and ends the run through after_forces.
    bool answer_run_requests = true;

  private:
    SceneParameters<dim>          parameters;
    Particles<dim>                particles;
    ExternalLoads<dim>            loads;
    PrescribedMotions<dim>        prescribed;
    std::vector<SurfaceMesh<dim>> surfaces;
    SurfaceMotions<dim>           surface_motions;
    /// The analytic walls at the current step, and how they move.
    std::vector<Wall<dim>> walls;
    WallMotions<dim>       wall_motions;
    /// Relative speed the critical step of Hertz-type laws assumes.
    double                             impact_velocity;
    std::unique_ptr<ContactModel<dim>> contacts;
    double                             dt_critical;
    double                             dt;
    unsigned long                      steps;
    /// Thermal physics, when the scene enables it: the model, its update
    /// interval in mechanical steps and the limits it was chosen from.
    std::unique_ptr<ThermalModel<dim>> thermal;
    unsigned int                       thermal_interval  = 0;
    double                             thermal_critical  = 0.;
    double                             thermal_continuum = 0.;
    /// Threads of the pair loop (Parallel/Threads).
    unsigned int threads = 1;
    /// Pouring during the run, when the scene asks for it.
    std::unique_ptr<Insertion<dim>> pouring;
    /// The checked payload of Restart/File, read before anything is written.
    std::string restart_payload;
    /// What a checkpoint must share with the scene that restarts from it,
    /// as "key = value" lines: the particles at t = 0, the materials and the
    /// law slots (two laws' histories may have the same bytes and another
    /// meaning, a Coulomb force and a Mindlin displacement, say).
    std::vector<std::string> checkpoint_scene;
  };
} // namespace demfe::dem

#endif
