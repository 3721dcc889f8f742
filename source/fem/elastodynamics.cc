#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/step_count.h>
#include <demfe/fem/elastodynamics.h>
#include <demfe/fem/run_output.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace demfe::fem
{
  namespace
  {
    /**
     * The dof of each component whose support point is nearest the probe
     * point, so that a probe costs one reduction per history row.
     */
    template <int dim> class Probe
    {
    public:
      Probe (const Elasticity<dim> &elasticity, const dealii::Point<dim> &at)
          : comm (elasticity.communicator ())
      {
        const auto &dofs = elasticity.dof_handler ();
        std::map<dealii::types::global_dof_index, dealii::Point<dim>> points;
        dealii::DoFTools::map_dofs_to_support_points (
          dealii::StaticMappingQ1<dim>::mapping, dofs, points);
        const dealii::IndexSet owned = dofs.locally_owned_dofs ();
        std::vector<double>    best (dim, 1e300);
        dof.assign (dim, dealii::numbers::invalid_dof_index);
        const auto                                  &fe = dofs.get_fe ();
        std::vector<dealii::types::global_dof_index> local (
          fe.n_dofs_per_cell ());
        for (const auto &cell : dofs.active_cell_iterators ())
          if (cell->is_locally_owned ())
          {
            cell->get_dof_indices (local);
            for (unsigned int i = 0; i < local.size (); ++i)
            {
              const unsigned int c = fe.system_to_component_index (i).first;
              const double       d = points[local[i]].distance (at);
              if (owned.is_element (local[i]) && d < best[c])
              {
                best[c] = d;
                dof[c]  = local[i];
              }
            }
          }
        // Keep the dof on the rank with the nearest point (lowest rank on
        // ties).
        const unsigned int rank =
          dealii::Utilities::MPI::this_mpi_process (comm);
        for (unsigned int c = 0; c < dim; ++c)
        {
          const double nearest = dealii::Utilities::MPI::min (best[c], comm);
          const unsigned int winner = dealii::Utilities::MPI::min (
            best[c] == nearest ? rank : 1u << 30, comm);
          if (rank != winner)
            dof[c] = dealii::numbers::invalid_dof_index;
        }
        distance = dealii::Utilities::MPI::min (best[0], comm);
      }

      std::vector<double>
      values (const VectorType &u) const
      {
        std::vector<double> v (dim, 0.0);
        for (unsigned int c = 0; c < dim; ++c)
          if (dof[c] != dealii::numbers::invalid_dof_index)
            v[c] = u[dof[c]];
        dealii::Utilities::MPI::sum (v, comm, v);
        return v;
      }

      /// Distance of the recorded node from the requested point.
      double distance;

    private:
      MPI_Comm                                     comm;
      std::vector<dealii::types::global_dof_index> dof;
    };

    /// Element-wise a = r / m.
    void
    divide (const VectorType &r, const VectorType &mass, VectorType &a)
    {
      a      = r;
      auto m = mass.begin ();
      for (auto x = a.begin (); x != a.end (); ++x, ++m)
        *x /= *m;
    }

    double
    mass_product (const VectorType &v, const VectorType &mass)
    {
      VectorType mv (v);
      mv.scale (mass);
      return mv * v;
    }

    template <int dim>
    std::unique_ptr<Probe<dim>>
    make_probe (const Elasticity<dim> &elasticity)
    {
      const auto        &probe = elasticity.parameters ().probe_point;
      dealii::Point<dim> at;
      for (unsigned int d = 0; d < dim; ++d)
        at[d] = probe[d];
      return std::make_unique<Probe<dim>> (elasticity, at);
    }
  } // namespace

  template <int dim>
  nlohmann::json
  run_elastodynamics (Elasticity<dim> &elasticity)
  {
    dealii::Timer        timer;
    const FemParameters &prm       = elasticity.parameters ();
    const auto          &dirichlet = elasticity.dirichlet_nodes ();
    const VectorType    &mass      = elasticity.lumped_mass ();
    const auto          &K         = elasticity.stiffness_matrix ();
    const double alpha = prm.rayleigh_mass, beta = prm.rayleigh_stiffness;

    // Central difference with damping is stable for
    // dt <= (2 / omega)(sqrt(1 + xi^2) - xi), xi = alpha/(2 omega) + beta
    // omega/2.
    const double omega = 2 / elasticity.critical_time_step ();
    const double xi    = alpha / (2 * omega) + beta * omega / 2;
    // 2/omega (sqrt(1 + xi^2) - xi), in a form without cancellation at
    // large xi (it gave 0 at a stiffness coefficient of 1e6).
    const double critical = 2 / omega / (std::sqrt (1 + xi * xi) + xi);
    double       dt       = prm.time_step;
    if (dt == 0)
      dt = prm.courant_number * critical;
    else
      core::check_parameter ("Time/Time step",
                             dt,
                             core::Range::left_open (0, critical),
                             "the critical step of the mesh");
    const unsigned long n_steps = core::step_count (prm.end_time, dt);
    dt                          = prm.end_time / n_steps;

    RunOutput output (prm.output_directory, elasticity.communicator ());
    std::vector<std::string> columns = {"time",
                                        "kinetic_energy",
                                        "strain_energy",
                                        "external_work",
                                        "damping_dissipation",
                                        "energy_balance"};
    for (unsigned int d = 0; d < dim; ++d)
      columns.push_back (std::string ("probe_") + "xyz"[d]);
    for (const std::string &c : elasticity.force_columns ())
      columns.push_back (c);
    output.open_history (columns);
    const auto probe = make_probe (elasticity);

    VectorType &u = elasticity.solution ();
    u             = elasticity.interpolate ("Initial conditions/Displacement",
                                prm.initial_displacement);
    dirichlet.apply (0, u);
    VectorType v = elasticity.interpolate ("Initial conditions/Velocity",
                                           prm.initial_velocity);
    VectorType f_ext, f_new, f_int = elasticity.make_vector ();
    VectorType r = elasticity.make_vector (), a = elasticity.make_vector ();
    VectorType cv             = elasticity.make_vector (),
               u_old          = elasticity.make_vector ();
    const bool time_dependent = elasticity.loads_depend_on_time ();
    elasticity.external_force (0, f_ext);

    // C v = alpha M v + beta K v
    auto damping_force = [&] (const VectorType &velocity, VectorType &out)
    {
      out = velocity;
      out.scale (mass);
      out *= alpha;
      if (beta > 0)
      {
        VectorType kv = elasticity.make_vector ();
        K.vmult (kv, velocity);
        out.add (beta, kv);
      }
    };

    double work = 0, dissipation = 0, initial_energy = 0, max_drift = 0;
    // The Dirichlet dofs (1) and the work their conditions do: the
    // reaction R = K u + C v - f_ext there (trapezoidal on the displacement
    // increments) plus the kinetic energy change of the prescribed nodes.
    VectorType fixed = elasticity.make_vector ();
    fixed            = 1.;
    {
      VectorType free (fixed);
      dirichlet.set_zero (free);
      fixed -= free;
    }
    VectorType reaction     = elasticity.make_vector (),
               reaction_old = elasticity.make_vector ();
    double support = 0, fixed_kinetic_0 = 0;
    double kinetic = 0, strain = 0, in_play = 0;
    auto   fixed_kinetic = [&] (const VectorType &velocity)
    {
      VectorType vc (velocity);
      vc.scale (fixed);
      return 0.5 * mass_product (vc, mass);
    };
    auto record = [&] (const double time, const VectorType &velocity)
    {
      kinetic = 0.5 * mass_product (velocity, mass);
      strain  = 0.5 * (u * f_int);
      if (time == 0)
        fixed_kinetic_0 = fixed_kinetic (velocity);
      const double supplied =
        work + support + fixed_kinetic (velocity) - fixed_kinetic_0;
      in_play = std::max ({in_play, kinetic + strain, std::abs (supplied)});
      const double balance = kinetic + strain - supplied + dissipation;
      AssertThrow (std::isfinite (balance),
                   dealii::ExcMessage (
                     "explicit elastodynamics blew up at t = " +
                     core::format_number (time) +
                     " (non-finite energy): reduce Time/Courant number"));
      std::vector<double> row = {
        time, kinetic, strain, work, dissipation, balance};
      const auto p = probe->values (u);
      row.insert (row.end (), p.begin (), p.end ());
      // Reactions f_int + C v - f_ext at the prescribed nodes (their own
      // inertia left out); applied tractions on the Neumann ids.
      VectorType reaction (f_int);
      reaction += cv;
      reaction -= f_ext;
      const auto reactions = dirichlet.sum_per_condition (reaction, dim);
      for (unsigned int b = 0; b < reactions.size (); ++b)
      {
        const bool neumann =
          prm.boundary_conditions[b].type == BoundaryType::neumann;
        for (unsigned int d = 0; d < dim; ++d)
          row.push_back (neumann ? elasticity.applied_tractions ()[b][d]
                                 : reactions[b][d]);
      }
      output.history_row (row);
      return balance;
    };

    K.vmult (f_int, u);
    damping_force (v, cv);
    r = f_ext;
    r -= f_int;
    r -= cv;
    reaction_old = r;
    reaction_old.scale (fixed);
    reaction_old *= -1.;
    dirichlet.set_zero (r);
    divide (r, mass, a);
    initial_energy          = record (0, v);
    double     energy_scale = std::abs (initial_energy);
    VectorType v_half (v);
    v_half.add (dt / 2, a);
    dirichlet.prescribe_velocity (u, dt, dt, v_half);

    unsigned int snapshot = 0;
    if (prm.write_vtu && prm.output_interval > 0)
      output.add_snapshot (
        0, elasticity.write_vtu (u, output.directory (), snapshot++));
    for (unsigned long n = 1; n <= n_steps; ++n)
    {
      const double time = n * dt;
      u_old             = u;
      u.add (dt, v_half);
      dirichlet.apply (time, u);
      if (time_dependent)
        elasticity.external_force (time, f_new);
      else
        f_new = f_ext;
      K.vmult (f_int, u);
      // W += (f^n + f^{n+1}) / 2 . (u^{n+1} - u^n)
      u_old -= u;
      work -= 0.5 * (f_ext * u_old + f_new * u_old);
      f_ext = f_new;
      damping_force (v_half, cv);
      dissipation += dt * (v_half * cv);
      r = f_ext;
      r -= f_int;
      r -= cv;
      reaction = r;
      reaction.scale (fixed);
      reaction *= -1.;
      support -= 0.5 * (reaction_old * u_old + reaction * u_old);
      reaction_old = reaction;
      dirichlet.set_zero (r);
      divide (r, mass, a);
      if (n % prm.history_interval == 0 || n == n_steps)
      {
        v = v_half;
        v.add (dt / 2, a);
        const double balance = record (time, v);
        energy_scale         = std::max (energy_scale, std::abs (balance));
        max_drift = std::max (max_drift, std::abs (balance - initial_energy));
      }
      v_half.add (dt, a);
      dirichlet.prescribe_velocity (u, time + dt, dt, v_half);
      if (prm.write_vtu && (n == n_steps || (prm.output_interval > 0 &&
                                             n % prm.output_interval == 0)))
        output.add_snapshot (
          time, elasticity.write_vtu (u, output.directory (), snapshot++));
    }

    nlohmann::json summary;
    summary["problem"] = "elastodynamics";
    summary["dofs"]    = elasticity.dof_handler ().n_dofs ();
    summary["ranks"] =
      dealii::Utilities::MPI::n_mpi_processes (elasticity.communicator ());
    summary["time_step"]            = dt;
    summary["critical_time_step"]   = critical;
    summary["wave_speed_time_step"] = elasticity.wave_speed_time_step ();
    summary["steps"]                = n_steps;
    summary["initial_energy"]       = initial_energy;
    summary["max_energy_drift"]     = max_drift;
    summary["relative_energy_drift"] =
      energy_scale > 0 ? max_drift / energy_scale : 0;
    // The end state of the balance E_kin + E_strain + D = E^0 + W_ext.
    const double supports = support + fixed_kinetic (v) - fixed_kinetic_0;
    const double error =
      kinetic + strain + dissipation - initial_energy - work - supports;
    summary["energy"] = {
      {"kinetic", kinetic},
      {"strain", strain},
      {"initial", initial_energy},
      {"external_work", work},
      {"support_work", supports},
      {"damping_dissipated", dissipation},
      {"balance_error", error},
      {"relative_balance_error", in_play > 0 ? std::abs (error) / in_play : 0}};
    summary["probe_distance"] = probe->distance;
    summary["wall_time"]      = timer.wall_time ();
    output.write_summary (summary);
    return summary;
  }

  template <int dim>
  nlohmann::json
  run_dynamic_relaxation (Elasticity<dim> &elasticity)
  {
    dealii::Timer        timer;
    const FemParameters &prm       = elasticity.parameters ();
    const auto          &dirichlet = elasticity.dirichlet_nodes ();
    const VectorType    &mass      = elasticity.lumped_mass ();
    const auto          &K         = elasticity.stiffness_matrix ();
    const double         time      = prm.end_time;
    const double dt = prm.courant_number * elasticity.critical_time_step ();
    const bool   viscous = prm.relaxation_damping == RelaxationDamping::viscous;
    const unsigned int n_increments = prm.relaxation_increments;

    RunOutput output (prm.output_directory, elasticity.communicator ());
    output.open_history ({"increment",
                          "load_factor",
                          "iteration",
                          "relative_residual",
                          "kinetic_energy",
                          "damping"});

    // The full load: f_ext on the free dofs and the prescribed values g.
    VectorType &u = elasticity.solution ();
    u             = elasticity.make_vector ();
    VectorType g  = elasticity.make_vector ();
    dirichlet.apply (time, g);
    VectorType f_full, f_ext, f_int = elasticity.make_vector ();
    VectorType r = elasticity.make_vector (), a = elasticity.make_vector ();
    elasticity.external_force (time, f_full);
    dirichlet.set_zero (f_full);
    VectorType free (f_full);
    free = 1;
    dirichlet.set_zero (free);
    double reference = f_full.l2_norm ();
    if (reference == 0)
    {
      // Loaded by prescribed displacements only: their first residual.
      K.vmult (f_int, g);
      r = f_int;
      dirichlet.set_zero (r);
      reference = r.l2_norm ();
    }
    AssertThrow (
      reference > 0,
      dealii::ExcMessage ("dynamic relaxation: no load, nothing to do"));

    double         residual = 1, c = 0;
    unsigned int   iteration = 0, total_iterations = 0;
    const bool     root       = output.is_root ();
    nlohmann::json increments = nlohmann::json::array ();
    VectorType     v_half (a);
    for (unsigned int k = 1; k <= n_increments; ++k)
    {
      // Increment k: the loads times k/N, relaxed from the previous
      // equilibrium (its prescribed values moved to the new ones).
      const double factor = double (k) / n_increments;
      f_ext               = f_full;
      f_ext *= factor;
      u.scale (free);
      u.add (factor, g);
      K.vmult (f_int, u);
      r = f_ext;
      r -= f_int;
      dirichlet.set_zero (r);
      divide (r, mass, a);
      v_half = a;
      v_half *= dt / 2;
      double       kinetic_old = 0;
      unsigned int next_report = 1;
      double       next_decade = 0.1;
      residual                 = 1;
      for (iteration = 1; iteration <= prm.relaxation_max_iterations;
           ++iteration)
      {
        u.add (dt, v_half);
        K.vmult (f_int, u);
        r = f_ext;
        r -= f_int;
        dirichlet.set_zero (r);
        // One reduction per iteration: |r|^2, u.K u and u.M u on the free
        // dofs (r and free are zero on the prescribed ones), v.M v.
        double sums[4] = {0, 0, 0, 0};
        {
          const double *ri = r.begin (), *fi = f_int.begin (),
                       *mi = mass.begin (), *vi = v_half.begin (),
                       *ei = free.begin ();
          for (const double *ui = u.begin (); ui != u.end ();
               ++ui, ++ri, ++fi, ++mi, ++vi, ++ei)
          {
            sums[0] += *ri * *ri;
            sums[1] += *ei * *ui * *fi;
            sums[2] += *ei * *mi * *ui * *ui;
            sums[3] += *mi * *vi * *vi;
          }
          dealii::Utilities::MPI::sum (
            dealii::ArrayView<const double> (sums, 4),
            elasticity.communicator (),
            dealii::ArrayView<double> (sums, 4));
        }
        // Relative to the load of this increment.
        residual             = std::sqrt (sums[0]) / (factor * reference);
        const double kinetic = 0.5 * sums[3];
        if (iteration % prm.history_interval == 0 ||
            residual < prm.relaxation_tolerance)
          output.history_row (
            {double (k), factor, double (iteration), residual, kinetic, c});
        if (root && (residual < next_decade || iteration == next_report))
        {
          std::cout << "  dynamic relaxation: increment " << k << "/"
                    << n_increments << ", iteration " << iteration
                    << ", relative residual " << residual << std::endl;
          while (residual < next_decade)
            next_decade /= 10;
          next_report *= 10;
        }
        AssertThrow (std::isfinite (residual),
                     dealii::ExcMessage ("dynamic relaxation diverged at "
                                         "iteration " +
                                         std::to_string (iteration) +
                                         ": reduce Time/Courant number"));
        if (residual < prm.relaxation_tolerance)
          break;
        divide (r, mass, a);
        if (viscous)
        {
          // Underwood: c = 2 omega_1 with omega_1^2 the Rayleigh quotient
          // of u.
          c =
            sums[2] > 0 ? 2 * std::sqrt (std::max (0.0, sums[1] / sums[2])) : 0;
          v_half.sadd ((2 - c * dt) / (2 + c * dt), 2 * dt / (2 + c * dt), a);
        }
        else if (kinetic < kinetic_old)
        {
          // Kinetic damping: a peak of the kinetic energy has passed;
          // restart from rest.
          v_half = a;
          v_half *= dt / 2;
          kinetic_old = 0;
        }
        else
        {
          v_half.add (dt, a);
          kinetic_old = kinetic;
        }
      }
      total_iterations += iteration;
      AssertThrow (residual < prm.relaxation_tolerance,
                   dealii::ExcMessage (
                     "dynamic relaxation did not converge in 'Dynamic "
                     "relaxation/Max iterations' = " +
                     std::to_string (prm.relaxation_max_iterations) +
                     " iterations of load increment " + std::to_string (k) +
                     " of " + std::to_string (n_increments) +
                     " (relative residual " + core::format_number (residual) +
                     ")"));
      increments.push_back ({{"increment", k},
                             {"load_factor", factor},
                             {"iterations", iteration},
                             {"relative_residual", residual},
                             {"max_displacement", u.linfty_norm ()}});
    }
    if (root)
      std::cout << "  dynamic relaxation converged: " << total_iterations
                << " iterations in " << n_increments
                << " increment(s), relative residual " << residual << std::endl;
    if (prm.write_vtu)
      output.add_snapshot (time,
                           elasticity.write_vtu (u, output.directory (), 0));

    nlohmann::json summary;
    summary["problem"] = "dynamic_relaxation";
    summary["damping"] = viscous ? "viscous" : "kinetic";
    summary["dofs"]    = elasticity.dof_handler ().n_dofs ();
    summary["ranks"] =
      dealii::Utilities::MPI::n_mpi_processes (elasticity.communicator ());
    summary["time_step"]         = dt;
    summary["iterations"]        = total_iterations;
    summary["increments"]        = increments;
    summary["relative_residual"] = residual;
    summary["max_displacement"]  = u.linfty_norm ();
    summary["energy"]            = elasticity.static_energy (u, time);
    const auto forces            = elasticity.boundary_forces (u, time);
    summary["boundary_forces"]   = nlohmann::json::object ();
    for (unsigned int b = 0; b < forces.size (); ++b)
      summary["boundary_forces"]
             [std::to_string (prm.boundary_conditions[b].boundary_id)] =
               forces[b];
    summary["wall_time"] = timer.wall_time ();
    output.write_summary (summary);
    return summary;
  }

  template nlohmann::json
  run_elastodynamics<2> (Elasticity<2> &);
  template nlohmann::json
  run_elastodynamics<3> (Elasticity<3> &);
  template nlohmann::json
  run_dynamic_relaxation<2> (Elasticity<2> &);
  template nlohmann::json
  run_dynamic_relaxation<3> (Elasticity<3> &);
} // namespace demfe::fem
