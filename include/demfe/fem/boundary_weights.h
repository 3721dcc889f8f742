#ifndef demfe_fem_boundary_weights_h
#define demfe_fem_boundary_weights_h

#include <deal.II/dofs/dof_handler.h>

#include <utility>
#include <vector>

namespace demfe::fem
{
  /**
   * @brief For every locally owned dof of @p component on the faces with
   * @p boundary_id: the integral of its shape function over those faces.
   * Scaled by a traction or flux, these are the consistent nodal loads of a
   * uniform load; their sum over all ranks is the area of the boundary.
   */
  template <int dim>
  std::vector<std::pair<dealii::types::global_dof_index, double>>
  boundary_weights (const dealii::DoFHandler<dim>   &dof_handler,
                    const dealii::types::boundary_id boundary_id,
                    const unsigned int               component = 0);
} // namespace demfe::fem

#endif
