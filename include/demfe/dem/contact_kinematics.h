#ifndef demfe_dem_contact_kinematics_h
#define demfe_dem_contact_kinematics_h

#include <deal.II/base/point.h>

#include <demfe/dem/vector_ops.h>

#include <cmath>
#include <limits>

namespace demfe::dem
{
  /**
   * @brief Geometry and relative motion of one contact (eqs. 17-26), seen
   * from particle i. A wall is the partner j with infinite radius and mass.
   */
  template <int dim> struct ContactKinematics
  {
    /// n_ij, from i towards j (eq. 18).
    dealii::Tensor<1, dim> normal;
    /// g (eq. 20); negative when the particles overlap.
    double gap;
    /// h = -g (eq. 29).
    double overlap;
    /// s_ij^c and s_ji^c: centres to the contact point.
    dealii::Tensor<1, dim> arm_i;
    dealii::Tensor<1, dim> arm_j;
    /// v_r (eq. 25), v_rn (eq. 26) and v_rt (eq. 24).
    dealii::Tensor<1, dim> relative_velocity;
    double                 normal_velocity;
    dealii::Tensor<1, dim> tangential_velocity;
    /// omega_r = omega_i - omega_j (eq. 109).
    AngularVector<dim> relative_angular_velocity;
    double             radius_i;
    double             radius_j;
    /// R* (eq. 56) and m* (eq. 61).
    double effective_radius;
    double effective_mass;
  };

  /// Relative velocity and its split, once normal and arms are known.
  template <int dim>
  inline void
  set_relative_motion (ContactKinematics<dim>       &k,
                       const dealii::Tensor<1, dim> &v_i,
                       const AngularVector<dim>     &omega_i,
                       const dealii::Tensor<1, dim> &v_j,
                       const AngularVector<dim>     &omega_j)
  {
    k.relative_velocity =
      (v_j + rotational_velocity (omega_j, k.arm_j)) -
      (v_i + rotational_velocity (omega_i, k.arm_i));             // eq. 25
    k.normal_velocity           = k.relative_velocity * k.normal; // eq. 26
    k.relative_angular_velocity = omega_i - omega_j;              // eq. 109
    k.tangential_velocity =
      k.relative_velocity - k.normal_velocity * k.normal; // eq. 24
  }

  /**
   * Kinematics of two particles at the centre distance @p distance = |x_j -
   * x_i| with @p inverse_distance = 1 / distance, which the contact loop
   * computes for a block of contacts at once. The contact point lies in the
   * middle of the overlap, so s_ij = (R_i - h/2) n_ij and s_ji = -(R_j - h/2)
   * n_ij.
   */
  template <int dim>
  inline ContactKinematics<dim>
  particle_kinematics (const dealii::Point<dim>     &x_i,
                       const dealii::Tensor<1, dim> &v_i,
                       const AngularVector<dim>     &omega_i,
                       const double                  r_i,
                       const double                  m_i,
                       const dealii::Point<dim>     &x_j,
                       const dealii::Tensor<1, dim> &v_j,
                       const AngularVector<dim>     &omega_j,
                       const double                  r_j,
                       const double                  m_j,
                       const double                  distance,
                       const double                  inverse_distance)
  {
    ContactKinematics<dim> k;
    k.normal           = inverse_distance * (x_j - x_i); // eq. 18
    k.gap              = distance - r_i - r_j;           // eq. 20
    k.overlap          = -k.gap;                         // eq. 29
    k.arm_i            = (r_i - 0.5 * k.overlap) * k.normal;
    k.arm_j            = -(r_j - 0.5 * k.overlap) * k.normal;
    k.radius_i         = r_i;
    k.radius_j         = r_j;
    k.effective_radius = r_i * r_j / (r_i + r_j); // eq. 56
    k.effective_mass   = m_i * m_j / (m_i + m_j); // eq. 61
    set_relative_motion (k, v_i, omega_i, v_j, omega_j);
    return k;
  }

  /**
   * Kinematics of a particle against a plane through @p p with unit normal
   * @p wall_normal pointing to the side of the particles. The contact point
   * lies on the plane; the wall moves with velocity @p v_wall and does not
   * rotate. R_j = m_j = infinity, hence R* = R_i and m* = m_i.
   */
  template <int dim>
  inline ContactKinematics<dim>
  plane_kinematics (const dealii::Point<dim>     &x_i,
                    const dealii::Tensor<1, dim> &v_i,
                    const AngularVector<dim>     &omega_i,
                    const double                  r_i,
                    const double                  m_i,
                    const dealii::Point<dim>     &p,
                    const dealii::Tensor<1, dim> &wall_normal,
                    const dealii::Tensor<1, dim> &v_wall)
  {
    ContactKinematics<dim> k;
    const double           distance = (x_i - p) * wall_normal;
    k.normal                        = -wall_normal;
    k.gap                           = distance - r_i;
    k.overlap                       = -k.gap;
    k.arm_i                         = distance * k.normal;
    k.arm_j                         = dealii::Tensor<1, dim> ();
    k.radius_i                      = r_i;
    k.radius_j                      = std::numeric_limits<double>::infinity ();
    k.effective_radius              = r_i;
    k.effective_mass                = m_i;
    set_relative_motion (k, v_i, omega_i, v_wall, AngularVector<dim> ());
    return k;
  }
} // namespace demfe::dem

#endif
