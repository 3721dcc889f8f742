#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/vector_tools.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/fem/cg_solve.h>
#include <demfe/fem/elasticity.h>
#include <demfe/fem/finite_values.h>
#include <demfe/fem/function_parsing.h>
#include <demfe/fem/mesh.h>
#include <demfe/fem/point_evaluation.h>
#include <demfe/fem/run_output.h>
#include <demfe/fem/solution_errors.h>

#include <cmath>
#include <iostream>

namespace demfe::fem
{
  namespace
  {
    /// The stress tensor at the output points, from the displacement gradient.
    template <int dim>
    class StressPostprocessor : public dealii::DataPostprocessorTensor<dim>
    {
    public:
      StressPostprocessor (const double lambda, const double mu)
          : dealii::DataPostprocessorTensor<dim> ("stress",
                                                  dealii::update_gradients)
          , lambda (lambda)
          , mu (mu)
      {
      }

      void
      evaluate_vector_field (
        const dealii::DataPostprocessorInputs::Vector<dim> &input,
        std::vector<dealii::Vector<double>> &computed) const override
      {
        for (unsigned int q = 0; q < input.solution_gradients.size (); ++q)
        {
          double trace = 0;
          for (unsigned int d = 0; d < dim; ++d)
            trace += input.solution_gradients[q][d][d];
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              computed[q][dealii::Tensor<2, dim>::component_to_unrolled_index (
                dealii::TableIndices<2> (i, j))] =
                mu * (input.solution_gradients[q][i][j] +
                      input.solution_gradients[q][j][i]) +
                (i == j ? lambda * trace : 0.0);
        }
      }

    private:
      double lambda, mu;
    };

    /// K_e = int lambda div(phi_i) div(phi_j) + 2 mu eps(phi_i) : eps(phi_j).
    template <int dim>
    void
    cell_stiffness (const dealii::FEValues<dim> &fe_values,
                    const double                 lambda,
                    const double                 mu,
                    dealii::FullMatrix<double>  &cell_matrix)
    {
      const dealii::FEValuesExtractors::Vector u (0);
      const unsigned int n = fe_values.get_fe ().n_dofs_per_cell ();
      std::vector<dealii::SymmetricTensor<2, dim>> eps (n);
      std::vector<double>                          div (n);
      cell_matrix = 0;
      for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
      {
        for (unsigned int i = 0; i < n; ++i)
        {
          eps[i] = fe_values[u].symmetric_gradient (i, q);
          div[i] = fe_values[u].divergence (i, q);
        }
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            cell_matrix (i, j) +=
              (lambda * div[i] * div[j] + 2 * mu * (eps[i] * eps[j])) *
              fe_values.JxW (q);
      }
    }
  } // namespace

  template <int dim>
  Elasticity<dim>::Elasticity (const FemParameters &parameters,
                               const MPI_Comm       comm)
      : prm (parameters)
      , comm (comm)
      , triangulation (comm)
      , fe (dealii::FE_Q<dim> (parameters.degree), dim)
      , dofs (triangulation)
  {
    const double E = prm.youngs_modulus, nu = prm.poisson_ratio;
    lambda     = E * nu / ((1 + nu) * (1 - 2 * nu));
    mu         = E / (2 * (1 + nu));
    body_force = parse_function<dim> ("Loads/Body force", prm.body_force, dim);
    for (const BoundaryCondition &bc : prm.boundary_conditions)
      tractions.push_back (
        bc.type == BoundaryType::neumann
          ? parse_function<dim> (
              "Boundary condition/Function", bc.expression, dim)
          : nullptr);
    traction_integrals.assign (prm.boundary_conditions.size (),
                               std::vector<double> (dim, 0.0));
  }

  template <int dim>
  void
  Elasticity<dim>::setup ()
  {
    make_mesh (prm.mesh, triangulation);
    check_boundary_ids (triangulation,
                        prm.boundary_conditions,
                        triangulation.get_communicator ());
    dofs.distribute_dofs (fe);
    owned = dofs.locally_owned_dofs ();
    dealii::DoFTools::extract_locally_relevant_dofs (dofs, relevant);
    dirichlet =
      std::make_unique<DirichletNodes<dim>> (dofs, prm.boundary_conditions);
    // The implicit static solve needs K regular; dynamic relaxation and
    // the dynamic schemes integrate M a = f - K u, which stays defined.
    if (prm.problem == Problem::elasticity)
    {
      const std::string free = dirichlet->free_rigid_motion ();
      AssertThrow (free.empty (),
                   dealii::ExcMessage (
                     "the Dirichlet conditions ('Boundary condition "
                     "<i>/Boundary id' and '/Components') leave rigid-body "
                     "motions free: " +
                     free +
                     "; the static problem 'Problem' = 'elasticity' is "
                     "singular; allowed: conditions that fix every "
                     "translation and rotation (or 'Problem' = "
                     "'dynamic_relaxation' when no load drives the free "
                     "motions)"));
    }

    dealii::DynamicSparsityPattern dsp (relevant);
    dealii::DoFTools::make_sparsity_pattern (dofs, dsp);
    dealii::SparsityTools::distribute_sparsity_pattern (
      dsp, owned, comm, relevant);
    stiffness.reinit (owned, owned, dsp, comm);
    mass.reinit (owned, comm);
    displacement.reinit (owned, comm);

    const dealii::QGauss<dim>                    quadrature (fe.degree + 1);
    dealii::FEValues<dim>                        fe_values (fe,
                                     quadrature,
                                     dealii::update_values |
                                       dealii::update_gradients |
                                       dealii::update_JxW_values);
    const unsigned int                           n = fe.n_dofs_per_cell ();
    dealii::FullMatrix<double>                   cell_matrix (n, n);
    dealii::Vector<double>                       cell_mass (n);
    std::vector<double>                          lumped (n);
    std::vector<dealii::types::global_dof_index> local_dofs (n);
    double                                       eigenvalue = 0;
    double                                       h_min      = 1e300;
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        fe_values.reinit (cell);
        cell_mass = 0;
        cell_stiffness (fe_values, lambda, mu, cell_matrix);
        for (unsigned int q = 0; q < quadrature.size (); ++q)
          for (unsigned int i = 0; i < n; ++i)
            // Row sum of the consistent mass: sum_j phi_j = 1 per component.
            cell_mass (i) += prm.density *
                             fe_values.shape_value_component (
                               i, q, fe.system_to_component_index (i).first) *
                             fe_values.JxW (q);
        cell->get_dof_indices (local_dofs);
        stiffness.add (local_dofs, cell_matrix);
        mass.add (local_dofs, cell_mass);
        for (unsigned int i = 0; i < n; ++i)
          lumped[i] = cell_mass (i);
        // LAPACK's eigenvalue routine ends the program on non-finite input.
        AssertThrow (
          std::isfinite (cell_matrix.frobenius_norm ()) &&
            std::isfinite (cell_mass.l2_norm ()),
          dealii::ExcMessage (
            "the element stiffness or mass is not finite: "
            "'Material/Young's modulus' = " +
            core::format_number (prm.youngs_modulus) +
            " Pa or 'Material/Density' = " + core::format_number (prm.density) +
            " kg/m^3 overflows a double on cells of " +
            core::format_number (cell->minimum_vertex_distance ()) +
            " m; allowed: smaller values"));
        eigenvalue = std::max (
          eigenvalue, largest_element_eigenvalue (cell_matrix, lumped));
        h_min = std::min (h_min, cell->minimum_vertex_distance ());
      }
    stiffness.compress (dealii::VectorOperation::add);
    mass.compress (dealii::VectorOperation::add);
    eigenvalue = dealii::Utilities::MPI::max (eigenvalue, comm);
    AssertThrow (
      std::isfinite (eigenvalue) && eigenvalue > 0.,
      dealii::ExcMessage (
        "the largest element frequency^2 K/M is " +
        core::format_number (eigenvalue) +
        " 1/s^2: 'Material/Young's modulus' = " +
        core::format_number (prm.youngs_modulus) +
        " Pa over 'Material/Density' = " + core::format_number (prm.density) +
        " kg/m^3 leaves the range of a double; allowed: a ratio "
        "whose frequencies are finite and positive"));
    h_min         = dealii::Utilities::MPI::min (h_min, comm);
    critical_step = 2 / std::sqrt (eigenvalue);
    wave_step = h_min / fe.degree / std::sqrt ((lambda + 2 * mu) / prm.density);
  }

  template <int dim>
  void
  Elasticity<dim>::set_nodal_load (const NodalLoad &load)
  {
    nodal_load = load;
  }

  template <int dim>
  bool
  Elasticity<dim>::loads_depend_on_time () const
  {
    bool depends =
      static_cast<bool> (nodal_load) || depends_on_time (prm.body_force);
    for (const BoundaryCondition &bc : prm.boundary_conditions)
      depends = depends || (bc.type == BoundaryType::neumann &&
                            depends_on_time (bc.expression));
    return depends;
  }

  template <int dim>
  void
  Elasticity<dim>::set_load_factor (const double factor)
  {
    load_factor = factor;
  }

  template <int dim>
  double
  Elasticity<dim>::get_load_factor () const
  {
    return load_factor;
  }

  template <int dim>
  void
  Elasticity<dim>::external_force (const double time, VectorType &force)
  {
    force.reinit (owned, comm);
    body_force->set_time (time);
    for (auto &t : tractions)
      if (t)
        t->set_time (time);
    const dealii::QGauss<dim>     quadrature (fe.degree + 1);
    const dealii::QGauss<dim - 1> face_quadrature (fe.degree + 1);
    dealii::FEValues<dim>         fe_values (fe,
                                     quadrature,
                                     dealii::update_values |
                                       dealii::update_quadrature_points |
                                       dealii::update_JxW_values);
    dealii::FEFaceValues<dim>     face_values (fe,
                                           face_quadrature,
                                           dealii::update_values |
                                             dealii::update_quadrature_points |
                                             dealii::update_JxW_values);
    const unsigned int            n = fe.n_dofs_per_cell ();
    dealii::Vector<double>        cell_rhs (n), value (dim);
    std::vector<dealii::types::global_dof_index> local_dofs (n);
    std::vector<double> integrals (tractions.size () * dim, 0.0);
    NonFiniteValue<dim> bad;
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        cell_rhs = 0;
        fe_values.reinit (cell);
        for (unsigned int q = 0; q < quadrature.size (); ++q)
        {
          body_force->vector_value (fe_values.quadrature_point (q), value);
          for (unsigned int d = 0; d < dim; ++d)
            bad.note (value (d),
                      "Loads/Body force",
                      prm.body_force,
                      fe_values.quadrature_point (q));
          for (unsigned int i = 0; i < n; ++i)
          {
            const unsigned int c = fe.system_to_component_index (i).first;
            cell_rhs (i) += value (c) *
                            fe_values.shape_value_component (i, q, c) *
                            fe_values.JxW (q);
          }
        }
        for (const unsigned int f : cell->face_indices ())
          if (cell->face (f)->at_boundary ())
            for (unsigned int b = 0; b < tractions.size (); ++b)
              if (tractions[b] && prm.boundary_conditions[b].boundary_id ==
                                    cell->face (f)->boundary_id ())
              {
                face_values.reinit (cell, f);
                for (unsigned int q = 0; q < face_quadrature.size (); ++q)
                {
                  tractions[b]->vector_value (face_values.quadrature_point (q),
                                              value);
                  for (unsigned int d = 0; d < dim; ++d)
                    bad.note (value (d),
                              "Boundary condition " + std::to_string (b) +
                                "/Function",
                              prm.boundary_conditions[b].expression,
                              face_values.quadrature_point (q));
                  for (unsigned int d = 0; d < dim; ++d)
                    integrals[b * dim + d] += value (d) * face_values.JxW (q);
                  for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int c =
                      fe.system_to_component_index (i).first;
                    cell_rhs (i) +=
                      value (c) * face_values.shape_value_component (i, q, c) *
                      face_values.JxW (q);
                  }
                }
              }
        cell->get_dof_indices (local_dofs);
        force.add (local_dofs, cell_rhs);
      }
    force.compress (dealii::VectorOperation::add);
    bad.check (comm, time, "in the body and on its Neumann boundaries");
    force *= load_factor;
    dealii::Utilities::MPI::sum (integrals, comm, integrals);
    for (unsigned int b = 0; b < tractions.size (); ++b)
      for (unsigned int d = 0; d < dim; ++d)
        traction_integrals[b][d] = load_factor * integrals[b * dim + d];
    if (nodal_load)
    {
      VectorType extra (owned, comm);
      nodal_load (time, extra);
      extra.compress (dealii::VectorOperation::add);
      force += extra;
    }
  }

  template <int dim>
  void
  Elasticity<dim>::internal_force (const VectorType &u, VectorType &force) const
  {
    stiffness.vmult (force, u);
  }

  template <int dim>
  unsigned int
  Elasticity<dim>::solve_static (const double time)
  {
    dealii::AffineConstraints<double> constraints;
    dirichlet->make_constraints (time, relevant, constraints);

    // The condensed system: constrained rows and columns eliminated with
    // the prescribed values moved to the right-hand side.
    dealii::TrilinosWrappers::SparseMatrix system;
    system.reinit (stiffness);
    system = 0;
    VectorType rhs (owned, comm);
    {
      const dealii::QGauss<dim> quadrature (fe.degree + 1);
      dealii::FEValues<dim>     fe_values (
        fe, quadrature, dealii::update_gradients | dealii::update_JxW_values);
      const unsigned int                           n = fe.n_dofs_per_cell ();
      dealii::FullMatrix<double>                   cell_matrix (n, n);
      dealii::Vector<double>                       cell_rhs (n);
      std::vector<dealii::types::global_dof_index> local_dofs (n);
      for (const auto &cell : dofs.active_cell_iterators ())
        if (cell->is_locally_owned ())
        {
          fe_values.reinit (cell);
          cell_stiffness (fe_values, lambda, mu, cell_matrix);
          cell->get_dof_indices (local_dofs);
          constraints.distribute_local_to_global (
            cell_matrix, cell_rhs, local_dofs, system, rhs);
        }
      system.compress (dealii::VectorOperation::add);
      rhs.compress (dealii::VectorOperation::add);
    }
    VectorType force;
    external_force (time, force);
    dirichlet->set_zero (force);
    rhs += force;

    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = fe.degree > 1;
    amg_data.smoother_sweeps       = 2;
    amg_data.aggregation_threshold = 0.02;
    dealii::DoFTools::extract_constant_modes (
      dofs, dealii::ComponentMask (), amg_data.constant_modes);
    dealii::TrilinosWrappers::PreconditionAMG amg;
    amg.initialize (system, amg_data);

    dirichlet->apply (time, displacement);
    const unsigned int iterations = solve_cg (
      system, displacement, rhs, amg, prm, "the static elasticity system");
    constraints.distribute (displacement);
    check_finite_solution (displacement,
                           "the displacement",
                           time,
                           "the loads were finite and CG converged, so the "
                           "displacements overflow a double: "
                           "'Material/Young's modulus' = " +
                             core::format_number (prm.youngs_modulus) +
                             " Pa is too small for the loads");
    return iterations;
  }

  template <int dim>
  std::vector<std::vector<double>>
  Elasticity<dim>::boundary_forces (const VectorType &u, const double time)
  {
    VectorType f_ext, f_int (owned, comm);
    external_force (time, f_ext);
    internal_force (u, f_int);
    f_int -= f_ext;
    std::vector<std::vector<double>> forces =
      dirichlet->sum_per_condition (f_int, dim);
    for (unsigned int b = 0; b < forces.size (); ++b)
      if (prm.boundary_conditions[b].type == BoundaryType::neumann)
        forces[b] = traction_integrals[b];
    return forces;
  }

  template <int dim>
  nlohmann::json
  Elasticity<dim>::static_energy (const VectorType &u, const double time)
  {
    VectorType f_ext, f_int (owned, comm), fixed (owned, comm);
    external_force (time, f_ext);
    internal_force (u, f_int);
    fixed = 1.;
    VectorType free (fixed);
    dirichlet->set_zero (free);
    fixed -= free;
    VectorType reaction (f_int);
    reaction -= f_ext;
    reaction.scale (fixed);
    const double strain = 0.5 * (u * f_int);
    const double work   = 0.5 * (u * f_ext) + 0.5 * (u * reaction);
    return {{"strain", strain},
            {"load_work", work},
            {"balance_error", strain - work},
            {"relative_balance_error",
             work != 0 ? std::abs (strain - work) / std::abs (work) : 0}};
  }

  template <int dim>
  std::pair<double, double>
  Elasticity<dim>::errors (const VectorType &u, const double time) const
  {
    AssertThrow (
      !prm.exact_solution.empty (),
      dealii::ExcMessage ("errors need Verification/Exact solution"));
    auto exact = parse_function<dim> (
      "Verification/Exact solution", prm.exact_solution, dim);
    exact->set_time (time);
    VectorType ghosted (owned, relevant, comm);
    ghosted = u;
    return l2_h1_errors (dofs, ghosted, *exact, fe.degree, prm.exact_solution);
  }

  template <int dim>
  dealii::Vector<double>
  Elasticity<dim>::point_value (const VectorType         &u,
                                const dealii::Point<dim> &point) const
  {
    return evaluate_at_point (dofs, u, point);
  }

  template <int dim>
  std::string
  Elasticity<dim>::write_vtu (const VectorType  &u,
                              const std::string &directory,
                              const unsigned int index) const
  {
    VectorType ghosted (owned, relevant, comm);
    ghosted = u;
    dealii::DataOut<dim> data_out;
    data_out.attach_dof_handler (dofs);
    const std::vector<std::string> names (dim, "displacement");
    const std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
      interpretation (
        dim, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector (
      ghosted, names, dealii::DataOut<dim>::type_dof_data, interpretation);
    const StressPostprocessor<dim> stress (lambda, mu);
    data_out.add_data_vector (ghosted, stress);
    dealii::Vector<float> rank (triangulation.n_active_cells ());
    rank = dealii::Utilities::MPI::this_mpi_process (comm);
    data_out.add_data_vector (rank, "rank");
    data_out.build_patches (fe.degree);
    return data_out.write_vtu_with_pvtu_record (
      directory + "/", "solution", index, comm, 4);
  }

  template <int dim>
  std::vector<std::string>
  Elasticity<dim>::force_columns () const
  {
    std::vector<std::string> columns;
    for (const BoundaryCondition &bc : prm.boundary_conditions)
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back ("force_" + std::to_string (bc.boundary_id) + "_" +
                           "xyz"[d]);
    return columns;
  }

  template <int dim>
  nlohmann::json
  Elasticity<dim>::run_static ()
  {
    dealii::Timer            timer;
    RunOutput                output (prm.output_directory, comm);
    std::vector<std::string> columns = {
      "time", "cg_iterations", "max_displacement"};
    for (const std::string &c : force_columns ())
      columns.push_back (c);
    output.open_history (columns);
    std::vector<double> times;
    if (prm.time_step == 0)
      times.push_back (prm.end_time);
    else
      for (unsigned int k = 1; k * prm.time_step < prm.end_time * (1 + 1e-12);
           ++k)
        times.push_back (k * prm.time_step);
    nlohmann::json summary;
    unsigned int   iterations = 0;
    for (unsigned int k = 0; k < times.size (); ++k)
    {
      iterations                 = solve_static (times[k]);
      const auto          forces = boundary_forces (displacement, times[k]);
      std::vector<double> row    = {
           times[k], double (iterations), displacement.linfty_norm ()};
      for (const auto &f : forces)
        row.insert (row.end (), f.begin (), f.end ());
      output.history_row (row);
      if (prm.write_vtu &&
          (k + 1 == times.size () ||
           (prm.output_interval > 0 && (k + 1) % prm.output_interval == 0)))
        output.add_snapshot (times[k],
                             write_vtu (displacement, output.directory (), k));
      summary["boundary_forces"] = nlohmann::json::object ();
      for (unsigned int b = 0; b < forces.size (); ++b)
        summary["boundary_forces"]
               [std::to_string (prm.boundary_conditions[b].boundary_id)] =
                 forces[b];
    }
    summary["energy"]        = static_energy (displacement, times.back ());
    summary["problem"]       = "elasticity";
    summary["dimension"]     = dim;
    summary["degree"]        = fe.degree;
    summary["cells"]         = triangulation.n_global_active_cells ();
    summary["dofs"]          = dofs.n_dofs ();
    summary["ranks"]         = dealii::Utilities::MPI::n_mpi_processes (comm);
    summary["cg_iterations"] = iterations;
    summary["max_displacement"] = displacement.linfty_norm ();
    if (!prm.exact_solution.empty ())
    {
      const auto [l2, h1] = errors (displacement, times.back ());
      summary["l2_error"] = l2;
      summary["h1_error"] = h1;
    }
    summary["wall_time"] = timer.wall_time ();
    output.write_summary (summary);
    return summary;
  }

  template <int dim>
  const std::vector<std::vector<double>> &
  Elasticity<dim>::applied_tractions () const
  {
    return traction_integrals;
  }

  template <int dim>
  double
  Elasticity<dim>::critical_time_step () const
  {
    return critical_step;
  }

  template <int dim>
  double
  Elasticity<dim>::wave_speed_time_step () const
  {
    return wave_step;
  }

  template <int dim>
  const VectorType &
  Elasticity<dim>::lumped_mass () const
  {
    return mass;
  }

  template <int dim>
  const DirichletNodes<dim> &
  Elasticity<dim>::dirichlet_nodes () const
  {
    return *dirichlet;
  }

  template <int dim>
  const dealii::DoFHandler<dim> &
  Elasticity<dim>::dof_handler () const
  {
    return dofs;
  }

  template <int dim>
  const dealii::TrilinosWrappers::SparseMatrix &
  Elasticity<dim>::stiffness_matrix () const
  {
    return stiffness;
  }

  template <int dim>
  VectorType &
  Elasticity<dim>::solution ()
  {
    return displacement;
  }

  template <int dim>
  const FemParameters &
  Elasticity<dim>::parameters () const
  {
    return prm;
  }

  template <int dim>
  MPI_Comm
  Elasticity<dim>::communicator () const
  {
    return comm;
  }

  template <int dim>
  VectorType
  Elasticity<dim>::make_vector () const
  {
    return VectorType (owned, comm);
  }

  template <int dim>
  VectorType
  Elasticity<dim>::interpolate (const std::string &key,
                                const std::string &expression) const
  {
    VectorType v (owned, comm);
    dealii::VectorTools::interpolate (
      dofs, *parse_function<dim> (key, expression, dim), v);
    check_interpolated (dofs, v, key, expression);
    return v;
  }

  template class Elasticity<2>;
  template class Elasticity<3>;
} // namespace demfe::fem
