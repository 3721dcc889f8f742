#include <demfe/dem/particles.h>

#include <cmath>

namespace demfe::dem
{
  template <int dim>
  void
  Particles<dim>::add (const dealii::Point<dim>     &x,
                       const double                  r,
                       const double                  density,
                       const double                  thickness,
                       const unsigned int            material_id,
                       const dealii::Tensor<1, dim> &v,
                       const AngularVector<dim>     &omega)
  {
    const double volume =
      dim == 2 ? M_PI * r * r * thickness : 4. / 3. * M_PI * r * r * r;
    const double m = density * volume;
    position.push_back (x);
    velocity.push_back (v);
    angular_velocity.push_back (omega);
    force.emplace_back ();
    torque.emplace_back ();
    radius.push_back (r);
    mass.push_back (m);
    inverse_mass.push_back (1. / m);
    inverse_inertia.push_back (1. /
                               (inertia_factor<dim> * m * r * r)); // eqs. 4-5
    material.push_back (material_id);
  }

  template struct Particles<2>;
  template struct Particles<3>;
} // namespace demfe::dem
