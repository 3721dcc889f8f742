#ifndef demfe_coupling_nodal_transfer_h
#define demfe_coupling_nodal_transfer_h

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>

#include <demfe/coupling/fe_surface.h>

#include <vector>

namespace demfe::coupling
{
  /**
   * @brief Contact forces and heat of a surface onto the nodes of an FE
   * field (DESIGN.md section 6). A contact at x_c on a face adds N_a(x_c) F
   * to node a (N_a the shape functions at the contact's unit-cell point);
   * its moment M adds (1/2) M x grad N_a, the nodal forces whose virtual
   * work is M . omega with omega = (1/2) curl u the small rotation at x_c:
   * they sum to zero and their moment about x_c is M. Heat Q adds N_a Q.
   * The shape functions sum to one and are complete to first order, so the
   * nodal loads sum to the contact forces, heat to the heat, and moments
   * about any point to the contacts' moments, to round-off. Contributions
   * are accumulated (impulse-preserving averaging over the DEM sub-steps)
   * until take().
   */
  template <int dim> class NodalTransfer
  {
  public:
    NodalTransfer (const FeSurface<dim>          &surface,
                   const dealii::DoFHandler<dim> &dofs);

    /// Accumulate @p scale times the loads of the @p contacts on surface
    /// @p surface_index (other surfaces are skipped).
    void
    add_forces (const std::vector<dem::SurfaceContact<dim>> &contacts,
                const unsigned int                           surface_index,
                const double                                 scale);

    /// Accumulate @p scale times the heat of @p heat on surface
    /// @p surface_index.
    void
    add_heat (const std::vector<dem::SurfaceHeat> &heat,
              const unsigned int                   surface_index,
              const double                         scale);

    /// @p out = what was accumulated (owned layout, compressed), then
    /// start again from zero.
    void
    take (VectorType &out);

    /// Sum of what was accumulated, per component, over all ranks.
    std::vector<double>
    total () const;

  private:
    void
    add_point (const unsigned int facet,
               const double      *weights,
               const double      *value,
               const double      *moment);

    const FeSurface<dim>          &surface;
    const dealii::DoFHandler<dim> &dofs;
    dealii::IndexSet               relevant;
    dealii::Vector<double>         buffer;
    std::vector<unsigned int>      component;
  };
} // namespace demfe::coupling

#endif
