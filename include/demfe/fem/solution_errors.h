#ifndef demfe_fem_solution_errors_h
#define demfe_fem_solution_errors_h

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <utility>

namespace demfe::fem
{
  /**
   * L2 norm and H1 seminorm of (u_h - u_exact) over the whole (distributed)
   * mesh, integrated with a Gauss rule two points above @p degree;
   * @p ghosted holds the locally relevant entries of u_h. Throws, naming
   * 'Verification/Exact solution' = @p expression, when they are not
   * finite.
   */
  template <int dim>
  std::pair<double, double>
  l2_h1_errors (const dealii::DoFHandler<dim>               &dofs,
                const dealii::TrilinosWrappers::MPI::Vector &ghosted,
                const dealii::Function<dim>                 &exact,
                const unsigned int                           degree,
                const std::string                           &expression);
} // namespace demfe::fem

#endif
