#include <deal.II/base/quadrature_lib.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <demfe/fem/solution_errors.h>

namespace demfe::fem
{
  template <int dim>
  std::pair<double, double>
  l2_h1_errors (const dealii::DoFHandler<dim>               &dofs,
                const dealii::TrilinosWrappers::MPI::Vector &ghosted,
                const dealii::Function<dim>                 &exact,
                const unsigned int                           degree)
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
    return {norm (dealii::VectorTools::L2_norm),
            norm (dealii::VectorTools::H1_seminorm)};
  }

  template std::pair<double, double>
  l2_h1_errors<2> (const dealii::DoFHandler<2> &,
                   const dealii::TrilinosWrappers::MPI::Vector &,
                   const dealii::Function<2> &,
                   unsigned int);
  template std::pair<double, double>
  l2_h1_errors<3> (const dealii::DoFHandler<3> &,
                   const dealii::TrilinosWrappers::MPI::Vector &,
                   const dealii::Function<3> &,
                   unsigned int);
} // namespace demfe::fem
