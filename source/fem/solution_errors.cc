#include <deal.II/base/quadrature_lib.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/fem/solution_errors.h>

#include <cmath>

namespace demfe::fem
{
  template <int dim>
  std::pair<double, double>
  l2_h1_errors (const dealii::DoFHandler<dim>               &dofs,
                const dealii::TrilinosWrappers::MPI::Vector &ghosted,
                const dealii::Function<dim>                 &exact,
                const unsigned int                           degree,
                const std::string                           &expression)
  {
    const dealii::QGauss<dim> quadrature (degree + 2);
    dealii::Vector<float>     cellwise (
      dofs.get_triangulation ().n_active_cells ());
    const auto norm = [&] (const dealii::VectorTools::NormType type)
    {
      dealii::VectorTools::integrate_difference (
        dofs, ghosted, exact, cellwise, quadrature, type);
      return dealii::VectorTools::compute_global_error (
        dofs.get_triangulation (), cellwise, type);
    };
    const double l2 = norm (dealii::VectorTools::L2_norm);
    const double h1 = norm (dealii::VectorTools::H1_seminorm);
    // The solution is checked finite: a NaN here is the exact solution's
    // (parsed and checked at the origin only).
    AssertThrow (std::isfinite (l2) && std::isfinite (h1),
                 dealii::ExcMessage (
                   "parameter 'Verification/Exact solution' = '" + expression +
                   "' is not finite everywhere in the domain (L2 error " +
                   core::format_number (l2) + ", H1 error " +
                   core::format_number (h1) +
                   "); allowed: a function finite in the domain"));
    return {l2, h1};
  }

  template std::pair<double, double>
  l2_h1_errors<2> (const dealii::DoFHandler<2> &,
                   const dealii::TrilinosWrappers::MPI::Vector &,
                   const dealii::Function<2> &,
                   unsigned int,
                   const std::string &);
  template std::pair<double, double>
  l2_h1_errors<3> (const dealii::DoFHandler<3> &,
                   const dealii::TrilinosWrappers::MPI::Vector &,
                   const dealii::Function<3> &,
                   unsigned int,
                   const std::string &);
} // namespace demfe::fem
