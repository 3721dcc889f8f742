#ifndef demfe_dem_thermal_model_h
#define demfe_dem_thermal_model_h

#include <demfe/core/time_function.h>
#include <demfe/dem/checkpoint.h>
#include <demfe/dem/contact_energy.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/surface_mesh.h>

#include <nlohmann/json.hpp>

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief Lumped-capacitance temperatures of the particles (section 6):
   * m_i c_i dtheta_i/dt = Q_i (eq. 122) with the sources of eq. 123
   * (external, internal generation, contact conduction eqs. 125-127,
   * convection, radiation) and frictional heat (eqs. 134-139), integrated
   * by forward Euler (eq. 128) every N mechanical steps on the configuration
   * of the mechanical step (staggered scheme of section 6.5). Thermal
   * expansion updates the radii, mass conserved. Exists only when the scene
   * enables thermal physics.
   *
   * A surface contact conducts like a wall at a prescribed temperature
   * (eq. 127), the surface side at the weights-interpolated vertex
   * temperature (a surface without temperatures is adiabatic); it takes
   * its share of frictional heat by the surface material's effusivity
   * (eq. 139). What the surfaces receive is kept per contact until
   * take_surface_heat().
   */
  template <int dim> class ThermalModel
  {
  public:
    ThermalModel (const SceneParameters<dim> &scene, const Particles<dim> &p);

    /**
     * Critical step of forward Euler for the contacts @p contacts, 2 /
     * lambda_max of C^-1 K bounded by Gershgorin's circles:
     * min_i 2 m_i c_i / (2 sum_j H_ij + sum_walls H_iw + h A_i +
     * 4 eps sigma A_i theta_i^3), which is min_i m_i c_i / sum_j H_ij for a
     * network of particles alone. Infinite when nothing conducts.
     */
    double
    critical_time_step (
      const Particles<dim>                   &p,
      const std::vector<HeatRecord>          &contacts,
      const std::vector<SurfaceContact<dim>> &surface_contacts,
      unsigned int                           &particle) const;

    /// Conduct with @p surfaces from now on (the model keeps the pointer;
    /// vertex temperatures are read at each update).
    void
    set_surfaces (const std::vector<SurfaceMesh<dim>> *surfaces);

    /// The continuum estimate l_min^2 / (2 a) (eq. 129 corrected, eq. 130),
    /// with l_min = 2 R_min.
    double
    continuum_time_step (const Particles<dim> &p) const;

    /// The contacts that touch at the initial positions (before any step).
    std::vector<HeatRecord>
    initial_contacts (const Particles<dim> &p) const;

    /// Give the next particle of @p p (its index is the number of particles
    /// known so far) its thermal state.
    void
    add (const Particles<dim>     &p,
         const ParticleInput<dim> &in,
         const Material           &material);

    /// Follow a removal of particles (Particles::remove, whose @p new_index
    /// it takes): the removed ones take their heat with them, m c (theta -
    /// theta_0) and the frictional heat collected for them since the last
    /// update, which the balance books as heat_removed.
    void
    remove (const std::vector<unsigned int> &new_index);

    /// The surface contacts at the initial positions.
    std::vector<SurfaceContact<dim>>
    initial_surface_contacts (const Particles<dim> &p) const;

    /// Keep this step's frictional heat, chi times the slip work, split by
    /// effusivity (eqs. 134-139).
    void
    collect_friction (const std::vector<HeatRecord>          &contacts,
                      const std::vector<SurfaceContact<dim>> &surface_contacts);

    /// Give the particles the frictional heat collected since the last
    /// update (at the end of a run; no expansion follows).
    void
    flush_friction ();

    /// Advance the temperatures from @p time by @p dt (eq. 128) with the
    /// contacts of this step; then expand the particles.
    void
    update (const double                            time,
            const double                            dt,
            Particles<dim>                         &p,
            const std::vector<HeatRecord>          &contacts,
            const std::vector<SurfaceContact<dim>> &surface_contacts);

    /// The heat each surface contact gave its surface since the last call
    /// (conduction and frictional heat), in the order it was given; clears
    /// the list.
    std::vector<SurfaceHeat>
    take_surface_heat ();

    double
    temperature (const unsigned int i) const
    {
      return theta[i];
    }

    const std::vector<double> &
    temperatures () const
    {
      return theta;
    }

    static std::vector<std::string>
    columns ();

    std::vector<double>
    row () const;

    nlohmann::json
    summary () const;

    /// Temperatures and the heat balance, for a restart; particles added
    /// after the start (pouring) have no heat source.
    void
    save (CheckpointWriter &out) const;

    void
    load (CheckpointReader &in);

  private:
    /// The per-particle arrays of doubles, in checkpoint order (a const or
    /// a non-const model).
    template <typename Model>
    static std::array<decltype (&std::declval<Model &> ().theta), 10>
    per_particle (Model &m)
    {
      return {{&m.theta,
               &m.theta_0,
               &m.capacity,
               &m.radius_0,
               &m.expansion,
               &m.effusivity,
               &m.diffusivity,
               &m.generation,
               &m.friction_heat,
               &m.last_change}};
    }

    double
    conductance (const HeatRecord &c) const;

    /// H of a contact (eqs. 125-127) of R* @p effective_radius at the
    /// contact temperature @p theta.
    double
    conductance (const double effective_radius, const double theta) const;

    /// The surface side of a surface contact: conducting, and its
    /// temperature.
    bool
    surface_temperature (const SurfaceContact<dim> &c, double &theta) const;

    void
    give_to_surface (const SurfaceContact<dim> &c, const double energy);

    double
    surface_area (const double radius) const;

    double
    wall_temperature (const unsigned int w, const double time) const;

    ThermalInput              input;
    double                    cylinder_length;
    std::vector<double>       theta;
    std::vector<double>       theta_0;
    std::vector<double>       capacity;
    std::vector<double>       radius_0;
    std::vector<double>       expansion;
    std::vector<double>       effusivity;
    std::vector<double>       diffusivity;
    std::vector<double>       generation;
    std::vector<double>       friction_heat;
    std::vector<double>       last_change;
    std::vector<unsigned int> growing_oscillations;
    /// The prm particles' heat sources that are not zero, and for each
    /// particle the index of its source (invalid_unsigned_int: none); a
    /// restart makes the functions again and reads the indices.
    std::vector<std::unique_ptr<core::TimeFunction>> source;
    std::vector<unsigned int>                        source_of;
    std::vector<std::unique_ptr<core::TimeFunction>> wall_theta;
    std::vector<double>                              wall_effusivity;
    std::vector<Wall<dim>>                           walls;
    PeriodicBoundaries<dim>                          periodic;
    std::unique_ptr<core::TimeFunction>              conductance_factor;
    std::vector<double>                              material_effusivity;
    const std::vector<SurfaceMesh<dim>>             *surfaces = nullptr;
    std::vector<SurfaceHeat>                         surface_heat;

    /// Heat balance [J].
    double        heat_sources        = 0.;
    double        heat_from_walls     = 0.;
    double        heat_convected      = 0.;
    double        heat_radiated       = 0.;
    double        friction_particles  = 0.;
    double        friction_walls      = 0.;
    double        friction_heat_walls = 0.;
    double        heat_from_surfaces  = 0.;
    double        friction_surfaces   = 0.;
    double        heat_removed        = 0.;
    double        smallest_critical = std::numeric_limits<double>::infinity ();
    double        time_step_used    = 0.;
    unsigned long n_updates         = 0;
  };
} // namespace demfe::dem

#endif
