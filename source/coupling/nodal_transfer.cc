#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>

#include <demfe/coupling/nodal_transfer.h>

namespace demfe::coupling
{
  namespace
  {
    /// (1/2) M x g: the nodal force of a moment (see the class comment).
    dealii::Tensor<1, 3>
    moment_force (const double *m, const dealii::Tensor<1, 3> &g)
    {
      const dealii::Tensor<1, 3> moment ({m[0], m[1], m[2]});
      return 0.5 * dealii::cross_product_3d (moment, g);
    }

    dealii::Tensor<1, 2>
    moment_force (const double *m, const dealii::Tensor<1, 2> &g)
    {
      return dealii::Tensor<1, 2> ({-0.5 * m[0] * g[1], 0.5 * m[0] * g[0]});
    }
  } // namespace

  template <int dim>
  NodalTransfer<dim>::NodalTransfer (const FeSurface<dim>          &surface,
                                     const dealii::DoFHandler<dim> &dofs)
      : surface (surface)
      , dofs (dofs)
  {
    dealii::DoFTools::extract_locally_relevant_dofs (dofs, relevant);
    buffer.reinit (relevant.n_elements ());
    component.assign (relevant.n_elements (), 0);
    const auto                                  &fe = dofs.get_fe ();
    std::vector<dealii::types::global_dof_index> local (fe.n_dofs_per_cell ());
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        cell->get_dof_indices (local);
        for (unsigned int i = 0; i < local.size (); ++i)
          component[relevant.index_within_set (local[i])] =
            fe.system_to_component_index (i).first;
      }
  }

  template <int dim>
  void
  NodalTransfer<dim>::add_point (const unsigned int facet,
                                 const double      *weights,
                                 const double      *value,
                                 const double      *moment)
  {
    const auto location = surface.locate (facet, weights);
    if (!location.owned)
      return;
    const auto                cell = dof_cell (dofs, location.cell);
    const auto               &fe   = cell->get_fe ();
    const dealii::Point<dim> &xi   = location.unit_point;
    std::vector<dealii::types::global_dof_index> local (fe.n_dofs_per_cell ());
    cell->get_dof_indices (local);

    // J^{-T} of the d-linear map at xi, for the physical gradients.
    dealii::Tensor<2, dim> inverse_transpose;
    if (moment != nullptr)
    {
      dealii::Tensor<2, dim> jacobian;
      for (const unsigned int v : cell->vertex_indices ())
        jacobian += dealii::outer_product (
          cell->vertex (v),
          dealii::GeometryInfo<dim>::d_linear_shape_function_gradient (xi, v));
      inverse_transpose = dealii::transpose (dealii::invert (jacobian));
    }
    for (unsigned int i = 0; i < local.size (); ++i)
    {
      const unsigned int c     = fe.system_to_component_index (i).first;
      double             nodal = fe.shape_value_component (i, xi, c) * value[c];
      if (moment != nullptr)
        nodal += moment_force (
          moment, inverse_transpose * fe.shape_grad_component (i, xi, c))[c];
      buffer[relevant.index_within_set (local[i])] += nodal;
    }
  }

  template <int dim>
  void
  NodalTransfer<dim>::add_forces (
    const std::vector<dem::SurfaceContact<dim>> &contacts,
    const unsigned int                           surface_index,
    const double                                 scale)
  {
    AssertThrow (dofs.get_fe ().n_components () == dim,
                 dealii::ExcMessage ("internal: forces need a vector field"));
    for (const dem::SurfaceContact<dim> &c : contacts)
      if (c.surface == surface_index)
      {
        double f[dim], m[dem::rotation_dim<dim>];
        bool   has_moment = false;
        for (unsigned int d = 0; d < dim; ++d)
          f[d] = scale * c.force[d];
        for (unsigned int d = 0; d < dem::rotation_dim<dim>; ++d)
        {
          m[d] = scale * c.moment[d];
          has_moment |= m[d] != 0.;
        }
        add_point (c.facet, c.weights.data (), f, has_moment ? m : nullptr);
      }
  }

  template <int dim>
  void
  NodalTransfer<dim>::add_heat (const std::vector<dem::SurfaceHeat> &heat,
                                const unsigned int surface_index,
                                const double       scale)
  {
    AssertThrow (dofs.get_fe ().n_components () == 1,
                 dealii::ExcMessage ("internal: heat needs a scalar field"));
    for (const dem::SurfaceHeat &h : heat)
      if (h.surface == surface_index)
      {
        const double q = scale * h.energy;
        add_point (h.facet, h.weights.data (), &q, nullptr);
      }
  }

  template <int dim>
  void
  NodalTransfer<dim>::take (VectorType &out)
  {
    out.reinit (dofs.locally_owned_dofs (),
                dofs.get_triangulation ().get_communicator ());
    std::vector<dealii::types::global_dof_index> indices;
    std::vector<double>                          values;
    for (unsigned int k = 0; k < buffer.size (); ++k)
      if (buffer[k] != 0.)
      {
        indices.push_back (relevant.nth_index_in_set (k));
        values.push_back (buffer[k]);
      }
    out.add (indices, values);
    out.compress (dealii::VectorOperation::add);
    buffer = 0.;
  }

  template <int dim>
  std::vector<double>
  NodalTransfer<dim>::total () const
  {
    std::vector<double> sum (dofs.get_fe ().n_components (), 0.);
    for (unsigned int k = 0; k < buffer.size (); ++k)
      sum[component[k]] += buffer[k];
    dealii::Utilities::MPI::sum (
      sum, dofs.get_triangulation ().get_communicator (), sum);
    return sum;
  }

  template class NodalTransfer<2>;
  template class NodalTransfer<3>;
} // namespace demfe::coupling
