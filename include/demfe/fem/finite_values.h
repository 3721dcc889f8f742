#ifndef demfe_fem_finite_values_h
#define demfe_fem_finite_values_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>

namespace demfe::fem
{
  /**
   * @brief The first value of a parsed input function (a load, a source, a
   * boundary value, an initial condition) that is not finite where it was
   * evaluated. Functions are checked at the origin when read; one singular
   * elsewhere (1/(x-0.5) at x = 0.5) is caught here, where the assembly or
   * interpolation evaluates it, instead of spreading NaN into the output.
   */
  template <int dim> class NonFiniteValue
  {
  public:
    /// Note @p value of parameter @p key = @p expression at @p point when it
    /// is not finite and nothing was noted yet; returns @p value.
    double
    note (const double              value,
          const std::string        &key,
          const std::string        &expression,
          const dealii::Point<dim> &point);

    /// Throws on every rank, with the same message, when any rank noted a
    /// value: a rank alone would leave the others waiting in the next
    /// collective call. @p where: "in the domain", "on the boundary".
    void
    check (const MPI_Comm comm, const double time, const std::string &where);

  private:
    std::string message;
  };

  /// Throws on every rank when an entry of @p u is not finite after an
  /// interpolation of @p key = @p expression (an initial condition), naming
  /// the first such node.
  template <int dim>
  void
  check_interpolated (const dealii::DoFHandler<dim>               &dofs,
                      const dealii::TrilinosWrappers::MPI::Vector &u,
                      const std::string                           &key,
                      const std::string                           &expression);

  /// Throws on every rank when an owned entry of @p u is not finite: the
  /// inputs were finite where evaluated, so the solve itself failed.
  /// @p what names the field and @p time the instant; @p hint says what to
  /// change.
  void
  check_finite_solution (const dealii::TrilinosWrappers::MPI::Vector &u,
                         const std::string                           &what,
                         const double                                 time,
                         const std::string                           &hint);
} // namespace demfe::fem

#endif
