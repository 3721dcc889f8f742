#include <deal.II/base/exceptions.h>
#include <deal.II/base/types.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/surface_detection.h>
#include <demfe/dem/thermal_model.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace demfe::dem
{
  namespace
  {
    /// Stefan-Boltzmann constant [W/(m^2 K^4)].
    constexpr double stefan_boltzmann = 5.670374419e-8;

    /// Consecutive updates of growing, sign-alternating temperature change
    /// that mark an unstable thermal step.
    constexpr unsigned int oscillation_limit = 8;
  } // namespace

  template <int dim>
  ThermalModel<dim>::ThermalModel (const SceneParameters<dim> &scene,
                                   const Particles<dim>       &p)
      : input (scene.thermal)
      , cylinder_length (scene.cylinder_length)
      , walls (scene.walls)
      , periodic (scene.periodic)
  {
    if (input.conductance_factor != "1")
      conductance_factor = std::make_unique<core::TimeFunction> (
        "Thermal/Conductance factor", input.conductance_factor, 1, "T");
    for (const Material &m : scene.materials)
      material_effusivity.push_back (m.effusivity ());
    // The particles at t = 0 are the input's, by global id (they may have
    // been reordered).
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      const ParticleInput<dim> &in = scene.particles[p.id[i]];
      add (p, in, scene.materials[in.material]);
    }
    for (unsigned int w = 0; w < scene.walls.size (); ++w)
    {
      const WallThermalInput &t = scene.wall_thermal[w];
      wall_theta.push_back (t.adiabatic
                              ? nullptr
                              : std::make_unique<core::TimeFunction> (
                                  t.key + "/Temperature", t.temperature, 1));
      wall_effusivity.push_back (
        scene.materials[scene.walls[w].material].effusivity ());
    }
  }

  template <int dim>
  void
  ThermalModel<dim>::add (const Particles<dim>     &p,
                          const ParticleInput<dim> &in,
                          const Material           &mat)
  {
    const unsigned int i = theta.size ();
    theta.push_back (in.temperature);
    theta_0.push_back (in.temperature);
    capacity.push_back (p.mass[i] * mat.specific_heat);
    radius_0.push_back (p.radius[i]);
    expansion.push_back (input.thermal_expansion ? mat.thermal_expansion : 0.);
    effusivity.push_back (mat.effusivity ());
    diffusivity.push_back (mat.thermal_conductivity /
                           (mat.density * mat.specific_heat)); // eq. 130
    generation.push_back (mat.heat_generation * p.mass[i] / mat.density);
    friction_heat.push_back (0.);
    last_change.push_back (0.);
    growing_oscillations.push_back (0);
    auto f = std::make_unique<core::TimeFunction> (
      "Particles/Particle " + std::to_string (i) + "/Heat source",
      in.heat_source,
      1);
    source_of.push_back (f->is_zero () ? dealii::numbers::invalid_unsigned_int
                                       : source.size ());
    if (!f->is_zero ())
      source.push_back (std::move (f));
  }

  template <int dim>
  double
  ThermalModel<dim>::conductance (const HeatRecord &c) const
  {
    if (c.wall && !wall_theta[c.j])
      return 0.; // adiabatic wall
    return conductance (c.effective_radius,
                        c.wall ? theta[c.i] : 0.5 * (theta[c.i] + theta[c.j]));
  }

  template <int dim>
  double
  ThermalModel<dim>::conductance (const double effective_radius,
                                  const double theta_c) const
  {
    const double h = input.conductance_from_area
                       ? input.conductance_coefficient *
                           input.contact_area_factor * effective_radius *
                           effective_radius         // eqs. 125-126
                       : input.contact_conductance; // eq. 127
    // A negative factor made heat flow from cold to hot.
    return conductance_factor ? h * conductance_factor->value_in (
                                      theta_c, 0, core::Range::non_negative ())
                              : h;
  }

  template <int dim>
  void
  ThermalModel<dim>::set_surfaces (const std::vector<SurfaceMesh<dim>> *s)
  {
    surfaces = s;
  }

  template <int dim>
  bool
  ThermalModel<dim>::surface_temperature (const SurfaceContact<dim> &c,
                                          double &theta_s) const
  {
    const SurfaceMesh<dim> &mesh = (*surfaces)[c.surface];
    if (mesh.temperatures.empty ())
      return false; // adiabatic surface
    theta_s = 0.;
    for (unsigned int a = 0; a < dim; ++a)
      theta_s += c.weights[a] * mesh.temperatures[mesh.facets[c.facet][a]];
    return true;
  }

  template <int dim>
  void
  ThermalModel<dim>::give_to_surface (const SurfaceContact<dim> &c,
                                      const double               energy)
  {
    SurfaceHeat h{c.surface, c.facet, {{0., 0., 0.}}, energy};
    for (unsigned int a = 0; a < dim; ++a)
      h.weights[a] = c.weights[a];
    surface_heat.push_back (h);
  }

  template <int dim>
  std::vector<SurfaceHeat>
  ThermalModel<dim>::take_surface_heat ()
  {
    std::vector<SurfaceHeat> taken;
    taken.swap (surface_heat);
    return taken;
  }

  template <int dim>
  void
  ThermalModel<dim>::remove (const std::vector<unsigned int> &new_index)
  {
    AssertThrow (new_index.size () == theta.size (),
                 dealii::ExcMessage ("internal: removal of " +
                                     std::to_string (new_index.size ()) +
                                     " particles from " +
                                     std::to_string (theta.size ())));
    const unsigned int gone = dealii::numbers::invalid_unsigned_int;
    for (unsigned int i = 0; i < theta.size (); ++i)
      if (new_index[i] == gone)
      {
        // Collected friction counts as given to the particle that left.
        friction_particles += friction_heat[i];
        heat_removed +=
          capacity[i] * (theta[i] - theta_0[i]) + friction_heat[i];
      }
    const auto compact = [&] (auto &v)
    {
      unsigned int k = 0;
      for (unsigned int i = 0; i < v.size (); ++i)
        if (new_index[i] != gone)
          v[k++] = std::move (v[i]);
      v.resize (k);
    };
    for (std::vector<double> *v : per_particle (*this))
      compact (*v);
    compact (growing_oscillations);
    compact (source_of);
  }

  template <int dim>
  std::vector<SurfaceContact<dim>>
  ThermalModel<dim>::initial_surface_contacts (const Particles<dim> &p) const
  {
    std::vector<SurfaceContact<dim>> c;
    if (surfaces == nullptr)
      return c;
    SurfaceContactDetector<dim>      detector;
    std::vector<FacetProximity<dim>> found;
    detector.find (p.position, p.radius, *surfaces, found);
    for (const FacetProximity<dim> &f : found)
      c.push_back ({f.particle,
                    f.surface,
                    f.facet,
                    f.weights,
                    f.point,
                    {},
                    {},
                    0.,
                    f.share});
    return c;
  }

  template <int dim>
  double
  ThermalModel<dim>::surface_area (const double radius) const
  {
    // Sphere, or the lateral surface of the cylinder in 2D.
    return dim == 3 ? 4. * M_PI * radius * radius
                    : 2. * M_PI * radius * cylinder_length;
  }

  template <int dim>
  double
  ThermalModel<dim>::wall_temperature (const unsigned int w,
                                       const double       time) const
  {
    // Absolute temperatures: a wall at or below 0 K is an input error.
    return wall_theta[w]->value_in (time, 0, core::Range::positive ());
  }

  template <int dim>
  std::vector<HeatRecord>
  ThermalModel<dim>::initial_contacts (const Particles<dim> &p) const
  {
    std::vector<HeatRecord> c;
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      for (unsigned int j = i + 1; j < p.size (); ++j)
        if (periodic.minimum_image (p.position[j] - p.position[i]).norm () <
            p.radius[i] + p.radius[j])
          c.push_back ({i,
                        j,
                        false,
                        p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                        0.});
      for (unsigned int w = 0; w < walls.size (); ++w)
        if (closest_point (walls[w], p.position[i]).distance < p.radius[i])
          c.push_back (
            {i, w, true, wall_effective_radius (walls[w], p.radius[i]), 0.});
    }
    return c;
  }

  template <int dim>
  double
  ThermalModel<dim>::critical_time_step (
    const Particles<dim>                   &p,
    const std::vector<HeatRecord>          &contacts,
    const std::vector<SurfaceContact<dim>> &surface_contacts,
    unsigned int                           &particle) const
  {
    std::vector<double> row (p.size (), 0.);
    double              theta_s;
    for (const SurfaceContact<dim> &c : surface_contacts)
      if (surface_temperature (c, theta_s))
        row[c.particle] +=
          c.share * conductance (p.radius[c.particle], theta[c.particle]);
    for (const HeatRecord &c : contacts)
    {
      const double h = conductance (c);
      if (c.wall)
        row[c.i] += h;
      else
      {
        row[c.i] += 2. * h;
        row[c.j] += 2. * h;
      }
    }
    double limit = std::numeric_limits<double>::infinity ();
    particle     = 0;
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      const double a = surface_area (p.radius[i]);
      row[i] += input.convection_coefficient * a + 4. * input.emissivity *
                                                     stefan_boltzmann * a *
                                                     std::pow (theta[i], 3);
      if (row[i] > 0. && 2. * capacity[i] / row[i] < limit)
      {
        limit    = 2. * capacity[i] / row[i];
        particle = i;
      }
    }
    return limit;
  }

  template <int dim>
  double
  ThermalModel<dim>::continuum_time_step (const Particles<dim> &p) const
  {
    double step = std::numeric_limits<double>::infinity ();
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      // a = lambda / (rho c) (eq. 130); rho c = m c / V.
      const double l = 2. * p.radius[i];
      step           = std::min (step, l * l / (2. * diffusivity[i]));
    }
    return step;
  }

  template <int dim>
  void
  ThermalModel<dim>::collect_friction (
    const std::vector<HeatRecord>          &contacts,
    const std::vector<SurfaceContact<dim>> &surface_contacts)
  {
    if (input.friction_heat_fraction == 0.)
      return;
    for (const SurfaceContact<dim> &c : surface_contacts)
    {
      if (c.slip_work == 0.)
        continue;
      const double q   = input.friction_heat_fraction * c.slip_work; // eq. 134
      const double e_i = effusivity[c.particle];
      const double alpha =
        e_i /
        (e_i + material_effusivity[(*surfaces)[c.surface].material]); // eq. 139
      friction_heat[c.particle] += alpha * q;                         // eq. 137
      friction_surfaces += (1. - alpha) * q;
      give_to_surface (c, (1. - alpha) * q);
    }
    for (const HeatRecord &c : contacts)
    {
      if (c.slip_work == 0.)
        continue;
      const double q   = input.friction_heat_fraction * c.slip_work; // eq. 134
      const double e_j = c.wall ? wall_effusivity[c.j] : effusivity[c.j];
      const double alpha = effusivity[c.i] / (effusivity[c.i] + e_j); // eq. 139
      friction_heat[c.i] += alpha * q;                                // eq. 137
      if (c.wall)
        friction_heat_walls += (1. - alpha) * q;
      else
        friction_heat[c.j] += (1. - alpha) * q;
    }
  }

  template <int dim>
  void
  ThermalModel<dim>::update (
    const double                            time,
    const double                            dt,
    Particles<dim>                         &p,
    const std::vector<HeatRecord>          &contacts,
    const std::vector<SurfaceContact<dim>> &surface_contacts)
  {
    unsigned int worst = 0;
    const double limit =
      critical_time_step (p, contacts, surface_contacts, worst);
    smallest_critical = std::min (smallest_critical, limit);
    time_step_used    = dt;
    AssertThrow (
      input.allow_step_above_critical || dt <= limit,
      dealii::ExcMessage (
        "at t = " + core::format_number (time) + " s the thermal step " +
        core::format_number (dt) + " s exceeds the thermal critical step " +
        core::format_number (limit) + " s of particle " +
        std::to_string (worst) +
        " (its contacts conduct more than when the run started); lower '" +
        input.update_interval_key +
        "' or the time step, or set 'Thermal/Allow time step above "
        "critical'"));

    const unsigned int  n = p.size ();
    std::vector<double> q (n, 0.);
    for (unsigned int i = 0; i < n; ++i)
    {
      double s = generation[i];
      if (source_of[i] != dealii::numbers::invalid_unsigned_int)
        s += source[source_of[i]]->value (time, 0);
      q[i] += s;
      heat_sources += s * dt;
      const double a = surface_area (p.radius[i]);
      if (input.convection_coefficient > 0.)
      {
        const double c = -input.convection_coefficient * a *
                         (theta[i] - input.ambient_temperature);
        q[i] += c;
        heat_convected -= c * dt;
      }
      if (input.emissivity > 0.)
      {
        const double r =
          -input.emissivity * stefan_boltzmann * a *
          (std::pow (theta[i], 4) - std::pow (input.ambient_temperature, 4));
        q[i] += r;
        heat_radiated -= r * dt;
      }
    }
    for (const HeatRecord &c : contacts)
    {
      const double h = conductance (c);
      if (h == 0.)
        continue;
      if (c.wall)
      {
        const double flow =
          -h * (theta[c.i] - wall_temperature (c.j, time)); // eq. 127
        q[c.i] += flow;
        heat_from_walls += flow * dt;
      }
      else
      {
        const double flow = -h * (theta[c.i] - theta[c.j]); // eq. 127
        q[c.i] += flow;
        q[c.j] -= flow;
      }
    }
    double theta_s;
    for (const SurfaceContact<dim> &c : surface_contacts)
      if (surface_temperature (c, theta_s))
      {
        const unsigned int i = c.particle;
        const double flow    = -c.share * conductance (p.radius[i], theta[i]) *
                            (theta[i] - theta_s); // eq. 127
        q[i] += flow;
        heat_from_surfaces += flow * dt;
        give_to_surface (c, -flow * dt);
      }
    for (unsigned int i = 0; i < n; ++i)
    {
      const double change =
        (q[i] * dt + friction_heat[i]) / capacity[i]; // eq. 128
      friction_particles += friction_heat[i];
      friction_heat[i] = 0.;
      theta[i] += change;
      AssertThrow (std::isfinite (theta[i]),
                   dealii::ExcMessage (
                     "at t = " + core::format_number (time) +
                     " s the temperature of particle " + std::to_string (i) +
                     " is not finite: the thermal step " +
                     core::format_number (dt) + " s is unstable"));
      if (change * last_change[i] < 0. &&
          std::abs (change) > std::abs (last_change[i]))
        ++growing_oscillations[i];
      else
        growing_oscillations[i] = 0;
      last_change[i] = change;
      // An unstable step can swing through 0 K before the oscillation
      // count is reached: a swing below 0 K ends the run as the oscillation
      // does; a steady fall below it is a heat sink's.
      const bool swinging = growing_oscillations[i] > 0;
      AssertThrow (growing_oscillations[i] < oscillation_limit &&
                     (theta[i] > 0. || !swinging),
                   dealii::ExcMessage (
                     "at t = " + core::format_number (time) +
                     " s the temperature of particle " + std::to_string (i) +
                     " has oscillated with growing amplitude over " +
                     std::to_string (growing_oscillations[i]) +
                     " thermal updates (now " + core::format_number (theta[i]) +
                     " K): the thermal step " + core::format_number (dt) +
                     " s is above the bound " + core::format_number (limit) +
                     " s of the forward-Euler limit (eq. 128, Gershgorin)"));
      AssertThrow (theta[i] > 0.,
                   dealii::ExcMessage (
                     "at t = " + core::format_number (time) +
                     " s the temperature of particle " + std::to_string (i) +
                     " fell to " + core::format_number (theta[i]) +
                     " K: its heat sinks (a negative 'Heat source' or "
                     "'Heat generation', colder walls, surfaces, convection "
                     "or radiation) drew more heat than it held; allowed: "
                     "temperatures above 0 K"));
      if (expansion[i] != 0.)
      {
        p.radius[i] =
          radius_0[i] * (1. + expansion[i] * (theta[i] - theta_0[i]));
        AssertThrow (
          p.radius[i] > 0.,
          dealii::ExcMessage (
            "at t = " + core::format_number (time) + " s particle " +
            std::to_string (i) + " at " + core::format_number (theta[i]) +
            " K (from " + core::format_number (theta_0[i]) +
            " K) would have the radius " + core::format_number (p.radius[i]) +
            " m: 'Materials/Material " + std::to_string (p.material[i]) +
            "/Thermal expansion coefficient' = " +
            core::format_number (expansion[i]) +
            " 1/K; allowed: 1 + alpha (T - T0) > 0"));
        if (p.inverse_inertia[i] > 0.) // mass conserved, J follows R^2
          p.inverse_inertia[i] =
            1. / (inertia_factor<dim> * p.mass[i] * p.radius[i] * p.radius[i]);
      }
    }
    friction_walls += friction_heat_walls;
    friction_heat_walls = 0.;
    ++n_updates;
  }

  template <int dim>
  void
  ThermalModel<dim>::flush_friction ()
  {
    for (unsigned int i = 0; i < theta.size (); ++i)
    {
      theta[i] += friction_heat[i] / capacity[i];
      friction_particles += friction_heat[i];
      friction_heat[i] = 0.;
    }
    friction_walls += friction_heat_walls;
    friction_heat_walls = 0.;
  }

  template <int dim>
  std::vector<std::string>
  ThermalModel<dim>::columns ()
  {
    return {"heat_stored",
            "heat_sources",
            "heat_from_walls",
            "heat_from_surfaces",
            "heat_convected",
            "heat_radiated",
            "heat_friction_particles",
            "heat_friction_walls",
            "heat_friction_surfaces",
            "heat_removed",
            "heat_balance_error"};
  }

  template <int dim>
  std::vector<double>
  ThermalModel<dim>::row () const
  {
    double stored = 0.;
    for (unsigned int i = 0; i < theta.size (); ++i)
      stored += capacity[i] * (theta[i] - theta_0[i]);
    return {stored,
            heat_sources,
            heat_from_walls,
            heat_from_surfaces,
            heat_convected,
            heat_radiated,
            friction_particles,
            friction_walls,
            friction_surfaces,
            heat_removed,
            stored + heat_removed -
              (heat_sources + heat_from_walls + heat_from_surfaces -
               heat_convected - heat_radiated + friction_particles)};
  }

  template <int dim>
  nlohmann::json
  ThermalModel<dim>::summary () const
  {
    nlohmann::json                 j;
    const std::vector<std::string> names  = columns ();
    const std::vector<double>      values = row ();
    for (unsigned int c = 0; c < names.size (); ++c)
      j[names[c]] = values[c];
    j["updates"]                = n_updates;
    j["thermal_time_step"]      = time_step_used;
    j["smallest_critical_step"] = smallest_critical;
    return j;
  }

  template <int dim>
  void
  ThermalModel<dim>::save (CheckpointWriter &out) const
  {
    for (const std::vector<double> *v : per_particle (*this))
      out.put (*v);
    out.put (growing_oscillations);
    out.put (source_of);
    for (const double x : {heat_sources,
                           heat_from_walls,
                           heat_convected,
                           heat_radiated,
                           friction_particles,
                           friction_walls,
                           friction_heat_walls,
                           heat_from_surfaces,
                           friction_surfaces,
                           heat_removed,
                           smallest_critical,
                           time_step_used})
      out.put (x);
    out.put (n_updates);
    // Heat given to the surfaces and not yet taken by a coupling.
    out.put (surface_heat);
  }

  template <int dim>
  void
  ThermalModel<dim>::load (CheckpointReader &in)
  {
    for (std::vector<double> *v : per_particle (*this))
    {
      in.get (*v);
      AssertThrow (v->size () == theta.size (),
                   dealii::ExcMessage ("the checkpoint is inconsistent: "
                                       "thermal arrays of different sizes"));
    }
    in.get (growing_oscillations);
    in.get (source_of);
    for (double *x : {&heat_sources,
                      &heat_from_walls,
                      &heat_convected,
                      &heat_radiated,
                      &friction_particles,
                      &friction_walls,
                      &friction_heat_walls,
                      &heat_from_surfaces,
                      &friction_surfaces,
                      &heat_removed,
                      &smallest_critical,
                      &time_step_used})
      in.get (*x);
    in.get (n_updates);
    in.get (surface_heat);
    AssertThrow (growing_oscillations.size () == theta.size () &&
                   source_of.size () == theta.size (),
                 dealii::ExcMessage ("the checkpoint is inconsistent: "
                                     "thermal arrays of different sizes"));
    for (const unsigned int k : source_of)
      AssertThrow (k == dealii::numbers::invalid_unsigned_int ||
                     k < source.size (),
                   dealii::ExcMessage ("the checkpoint is inconsistent: a "
                                       "heat source this scene does not have"));
  }

  template class ThermalModel<2>;
  template class ThermalModel<3>;
} // namespace demfe::dem
