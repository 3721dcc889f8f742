#ifndef demfe_dem_vector_ops_h
#define demfe_dem_vector_ops_h

#include <deal.II/base/tensor.h>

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
} // namespace demfe::dem

#endif
