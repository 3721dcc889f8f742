#ifndef demfe_dem_vector_ops_h
#define demfe_dem_vector_ops_h

#include <deal.II/base/tensor.h>

#include <cmath>

namespace demfe::dem
{
  /// Number of rotational degrees of freedom: 1 for discs (2D), 3 for spheres.
  template <int dim> constexpr int rotation_dim = (dim == 2 ? 1 : 3);

  /// Angular velocity, moment and rotation: a scalar about z in 2D (stored as
  /// a one-component tensor), a vector in 3D.
  template <int dim> using AngularVector = dealii::Tensor<1, rotation_dim<dim>>;

  /// omega x s: velocity of a point at arm s from the centre (eq. 25).
  inline dealii::Tensor<1, 3>
  rotational_velocity (const AngularVector<3>     &omega,
                       const dealii::Tensor<1, 3> &s)
  {
    return dealii::cross_product_3d (omega, s);
  }

  inline dealii::Tensor<1, 2>
  rotational_velocity (const AngularVector<2>     &omega,
                       const dealii::Tensor<1, 2> &s)
  {
    dealii::Tensor<1, 2> v;
    v[0] = -omega[0] * s[1];
    v[1] = omega[0] * s[0];
    return v;
  }

  /// s x F: moment of a force F applied at arm s (eq. 7).
  inline AngularVector<3>
  moment_of (const dealii::Tensor<1, 3> &s, const dealii::Tensor<1, 3> &force)
  {
    return dealii::cross_product_3d (s, force);
  }

  inline AngularVector<2>
  moment_of (const dealii::Tensor<1, 2> &s, const dealii::Tensor<1, 2> &force)
  {
    AngularVector<2> m;
    m[0] = s[0] * force[1] - s[1] * force[0];
    return m;
  }

  /// The rotation by the angle |phi| about phi (Rodrigues), about z in 2D.
  inline dealii::Tensor<2, 2>
  rotation_by (const AngularVector<2> &phi)
  {
    const double         c = std::cos (phi[0]), s = std::sin (phi[0]);
    dealii::Tensor<2, 2> q;
    q[0][0] = c;
    q[0][1] = -s;
    q[1][0] = s;
    q[1][1] = c;
    return q;
  }

  inline dealii::Tensor<2, 3>
  rotation_by (const AngularVector<3> &phi)
  {
    const double         angle = phi.norm ();
    dealii::Tensor<2, 3> q;
    for (unsigned int d = 0; d < 3; ++d)
      q[d][d] = 1.;
    if (angle == 0.)
      return q;
    const dealii::Tensor<1, 3> a = phi / angle;
    dealii::Tensor<2, 3>       k;
    k[0][1] = -a[2];
    k[0][2] = a[1];
    k[1][0] = a[2];
    k[1][2] = -a[0];
    k[2][0] = -a[1];
    k[2][1] = a[0];
    return q + std::sin (angle) * k + (1. - std::cos (angle)) * (k * k);
  }
} // namespace demfe::dem

#endif
