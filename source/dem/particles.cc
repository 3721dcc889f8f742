#include <deal.II/base/exceptions.h>
#include <deal.II/base/types.h>

#include <demfe/dem/particles.h>

#include <cmath>
#include <string>

namespace demfe::dem
{
  template <int dim>
  void
  Particles<dim>::reserve (const std::size_t n)
  {
    for_each_array ([n] (auto &v) { v.reserve (n); });
  }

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
    index_by_id.resize (next_id + 1, absent);
    index_by_id[next_id] = id.size ();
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
    for_each_array (compact);
    index_ids ();
    return new_index;
  }

  template <int dim>
  void
  Particles<dim>::reorder (const std::vector<unsigned int> &order)
  {
    AssertThrow (order.size () == size (),
                 dealii::ExcMessage (
                   "internal: an order of " + std::to_string (order.size ()) +
                   " entries for " + std::to_string (size ()) + " particles"));
    std::vector<bool> taken (size (), false);
    for (const unsigned int i : order)
    {
      AssertThrow (i < size () && !taken[i],
                   dealii::ExcMessage ("internal: the order of the particles "
                                       "is not a permutation"));
      taken[i] = true;
    }
    const auto permute = [&] (auto &v)
    {
      auto reordered = v;
      for (unsigned int k = 0; k < order.size (); ++k)
        reordered[k] = v[order[k]];
      v.swap (reordered);
    };
    for_each_array (permute);
    index_ids ();
  }

  template <int dim>
  void
  Particles<dim>::index_ids ()
  {
    index_by_id.assign (next_id, absent);
    for (unsigned int i = 0; i < id.size (); ++i)
    {
      AssertThrow (
        id[i] < next_id && index_by_id[id[i]] == absent,
        dealii::ExcMessage ("particle " + std::to_string (i) +
                            " has the global id " + std::to_string (id[i]) +
                            ", which is not below the next id (" +
                            std::to_string (next_id) + ") or is not unique"));
      index_by_id[id[i]] = i;
    }
  }

  template struct Particles<2>;
  template struct Particles<3>;
} // namespace demfe::dem
