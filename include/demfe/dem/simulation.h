#ifndef demfe_dem_simulation_h
#define demfe_dem_simulation_h

#include <demfe/dem/contact_model.h>
#include <demfe/dem/external_loads.h>
#include <demfe/dem/insertion.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/thermal_model.h>

#include <nlohmann/json.hpp>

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
   */
  template <int dim> class Simulation
  {
  public:
    explicit Simulation (const SceneParameters<dim> &parameters);

    /// Run; returns the content of summary.json.
    nlohmann::json
    run ();

    double
    critical_time_step () const;

    double
    time_step () const;

    unsigned long
    n_steps () const;

    /// A one-line description of the scene and its time step.
    std::string
    description () const;

  private:
    nlohmann::json
    run_engine ();

    SceneParameters<dim>   parameters;
    Particles<dim>         particles;
    ExternalLoads<dim>     loads;
    PrescribedMotions<dim> prescribed;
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
    /// Pouring during the run, when the scene asks for it.
    std::unique_ptr<Insertion<dim>> pouring;
    /// The checked payload of Restart/File, read before anything is written.
    std::string restart_payload;
  };
} // namespace demfe::dem

#endif
