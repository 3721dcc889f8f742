#ifndef demfe_dem_particle_label_h
#define demfe_dem_particle_label_h

#include <demfe/dem/contact_model.h>
#include <demfe/dem/particles.h>

#include <string>

namespace demfe::dem
{
  /// "particle i" for a message, with its global id when that differs from
  /// the index (after a removal or with 'Sort particles'): the id is what
  /// the input and the snapshots name.
  template <int dim>
  std::string
  particle_label (const Particles<dim> &p, const unsigned int i)
  {
    std::string label = "particle " + std::to_string (i);
    if (i < p.size () && p.id[i] != i)
      label += " (global id " + std::to_string (p.id[i]) + ")";
    return label;
  }

  /// The partner @p j of a contact for a message: particle_label() for a
  /// particle, "wall j" or "surface j" otherwise.
  template <int dim>
  std::string
  partner_label (const Particles<dim> &p,
                 const Partner         partner,
                 const unsigned int    j)
  {
    return partner == Partner::particle
             ? particle_label (p, j)
             : std::string (partner_name (partner)) + " " + std::to_string (j);
  }
} // namespace demfe::dem

#endif
