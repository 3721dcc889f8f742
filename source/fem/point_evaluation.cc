#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>

#include <demfe/fem/point_evaluation.h>

namespace demfe::fem
{
  template <int dim>
  dealii::Vector<double>
  evaluate_at_point (const dealii::DoFHandler<dim>               &dof_handler,
                     const dealii::TrilinosWrappers::MPI::Vector &u,
                     const dealii::Point<dim>                    &point)
  {
    const MPI_Comm   comm = dof_handler.get_communicator ();
    dealii::IndexSet relevant;
    dealii::DoFTools::extract_locally_relevant_dofs (dof_handler, relevant);
    dealii::TrilinosWrappers::MPI::Vector ghosted (
      dof_handler.locally_owned_dofs (), relevant, comm);
    ghosted               = u;
    const unsigned int  n = dof_handler.get_fe ().n_components ();
    std::vector<double> value (n + 1, 0.0);
    try
    {
      const auto cell_and_point =
        dealii::GridTools::find_active_cell_around_point (
          dealii::StaticMappingQ1<dim>::mapping, dof_handler, point);
      // 9.4 returns an invalid iterator when no cell of this rank fits.
      if (cell_and_point.first.state () == dealii::IteratorState::valid &&
          cell_and_point.first->is_locally_owned ())
      {
        const dealii::Quadrature<dim> q (
          dealii::GeometryInfo<dim>::project_to_unit_cell (
            cell_and_point.second));
        dealii::FEValues<dim> fe_values (
          dof_handler.get_fe (), q, dealii::update_values);
        fe_values.reinit (cell_and_point.first);
        std::vector<dealii::Vector<double>> values (1,
                                                    dealii::Vector<double> (n));
        fe_values.get_function_values (ghosted, values);
        for (unsigned int c = 0; c < n; ++c)
          value[c] = values[0][c];
        value[n] = 1;
      }
    }
    catch (...)
    {
      // The point is not in this rank's part of the mesh.
    }
    dealii::Utilities::MPI::sum (value, comm, value);
    AssertThrow (value[n] > 0,
                 dealii::ExcMessage ("point evaluation: the point lies "
                                     "outside the mesh"));
    dealii::Vector<double> result (n);
    for (unsigned int c = 0; c < n; ++c)
      result[c] = value[c] / value[n];
    return result;
  }

  template dealii::Vector<double>
  evaluate_at_point<2> (const dealii::DoFHandler<2> &,
                        const dealii::TrilinosWrappers::MPI::Vector &,
                        const dealii::Point<2> &);
  template dealii::Vector<double>
  evaluate_at_point<3> (const dealii::DoFHandler<3> &,
                        const dealii::TrilinosWrappers::MPI::Vector &,
                        const dealii::Point<3> &);
} // namespace demfe::fem
