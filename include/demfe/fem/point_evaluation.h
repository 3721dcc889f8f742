#ifndef demfe_fem_point_evaluation_h
#define demfe_fem_point_evaluation_h

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

namespace demfe::fem
{
  /**
   * @brief The finite element field @p u (owned layout) at @p point, found
   * on the rank that owns the cell around it and known on all ranks.
   */
  template <int dim>
  dealii::Vector<double>
  evaluate_at_point (const dealii::DoFHandler<dim>               &dof_handler,
                     const dealii::TrilinosWrappers::MPI::Vector &u,
                     const dealii::Point<dim>                    &point);
} // namespace demfe::fem

#endif
