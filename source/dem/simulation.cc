#include <deal.II/base/exceptions.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parallel.h>
#include <deal.II/base/timer.h>

#include <demfe/core/csv_writer.h>
#include <demfe/core/error_handling.h>
#include <demfe/core/json_output.h>
#include <demfe/core/output_directory.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/core/point_output.h>
#include <demfe/core/progress.h>
#include <demfe/core/run_requests.h>
#include <demfe/core/step_count.h>
#include <demfe/core/surface_output.h>
#include <demfe/core/vector_text.h>
#include <demfe/dem/checkpoint.h>
#include <demfe/dem/contact_law_registry.h>
#include <demfe/dem/contact_model.h>
#include <demfe/dem/contact_monitor.h>
#include <demfe/dem/critical_time_step.h>
#include <demfe/dem/energy_balance.h>
#include <demfe/dem/insertion.h>
#include <demfe/dem/particle_file.h>
#include <demfe/dem/particle_label.h>
#include <demfe/dem/simulation.h>
#include <demfe/dem/spatial_order.h>
#include <demfe/dem/stability_monitor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <tuple>

namespace demfe::dem
{
  namespace
  {
    const char *const axis[3] = {"x", "y", "z"};

    template <int n>
    nlohmann::json
    to_json (const dealii::Tensor<1, n> &t)
    {
      nlohmann::json j = nlohmann::json::array ();
      for (unsigned int d = 0; d < n; ++d)
        j.push_back (t[d]);
      return j;
    }

    /// The history columns of probed particle @p i.
    template <int dim>
    std::vector<std::string>
    particle_probe_columns (const std::uint64_t i, const bool thermal)
    {
      std::vector<std::string> c;
      const std::string        p = "p" + std::to_string (i) + "_";
      for (const std::string q : {"", "v", "f", "fext_"})
        for (unsigned int d = 0; d < dim; ++d)
          c.push_back (p + q + axis[d]);
      for (const std::string q : {"w", "torque_"})
        for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
          c.push_back (p + q + (dim == 2 ? "z" : axis[d]));
      if (thermal)
        c.push_back (p + "T");
      return c;
    }

    /// The history columns of contact probe @p probe.
    template <int dim>
    std::vector<std::string>
    contact_probe_columns (const ContactProbeInput &probe)
    {
      std::vector<std::string> c;
      const std::string        p = probe.label () + "_";
      for (const std::string q :
           {"gap", "vrn", "fn_elastic", "fn_damping", "fn"})
        c.push_back (p + q);
      for (unsigned int d = 0; d < dim; ++d)
        c.push_back (p + "ft_" + axis[d]);
      c.push_back (p + "ft");
      c.push_back (p + "slip");
      return c;
    }

    template <int dim>
    std::vector<std::string>
    history_columns (const SceneParameters<dim> &s)
    {
      std::vector<std::string> c = {"time"};
      for (const unsigned int i : s.probe_particles)
        for (const std::string &column :
             particle_probe_columns<dim> (i, s.thermal.enabled))
          c.push_back (column);
      for (const ContactProbeInput &probe : s.probe_contacts)
        for (const std::string &column : contact_probe_columns<dim> (probe))
          c.push_back (column);
      for (const unsigned int w : s.probe_walls)
        for (const std::string q : {"", "f"})
          for (unsigned int d = 0; d < dim; ++d)
            c.push_back ("w" + std::to_string (w) + "_" + q + axis[d]);
      if (s.energy_balance)
        for (const std::string &e : EnergyBalance<dim>::columns ())
          c.push_back (e);
      if (s.thermal.enabled)
        for (const std::string &e : ThermalModel<dim>::columns ())
          c.push_back (e);
      return c;
    }

    /// @p p with two particles of the smallest and two of the largest kind
    /// that pouring will insert, for the critical time step.
    template <int dim>
    Particles<dim>
    with_poured_kinds (Particles<dim> p, const SceneParameters<dim> &s)
    {
      const InsertionInput<dim> &in = s.insertion;
      for (const double r : {in.radius.smallest (), in.radius.largest ()})
        for (unsigned int copy = 0; copy < 2; ++copy)
          p.add (dealii::Point<dim> (),
                 r,
                 s.materials[in.material].density,
                 s.cylinder_length,
                 in.material,
                 in.velocity,
                 AngularVector<dim> ());
      return p;
    }

    /// The force chains of a step: one line cell per contact from the
    /// centre of i to the centre of j or to the contact point on the wall or
    /// facet (each line its own two points), with F_n, F_t, |F_t|, the
    /// overlap and the kind (0 pair, 1 wall, 2 surface) as cell data.
    template <int dim>
    void
    write_contact_network (core::SurfaceOutput<dim>              &out,
                           const std::vector<ContactRecord<dim>> &records,
                           const Particles<dim>                  &p,
                           const double                           t,
                           const unsigned int                     index)
    {
      using Field = typename core::SurfaceOutput<dim>::Field;
      std::vector<dealii::Point<dim>> points;
      std::vector<unsigned int>       cells;
      Field                           normal{"normal_force", 1, {}};
      Field                           tangential{"tangential_force", dim, {}};
      Field magnitude{"tangential_force_magnitude", 1, {}};
      Field overlap{"overlap", 1, {}}, kind{"kind", 1, {}};
      for (const ContactRecord<dim> &c : records)
      {
        cells.push_back (points.size ());
        points.push_back (p.position[c.i]);
        cells.push_back (points.size ());
        points.push_back (c.end);
        normal.values.push_back (c.normal_force);
        for (unsigned int d = 0; d < dim; ++d)
          tangential.values.push_back (c.tangential_force[d]);
        magnitude.values.push_back (c.tangential_force.norm ());
        overlap.values.push_back (c.overlap);
        kind.values.push_back (c.kind);
      }
      out.write (t,
                 index,
                 points,
                 cells,
                 {},
                 {normal, tangential, magnitude, overlap, kind});
    }

    /// Two unit vectors that complete the unit vector @p a to a
    /// right-handed frame (3D); in 2D the first is a turned by 90 degrees.
    template <int dim>
    std::pair<dealii::Tensor<1, dim>, dealii::Tensor<1, dim>>
    frame_around (const dealii::Tensor<1, dim> &a)
    {
      dealii::Tensor<1, dim> e1, e2;
      if constexpr (dim == 3)
      {
        unsigned int least = 0;
        for (unsigned int d = 1; d < 3; ++d)
          if (std::abs (a[d]) < std::abs (a[least]))
            least = d;
        dealii::Tensor<1, 3> unit;
        unit[least] = 1.;
        e1          = dealii::cross_product_3d (a, unit);
        e1 /= e1.norm ();
        e2 = dealii::cross_product_3d (a, e1);
      }
      else
      {
        e1[0] = -a[1];
        e1[1] = a[0];
      }
      return {e1, e2};
    }

    /// One snapshot of the analytic walls. A plane is unbounded: it is
    /// drawn as the rectangle (a segment in 2D) of it that covers the
    /// projection of the particles' bounding box (centres +- the largest
    /// radius), none without particles. A cylinder: in 3D a band of
    /// triangles over the particles' extent along the axis, in 2D the
    /// circle as lines. Point data: the wall's velocity at each vertex (it
    /// shows a rotation); cell data: the wall index.
    template <int dim>
    void
    write_wall_snapshot (core::SurfaceOutput<dim>     &out,
                         const std::vector<Wall<dim>> &walls,
                         const Particles<dim>         &p,
                         const double                  t,
                         const unsigned int            index)
    {
      constexpr unsigned int          n = 64; // segments around
      std::vector<dealii::Point<dim>> points;
      std::vector<unsigned int>       cells;
      using Field = typename core::SurfaceOutput<dim>::Field;
      Field velocity{"velocity", dim, {}}, wall{"wall", 1, {}};
      // The particles' bounding box, for the planes.
      dealii::Point<dim> box_lower, box_upper;
      if (p.size () > 0)
      {
        const double r = *std::max_element (p.radius.begin (), p.radius.end ());
        for (unsigned int d = 0; d < dim; ++d)
        {
          box_lower[d] = std::numeric_limits<double>::infinity ();
          box_upper[d] = -box_lower[d];
        }
        for (const dealii::Point<dim> &x : p.position)
          for (unsigned int d = 0; d < dim; ++d)
          {
            box_lower[d] = std::min (box_lower[d], x[d] - r);
            box_upper[d] = std::max (box_upper[d], x[d] + r);
          }
      }
      for (unsigned int w = 0; w < walls.size (); ++w)
      {
        const Wall<dim> &c = walls[w];
        if (c.shape == WallShape::plane)
        {
          if (p.size () == 0)
            continue;
          const auto [e1, e2] = frame_around<dim> (c.normal);
          // The box's corners projected onto the plane's axes e1 (, e2).
          std::array<double, 2> lo{{std::numeric_limits<double>::infinity (),
                                    std::numeric_limits<double>::infinity ()}};
          std::array<double, 2> hi{{-lo[0], -lo[1]}};
          for (unsigned int k = 0; k < (1u << dim); ++k)
          {
            dealii::Tensor<1, dim> corner;
            for (unsigned int d = 0; d < dim; ++d)
              corner[d] =
                ((k >> d) & 1u ? box_upper[d] : box_lower[d]) - c.point[d];
            const double s1 = corner * e1, s2 = corner * e2;
            lo = {{std::min (lo[0], s1), std::min (lo[1], s2)}};
            hi = {{std::max (hi[0], s1), std::max (hi[1], s2)}};
          }
          const unsigned int offset = points.size ();
          if constexpr (dim == 3)
          {
            for (const double a : {lo[0], hi[0]})
              for (const double b : {lo[1], hi[1]})
                points.push_back (c.point + a * e1 + b * e2);
            cells.insert (cells.end (),
                          {offset,
                           offset + 2,
                           offset + 1,
                           offset + 1,
                           offset + 2,
                           offset + 3});
            wall.values.insert (wall.values.end (), {1. * w, 1. * w});
          }
          else
          {
            points.push_back (c.point + lo[0] * e1);
            points.push_back (c.point + hi[0] * e1);
            cells.insert (cells.end (), {offset, offset + 1});
            wall.values.push_back (w);
          }
          for (unsigned int a = offset; a < points.size (); ++a)
          {
            const dealii::Tensor<1, dim> v =
              closest_point (c, points[a]).velocity;
            for (unsigned int d = 0; d < dim; ++d)
              velocity.values.push_back (v[d]);
          }
          continue;
        }
        // The circle's plane: normal to the axis in 3D, the xy plane in 2D.
        dealii::Tensor<1, dim> e1, e2;
        if constexpr (dim == 3)
          std::tie (e1, e2) = frame_around<dim> (c.normal);
        else
        {
          e1[0] = 1.;
          e2[1] = 1.;
        }
        double lower = -c.radius, upper = c.radius;
        if constexpr (dim == 3)
        {
          if (p.size () > 0)
          {
            lower = std::numeric_limits<double>::infinity ();
            upper = -lower;
            for (unsigned int i = 0; i < p.size (); ++i)
            {
              const double along = (p.position[i] - c.point) * c.normal;
              lower              = std::min (lower, along - p.radius[i]);
              upper              = std::max (upper, along + p.radius[i]);
            }
          }
        }
        const unsigned int offset = points.size ();
        for (unsigned int k = 0; k < n; ++k)
        {
          const double             phi = 2. * M_PI * k / n;
          const dealii::Point<dim> q =
            c.point + c.radius * (std::cos (phi) * e1 + std::sin (phi) * e2);
          if constexpr (dim == 3)
          {
            points.push_back (q + lower * c.normal);
            points.push_back (q + upper * c.normal);
          }
          else
            points.push_back (q);
        }
        for (unsigned int a = offset; a < points.size (); ++a)
        {
          const dealii::Tensor<1, dim> v =
            closest_point (c, points[a]).velocity;
          for (unsigned int d = 0; d < dim; ++d)
            velocity.values.push_back (v[d]);
        }
        for (unsigned int k = 0; k < n; ++k)
        {
          const unsigned int next = (k + 1) % n;
          if constexpr (dim == 3)
          {
            const unsigned int a = offset + 2 * k, b = offset + 2 * next;
            cells.insert (cells.end (), {a, b, a + 1, a + 1, b, b + 1});
            wall.values.insert (wall.values.end (), {1. * w, 1. * w});
          }
          else
          {
            cells.insert (cells.end (), {offset + k, offset + next});
            wall.values.push_back (w);
          }
        }
      }
      out.write (t, index, points, cells, {velocity}, {wall});
    }

    /// One snapshot of all surfaces: one cell per facet with its surface
    /// index and the contact force on it, vertex velocity and temperature.
    template <int dim>
    void
    write_surface_snapshot (core::SurfaceOutput<dim>               &out,
                            const std::vector<SurfaceMesh<dim>>    &surfaces,
                            const std::vector<SurfaceContact<dim>> &contacts,
                            const double                            t,
                            const unsigned int                      index)
    {
      std::vector<dealii::Point<dim>> points;
      std::vector<unsigned int>       cells, first_cell;
      using Field = typename core::SurfaceOutput<dim>::Field;
      Field velocity{"velocity", dim, {}}, temperature{"temperature", 1, {}};
      Field surface{"surface", 1, {}}, force{"force", dim, {}};
      for (unsigned int k = 0; k < surfaces.size (); ++k)
      {
        const SurfaceMesh<dim> &m      = surfaces[k];
        const unsigned int      offset = points.size ();
        first_cell.push_back (surface.values.size ());
        for (unsigned int a = 0; a < m.vertices.size (); ++a)
        {
          points.push_back (m.vertices[a]);
          for (unsigned int d = 0; d < dim; ++d)
            velocity.values.push_back (
              m.velocities.empty () ? 0. : m.velocities[a][d]);
          temperature.values.push_back (
            m.temperatures.empty () ? 0. : m.temperatures[a]);
        }
        for (const auto &f : m.facets)
        {
          for (const unsigned int v : f)
            cells.push_back (offset + v);
          surface.values.push_back (k);
        }
      }
      force.values.assign (dim * surface.values.size (), 0.);
      for (const SurfaceContact<dim> &c : contacts)
        for (unsigned int d = 0; d < dim; ++d)
          force.values[dim * (first_cell[c.surface] + c.facet) + d] +=
            c.force[d];
      out.write (
        t, index, points, cells, {velocity, temperature}, {surface, force});
    }

    /// Runs @p read on the checkpoint @p file; an error that does not say
    /// where it came from (a crafted or damaged file whose checksum holds:
    /// "the checkpoint is inconsistent") is prefixed with the parameter.
    template <typename Read>
    auto
    reading_restart_file (const std::string &file, Read &&read)
    {
      try
      {
        return read ();
      }
      catch (const std::exception &e)
      {
        const std::string message = core::message_of (e);
        throw dealii::ExcMessage (
          message.rfind ("parameter 'Restart/File'", 0) == 0
            ? message
            : "parameter 'Restart/File' = '" + file + "': " + message);
      }
    }

    /// The scene lines of a checkpoint (Simulation::checkpoint_scene).
    std::vector<std::string>
    read_scene_lines (CheckpointReader &in)
    {
      std::uint64_t n = 0;
      in.get (n);
      AssertThrow (n <= 64,
                   dealii::ExcMessage ("the checkpoint is inconsistent: " +
                                       std::to_string (n) + " scene lines"));
      std::vector<std::string> lines (n);
      for (std::string &line : lines)
        in.get (line);
      return lines;
    }
  } // namespace

  template <int dim>
  Simulation<dim>::Simulation (const SceneParameters<dim>          &p,
                               const std::vector<SurfaceMesh<dim>> &extra)
      : Simulation (SceneParameters<dim> (p), extra)
  {
  }

  template <int dim>
  Simulation<dim>::Simulation (SceneParameters<dim>               &&input,
                               const std::vector<SurfaceMesh<dim>> &extra)
      : parameters (std::move (input))
      , loads (parameters)
      , prescribed (parameters)
      , surface_motions (parameters)
      , walls (parameters.walls)
      , wall_motions (parameters)
  {
    const SceneParameters<dim> &p = parameters;
    for (const SurfaceInput<dim> &in : p.surfaces)
      surfaces.push_back (in.mesh);
    surfaces.insert (surfaces.end (), extra.begin (), extra.end ());
    particles.reserve (p.particles.size ());
    for (const ParticleInput<dim> &in : p.particles)
      particles.add (in.position,
                     in.radius,
                     p.materials[in.material].density,
                     p.cylinder_length,
                     in.material,
                     in.velocity,
                     in.angular_velocity);
    // A mass or moment of inertia that under- or overflows a double (a
    // radius of 1e-300 m, say) would make the first step non-finite.
    for (unsigned int i = 0; i < particles.size (); ++i)
      AssertThrow (
        std::isfinite (particles.inverse_mass[i]) &&
          std::isfinite (particles.mass[i]) &&
          std::isfinite (particles.inverse_inertia[i]),
        dealii::ExcMessage (
          "particle " + std::to_string (i) + " (radius " +
          core::format_number (particles.radius[i]) + " m, density " +
          core::format_number (p.materials[particles.material[i]].density) +
          " kg/m^3) has a mass of " + core::format_number (particles.mass[i]) +
          " kg, and its mass or moment of inertia is out of the range of a "
          "double or of its inverse; allowed: a radius and density whose "
          "mass and inertia are finite and positive"));
    for (unsigned int i = 0; i < p.particles.size (); ++i)
      if (p.particles[i].fixed_rotation)
        particles.inverse_inertia[i] = 0.; // J = infinity
    if (p.sort_particles && particles.size () > 1)
    {
      const double mean_radius = std::accumulate (particles.radius.begin (),
                                                  particles.radius.end (),
                                                  0.) /
                                 particles.size ();
      particles.reorder (
        spatial_order (particles, 2. * mean_radius + p.neighbour_skin));
      // The loads and motions were made for the prm's indices.
      loads.follow (particles);
      prescribed.follow (particles);
    }
    prescribed.initialize (particles);
    const ContactLawChoice &law = p.contact_law.choice;
    checkpoint_scene            = {
                 "particles at t = 0 (prm, 'Particles/Particle file', 'Insertion') = " +
                   std::to_string (p.particles.size ()),
                 "'Materials/Number of materials' = " +
                   std::to_string (p.materials.size ()),
                 "'Contact law/Normal force' = " + name_of (law.normal),
                 "'Contact law/Normal damping' = " + name_of (law.damping),
                 "'Contact law/Tangential force' = " + name_of (law.tangential),
                 "'Contact law/Rolling resistance' = " + name_of (law.rolling),
                 std::string ("'Contact law/Bonds' = ") +
                   (p.contact_law.bonds ? "true" : "false")};

    impact_velocity = p.impact_velocity;
    if (impact_velocity == 0.)
      for (const auto &v : particles.velocity)
        impact_velocity = std::max (impact_velocity, 2. * v.norm ());
    // A moving wall's speed at t = 0 counts like a particle's: a plane's
    // translation (its turning speed grows with the distance from its
    // pivot, which only the prm's impact velocity can bound), a cylinder's
    // surface speed.
    wall_motions.set_state (0., walls);
    if (p.impact_velocity == 0.)
      for (const Wall<dim> &w : walls)
        impact_velocity = std::max (
          impact_velocity,
          2. * (w.velocity.norm () + (w.shape == WallShape::cylinder
                                        ? w.angular_velocity.norm () * w.radius
                                        : 0.)));

    if (p.insertion.pouring ())
    {
      pouring = std::make_unique<Insertion<dim>> (p.insertion, p.periodic);
      if (p.impact_velocity == 0.)
        impact_velocity =
          std::max (impact_velocity,
                    2. * (p.insertion.velocity.norm () +
                          std::sqrt (dim) * p.insertion.velocity_spread));
    }

    contacts = make_contact_model<dim> (p.materials, p.contact_law);
    contacts->set_neighbour_skin (p.neighbour_skin, p.inner_skin_fraction);
    threads = p.threads == 0 ? dealii::MultithreadInfo::n_cores () : p.threads;
    dealii::MultithreadInfo::set_thread_limit (threads);
    contacts->set_threads (threads);
    contacts->set_periodic (p.periodic);
    for (dealii::Point<dim> &x : particles.position)
      p.periodic.wrap (x);
    contacts->set_surfaces (&surfaces);
    // A call in each branch: a conditional expression of the particles
    // (a copy with the poured kinds, or the particles) copied them.
    dt_critical =
      pouring
        ? contacts->critical_time_step (
            with_poured_kinds (particles, p), p.walls, impact_velocity)
        : contacts->critical_time_step (particles, p.walls, impact_velocity);

    if (p.time_step == 0.)
    {
      AssertThrow (
        std::isfinite (dt_critical),
        dealii::ExcMessage (
          "parameter 'Time/Time step' = 0 (automatic) needs a "
          "possible contact to estimate the critical time step; this "
          "scene has none, so give the time step explicitly"));
      dt = p.safety_factor * dt_critical;
    }
    else
    {
      dt = p.time_step;
      AssertThrow (
        dt <= dt_critical || p.allow_step_above_critical,
        dealii::ExcMessage (
          "parameter 'Time/Time step' = " + core::format_number (dt) +
          " s exceeds the critical time step of eqs. 14-16; allowed "
          "range: (0, " +
          core::format_number (dt_critical) +
          "]; set 'Time/Allow time step above critical = true' to "
          "run anyway"));
    }
    steps = core::step_count (p.end_time, dt);

    if (p.thermal.enabled)
    {
      thermal = std::make_unique<ThermalModel<dim>> (p, particles);
      thermal->set_surfaces (&surfaces);
      surface_motions.set_state (0., surfaces);
      contacts->track_heat ();
      if (p.thermal.youngs_modulus_factor != "1" ||
          p.thermal.friction_factor != "1")
        contacts->make_temperature_dependent (thermal->temperatures (),
                                              p.thermal.youngs_modulus_factor,
                                              p.thermal.friction_factor);
      unsigned int worst = 0;
      thermal_critical   = thermal->critical_time_step (
        particles,
        thermal->initial_contacts (particles),
        thermal->initial_surface_contacts (particles),
        worst);
      thermal_continuum = thermal->continuum_time_step (particles);
      // Sub-cycling beyond this gains little and delays the response to
      // contacts that form later (they are re-checked at every update).
      constexpr unsigned int max_interval = 1000;
      const double allowed = p.thermal.safety_factor * thermal_critical / dt;
      if (p.thermal.update_interval == 0)
        thermal_interval = static_cast<unsigned int> (std::clamp (
          std::floor (allowed), 1., static_cast<double> (max_interval)));
      else
        thermal_interval = p.thermal.update_interval;
      AssertThrow (
        thermal_interval * dt <= thermal_critical ||
          p.thermal.allow_step_above_critical,
        dealii::ExcMessage (
          (p.thermal.update_interval == 0
             ? std::string ("the mechanical time step ") +
                 core::format_number (dt) + " s"
             : "parameter '" + p.thermal.update_interval_key + "' = " +
                 std::to_string (thermal_interval) + " (thermal step " +
                 core::format_number (thermal_interval * dt) + " s)") +
          " exceeds the thermal critical step " +
          core::format_number (thermal_critical) + " s of particle " +
          std::to_string (worst) + " (forward Euler, eq. 128); " +
          (thermal_critical >= dt
             ? "allowed range of '" + p.thermal.update_interval_key +
                 "': [1, " +
                 std::to_string (static_cast<unsigned long> (
                   std::floor (thermal_critical / dt))) +
                 "]"
             : "no update interval helps: the mechanical step must not "
               "exceed the thermal one, allowed range of 'Time/Time step': "
               "(0, " +
                 core::format_number (thermal_critical) + "]") +
          "; set 'Thermal/Allow time step above critical = true' to run "
          "anyway"));
    }

    if (!p.restart_file.empty ())
      reading_restart_file (
        p.restart_file,
        [&]
        {
          restart_payload = read_checkpoint_file (p.restart_file, dim);
          CheckpointReader in (restart_payload);
          double           saved_dt   = 0.;
          std::uint64_t    saved_step = 0;
          in.get (saved_dt);
          in.get (saved_step);
          const std::string key =
            "parameter 'Restart/File' = '" + p.restart_file + "': ";
          const std::vector<std::string> saved_scene = read_scene_lines (in);
          for (std::size_t k = 0; k < checkpoint_scene.size (); ++k)
            AssertThrow (k < saved_scene.size () &&
                           saved_scene[k] == checkpoint_scene[k],
                         dealii::ExcMessage (
                           key + "the checkpoint was written with " +
                           (k < saved_scene.size () ? saved_scene[k] : "less") +
                           ", this scene has " + checkpoint_scene[k] +
                           "; restart with the scene that wrote it"));
          AssertThrow (saved_dt == dt,
                       dealii::ExcMessage (
                         key +
                         "the checkpoint was written with the time step " +
                         core::format_number (saved_dt) +
                         " s, this scene has " + core::format_number (dt) +
                         " s; restart with the scene that wrote it"));
          AssertThrow (
            saved_step < steps,
            dealii::ExcMessage (key + "the checkpoint is at t = " +
                                core::format_number (saved_step * dt) +
                                " s; allowed 'Time/End time': beyond that"));
        });
    // From here on the particles live in `particles`: the input list (a
    // few hundred bytes per particle) is not read again.
    parameters.particles.clear ();
    parameters.particles.shrink_to_fit ();
  }

  template <int dim>
  const SceneParameters<dim> &
  Simulation<dim>::scene () const
  {
    return parameters;
  }

  template <int dim>
  double
  Simulation<dim>::critical_time_step () const
  {
    return dt_critical;
  }

  template <int dim>
  double
  Simulation<dim>::time_step () const
  {
    return dt;
  }

  template <int dim>
  void
  Simulation<dim>::set_load_factor (const double factor)
  {
    loads.set_load_factor (factor);
  }

  template <int dim>
  unsigned long
  Simulation<dim>::n_steps () const
  {
    return steps;
  }

  template <int dim>
  std::vector<SurfaceMesh<dim>> &
  Simulation<dim>::surface_meshes ()
  {
    return surfaces;
  }

  template <int dim>
  ContactModel<dim> &
  Simulation<dim>::contact_model ()
  {
    return *contacts;
  }

  template <int dim>
  Particles<dim> &
  Simulation<dim>::particle_data ()
  {
    return particles;
  }

  template <int dim>
  ThermalModel<dim> *
  Simulation<dim>::thermal_model ()
  {
    return thermal.get ();
  }

  template <int dim>
  std::string
  Simulation<dim>::description () const
  {
    std::ostringstream s;
    s << dim << "D, " << particles.size () << " particles, " << walls.size ()
      << " walls, " << surfaces.size () << " surfaces, contact law "
      << name_of (parameters.contact_law.choice.normal) << " / "
      << name_of (parameters.contact_law.choice.damping) << " / "
      << name_of (parameters.contact_law.choice.tangential) << " / "
      << name_of (parameters.contact_law.choice.rolling)
      << "\n  critical time step " << dt_critical
      << " s (eqs. 14-16), time step " << dt << " s = " << dt / dt_critical
      << " x critical, " << steps << " steps to t = " << steps * dt << " s";
    if (pouring)
    {
      // Batch k is due at k x interval: say so when the run ends before
      // the last one rather than pour fewer particles unannounced.
      const InsertionInput<dim> &in = parameters.insertion;
      const double               batches =
        std::ceil (double (in.n_particles) / in.particles_per_batch);
      const double last = (batches - 1) * in.interval;
      const double end  = steps * dt + 0.5 * dt;
      if (last > end)
        s << "\n  note: pouring 'Insertion/Number of particles' = "
          << in.n_particles << " in batches of 'Particles per insertion' = "
          << in.particles_per_batch
          << " every 'Insertion interval' = " << in.interval
          << " s ends at t = " << last
          << " s, after the end of the run: it pours at most "
          << std::min<double> (in.n_particles,
                               (std::floor (end / in.interval) + 1) *
                                 in.particles_per_batch)
          << " of them (summary.json: inserted_particles)";
    }
    return s.str ();
  }

  template <int dim>
  nlohmann::json
  Simulation<dim>::run ()
  {
    const SceneParameters<dim> &s  = parameters;
    const std::string summary_file = s.output_directory + "/summary.json";
    dealii::Timer     timer;

    ContactModel<dim> &contacts = *this->contacts;
    const bool         restart  = !restart_payload.empty ();
    if (s.contact_law.bonds && !restart)
      contacts.create_bonds (particles, walls);
    std::vector<unsigned int> probe_ids;
    for (const ContactProbeInput &c : s.probe_contacts)
      probe_ids.push_back (contacts.add_probe (c.first, c.second, c.with_wall));
    std::vector<ContactMonitor<dim>> monitors (s.probe_contacts.size ());

    std::unique_ptr<core::CsvWriter>             history;
    std::unique_ptr<core::PointCloudOutput<dim>> snapshots;
    std::unique_ptr<core::SurfaceOutput<dim>>    surface_snapshots;
    std::unique_ptr<core::SurfaceOutput<dim>>    network_snapshots;
    std::unique_ptr<core::SurfaceOutput<dim>>    wall_snapshots;
    // The output is made once the state the run starts from passed its
    // checks: an input that overlaps beyond the limit, or a checkpoint that
    // does not fit the scene, leaves no directory behind.
    bool       output_open = false;
    const auto open_output = [&] ()
    {
      core::create_output_directory (s.output_directory);
      history = std::make_unique<core::CsvWriter> (
        s.output_directory + "/history.csv", history_columns (s));
      if (s.snapshot_interval > 0)
      {
        if (!walls.empty ())
          wall_snapshots = std::make_unique<core::SurfaceOutput<dim>> (
            s.output_directory, "walls");
        snapshots = std::make_unique<core::PointCloudOutput<dim>> (
          s.output_directory, "particles");
        if (!surfaces.empty ())
          surface_snapshots = std::make_unique<core::SurfaceOutput<dim>> (
            s.output_directory, "surfaces");
        if (s.contact_network)
          network_snapshots = std::make_unique<core::SurfaceOutput<dim>> (
            s.output_directory, "contacts", 2);
      }
      output_open = true;
    };
    core::ProgressReporter progress (steps * dt, s.progress_interval);
    unsigned int           n_snapshots = 0;

    bool   first_step = true;
    double now        = 0.;
    // u'^n from the staggered u'^{n-1/2} and F^n (u'^0 before the first
    // step); a driven particle's from its prescribed motion.
    const auto synchronized_velocity = [&] (const unsigned int i)
    {
      if (prescribed.is_driven (i))
        return prescribed.velocity (i, now, dt);
      if (first_step)
        return particles.velocity[i];
      return dealii::Tensor<1, dim> (particles.velocity[i] +
                                     0.5 * dt * particles.inverse_mass[i] *
                                       particles.force[i]);
    };
    // A probed particle by its global id, its index in the prm; none once
    // it was removed.
    const auto probed_index = [&] (const unsigned int probe)
    { return particles.index_of (s.probe_particles[probe]); };
    const auto synchronized_angular_velocity = [&] (const unsigned int i)
    {
      if (first_step)
        return particles.angular_velocity[i];
      return AngularVector<dim> (particles.angular_velocity[i] +
                                 0.5 * dt * particles.inverse_inertia[i] *
                                   particles.torque[i]);
    };

    EnergyBalance<dim> energy;
    ForceSplit<dim>    split;
    if (s.energy_balance)
      contacts.track_energy (s.removal);
    // A step of free particles under gravity alone can move them in the
    // contact pass (ContactModel::integrate_and_compute()); thermal
    // expansion, insertion, removal and periodic wrapping come between the
    // drift and the forces.
    const bool fusable = s.fused_step && !prescribed.any () &&
                         !s.periodic.any () && !loads.has_point_loads () &&
                         !thermal && !s.energy_balance && !before_forces &&
                         !pouring && !s.removal;
    // @p motion: the step's drift is still to come, in the contact pass
    // (ContactModel::fuses_next_step() accepted it), and its motion goes
    // there.
    const auto compute_forces =
      [&] (const unsigned long step, const double t, StepMotion *motion)
    {
      surface_motions.set_state (t, surfaces);
      wall_motions.set_state (t, walls);
      if (before_forces)
        before_forces (step, t);
      // Force chains are recorded for the steps that write a snapshot (a
      // coupling may end the run at any step).
      if (network_snapshots)
        contacts.record_contacts (step % s.snapshot_interval == 0 ||
                                  step >= steps || after_forces);
      bool computed = false;
      if (motion != nullptr)
      {
        const FusedStep fused = contacts.integrate_and_compute (
          particles, walls, dt, loads.scaled_gravity ());
        *motion  = fused.motion;
        computed = fused.computed;
        if (!computed)
          contacts.bound_motion (dt * motion->fastest_speed);
      }
      if (!computed)
      {
        loads.apply (t, particles);
        if (s.energy_balance)
        {
          split.load_force  = particles.force;
          split.load_torque = particles.torque;
        }
        contacts.compute (particles, walls, dt);
      }
      if (thermal)
        thermal->collect_friction (contacts.heat_records (),
                                   contacts.surface_contacts ());
      if (s.energy_balance)
      {
        split.undamped_force  = particles.force;
        split.undamped_torque = particles.torque;
      }
      loads.apply_background_damping (particles);
      // A coupling may end the run at this step.
      if (after_forces && !after_forces (step, t))
        steps = step;
    };

    // The last step found every position and velocity finite, and no
    // particle came or went since: the state check reads the forces only.
    bool moved_finite = false;
    // @p initial: the state as the input gave it, before any step.
    const auto check_state = [&] (const double t, const bool initial)
    {
      if (contacts.max_relative_overlap () > max_relative_overlap)
      {
        const auto [i, j, partner] = contacts.most_overlapping_contact ();
        AssertThrow (
          false,
          dealii::ExcMessage (
            "at t = " + core::format_number (t) + " s the contact of " +
            particle_label (particles, i) + " with " +
            partner_label (particles, partner, j) + " overlaps by " +
            core::format_number (contacts.max_relative_overlap ()) +
            " of the smaller radius (limit " +
            core::format_number (max_relative_overlap) + "): " +
            (initial
               ? "the input places them so (the prm's particles, "
                 "'Particles/Particle file', the insertion, the walls); "
                 "allowed: initial overlaps up to the limit"
               : "the contact is too soft for the load or impact speed, or "
                 "the time step is too large")));
      }
      // Counted on the threads; the first one is named in order.
      // The squares must be finite too: the energies and contact norms take
      // them (a load of 1e300 N ran on to an infinite kinetic energy in
      // history.csv when only the values were checked).
      const auto out_of_range = [&] (const unsigned int i)
      {
        return !std::isfinite (particles.position[i].norm_square ()) ||
               !std::isfinite (particles.velocity[i].norm_square ()) ||
               !std::isfinite (particles.force[i].norm_square ());
      };
      const bool         forces_only = !initial && moved_finite;
      const unsigned int n_out_of_range =
        dealii::parallel::accumulate_from_subranges<unsigned int> (
          [&] (const unsigned int begin, const unsigned int end)
          {
            unsigned int n = 0;
            for (unsigned int i = begin; i < end; ++i)
              n += forces_only
                     ? !std::isfinite (particles.force[i].norm_square ())
                     : out_of_range (i);
            return n;
          },
          0u,
          particles.size (),
          4096);
      for (unsigned int i = 0; n_out_of_range > 0 && i < particles.size (); ++i)
        AssertThrow (
          !out_of_range (i),
          dealii::ExcMessage (
            "at t = " + core::format_number (t) + " s " +
            particle_label (particles, i) +
            " has a position, velocity or force (x = " +
            core::vector_text (particles.position[i]) +
            " m, v = " + core::vector_text (particles.velocity[i]) +
            " m/s, F = " + core::vector_text (particles.force[i]) +
            " N) that is not finite or whose square is not (allowed: "
            "magnitudes below 1.3e154): " +
            (initial ? "the input gives it (positions, velocities, 'Force' "
                       "and 'Moment' loads, gravity)"
                     : "the run became unstable (time step above the "
                       "critical one?), or a load grew beyond that range")));
    };

    std::vector<ContactKinematics<dim>> probe_kinematics (
      s.probe_contacts.size ());
    // A probed pair at the synchronized velocities, j at its minimum image.
    const auto probe_pair_kinematics =
      [&] (const unsigned int i, const unsigned int j)
    {
      const dealii::Point<dim> x_j =
        particles.position[i] +
        s.periodic.minimum_image (particles.position[j] -
                                  particles.position[i]);
      const double distance = x_j.distance (particles.position[i]);
      return particle_kinematics (particles.position[i],
                                  synchronized_velocity (i),
                                  synchronized_angular_velocity (i),
                                  particles.radius[i],
                                  particles.mass[i],
                                  x_j,
                                  synchronized_velocity (j),
                                  synchronized_angular_velocity (j),
                                  particles.radius[j],
                                  particles.mass[j],
                                  distance,
                                  1. / distance);
    };
    std::vector<dealii::Tensor<1, dim>> synchronized_v;
    std::vector<AngularVector<dim>>     synchronized_omega;
    const auto observe = [&] (const unsigned long step, const double t)
    {
      now = t;
      if (s.energy_balance)
      {
        synchronized_v.resize (particles.size ());
        synchronized_omega.resize (particles.size ());
        for (unsigned int i = 0; i < particles.size (); ++i)
        {
          synchronized_v[i]     = synchronized_velocity (i);
          synchronized_omega[i] = synchronized_angular_velocity (i);
        }
        energy.update (t,
                       particles,
                       synchronized_v,
                       synchronized_omega,
                       split,
                       prescribed,
                       contacts);
      }
      for (unsigned int k = 0; k < s.probe_contacts.size (); ++k)
      {
        // The probe's particles as they are numbered now (removals).
        const auto        &probe = contacts.probe (probe_ids[k]);
        const unsigned int i     = probe.first;
        const unsigned int j     = probe.second;
        if (i == dealii::numbers::invalid_unsigned_int)
          continue;
        probe_kinematics[k] =
          probe.with_wall
            ? wall_kinematics (particles.position[i],
                               synchronized_velocity (i),
                               synchronized_angular_velocity (i),
                               particles.radius[i],
                               particles.mass[i],
                               walls[j],
                               closest_point (walls[j], particles.position[i]))
            : probe_pair_kinematics (i, j);
        monitors[k].update (
          {t,
           probe_kinematics[k].gap,
           probe_kinematics[k].normal_velocity,
           probe.in_contact,
           probe.in_contact ? probe.force : ContactForce<dim>{}});
      }
      if (step % s.history_interval == 0 || step == steps)
      {
        std::vector<std::optional<double>> row = {t};
        for (unsigned int probe = 0; probe < s.probe_particles.size (); ++probe)
        {
          const std::optional<unsigned int> index = probed_index (probe);
          if (!index)
          {
            row.resize (row.size () +
                        particle_probe_columns<dim> (s.probe_particles[probe],
                                                     thermal != nullptr)
                          .size ());
            continue;
          }
          const unsigned int i    = *index;
          const auto         v    = synchronized_velocity (i);
          const auto         fext = loads.force (i, t, particles);
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (particles.position[i][d]);
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (v[d]);
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (particles.force[i][d]);
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (fext[d]);
          const auto w = synchronized_angular_velocity (i);
          for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
            row.push_back (w[d]);
          for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
            row.push_back (particles.torque[i][d]);
          if (thermal)
            row.push_back (thermal->temperature (i));
        }
        for (unsigned int k = 0; k < s.probe_contacts.size (); ++k)
        {
          const auto &probe = contacts.probe (probe_ids[k]);
          if (probe.first == dealii::numbers::invalid_unsigned_int)
          {
            row.resize (
              row.size () +
              contact_probe_columns<dim> (s.probe_contacts[k]).size ());
            continue;
          }
          const ContactForce<dim> f =
            probe.in_contact ? probe.force : ContactForce<dim>{};
          row.insert (row.end (),
                      {probe_kinematics[k].gap,
                       probe_kinematics[k].normal_velocity,
                       f.normal_elastic,
                       f.normal_damping,
                       f.normal ()});
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (f.tangential[d]);
          row.push_back (f.tangential.norm ());
          row.push_back (f.slipping ? 1. : 0.);
        }
        for (const unsigned int w : s.probe_walls)
        {
          const dealii::Tensor<1, dim> f = contacts.force_on_wall (w);
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (walls[w].point[d]);
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (f[d]);
        }
        if (s.energy_balance)
          for (const double e : energy.row ())
            row.push_back (e);
        if (thermal)
          for (const double e : thermal->row ())
            row.push_back (e);
        history->write_row_with_gaps (row);
      }
      if (snapshots && (step % s.snapshot_interval == 0 || step == steps))
      {
        if (surface_snapshots)
          write_surface_snapshot (*surface_snapshots,
                                  surfaces,
                                  contacts.surface_contacts (),
                                  t,
                                  n_snapshots);
        if (wall_snapshots)
          write_wall_snapshot (
            *wall_snapshots, walls, particles, t, n_snapshots);
        if (network_snapshots)
          write_contact_network (*network_snapshots,
                                 contacts.contact_records (),
                                 particles,
                                 t,
                                 n_snapshots);
        const unsigned int  n = particles.size ();
        std::vector<double> radius (particles.radius), material (n), id (n);
        std::vector<double> velocity, force, omega;
        for (unsigned int i = 0; i < n; ++i)
        {
          material[i]  = particles.material[i];
          id[i]        = particles.id[i];
          const auto v = synchronized_velocity (i);
          const auto w = synchronized_angular_velocity (i);
          for (unsigned int d = 0; d < dim; ++d)
          {
            velocity.push_back (v[d]);
            force.push_back (particles.force[i][d]);
          }
          for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
            omega.push_back (w[d]);
        }
        snapshots->start (particles.position);
        snapshots->add_scalar ("radius", radius);
        snapshots->add_scalar ("material", material);
        snapshots->add_scalar ("id", id);
        snapshots->add_vector ("velocity", dim, velocity);
        snapshots->add_vector ("angular_velocity", rotation_dim<dim>, omega);
        snapshots->add_vector ("force", dim, force);
        if (thermal)
          snapshots->add_scalar ("temperature", thermal->temperatures ());
        snapshots->write (t, n_snapshots++);
      }
      progress.update (t, step);
    };

    nlohmann::json summary;
    summary["application"]         = "dem";
    summary["prm_file"]            = s.prm_file;
    summary["dimension"]           = dim;
    summary["number_of_particles"] = particles.size ();
    summary["number_of_walls"]     = walls.size ();
    summary["number_of_surfaces"]  = surfaces.size ();
    summary["contact_law"]         = {
              {"normal", name_of (s.contact_law.choice.normal)},
              {"damping", name_of (s.contact_law.choice.damping)},
              {"tangential", name_of (s.contact_law.choice.tangential)},
              {"rolling", name_of (s.contact_law.choice.rolling)}};
    summary["time_step"]                              = dt;
    summary["critical_time_step"]                     = dt_critical;
    summary["impact_velocity_for_critical_time_step"] = impact_velocity;
    summary["time_step_to_critical"]                  = dt / dt_critical;
    if (thermal)
      summary["thermal"] = {{"critical_time_step", thermal_critical},
                            {"continuum_time_step_estimate", thermal_continuum},
                            {"update_interval", thermal_interval},
                            {"thermal_time_step", thermal_interval * dt}};
    // Forward Euler (eq. 128) from t_n over the next interval, on the
    // configuration and contacts of step n (section 6.5).
    const auto update_temperatures =
      [&] (const unsigned long step, const double t)
    {
      if (thermal && step % thermal_interval == 0 && step < steps)
        thermal->update (t,
                         thermal_interval * dt,
                         particles,
                         contacts.heat_records (),
                         contacts.surface_contacts ());
    };

    StabilityMonitor<dim> monitor (s, impact_velocity);
    // t = t_base + (step - step_base) dt: a run at a constant step keeps
    // t_n = n dt exactly.
    double        t = 0., t_base = 0.;
    unsigned long step = 0, step_base = 0;

    // Poured particles join before the forces of their first step.
    const auto insert_due = [&] (const double t)
    {
      if (!pouring)
        return;
      const unsigned int first = particles.size ();
      for (const ParticleInput<dim> &in :
           pouring->pour (t, dt, particles.position, particles.radius))
      {
        particles.add (in.position,
                       in.radius,
                       s.materials[in.material].density,
                       s.cylinder_length,
                       in.material,
                       in.velocity,
                       in.angular_velocity);
        if (thermal)
          thermal->add (particles, in, s.materials[in.material]);
      }
      if (particles.size () > first)
        moved_finite = false; // the step did not see the new ones
      if (s.energy_balance && particles.size () > first)
        energy.note_inserted (first);
    };

    // Particles whose centre left Removal/Box go, with their contacts.
    std::uint64_t     n_removed = 0;
    std::vector<bool> outside;
    const auto        remove_escaped = [&] ()
    {
      if (!s.removal)
        return;
      outside.assign (particles.size (), false);
      bool any = false;
      // A particle whose position or velocity is out of range (the square
      // not finite) did not escape: the state check names it. Counted as
      // outside the box, it went without a word.
      for (unsigned int i = 0; i < particles.size (); ++i)
        if (std::isfinite (particles.position[i].norm_square ()) &&
            std::isfinite (particles.velocity[i].norm_square ()))
          for (unsigned int d = 0; d < dim; ++d)
            if (!(particles.position[i][d] >= s.removal_lower[d] &&
                  particles.position[i][d] <= s.removal_upper[d]))
            {
              outside[i] = true;
              any        = true;
            }
      if (!any)
        return;
      const std::size_t before = particles.size ();
      moved_finite             = false;
      if (s.energy_balance)
        energy.remove (particles,
                       outside,
                       prescribed,
                       contacts.stored_energy_leaving (outside));
      const std::vector<unsigned int> new_index = particles.remove (outside);
      contacts.renumber (new_index);
      if (thermal)
        thermal->remove (new_index);
      loads.follow (particles);
      prescribed.follow (particles);
      n_removed += before - particles.size ();
    };

    // The state after a step: what the next step starts from.
    const auto write_checkpoint = [&] (const unsigned long step)
    {
      CheckpointWriter out;
      out.put (dt);
      out.put<std::uint64_t> (step);
      out.put<std::uint64_t> (checkpoint_scene.size ());
      for (const std::string &line : checkpoint_scene)
        out.put (line);
      out.put (n_snapshots);
      save (out, particles);
      contacts.save (out);
      out.put (s.energy_balance);
      if (s.energy_balance)
        energy.save (out);
      out.put (thermal != nullptr);
      if (thermal)
      {
        thermal->save (out);
        // The last step of a run skips its thermal update; a restart owes it.
        out.put (step % thermal_interval == 0 && step >= steps);
      }
      out.put (pouring != nullptr);
      if (pouring)
        pouring->save (out);
      // Where the current step size started (adaptive stepping).
      out.put (t_base);
      out.put<std::uint64_t> (step_base);
      surface_motions.save (out, surfaces);
      wall_motions.save (out, walls);
      monitor.save (out);
      out.put (n_removed);
      write_checkpoint_file (
        s.output_directory + "/checkpoint.bin", dim, out.payload ());
    };
    const auto restore = [&] ()
    {
      CheckpointReader in (restart_payload);
      double           saved_dt   = 0.;
      std::uint64_t    saved_step = 0;
      in.get (saved_dt);
      in.get (saved_step);
      read_scene_lines (in); // compared in the constructor
      in.get (n_snapshots);
      load (in, particles);
      contacts.load (in);
      const auto same = [&] (const bool here, const std::string &what)
      {
        bool saved = false;
        in.get (saved);
        AssertThrow (
          saved == here,
          dealii::ExcMessage ("parameter 'Restart/File' = '" + s.restart_file +
                              "': the checkpoint was written " +
                              (saved ? "with " : "without ") + what +
                              ", this scene has " + (here ? "it" : "not")));
      };
      same (s.energy_balance, "'Output/Energy balance'");
      if (s.energy_balance)
        energy.load (in);
      same (thermal != nullptr, "'Thermal/Enabled'");
      bool thermal_update_due = false;
      if (thermal)
      {
        thermal->load (in);
        in.get (thermal_update_due);
      }
      same (pouring != nullptr, "pouring ('Insertion/Insertion interval')");
      if (pouring)
        pouring->load (in);
      std::uint64_t saved_base = 0;
      in.get (t_base);
      in.get (saved_base);
      step_base = saved_base;
      surface_motions.load (in, surfaces, s.restart_file);
      wall_motions.load (in, walls, s.restart_file);
      monitor.load (in);
      in.get (n_removed);
      AssertThrow (in.at_end (),
                   dealii::ExcMessage ("parameter 'Restart/File' = '" +
                                       s.restart_file +
                                       "': the checkpoint holds more than "
                                       "this scene reads"));
      // The loads and motions were made for the prm's indices.
      loads.follow (particles);
      prescribed.follow (particles);
      for (unsigned int k = 0; k < s.probe_contacts.size (); ++k)
      {
        const ContactProbeInput          &c = s.probe_contacts[k];
        const std::optional<unsigned int> i = particles.index_of (c.first);
        const std::optional<unsigned int> j =
          c.with_wall ? std::optional<unsigned int> (c.second)
                      : particles.index_of (c.second);
        contacts.move_probe (probe_ids[k],
                             i && j ? *i
                                    : dealii::numbers::invalid_unsigned_int,
                             j ? *j : dealii::numbers::invalid_unsigned_int);
      }
      if (thermal_update_due)
        update_temperatures (saved_step,
                             t_base + (saved_step - step_base) * dt);
      return static_cast<unsigned long> (saved_step);
    };

    // Thermal expansion changes radii, which a bound of the centres'
    // motion does not cover.
    const bool fixed_radii = !thermal || !s.thermal.thermal_expansion;
    // The steps are timed as LIGGGHTS's "Loop time" (LAMMPS's run command)
    // times them: without the setup before the first step (the first
    // contact detection and forces, or reading the restart file).
    dealii::Timer stepping;
    double        setup_wall_time = 0.;
    // The particles each step of this run moved (pouring and removal
    // change their number; a restart starts counting at its step).
    std::uint64_t particle_steps = 0;
    const auto    monitor_step   = [&] ()
    {
      const double dt_new =
        monitor.next_time_step (t, dt, contacts, particles, walls);
      if (s.energy_balance)
        monitor.check_energy (t, energy);
      if (dt_new < dt && step < steps)
      {
        if (step > 0)
          change_time_step (particles, dt, dt_new);
        dt        = dt_new;
        t_base    = t;
        step_base = step;
        steps     = step + static_cast<unsigned long> (
                         std::ceil ((s.end_time - t) / dt - 1e-9));
      }
    };
    // The signal whose stop request ended the run before its end time, if
    // any; the checkpoints written on request (SIGUSR1).
    std::string   stopped_by;
    unsigned long n_requested = 0;
    try
    {
      if (restart)
      {
        step = reading_restart_file (s.restart_file, restore);
        t    = t_base + (step - step_base) * dt;
        now  = t;
        open_output ();
      }
      else
      {
        insert_due (t);
        remove_escaped ();
        compute_forces (step, t, nullptr);
        check_state (t, true);
        open_output ();
        observe (step, t);
        update_temperatures (step, t);
        monitor_step ();
      }
      first_step      = false;
      setup_wall_time = stepping.wall_time ();
      stepping.restart ();
      for (++step; step <= steps; ++step)
      {
        particle_steps += particles.size ();
        const bool fused =
          fusable && step > 1 && contacts.fuses_next_step (particles);
        StepMotion motion{0., true};
        if (!fused)
        {
          motion =
            central_difference_step (particles, prescribed, t, dt, step == 1);
          moved_finite = motion.finite;
          if (fixed_radii)
            contacts.bound_motion (dt * motion.fastest_speed);
          if (s.periodic.any ())
            for (dealii::Point<dim> &x : particles.position)
              s.periodic.wrap (x);
        }
        surface_motions.advance (t, dt, surfaces);
        wall_motions.advance (t, dt, walls);
        t = t_base + (step - step_base) * dt;
        insert_due (t);
        remove_escaped ();
        compute_forces (step, t, fused ? &motion : nullptr);
        if (fused)
          moved_finite = motion.finite;
        // A stop request (SIGTERM, SIGINT) makes this step the last one,
        // with its row, snapshot and a checkpoint.
        if (const int signal =
              answer_run_requests ? core::take_stop_request () : 0;
            signal != 0 && step < steps)
        {
          steps      = step;
          stopped_by = core::signal_name (signal);
        }
        check_state (t, false);
        observe (step, t);
        update_temperatures (step, t);
        monitor_step ();
        const bool requested =
          answer_run_requests && core::take_checkpoint_request ();
        n_requested += requested ? 1 : 0;
        if (requested || !stopped_by.empty () ||
            (s.checkpoint_interval > 0 &&
             (step % s.checkpoint_interval == 0 || step == steps)))
          write_checkpoint (step);
      }
    }
    catch (...)
    {
      if (!output_open)
        throw;
      summary["status"]            = "failed";
      summary["failed_at_time"]    = t;
      summary["steps"]             = step;
      summary["wall_time"]         = timer.wall_time ();
      summary["stability_monitor"] = monitor.summary ();
      if (s.energy_balance)
        summary["energy"] = energy.summary ();
      if (thermal)
        summary["thermal"].update (thermal->summary ());
      try
      {
        throw;
      }
      catch (const std::exception &exc)
      {
        summary["message"] = core::message_of (exc);
      }
      core::write_json (summary_file, summary);
      throw;
    }
    stepping.stop ();
    if (thermal)
      thermal->flush_friction ();
    if (!s.final_particle_file.empty ())
    {
      std::vector<dealii::Tensor<1, dim>> v (particles.size ());
      std::vector<AngularVector<dim>>     omega (particles.size ());
      for (unsigned int i = 0; i < particles.size (); ++i)
      {
        v[i]     = synchronized_velocity (i);
        omega[i] = synchronized_angular_velocity (i);
      }
      const std::string file = s.output_directory + "/" + s.final_particle_file;
      write_particle_file (file, particles, v, omega);
      summary["final_particle_file"] = file;
    }

    summary["number_of_particles"] = particles.size ();
    if (pouring)
    {
      summary["inserted_particles"]  = pouring->n_inserted ();
      summary["particles_to_insert"] = parameters.insertion.n_particles;
    }
    if (s.removal)
      summary["removed_particles"] = n_removed;
    summary["stability_monitor"] = monitor.summary ();
    summary["final_time_step"]   = dt;
    summary["status"] = stopped_by.empty () ? "completed" : "interrupted";
    if (!stopped_by.empty ())
      summary["stopped_by"] = stopped_by;
    summary["checkpoints_on_request"] = n_requested;
    summary["end_time"]               = t;
    summary["steps"]                  = steps;
    summary["wall_time"]              = timer.wall_time ();
    summary["setup_wall_time"]        = setup_wall_time;
    summary["stepping_wall_time"]     = stepping.wall_time ();
    summary["particle_steps_per_second"] =
      stepping.wall_time () > 0. ? particle_steps / stepping.wall_time () : 0.;
    if (s.energy_balance)
      summary["energy"] = energy.summary ();
    if (thermal)
      summary["thermal"].update (thermal->summary ());
    summary["bonds"] = {{"created", contacts.n_bonds ()},
                        {"broken", contacts.n_broken_bonds ()}};
    if (particles.size () > 0)
    {
      // Bed height and spread of a packing without per-particle output.
      dealii::Point<dim> lower = particles.position[0], upper = lower;
      for (const dealii::Point<dim> &x : particles.position)
        for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] = std::min (lower[d], x[d]);
          upper[d] = std::max (upper[d], x[d]);
        }
      summary["centre_extent"] = {{"lower", to_json<dim> (lower)},
                                  {"upper", to_json<dim> (upper)}};
    }
    summary["threads"]                 = threads;
    summary["threaded_pair_steps"]     = contacts.n_threaded_steps ();
    summary["threaded_surface_steps"]  = contacts.n_threaded_surface_steps ();
    const FusedStepCounts fused_counts = contacts.fused_step_counts ();
    summary["fused_steps"]             = {{"fused", fused_counts.fused},
                                          {"given_up", fused_counts.given_up},
                                          {"separate", fused_counts.separate}};
    summary["neighbour_list"]          = {
               {"skin", s.neighbour_skin},
               {"inner_skin_fraction", s.inner_skin_fraction},
               {"builds", contacts.n_neighbour_builds ()},
               {"filters", contacts.n_neighbour_filters ()},
               {"checks_spared_by_motion_bound", contacts.n_spared_neighbour_checks ()}};
    summary["final_contacts"] = {
      {"particle_particle", contacts.n_pair_contacts ()},
      {"particle_wall", contacts.n_wall_contacts ()},
      {"particle_surface", contacts.surface_contacts ().size ()}};

    nlohmann::json probes;
    for (unsigned int k = 0; k < s.probe_contacts.size (); ++k)
    {
      const ContactProbeInput &c = s.probe_contacts[k];
      nlohmann::json           j = monitors[k].summary ();
      // Its particles as numbered now.
      const unsigned int i      = contacts.probe (probe_ids[k]).first;
      const unsigned int second = contacts.probe (probe_ids[k]).second;
      if (i == dealii::numbers::invalid_unsigned_int)
      {
        j["removed"]       = true;
        probes[c.label ()] = j;
        continue;
      }
      const unsigned int mat_j =
        c.with_wall ? walls[second].material : particles.material[second];
      const auto side = [&] (const unsigned int q)
      {
        return ContactSide{particles.radius[q],
                           particles.inverse_mass[q],
                           1. / (inertia_factor<dim> * particles.mass[q])};
      };
      const ContactSide wall{std::numeric_limits<double>::infinity (), 0., 0.};
      const ContactExtreme extreme =
        contacts.extreme (side (i),
                          c.with_wall ? wall : side (second),
                          particles.material[i],
                          mat_j,
                          impact_velocity);
      j["normal_stiffness"] = extreme.normal_stiffness;
      j["critical_overlap"] = extreme.overlap;
      j["damping_ratio"] =
        contacts.damping_ratio (particles.material[i], mat_j);
      j["effective_mass"] = c.with_wall
                              ? particles.mass[i]
                              : particles.mass[i] * particles.mass[second] /
                                  (particles.mass[i] + particles.mass[second]);
      probes[c.label ()]  = j;
    }
    summary["contacts"] = probes;

    nlohmann::json final_state;
    for (unsigned int probe = 0; probe < s.probe_particles.size (); ++probe)
    {
      nlohmann::json &j =
        final_state[std::to_string (s.probe_particles[probe])];
      const std::optional<unsigned int> index = probed_index (probe);
      if (!index)
      {
        j = {{"removed", true}};
        continue;
      }
      const unsigned int i = *index;
      j = {{"position", to_json<dim> (particles.position[i])},
           {"velocity", to_json<dim> (synchronized_velocity (i))},
           {"angular_velocity",
            to_json<rotation_dim<dim>> (synchronized_angular_velocity (i))},
           {"radius", particles.radius[i]}};
      if (thermal)
        j["temperature"] = thermal->temperature (i);
    }
    summary["particles"]        = final_state;
    nlohmann::json wall_summary = nlohmann::json::object ();
    for (unsigned int w = 0; w < walls.size (); ++w)
    {
      nlohmann::json &j = wall_summary[std::to_string (w)];
      j["force"]        = to_json<dim> (contacts.force_on_wall (w));
      j["point"]        = to_json<dim> (walls[w].point);
      if (walls[w].shape == WallShape::plane)
        j["normal"] = to_json<dim> (walls[w].normal);
    }
    summary["walls"]               = wall_summary;
    nlohmann::json surface_summary = nlohmann::json::object ();
    for (unsigned int k = 0; k < surfaces.size (); ++k)
    {
      dealii::Tensor<1, dim> force;
      unsigned int           n = 0;
      for (const SurfaceContact<dim> &c : contacts.surface_contacts ())
        if (c.surface == k)
        {
          force += c.force;
          ++n;
        }
      surface_summary[std::to_string (k)] = {{"force", to_json<dim> (force)},
                                             {"contacts", n}};
    }
    summary["surfaces"] = surface_summary;

    core::write_json (summary_file, summary);
    return summary;
  }

  template class Simulation<2>;
  template class Simulation<3>;
} // namespace demfe::dem
