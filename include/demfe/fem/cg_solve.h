#ifndef demfe_fem_cg_solve_h
#define demfe_fem_cg_solve_h

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_vector.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/fem/fem_parameters.h>

#include <string>

namespace demfe::fem
{
  /**
   * @brief Solve A x = b by CG with @p preconditioner to 'Solver/Tolerance'
   * times |b| in at most 'Solver/Max iterations' (from @p prm); returns the
   * iterations. A solve that does not converge stops the run naming both
   * keys, their values, the residual reached and @p what was solved
   * (deal.II's NoConvergence text names none of them).
   */
  template <typename Matrix, typename Preconditioner>
  unsigned int
  solve_cg (const Matrix                                &a,
            dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b,
            const Preconditioner                        &preconditioner,
            const FemParameters                         &prm,
            const std::string                           &what)
  {
    const double          target = prm.solver_tolerance * b.l2_norm ();
    dealii::SolverControl control (prm.solver_max_iterations, target);
    dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg (control);
    try
    {
      cg.solve (a, x, b, preconditioner);
    }
    catch (const dealii::SolverControl::NoConvergence &e)
    {
      AssertThrow (false,
                   dealii::ExcMessage (
                     "CG on " + what + " did not converge: residual " +
                     core::format_number (e.last_residual) + " after " +
                     std::to_string (e.last_step) + " iterations, target " +
                     core::format_number (target) + " ('Solver/Tolerance' = " +
                     core::format_number (prm.solver_tolerance) +
                     " times the right-hand side); allowed: more 'Solver/Max "
                     "iterations' (= " +
                     std::to_string (prm.solver_max_iterations) +
                     "), a looser tolerance, or a better conditioned problem"));
    }
    return control.last_step ();
  }
} // namespace demfe::fem

#endif
