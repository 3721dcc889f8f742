#include <demfe/dem/wall_motion.h>

namespace demfe::dem
{
  template <int dim>
  WallMotions<dim>::WallMotions (const SceneParameters<dim> &scene)
  {
    for (unsigned int w = 0; w < scene.walls.size (); ++w)
    {
      const WallMotionInput &in  = scene.wall_motion[w];
      const std::string     &key = scene.wall_thermal[w].key;
      keys.push_back (key);
      if (scene.walls[w].shape == WallShape::plane)
      {
        motions.emplace_back (); // planes are fixed
        continue;
      }
      auto v = std::make_unique<core::TimeFunction> (
        key + "/Velocity", in.velocity, dim);
      auto omega = std::make_unique<core::TimeFunction> (
        key + "/Angular velocity", in.angular_speed, 1);
      Motion m;
      if (!v->is_zero () || !omega->is_zero ())
      {
        m.velocity      = std::move (v);
        m.angular_speed = std::move (omega);
      }
      motions.push_back (std::move (m));
    }
  }

  template <int dim>
  void
  WallMotions<dim>::set_state (const double            time,
                               std::vector<Wall<dim>> &walls) const
  {
    for (unsigned int w = 0; w < motions.size (); ++w)
      if (motions[w].velocity)
      {
        for (unsigned int d = 0; d < dim; ++d)
          walls[w].velocity[d] = motions[w].velocity->value (time, d);
        walls[w].angular_speed = motions[w].angular_speed->value (time, 0);
      }
  }

  template <int dim>
  void
  WallMotions<dim>::advance (const double            time,
                             const double            dt,
                             std::vector<Wall<dim>> &walls) const
  {
    const double half = time + 0.5 * dt;
    for (unsigned int w = 0; w < motions.size (); ++w)
      if (motions[w].velocity)
        for (unsigned int d = 0; d < dim; ++d)
          walls[w].point[d] += dt * motions[w].velocity->value (half, d);
  }

  template <int dim>
  void
  WallMotions<dim>::save (CheckpointWriter             &out,
                          const std::vector<Wall<dim>> &walls) const
  {
    out.put<std::uint64_t> (walls.size ());
    for (unsigned int w = 0; w < walls.size (); ++w)
    {
      out.put (motions[w].velocity != nullptr);
      out.put (walls[w].point);
      out.put (walls[w].velocity);
      out.put (walls[w].angular_speed);
    }
  }

  template <int dim>
  void
  WallMotions<dim>::load (CheckpointReader       &in,
                          std::vector<Wall<dim>> &walls,
                          const std::string      &file) const
  {
    const std::string key = "parameter 'Restart/File' = '" + file + "': ";
    std::uint64_t     n   = 0;
    in.get (n);
    AssertThrow (n == walls.size (),
                 dealii::ExcMessage (
                   key + "the checkpoint holds " + std::to_string (n) +
                   " walls, this scene has " + std::to_string (walls.size ()) +
                   " (Walls: Wall k, Cylinder k and Box); restart with the "
                   "scene that wrote it"));
    for (unsigned int w = 0; w < walls.size (); ++w)
    {
      bool moving = false;
      in.get (moving);
      AssertThrow (
        moving == (motions[w].velocity != nullptr),
        dealii::ExcMessage (key + "wall " + std::to_string (w) + " was " +
                            (moving ? "moving" : "at rest") +
                            " in the checkpoint and is " +
                            (motions[w].velocity ? "moving" : "at rest") +
                            " in this scene ('" + keys[w] +
                            "/Velocity', 'Angular velocity'); restart with the "
                            "scene that wrote it"));
      in.get (walls[w].point);
      in.get (walls[w].velocity);
      in.get (walls[w].angular_speed);
    }
  }

  template class WallMotions<2>;
  template class WallMotions<3>;
} // namespace demfe::dem
