#include <demfe/dem/surface_motion.h>

namespace demfe::dem
{
  namespace
  {
    template <int n>
    dealii::Tensor<1, n>
    value (const core::TimeFunction &f, const double t)
    {
      dealii::Tensor<1, n> v;
      for (unsigned int d = 0; d < n; ++d)
        v[d] = f.value (t, d);
      return v;
    }
  } // namespace

  template <int dim>
  SurfaceMotions<dim>::SurfaceMotions (const SceneParameters<dim> &scene)
  {
    for (unsigned int k = 0; k < scene.surfaces.size (); ++k)
    {
      const SurfaceInput<dim> &in = scene.surfaces[k];
      const std::string key       = "Walls/Surface " + std::to_string (k) + "/";
      Motion            m;
      m.reference = in.mesh.vertices;
      m.centre_0  = in.centre;
      m.centre    = in.centre;
      for (unsigned int d = 0; d < dim; ++d)
        m.rotation[d][d] = 1.;
      auto v = std::make_unique<core::TimeFunction> (
        key + "Velocity", in.velocity, dim);
      auto w = std::make_unique<core::TimeFunction> (
        key + "Angular velocity", in.angular_velocity, rotation_dim<dim>);
      if (!v->is_zero () || !w->is_zero ())
      {
        m.velocity         = std::move (v);
        m.angular_velocity = std::move (w);
      }
      if (scene.thermal.enabled && !in.thermal.adiabatic)
        m.temperature = std::make_unique<core::TimeFunction> (
          key + "Temperature", in.thermal.temperature, 1);
      motions.push_back (std::move (m));
    }
  }

  template <int dim>
  void
  SurfaceMotions<dim>::set_state (const double                   time,
                                  std::vector<SurfaceMesh<dim>> &s) const
  {
    for (unsigned int k = 0; k < motions.size (); ++k)
    {
      const Motion     &m    = motions[k];
      SurfaceMesh<dim> &mesh = s[k];
      if (m.temperature)
        mesh.temperatures.assign (
          mesh.vertices.size (),
          m.temperature->value_in (time, 0, core::Range::positive ()));
      if (!m.velocity)
        continue;
      const dealii::Tensor<1, dim> v = value<dim> (*m.velocity, time);
      const AngularVector<dim>     w =
        value<rotation_dim<dim>> (*m.angular_velocity, time);
      mesh.velocities.resize (mesh.vertices.size ());
      for (unsigned int a = 0; a < mesh.vertices.size (); ++a)
        mesh.velocities[a] =
          v + rotational_velocity (w, mesh.vertices[a] - m.centre);
    }
  }

  template <int dim>
  void
  SurfaceMotions<dim>::advance (const double                   time,
                                const double                   dt,
                                std::vector<SurfaceMesh<dim>> &s)
  {
    const double half = time + 0.5 * dt;
    for (unsigned int k = 0; k < motions.size (); ++k)
    {
      Motion &m = motions[k];
      if (!m.velocity)
        continue;
      m.centre += dt * value<dim> (*m.velocity, half);
      m.rotation = rotation_by (dt * value<rotation_dim<dim>> (
                                       *m.angular_velocity, half)) *
                   m.rotation;
      for (unsigned int a = 0; a < m.reference.size (); ++a)
        s[k].vertices[a] =
          m.centre + m.rotation * (m.reference[a] - m.centre_0);
    }
  }

  template <int dim>
  void
  SurfaceMotions<dim>::save (CheckpointWriter                    &out,
                             const std::vector<SurfaceMesh<dim>> &s) const
  {
    out.put<std::uint64_t> (s.size ());
    for (const SurfaceMesh<dim> &mesh : s)
    {
      out.put (mesh.vertices);
      out.put (mesh.velocities);
      out.put (mesh.temperatures);
    }
    out.put<std::uint64_t> (motions.size ());
    for (const Motion &m : motions)
    {
      out.put (m.velocity != nullptr);
      out.put (m.centre);
      out.put (m.rotation);
    }
  }

  template <int dim>
  void
  SurfaceMotions<dim>::load (CheckpointReader              &in,
                             std::vector<SurfaceMesh<dim>> &s,
                             const std::string             &file)
  {
    const std::string key = "parameter 'Restart/File' = '" + file + "': ";
    std::uint64_t     n   = 0;
    in.get (n);
    AssertThrow (n == s.size (),
                 dealii::ExcMessage (
                   key + "the checkpoint holds " + std::to_string (n) +
                   " surfaces, this scene has " + std::to_string (s.size ()) +
                   " ('Walls/Number of surfaces' and surfaces added by a "
                   "coupling); restart with the scene that wrote it"));
    for (unsigned int k = 0; k < s.size (); ++k)
    {
      SurfaceMesh<dim>               &mesh = s[k];
      std::vector<dealii::Point<dim>> vertices;
      in.get (vertices);
      AssertThrow (vertices.size () == mesh.vertices.size (),
                   dealii::ExcMessage (
                     key + "surface " + std::to_string (k) + " has " +
                     std::to_string (vertices.size ()) +
                     " vertices in the checkpoint, " +
                     std::to_string (mesh.vertices.size ()) +
                     " in this scene ('Walls/Surface " + std::to_string (k) +
                     "/File'); restart with the scene that wrote it"));
      mesh.vertices = std::move (vertices);
      in.get (mesh.velocities);
      in.get (mesh.temperatures);
      AssertThrow ((mesh.velocities.empty () ||
                    mesh.velocities.size () == mesh.vertices.size ()) &&
                     (mesh.temperatures.empty () ||
                      mesh.temperatures.size () == mesh.vertices.size ()),
                   dealii::ExcMessage ("the checkpoint is inconsistent: "
                                       "surface arrays of different sizes"));
    }
    in.get (n);
    AssertThrow (n == motions.size (),
                 dealii::ExcMessage (key + "the checkpoint holds " +
                                     std::to_string (n) +
                                     " prm surfaces, this scene has " +
                                     std::to_string (motions.size ()) +
                                     " ('Walls/Number of surfaces')"));
    for (unsigned int k = 0; k < motions.size (); ++k)
    {
      Motion &m      = motions[k];
      bool    moving = false;
      in.get (moving);
      AssertThrow (
        moving == (m.velocity != nullptr),
        dealii::ExcMessage (
          key + "surface " + std::to_string (k) + " was " +
          (moving ? "moving" : "at rest") + " in the checkpoint and is " +
          (m.velocity ? "moving" : "at rest") +
          " in this scene ('Walls/Surface " + std::to_string (k) +
          "/Velocity', 'Angular velocity'); restart with the scene that wrote "
          "it"));
      in.get (m.centre);
      in.get (m.rotation);
    }
  }

  template class SurfaceMotions<2>;
  template class SurfaceMotions<3>;
} // namespace demfe::dem
