#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/step_count.h>
#include <demfe/fem/cg_solve.h>
#include <demfe/fem/finite_values.h>
#include <demfe/fem/function_parsing.h>
#include <demfe/fem/heat_conduction.h>
#include <demfe/fem/mesh.h>
#include <demfe/fem/point_evaluation.h>
#include <demfe/fem/run_output.h>
#include <demfe/fem/solution_errors.h>

#include <algorithm>
#include <cmath>

namespace demfe::fem
{
  template <int dim>
  HeatConduction<dim>::HeatConduction (const FemParameters &parameters,
                                       const MPI_Comm       comm)
      : prm (parameters)
      , comm (comm)
      , triangulation (comm)
      , fe (parameters.degree)
      , dofs (triangulation)
  {
    source = parse_function<dim> ("Loads/Heat source", prm.heat_source, 1);
    for (const BoundaryCondition &bc : prm.boundary_conditions)
      fluxes.push_back (bc.type == BoundaryType::neumann
                          ? parse_function<dim> (
                              "Boundary condition/Function", bc.expression, 1)
                          : nullptr);
    applied_fluxes.assign (fluxes.size (), 0.0);
  }

  template <int dim>
  void
  HeatConduction<dim>::setup ()
  {
    make_mesh (prm.mesh, triangulation);
    check_boundary_ids (triangulation, prm.boundary_conditions, comm);
    dofs.distribute_dofs (fe);
    owned = dofs.locally_owned_dofs ();
    dealii::DoFTools::extract_locally_relevant_dofs (dofs, relevant);
    dirichlet =
      std::make_unique<DirichletNodes<dim>> (dofs, prm.boundary_conditions);
    dealii::DynamicSparsityPattern dsp (relevant);
    dealii::DoFTools::make_sparsity_pattern (dofs, dsp);
    dealii::SparsityTools::distribute_sparsity_pattern (
      dsp, owned, comm, relevant);
    stiffness.reinit (owned, owned, dsp, comm);
    capacity.reinit (owned, owned, dsp, comm);
    system.reinit (owned, owned, dsp, comm);
    lumped.reinit (owned, comm);
    temperature.reinit (owned, comm);

    const double               rho_c = prm.density * prm.heat_capacity;
    const dealii::QGauss<dim>  quadrature (fe.degree + 1);
    dealii::FEValues<dim>      fe_values (fe,
                                     quadrature,
                                     dealii::update_values |
                                       dealii::update_gradients |
                                       dealii::update_JxW_values);
    const unsigned int         n = fe.n_dofs_per_cell ();
    dealii::FullMatrix<double> cell_k (n, n), cell_m (n, n);
    std::vector<double>        cell_lumped (n);
    dealii::Vector<double>     lumped_values (n);
    std::vector<dealii::types::global_dof_index> local_dofs (n);
    double                                       eigenvalue = 0;
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        fe_values.reinit (cell);
        cell_k = 0;
        cell_m = 0;
        for (unsigned int q = 0; q < quadrature.size (); ++q)
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
            {
              cell_k (i, j) += prm.conductivity * fe_values.shape_grad (i, q) *
                               fe_values.shape_grad (j, q) * fe_values.JxW (q);
              cell_m (i, j) += rho_c * fe_values.shape_value (i, q) *
                               fe_values.shape_value (j, q) * fe_values.JxW (q);
            }
        for (unsigned int i = 0; i < n; ++i)
        {
          cell_lumped[i] = 0;
          for (unsigned int j = 0; j < n; ++j)
            cell_lumped[i] += cell_m (i, j);
          lumped_values (i) = cell_lumped[i];
        }
        cell->get_dof_indices (local_dofs);
        stiffness.add (local_dofs, cell_k);
        capacity.add (local_dofs, cell_m);
        lumped.add (local_dofs, lumped_values);
        // LAPACK's eigenvalue routine ends the program on non-finite input.
        AssertThrow (std::isfinite (cell_k.frobenius_norm ()) &&
                       std::isfinite (cell_m.frobenius_norm ()),
                     dealii::ExcMessage (
                       "the element conductance or capacity is not finite: "
                       "'Material/Conductivity' = " +
                       core::format_number (prm.conductivity) +
                       " W/m/K, 'Material/Density' = " +
                       core::format_number (prm.density) +
                       " kg/m^3 or 'Material/Heat capacity' = " +
                       core::format_number (prm.heat_capacity) +
                       " J/kg/K overflows a double on cells of " +
                       core::format_number (cell->minimum_vertex_distance ()) +
                       " m; allowed: smaller values"));
        eigenvalue = std::max (
          eigenvalue, largest_element_eigenvalue (cell_k, cell_lumped));
      }
    stiffness.compress (dealii::VectorOperation::add);
    capacity.compress (dealii::VectorOperation::add);
    lumped.compress (dealii::VectorOperation::add);
    eigenvalue = dealii::Utilities::MPI::max (eigenvalue, comm);
    AssertThrow (std::isfinite (eigenvalue) && eigenvalue > 0.,
                 dealii::ExcMessage (
                   "the largest element rate K/M is " +
                   core::format_number (eigenvalue) +
                   " 1/s: 'Material/Conductivity' = " +
                   core::format_number (prm.conductivity) +
                   " W/m/K over 'Material/Density' x 'Heat capacity' = " +
                   core::format_number (prm.density * prm.heat_capacity) +
                   " J/m^3/K leaves the range of a double; allowed: a ratio "
                   "whose rates are finite and positive"));
    // Forward Euler is stable for dt lambda_max <= 2.
    critical_step = 2 / eigenvalue;
  }

  template <int dim>
  void
  HeatConduction<dim>::set_nodal_heat (const NodalHeat &heat)
  {
    nodal_heat = heat;
  }

  template <int dim>
  void
  HeatConduction<dim>::heat_input (const double time, VectorType &f)
  {
    f.reinit (owned, comm);
    source->set_time (time);
    for (auto &q : fluxes)
      if (q)
        q->set_time (time);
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
    dealii::Vector<double>        cell_rhs (n);
    std::vector<dealii::types::global_dof_index> local_dofs (n);
    std::vector<double> integrals (fluxes.size (), 0.0);
    NonFiniteValue<dim> bad;
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        cell_rhs = 0;
        fe_values.reinit (cell);
        for (unsigned int q = 0; q < quadrature.size (); ++q)
        {
          const double s =
            bad.note (source->value (fe_values.quadrature_point (q)),
                      "Loads/Heat source",
                      prm.heat_source,
                      fe_values.quadrature_point (q));
          for (unsigned int i = 0; i < n; ++i)
            cell_rhs (i) +=
              s * fe_values.shape_value (i, q) * fe_values.JxW (q);
        }
        for (const unsigned int f : cell->face_indices ())
          if (cell->face (f)->at_boundary ())
            for (unsigned int b = 0; b < fluxes.size (); ++b)
              if (fluxes[b] && prm.boundary_conditions[b].boundary_id ==
                                 cell->face (f)->boundary_id ())
              {
                face_values.reinit (cell, f);
                for (unsigned int q = 0; q < face_quadrature.size (); ++q)
                {
                  const double flux = bad.note (
                    fluxes[b]->value (face_values.quadrature_point (q)),
                    "Boundary condition " + std::to_string (b) + "/Function",
                    prm.boundary_conditions[b].expression,
                    face_values.quadrature_point (q));
                  integrals[b] += flux * face_values.JxW (q);
                  for (unsigned int i = 0; i < n; ++i)
                    cell_rhs (i) += flux * face_values.shape_value (i, q) *
                                    face_values.JxW (q);
                }
              }
        cell->get_dof_indices (local_dofs);
        f.add (local_dofs, cell_rhs);
      }
    f.compress (dealii::VectorOperation::add);
    bad.check (comm, time, "in the body and on its Neumann boundaries");
    dealii::Utilities::MPI::sum (integrals, comm, applied_fluxes);
    if (nodal_heat)
    {
      VectorType extra (owned, comm);
      nodal_heat (time, extra);
      extra.compress (dealii::VectorOperation::add);
      f += extra;
    }
  }

  template <int dim>
  void
  HeatConduction<dim>::build_system (const double w_m, const double w_k)
  {
    dealii::AffineConstraints<double> constraints;
    dirichlet->make_constraints (0, relevant, constraints, true);
    system = 0;
    const dealii::QGauss<dim>  quadrature (fe.degree + 1);
    dealii::FEValues<dim>      fe_values (fe,
                                     quadrature,
                                     dealii::update_values |
                                       dealii::update_gradients |
                                       dealii::update_JxW_values);
    const unsigned int         n     = fe.n_dofs_per_cell ();
    const double               rho_c = prm.density * prm.heat_capacity;
    dealii::FullMatrix<double> cell_matrix (n, n);
    std::vector<dealii::types::global_dof_index> local_dofs (n);
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        fe_values.reinit (cell);
        cell_matrix = 0;
        for (unsigned int q = 0; q < quadrature.size (); ++q)
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              cell_matrix (i, j) +=
                (w_k * prm.conductivity * fe_values.shape_grad (i, q) *
                   fe_values.shape_grad (j, q) +
                 w_m * rho_c * fe_values.shape_value (i, q) *
                   fe_values.shape_value (j, q)) *
                fe_values.JxW (q);
        cell->get_dof_indices (local_dofs);
        constraints.distribute_local_to_global (
          cell_matrix, local_dofs, system);
      }
    system.compress (dealii::VectorOperation::add);
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = fe.degree > 1;
    amg_data.smoother_sweeps       = 2;
    amg = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG> ();
    amg->initialize (system, amg_data);
  }

  template <int dim>
  unsigned int
  HeatConduction<dim>::solve_with_dirichlet (const double w_m,
                                             const double w_k,
                                             const double time,
                                             VectorType  &rhs,
                                             VectorType  &T)
  {
    // T = T_g + d with T_g the prescribed values (zero elsewhere):
    // A_c d = rhs - A T_g on the free dofs, d = 0 on the prescribed ones.
    VectorType lift (owned, comm), a_lift (owned, comm), tmp (owned, comm);
    dirichlet->apply (time, lift);
    capacity.vmult (tmp, lift);
    a_lift.add (w_m, tmp);
    stiffness.vmult (tmp, lift);
    a_lift.add (w_k, tmp);
    rhs -= a_lift;
    dirichlet->set_zero (rhs);
    VectorType         d (owned, comm);
    const unsigned int iterations = solve (system, rhs, d);
    T                             = lift;
    T += d;
    return iterations;
  }

  template <int dim>
  unsigned int
  HeatConduction<dim>::solve (
    const dealii::TrilinosWrappers::SparseMatrix &matrix,
    const VectorType                             &rhs,
    VectorType                                   &x)
  {
    const double norm = rhs.l2_norm ();
    if (norm == 0)
    {
      x = 0;
      return 0;
    }
    return solve_cg (matrix, x, rhs, *amg, prm, "the heat system");
  }

  template <int dim>
  std::pair<double, double>
  HeatConduction<dim>::errors (const VectorType &T, const double time) const
  {
    AssertThrow (
      !prm.exact_solution.empty (),
      dealii::ExcMessage ("errors need Verification/Exact solution"));
    auto exact = parse_function<dim> (
      "Verification/Exact solution", prm.exact_solution, 1);
    exact->set_time (time);
    VectorType ghosted (owned, relevant, comm);
    ghosted = T;
    return l2_h1_errors (dofs, ghosted, *exact, fe.degree, prm.exact_solution);
  }

  template <int dim>
  std::string
  HeatConduction<dim>::write_vtu (const VectorType  &T,
                                  const std::string &directory,
                                  const unsigned int index) const
  {
    VectorType ghosted (owned, relevant, comm);
    ghosted = T;
    dealii::DataOut<dim> data_out;
    data_out.attach_dof_handler (dofs);
    data_out.add_data_vector (ghosted, "temperature");
    dealii::Vector<float> rank (triangulation.n_active_cells ());
    rank = dealii::Utilities::MPI::this_mpi_process (comm);
    data_out.add_data_vector (rank, "rank");
    data_out.build_patches (fe.degree);
    return data_out.write_vtu_with_pvtu_record (
      directory + "/", "solution", index, comm, 4);
  }

  template <int dim>
  nlohmann::json
  HeatConduction<dim>::run ()
  {
    dealii::Timer timer;
    const bool    steady       = prm.heat_scheme == HeatScheme::steady;
    const bool explicit_scheme = prm.heat_scheme == HeatScheme::explicit_lumped;
    double     dt              = prm.time_step;
    if (explicit_scheme)
    {
      if (dt == 0)
        dt = prm.courant_number * critical_step;
      else
        core::check_parameter ("Time/Time step",
                               dt,
                               core::Range::left_open (0, critical_step),
                               "the critical step of the explicit scheme");
    }
    const unsigned long n_steps =
      steady ? 1 : core::step_count (prm.end_time, dt);
    if (!steady)
      dt = prm.end_time / n_steps;
    const double theta = prm.theta;

    RunOutput                output (prm.output_directory, comm);
    std::vector<std::string> columns = {
      "time", "heat_content", "max_temperature"};
    for (const BoundaryCondition &bc : prm.boundary_conditions)
      columns.push_back ("heat_flow_" + std::to_string (bc.boundary_id));
    output.open_history (columns);

    VectorType &T = temperature;
    {
      auto initial = parse_function<dim> (
        "Initial conditions/Temperature", prm.initial_temperature, 1);
      dealii::VectorTools::interpolate (dofs, *initial, T);
      check_interpolated (
        dofs, T, "Initial conditions/Temperature", prm.initial_temperature);
    }
    VectorType f_old, f_new, rhs (owned, comm), tmp (owned, comm),
      reaction (owned, comm), T_old (owned, comm);
    unsigned int        iterations = 0, snapshot = 0;
    std::vector<double> flows (prm.boundary_conditions.size (), 0.0);
    // Heat balance: summed over the dofs, K drops out (its rows sum to
    // zero) and the capacity rows sum to the lumped mass, so each step
    // changes the heat content lumped.T by dt times the sum of the
    // (theta-weighted) loads F and the Dirichlet reactions R.
    VectorType ones (owned, comm);
    ones                   = 1.;
    double heat_supplied   = 0.;
    double initial_content = 0.;

    auto record = [&] (const double time)
    {
      // Dirichlet ids: the heat entering through them (nodal reaction);
      // Neumann ids: the integral of the applied flux.
      const auto sums = dirichlet->sum_per_condition (reaction, 1);
      for (unsigned int b = 0; b < flows.size (); ++b)
        flows[b] = prm.boundary_conditions[b].type == BoundaryType::dirichlet
                     ? sums[b][0]
                     : applied_fluxes[b];
      check_finite_solution (T,
                             "the temperature",
                             time,
                             "the sources and boundary values were finite, "
                             "the step failed (reduce Time/Time step)");
      std::vector<double> row = {time, lumped * T, T.linfty_norm ()};
      row.insert (row.end (), flows.begin (), flows.end ());
      output.history_row (row);
    };

    if (steady)
    {
      build_system (0, 1);
      heat_input (prm.end_time, f_new);
      rhs        = f_new;
      iterations = solve_with_dirichlet (0, 1, prm.end_time, rhs, T);
      // R = K T - F on the prescribed nodes.
      stiffness.vmult (reaction, T);
      reaction -= f_new;
      record (prm.end_time);
      heat_supplied = f_new * ones + reaction * ones;
    }
    else
    {
      if (!explicit_scheme)
        build_system (1, theta * dt);
      dirichlet->apply (0, T);
      heat_input (0, f_old);
      reaction = 0;
      record (0);
      initial_content = lumped * T;
      if (prm.write_vtu && prm.output_interval > 0)
        output.add_snapshot (0, write_vtu (T, output.directory (), snapshot++));
      for (unsigned long n = 1; n <= n_steps; ++n)
      {
        const double time = n * dt;
        T_old             = T;
        heat_input (time, f_new);
        if (explicit_scheme)
        {
          // T^{n+1} = T^n + dt M_L^{-1} (F^n - K T^n)
          stiffness.vmult (tmp, T_old);
          rhs = f_old;
          rhs -= tmp;
          VectorType increment (rhs);
          auto       m = lumped.begin ();
          for (auto x = increment.begin (); x != increment.end (); ++x, ++m)
            *x *= dt / *m;
          T += increment;
          dirichlet->apply (time, T);
          // R = M_L (T^{n+1} - T^n) / dt + K T^n - F^n
          reaction = T;
          reaction -= T_old;
          reaction.scale (lumped);
          reaction /= dt;
          reaction += tmp;
          reaction -= f_old;
          heat_supplied += dt * (f_old * ones + reaction * ones);
        }
        else
        {
          iterations += theta_step (time, dt, f_old, f_new, T, reaction);
          heat_supplied +=
            dt * (theta * (f_new * ones) + (1 - theta) * (f_old * ones) +
                  reaction * ones);
        }
        f_old = f_new;
        if (n % prm.history_interval == 0 || n == n_steps)
          record (time);
        if (prm.write_vtu && (n == n_steps || (prm.output_interval > 0 &&
                                               n % prm.output_interval == 0)))
          output.add_snapshot (time,
                               write_vtu (T, output.directory (), snapshot++));
      }
    }
    if (steady && prm.write_vtu)
      output.add_snapshot (prm.end_time, write_vtu (T, output.directory (), 0));

    nlohmann::json summary;
    summary["problem"]       = "heat";
    summary["scheme"]        = steady            ? "steady"
                               : explicit_scheme ? "explicit"
                                                 : "theta";
    summary["dimension"]     = dim;
    summary["degree"]        = fe.degree;
    summary["cells"]         = triangulation.n_global_active_cells ();
    summary["dofs"]          = dofs.n_dofs ();
    summary["ranks"]         = dealii::Utilities::MPI::n_mpi_processes (comm);
    summary["cg_iterations"] = iterations;
    summary["steps"]         = steady ? 0ul : n_steps;
    summary["time_step"]     = steady ? 0.0 : dt;
    summary["critical_time_step_explicit"] = critical_step;
    summary["heat_flows"]                  = nlohmann::json::object ();
    for (unsigned int b = 0; b < flows.size (); ++b)
      summary["heat_flows"]
             [std::to_string (prm.boundary_conditions[b].boundary_id)] =
               flows[b];
    if (steady)
    {
      // What the sources and boundaries supply must leave again: the sum
      // of F + R is 1.K T = 0.
      double scale = 0;
      for (const double q : flows)
        scale += std::abs (q);
      summary["energy"] = {{"heat_supplied_rate", heat_supplied},
                           {"relative_balance_error",
                            scale > 0 ? std::abs (heat_supplied) / scale : 0}};
    }
    else
    {
      const double content = lumped * T;
      const double error   = content - initial_content - heat_supplied;
      const double scale   = std::max ({std::abs (content),
                                        std::abs (initial_content),
                                        std::abs (heat_supplied)});
      summary["energy"]    = {
           {"heat_content", content},
           {"heat_content_initial", initial_content},
           {"heat_supplied", heat_supplied},
           {"balance_error", error},
           {"relative_balance_error", scale > 0 ? std::abs (error) / scale : 0}};
    }
    if (!prm.exact_solution.empty ())
    {
      const auto [l2, h1] = errors (T, prm.end_time);
      summary["l2_error"] = l2;
      summary["h1_error"] = h1;
    }
    summary["wall_time"] = timer.wall_time ();
    output.write_summary (summary);
    return summary;
  }

  template <int dim>
  unsigned int
  HeatConduction<dim>::theta_step (const double      time,
                                   const double      dt,
                                   const VectorType &f_old,
                                   const VectorType &f_new,
                                   VectorType       &T,
                                   VectorType       &reaction)
  {
    const double theta = prm.theta;
    // rhs = (M - (1 - theta) dt K) T^n + dt (theta F^{n+1} + (1 - theta) F^n)
    VectorType rhs (owned, comm), tmp (owned, comm);
    capacity.vmult (rhs, T);
    stiffness.vmult (tmp, T);
    rhs.add (-(1 - theta) * dt, tmp);
    rhs.add (theta * dt, f_new, (1 - theta) * dt, f_old);
    const VectorType   full_rhs (rhs);
    const unsigned int iterations =
      solve_with_dirichlet (1, theta * dt, time, rhs, T);
    // R dt = (M + theta dt K) T^{n+1} - full rhs
    capacity.vmult (reaction, T);
    stiffness.vmult (tmp, T);
    reaction.add (theta * dt, tmp);
    reaction -= full_rhs;
    reaction /= dt;
    return iterations;
  }

  template <int dim>
  void
  HeatConduction<dim>::start_transient (const double dt)
  {
    AssertThrow (
      prm.heat_scheme == HeatScheme::theta,
      dealii::ExcMessage ("parameter 'Time/Scheme' of the heat problem must be "
                          "theta when a driver steps it (the coupling)"));
    step = dt;
    build_system (1, prm.theta * dt);
    auto initial = parse_function<dim> (
      "Initial conditions/Temperature", prm.initial_temperature, 1);
    dealii::VectorTools::interpolate (dofs, *initial, temperature);
    check_interpolated (dofs,
                        temperature,
                        "Initial conditions/Temperature",
                        prm.initial_temperature);
    dirichlet->apply (0, temperature);
    heat_input (0, step_input);
    step_reaction.reinit (owned, comm);
  }

  template <int dim>
  unsigned int
  HeatConduction<dim>::advance (const double time)
  {
    VectorType f_new;
    heat_input (time + step, f_new);
    const unsigned int iterations = theta_step (
      time + step, step, step_input, f_new, temperature, step_reaction);
    step_input = f_new;
    return iterations;
  }

  template <int dim>
  double
  HeatConduction<dim>::heat_content () const
  {
    return lumped * temperature;
  }

  template <int dim>
  std::vector<double>
  HeatConduction<dim>::dirichlet_heat_flows () const
  {
    const auto          sums = dirichlet->sum_per_condition (step_reaction, 1);
    std::vector<double> flows;
    for (const auto &s : sums)
      flows.push_back (s[0]);
    return flows;
  }

  template <int dim>
  double
  HeatConduction<dim>::critical_time_step () const
  {
    return critical_step;
  }

  template <int dim>
  typename HeatConduction<dim>::VectorType &
  HeatConduction<dim>::solution ()
  {
    return temperature;
  }

  template <int dim>
  const dealii::DoFHandler<dim> &
  HeatConduction<dim>::dof_handler () const
  {
    return dofs;
  }

  template class HeatConduction<2>;
  template class HeatConduction<3>;
} // namespace demfe::fem
