#include <deal.II/base/exceptions.h>
#include <deal.II/base/types.h>

#include <demfe/dem/particles.h>

#include <cmath>
#include <string>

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
    id.push_back (next_id++);
  }

  template <int dim>
  std::vector<unsigned int>
  Particles<dim>::remove (const std::vector<bool> &removed)
  {
    AssertThrow (removed.size () == size (),
                 dealii::ExcMessage ("internal: removal mask of " +
                                     std::to_string (removed.size ()) +
                                     " entries for " +
                                     std::to_string (size ()) + " particles"));
    std::vector<unsigned int> new_index (size (),
                                         dealii::numbers::invalid_unsigned_int);
    unsigned int              kept    = 0;
    const auto                compact = [&] (auto &v)
    {
      unsigned int k = 0;
      for (unsigned int i = 0; i < v.size (); ++i)
        if (!removed[i])
          v[k++] = v[i];
      v.resize (k);
    };
    for (unsigned int i = 0; i < size (); ++i)
      if (!removed[i])
        new_index[i] = kept++;
    compact (position);
    compact (velocity);
    compact (angular_velocity);
    compact (force);
    compact (torque);
    compact (radius);
    compact (mass);
    compact (inverse_mass);
    compact (inverse_inertia);
    compact (material);
    compact (id);
    return new_index;
  }

  template struct Particles<2>;
  template struct Particles<3>;
} // namespace demfe::dem
