#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>

#include <demfe/fem/boundary_weights.h>

#include <vector>

namespace demfe::fem
{
  template <int dim>
  std::vector<std::pair<dealii::types::global_dof_index, double>>
  boundary_weights (const dealii::DoFHandler<dim>   &dof_handler,
                    const dealii::types::boundary_id boundary_id,
                    const unsigned int               component)
  {
    const dealii::FiniteElement<dim> &fe = dof_handler.get_fe ();
    const dealii::QGauss<dim - 1>     quadrature (fe.degree + 1);
    dealii::FEFaceValues<dim>         face_values (
      fe, quadrature, dealii::update_values | dealii::update_JxW_values);
    const dealii::IndexSet owned = dof_handler.locally_owned_dofs ();
    std::vector<dealii::types::global_dof_index> dofs (fe.n_dofs_per_cell ());
    // Faces of cells owned elsewhere contribute to owned dofs too: add into
    // a distributed vector.
    dealii::TrilinosWrappers::MPI::Vector weights (
      owned, dof_handler.get_communicator ());
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        for (const unsigned int f : cell->face_indices ())
          if (cell->face (f)->at_boundary () &&
              cell->face (f)->boundary_id () == boundary_id)
          {
            face_values.reinit (cell, f);
            cell->get_dof_indices (dofs);
            for (unsigned int i = 0; i < dofs.size (); ++i)
              if (fe.system_to_component_index (i).first == component)
              {
                double w = 0;
                for (unsigned int q = 0; q < quadrature.size (); ++q)
                  w += face_values.shape_value_component (i, q, component) *
                       face_values.JxW (q);
                weights.add (
                  std::vector<dealii::types::global_dof_index>{dofs[i]},
                  std::vector<double>{w});
              }
          }
    weights.compress (dealii::VectorOperation::add);
    std::vector<std::pair<dealii::types::global_dof_index, double>> result;
    for (const auto dof : owned)
      if (weights[dof] != 0)
        result.emplace_back (dof, weights[dof]);
    return result;
  }

  template std::vector<std::pair<dealii::types::global_dof_index, double>>
  boundary_weights<2> (const dealii::DoFHandler<2> &,
                       const dealii::types::boundary_id,
                       const unsigned int);
  template std::vector<std::pair<dealii::types::global_dof_index, double>>
  boundary_weights<3> (const dealii::DoFHandler<3> &,
                       const dealii::types::boundary_id,
                       const unsigned int);
} // namespace demfe::fem
