#ifndef demfe_dem_central_difference_h
#define demfe_dem_central_difference_h

#include <demfe/dem/particles.h>

#include <algorithm>

namespace demfe::dem
{
  /**
   * One step of the central-difference scheme (eqs. 8-13) for free particles:
   * u'^{n+1/2} = u'^{n-1/2} + dt F^n / m, omega likewise with T^n / J, then
   * u^{n+1} = u^n + dt u'^{n+1/2}. On the first step the given initial
   * velocities are u'^0 and only half a step of acceleration is added, which
   * starts the staggered scheme at second order.
   */
  struct StepMotion
  {
    /// The largest speed |u'^{n+1/2}| of the drift, which bounds every
    /// centre's displacement in the step.
    double fastest_speed;
    /// Every new position and velocity, and their squares, is finite: a
    /// state check after the step then needs to look at the forces only.
    /// False also when the sum of all the squares overflows.
    bool finite;
  };

  /// The kick of particle @p i by @p kick (dt, or dt / 2 on the first
  /// step) times its acceleration (eqs. 8-9, 11-12).
  template <int dim>
  inline void
  kick_particle (Particles<dim> &p, const unsigned int i, const double kick)
  {
    p.velocity[i] += kick * p.inverse_mass[i] * p.force[i];
    p.angular_velocity[i] += kick * p.inverse_inertia[i] * p.torque[i];
  }

  /// The drift of particle @p i (eq. 10); the largest squared speed goes to
  /// @p v2, |x|^2 + |v|^2 is added to @p sum (not finite when any term is
  /// not: the squares are not negative, so no infinities cancel).
  template <int dim>
  inline void
  drift_particle (Particles<dim>    &p,
                  const unsigned int i,
                  const double       dt,
                  double            &v2,
                  double            &sum)
  {
    p.position[i] += dt * p.velocity[i];
    const double speed2 = p.velocity[i].norm_square ();
    v2                  = std::max (v2, speed2);
    sum += speed2 + p.position[i].norm_square ();
  }

  /// Start particle @p i's resultants of a step at its weight m g (0 + m g,
  /// the bits of a reset and an add) and no moment.
  template <int dim>
  inline void
  start_resultants (Particles<dim>               &p,
                    const unsigned int            i,
                    const dealii::Tensor<1, dim> &gravity,
                    const bool                    weighed)
  {
    p.force[i]  = 0;
    p.torque[i] = 0;
    if (weighed)
      p.force[i] += p.mass[i] * gravity;
  }
} // namespace demfe::dem

#endif
