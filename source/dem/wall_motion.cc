#include <demfe/dem/wall_motion.h>

namespace demfe::dem
{
  template <int dim>
  WallMotions<dim>::WallMotions (const SceneParameters<dim> &scene)
  {
    for (unsigned int w = 0; w < scene.walls.size (); ++w)
    {
      const WallMotionInput &in = scene.wall_motion[w];
      keys.push_back (
        "'" + in.velocity_key + "'" +
        (in.angular_key.empty () ? "" : ", '" + in.angular_key + "'"));
      // A cylinder's angular speed about its axis; a plane's angular
      // velocity.
      const bool plane = scene.walls[w].shape == WallShape::plane;
      auto       v     = std::make_unique<core::TimeFunction> (
        in.velocity_key, in.velocity, dim);
      auto omega = std::make_unique<core::TimeFunction> (
        in.angular_key, in.angular_speed, plane ? rotation_dim<dim> : 1);
      Motion m;
      if (!v->is_zero () || !omega->is_zero ())
      {
        m.velocity      = std::move (v);
        m.angular_speed = std::move (omega);
        m.turning       = !m.angular_speed->is_zero ();
      }
      motions.push_back (std::move (m));
    }
  }

  template <int dim>
  AngularVector<dim>
  WallMotions<dim>::angular_velocity (const unsigned int w,
                                      const Wall<dim>   &wall,
                                      const double       time) const
  {
    AngularVector<dim> omega;
    if (wall.shape == WallShape::plane)
      for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
        omega[d] = motions[w].angular_speed->value (time, d);
    else if constexpr (dim == 3)
      omega = motions[w].angular_speed->value (time, 0) * wall.normal;
    else
      omega[0] = motions[w].angular_speed->value (time, 0);
    return omega;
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
        walls[w].angular_velocity = angular_velocity (w, walls[w], time);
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
      {
        Wall<dim>             &wall = walls[w];
        dealii::Tensor<1, dim> shift;
        for (unsigned int d = 0; d < dim; ++d)
          shift[d] = dt * motions[w].velocity->value (half, d);
        // A plane turns about its pivot by omega(t + dt/2) dt, its point
        // carried along; a cylinder keeps its shape.
        if (motions[w].turning && wall.shape == WallShape::plane)
        {
          const dealii::Tensor<2, dim> q =
            rotation_by (dt * angular_velocity (w, wall, half));
          const dealii::Tensor<1, dim> arm = wall.point - wall.pivot;
          wall.pivot += shift;
          wall.point  = wall.pivot + q * arm;
          wall.normal = q * wall.normal;
          wall.normal /= wall.normal.norm (); // no drift of |n|
        }
        else
        {
          wall.point += shift;
          wall.pivot += shift;
        }
      }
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
      out.put (walls[w].pivot);
      out.put (walls[w].normal);
      out.put (walls[w].velocity);
      out.put (walls[w].angular_velocity);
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
        dealii::ExcMessage (
          key + "wall " + std::to_string (w) + " was " +
          (moving ? "moving" : "at rest") + " in the checkpoint and is " +
          (motions[w].velocity ? "moving" : "at rest") + " in this scene (" +
          keys[w] + "); restart with the scene that wrote it"));
      in.get (walls[w].point);
      in.get (walls[w].pivot);
      in.get (walls[w].normal);
      in.get (walls[w].velocity);
      in.get (walls[w].angular_velocity);
    }
  }

  template class WallMotions<2>;
  template class WallMotions<3>;
} // namespace demfe::dem
