#ifndef demfe_dem_walls_h
#define demfe_dem_walls_h

#include <deal.II/base/point.h>

#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/vector_ops.h>

#include <cmath>
#include <limits>

namespace demfe::dem
{
  enum class WallShape
  {
    plane,
    cylinder
  };

  /**
   * @brief An analytic wall of infinite mass: a plane, or an infinite
   * circular cylinder (a circle in 2D) with particles inside or outside.
   * Either may translate; a plane may turn about a pivot, a cylinder about
   * its axis (doc/walls.md).
   */
  template <int dim> struct Wall
  {
    WallShape          shape = WallShape::plane;
    dealii::Point<dim> point;
    /// Plane: unit normal to the particles' side. Cylinder: the unit axis in
    /// 3D, unused in 2D (the axis is z).
    dealii::Tensor<1, dim> normal;
    unsigned int           material = 0;
    /// Cylinder only: radius and side of the particles.
    double radius = 0.;
    bool   inside = true;
    /// Plane only: the point it turns about (its Point unless the prm
    /// gives another; a Box's planes share one).
    dealii::Point<dim> pivot;
    /// Translation velocity (of a plane's pivot and point, of a cylinder's
    /// axis) and angular velocity about the pivot or the axis (about z in
    /// 2D; along the axis for a cylinder) at this step.
    dealii::Tensor<1, dim> velocity;
    AngularVector<dim>     angular_velocity;
  };

  /// Where a particle centre meets a wall: the signed distance of the
  /// centre from the surface (positive on the particles' side), a point of
  /// the tangent plane at the closest point (for a plane its given point,
  /// so that plane contacts are evaluated as before), the unit normal there
  /// pointing to the particle, and the wall's velocity at the closest point.
  template <int dim> struct WallPoint
  {
    double                 distance;
    dealii::Point<dim>     point;
    dealii::Tensor<1, dim> normal;
    dealii::Tensor<1, dim> velocity;
  };

  template <int dim>
  inline WallPoint<dim>
  closest_point (const Wall<dim> &w, const dealii::Point<dim> &x)
  {
    if (w.shape == WallShape::plane)
    {
      const double distance = (x - w.point) * w.normal;
      if (w.angular_velocity == AngularVector<dim> ())
        return {distance, w.point, w.normal, w.velocity};
      // A turning plane moves at the contact point x - distance n (eq. 25
      // on the wall side, about the pivot).
      return {distance,
              w.point,
              w.normal,
              w.velocity +
                rotational_velocity (w.angular_velocity,
                                     x - distance * w.normal - w.pivot)};
    }
    dealii::Tensor<1, dim> radial = x - w.point;
    dealii::Tensor<1, dim> along;
    if constexpr (dim == 3)
      along = (radial * w.normal) * w.normal;
    radial -= along;
    const double d = radial.norm ();
    // On the axis (only possible inside, far from the surface) any radial
    // direction serves.
    dealii::Tensor<1, dim> e;
    if (d > 0.)
      e = radial / d;
    else
      e[0] = 1.;
    const dealii::Tensor<1, dim> arm = w.radius * e;
    return {w.inside ? w.radius - d : d - w.radius,
            w.point + along + arm,
            w.inside ? -e : e,
            w.velocity + rotational_velocity (w.angular_velocity, arm)};
  }

  /**
   * R* of a particle of radius @p r against the wall (eq. 56 with the
   * wall's curvature). A plane: r. A circle in 2D: r Rc / (Rc -+ r), - for
   * particles inside (concave), + outside. A cylinder in 3D curves in one
   * direction only: the relative principal radii are r along the axis and
   * r Rc / (Rc -+ r) around it, and Hertz's equivalent radius of the
   * elliptic contact is their geometric mean (Johnson, Contact Mechanics,
   * 1985, section 4.2), r sqrt(Rc / (Rc -+ r)). The ellipticity correction
   * it leaves out is even in ln(R''/R') = ln(Rc / (Rc -+ r)), so of second
   * order in r / Rc.
   */
  template <int dim>
  inline double
  wall_effective_radius (const Wall<dim> &w, const double r)
  {
    if (w.shape == WallShape::plane)
      return r;
    const double ratio = w.radius / (w.inside ? w.radius - r : w.radius + r);
    return dim == 2 ? r * ratio : r * std::sqrt (ratio);
  }

  /// The kinematics of a particle against a wall at its closest point @p c:
  /// plane_kinematics on the tangent plane, with the wall's curvature in R*
  /// and, on a cylinder, the gap of @p c itself, so that the contact test
  /// and the law see the same overlap.
  template <int dim>
  inline ContactKinematics<dim>
  wall_kinematics (const dealii::Point<dim>     &x_i,
                   const dealii::Tensor<1, dim> &v_i,
                   const AngularVector<dim>     &omega_i,
                   const double                  r_i,
                   const double                  m_i,
                   const Wall<dim>              &w,
                   const WallPoint<dim>         &c)
  {
    if (w.shape == WallShape::plane)
      return plane_kinematics (
        x_i, v_i, omega_i, r_i, m_i, c.point, c.normal, c.velocity);
    ContactKinematics<dim> k;
    k.normal           = -c.normal;
    k.gap              = c.distance - r_i;
    k.overlap          = -k.gap;
    k.arm_i            = c.distance * k.normal;
    k.arm_j            = dealii::Tensor<1, dim> ();
    k.radius_i         = r_i;
    k.radius_j         = std::numeric_limits<double>::infinity ();
    k.effective_radius = wall_effective_radius (w, r_i);
    k.effective_mass   = m_i;
    set_relative_motion (k, v_i, omega_i, c.velocity, AngularVector<dim> ());
    return k;
  }
} // namespace demfe::dem

#endif
