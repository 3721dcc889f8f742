#ifndef demfe_dem_wall_motion_h
#define demfe_dem_wall_motion_h

#include <demfe/core/time_function.h>
#include <demfe/dem/checkpoint.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/walls.h>

#include <memory>
#include <string>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief The prescribed motion of the analytic walls that move (those
   * with a Velocity or an Angular velocity): the wall's point (a plane's
   * pivot, a cylinder's axis point) follows the central-difference pattern
   * of the particles (eq. 13), advanced with v at the half step, and a
   * turning plane's normal is rotated by omega(t + dt/2) dt about it; the
   * velocity and angular velocity that the contacts see at a step are v(t)
   * and omega(t). A turning cylinder keeps its shape, so only the speed at
   * the surface (eq. 25 on the wall side) changes.
   */
  template <int dim> class WallMotions
  {
  public:
    explicit WallMotions (const SceneParameters<dim> &scene);

    /// Velocities and angular speeds at @p time.
    void
    set_state (const double time, std::vector<Wall<dim>> &walls) const;

    /// Move the axes from @p time to @p time + @p dt.
    void
    advance (const double            time,
             const double            dt,
             std::vector<Wall<dim>> &walls) const;

    /// Every wall's point, normal, velocity and angular velocity, and which
    /// move.
    void
    save (CheckpointWriter &out, const std::vector<Wall<dim>> &walls) const;

    /// Reads what save() wrote; refuses a checkpoint of other walls (count
    /// or motion), naming the wall.
    void
    load (CheckpointReader       &in,
          std::vector<Wall<dim>> &walls,
          const std::string      &file) const;

  private:
    struct Motion
    {
      std::unique_ptr<core::TimeFunction> velocity;
      /// A plane's angular velocity, a cylinder's speed about its axis.
      std::unique_ptr<core::TimeFunction> angular_speed;
      bool                                turning = false;
    };

    /// The angular velocity of wall @p w at @p time.
    AngularVector<dim>
    angular_velocity (const unsigned int w,
                      const Wall<dim>   &wall,
                      const double       time) const;

    /// One per wall; empty functions for a wall at rest.
    std::vector<Motion> motions;
    /// Each wall's motion entries, quoted, for messages.
    std::vector<std::string> keys;
  };
} // namespace demfe::dem

#endif
