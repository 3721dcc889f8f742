// Verification of the fem module against analytic values:
//   test_fem <case> <parameter_files dir> <output dir> [--compare-serial]
// With --compare-serial (the mpi label) the case runs on all ranks, then
// again on each rank alone, and the measured quantities must agree to the
// stated tolerance besides passing the analytic checks.
#include <deal.II/base/mpi.h>

#include <demfe/core/csv_writer.h>
#include <demfe/core/json_output.h>
#include <demfe/fem/application.h>
#include <demfe/fem/boundary_weights.h>
#include <demfe/fem/elasticity.h>
#include <demfe/fem/elastodynamics.h>
#include <demfe/fem/heat_conduction.h>
#include <demfe/fem/point_evaluation.h>

#include "../checker.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

using namespace demfe;
using testing::Checker;

namespace
{
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  /// Named results, compared between the parallel and the serial run with
  /// a relative tolerance each.
  struct Measured
  {
    std::vector<std::tuple<std::string, double, double>> values;
    void
    add (const std::string &name, const double value, const double tolerance)
    {
      values.emplace_back (name, value, tolerance);
    }
  };

  struct Context
  {
    std::string prm_dir;
    std::string output;
    MPI_Comm    comm;
    Checker    &check;
  };

  /// The run the checks that follow read, for the verification log
  /// (checker.h): its step (0: static), mesh and wall time.
  nlohmann::json
  logged (const nlohmann::json &summary)
  {
    testing::RunRecord &r = testing::last_run ();
    r.prm_file            = "";
    r.time_step           = summary.value ("time_step", 0.);
    r.wall_time           = summary.value ("wall_time", -1.);
    r.mesh                = "";
    if (summary.contains ("degree"))
      r.mesh = "Q" + std::to_string (summary["degree"].get<int> ()) + ", ";
    if (summary.contains ("dofs"))
      r.mesh += std::to_string (summary["dofs"].get<long> ()) + " dofs";
    return summary;
  }

  fem::FemParameters
  parameters (const Context &c, const std::string &prm, Overrides overrides)
  {
    // The case's own overrides come last, so a case may redirect its output.
    overrides.insert (overrides.begin (), {"Output/Directory", c.output});
    return fem::read_fem_parameters (c.prm_dir + "/" + prm, overrides);
  }

  double
  order (const double e_coarse, const double e_fine)
  {
    return std::log2 (e_coarse / e_fine);
  }

  /// L2 and H1 errors and orders for Q1 and Q2 on three refinements.
  void
  mms_orders (const Context &c, const std::string &prm, Measured &m)
  {
    // The refinement sweep for doc/ (error against h and run time).
    std::unique_ptr<core::CsvWriter> table;
    if (dealii::Utilities::MPI::this_mpi_process (c.comm) == 0)
    {
      std::filesystem::create_directories (c.output);
      table = std::make_unique<core::CsvWriter> (
        c.output + "/convergence.csv",
        std::vector<std::string>{
          "degree", "h", "dofs", "l2_error", "h1_error", "wall_time"});
    }
    for (const unsigned int degree : {1u, 2u})
    {
      std::vector<double> l2, h1;
      std::cout << "  " << prm << ", Q" << degree
                << ":\n    h        dofs     L2 error      H1 error      "
                   "wall time [s]"
                << std::endl;
      for (const unsigned int refinement : {1u, 2u, 3u})
      {
        const fem::FemParameters run_prm =
          parameters (c,
                      prm,
                      {{"Finite element/Degree", std::to_string (degree)},
                       {"Mesh/Global refinements", std::to_string (refinement)},
                       {"Output/VTU", "false"}});
        // Runs of milliseconds: the work-precision plot takes the best of
        // three wall times (the first also pays for warming the caches).
        nlohmann::json summary = fem::run_problem (run_prm, c.comm);
        for (unsigned int repeat = 1; repeat < 3; ++repeat)
          summary["wall_time"] = std::min (
            summary["wall_time"].get<double> (),
            fem::run_problem (run_prm, c.comm)["wall_time"].get<double> ());
        logged (summary);
        l2.push_back (summary["l2_error"]);
        h1.push_back (summary["h1_error"]);
        if (table)
          table->write_row ({double (degree),
                             1.0 / (4 << refinement),
                             summary["dofs"].get<double> (),
                             l2.back (),
                             h1.back (),
                             summary["wall_time"].get<double> ()});
        std::cout << "    1/" << (4 << refinement) << "  " << summary["dofs"]
                  << "  " << l2.back () << "  " << h1.back () << "  "
                  << summary["wall_time"] << std::endl;
        const std::string level =
          "Q" + std::to_string (degree) + " r" + std::to_string (refinement);
        // Errors are differences of the solution; the solvers stop at 1e-12
        // relative residual, far below the errors.
        m.add (level + " L2 error", l2.back (), 1e-6);
        m.add (level + " H1 error", h1.back (), 1e-6);
      }
      for (unsigned int k = 1; k < 3; ++k)
        std::cout << "    orders " << k << ": L2 " << order (l2[k - 1], l2[k])
                  << ", H1 " << order (h1[k - 1], h1[k]) << std::endl;
      const std::string q = "Q" + std::to_string (degree);
      c.check.absolute (q + " L2 order (h = 1/16 -> 1/32)",
                        order (l2[1], l2[2]),
                        degree + 1,
                        0.1);
      c.check.absolute (
        q + " H1 order (h = 1/16 -> 1/32)", order (h1[1], h1[2]), degree, 0.1);
    }
  }

  Measured
  elasticity_mms (const Context &c)
  {
    Measured m;
    mms_orders (c, "fem_elasticity_mms.prm", m);
    return m;
  }

  Measured
  heat_mms (const Context &c)
  {
    Measured m;
    mms_orders (c, "fem_heat_mms.prm", m);
    return m;
  }

  // Timoshenko: P L^3 / (3 E I) + P L / (kappa G A), see fem_cantilever.prm.
  constexpr double cantilever_timoshenko = 32.0 + 0.048;

  Measured
  cantilever (const Context &c)
  {
    Measured           m;
    const auto         prm = parameters (c, "fem_cantilever.prm", {});
    fem::Elasticity<2> beam (prm, c.comm);
    beam.setup ();
    const nlohmann::json summary = logged (beam.run_static ());
    const double tip = -beam.point_value (beam.solution (), {20, 0.5}) (1);
    std::cout << "  " << summary["dofs"] << " dofs, "
              << summary["cg_iterations"] << " CG iterations, "
              << summary["wall_time"] << " s" << std::endl;
    c.check.relative ("tip deflection vs Timoshenko (Euler-Bernoulli 32.0)",
                      tip,
                      cantilever_timoshenko,
                      0.01);
    // Strain energy = work of the end load P = 1: P delta / 2.
    c.check.relative ("strain energy vs P delta_Timoshenko / 2",
                      summary["energy"]["strain"],
                      0.5 * cantilever_timoshenko,
                      0.01);
    c.check.at_most ("Clapeyron: |U - W / 2| / (W / 2), CG tolerance 1e-12",
                     summary["energy"]["relative_balance_error"],
                     1e-8);
    // Equilibrium: the clamp carries the end load.
    const auto reaction = summary["boundary_forces"]["0"];
    c.check.absolute ("clamp reaction y = P", reaction[1], 1.0, 1e-8);
    c.check.absolute ("clamp reaction x = 0", reaction[0], 0.0, 1e-8);
    c.check.absolute (
      "applied end force y", summary["boundary_forces"]["1"][1], -1.0, 1e-12);
    c.check.is_true ("solution.pvd written",
                     std::filesystem::exists (c.output + "/solution.pvd"));
    m.add ("tip deflection", tip, 1e-8);
    return m;
  }

  Measured
  dynamic_relaxation (const Context &c)
  {
    Measured           m;
    const auto         prm = parameters (c,
                                 "fem_cantilever.prm",
                                 {{"Problem", "dynamic_relaxation"},
                                          // 20 x 1 cells: half the iterations of 40 x
                                          // 2, as omega_max ~ 1 / h.
                                          {"Mesh/Subdivisions", "20, 1"},
                                          {"Output/VTU", "false"}});
    fem::Elasticity<2> beam (prm, c.comm);
    beam.setup ();
    beam.solve_static (prm.end_time);
    const fem::VectorType direct  = beam.solution ();
    const nlohmann::json  summary = logged (fem::run_dynamic_relaxation (beam));
    fem::VectorType       difference (beam.solution ());
    difference -= direct;
    const double relative = difference.l2_norm () / direct.l2_norm ();
    const double tip      = -beam.point_value (beam.solution (), {20, 0.5}) (1);
    std::cout << "  dynamic relaxation (" << summary["damping"]
              << " damping): " << summary["iterations"] << " iterations, dt "
              << summary["time_step"] << ", " << summary["wall_time"] << " s"
              << std::endl;
    c.check.at_most ("|u_DR - u_direct| / |u_direct|", relative, 1e-3);
    c.check.relative (
      "DR tip deflection vs Timoshenko", tip, cantilever_timoshenko, 0.01);
    // Converged to 1e-7 relative residual: solutions agree to ~1e-6.
    m.add ("DR tip deflection", tip, 1e-5);

    // Kinetic damping on the bar of fem_bar_vibration.prm pulled by an end
    // traction t = 0.01: u(L) = t L / E exactly (linear in x), reaction -t H.
    const auto bar_prm =
      parameters (c,
                  "fem_bar_vibration.prm",
                  {{"Problem", "dynamic_relaxation"},
                   {"Initial conditions/Displacement", ""},
                   {"Boundary condition 1/Boundary id", "1"},
                   {"Boundary condition 1/Type", "neumann"},
                   {"Boundary condition 1/Function", "0.01; 0"},
                   {"Dynamic relaxation/Damping", "kinetic"},
                   {"Dynamic relaxation/Tolerance", "1e-8"},
                   {"Output/VTU", "false"},
                   {"Output/History interval", "10"},
                   {"Output/Directory", c.output + "/kinetic_bar"}});
    fem::Elasticity<2> bar (bar_prm, c.comm);
    bar.setup ();
    const nlohmann::json bar_summary =
      logged (fem::run_dynamic_relaxation (bar));
    const double end_u = bar.point_value (bar.solution (), {1, 0.025}) (0);
    std::cout << "  kinetic damping, bar: " << bar_summary["iterations"]
              << " iterations" << std::endl;
    c.check.relative ("kinetic DR bar: u(L) vs t L / E", end_u, 0.01, 1e-6);
    c.check.relative ("kinetic DR bar: reaction vs -t H",
                      bar_summary["boundary_forces"]["0"][0].get<double> (),
                      -0.01 * 0.05,
                      1e-6);
    // U = (t H) u(L) / 2 = t^2 H L / (2 E).
    c.check.relative ("kinetic DR bar: strain energy vs t^2 H L / (2 E)",
                      bar_summary["energy"]["strain"],
                      0.01 * 0.01 * 0.05 / 2,
                      1e-6);
    m.add ("kinetic DR u(L)", end_u, 1e-6);

    // The same bar loaded in 4 increments: each one relaxes to the linear
    // solution of its load factor k/4, u(L) = (k/4) t L / E.
    auto stepped_prm                  = bar_prm;
    stepped_prm.relaxation_increments = 4;
    stepped_prm.output_directory      = c.output + "/kinetic_bar_increments";
    fem::Elasticity<2> stepped (stepped_prm, c.comm);
    stepped.setup ();
    const nlohmann::json stepped_summary =
      fem::run_dynamic_relaxation (stepped);
    const nlohmann::json &increments = stepped_summary["increments"];
    c.check.is_true ("kinetic DR bar in 4 increments: 4 converged increments",
                     increments.size () == 4);
    const double u_max = stepped_summary["max_displacement"].get<double> ();
    for (unsigned int k = 0; k + 1 < increments.size (); ++k)
      c.check.relative ("kinetic DR bar, increment " + std::to_string (k + 1) +
                          ": max |u| against (k/4) max |u| of the full load",
                        increments[k]["max_displacement"].get<double> (),
                        (k + 1) / 4. * u_max,
                        1e-6);
    c.check.relative ("kinetic DR bar in 4 increments: u(L) vs t L / E",
                      stepped.point_value (stepped.solution (), {1, 0.025}) (0),
                      0.01,
                      1e-6);
    std::cout << "  kinetic damping, bar in 4 increments: "
              << stepped_summary["iterations"] << " iterations" << std::endl;
    return m;
  }

  /// Times where @p u changes sign, linearly interpolated.
  std::vector<double>
  zero_crossings (const std::vector<double> &t, const std::vector<double> &u)
  {
    std::vector<double> crossings;
    for (unsigned int i = 1; i < t.size (); ++i)
      if ((u[i - 1] > 0) != (u[i] > 0))
        crossings.push_back (t[i - 1] +
                             (t[i] - t[i - 1]) * u[i - 1] / (u[i - 1] - u[i]));
    return crossings;
  }

  Measured
  bar_vibration (const Context &c)
  {
    Measured m;
    {
      const auto         prm = parameters (c, "fem_bar_vibration.prm", {});
      fem::Elasticity<2> bar (prm, c.comm);
      bar.setup ();
      const nlohmann::json summary = logged (fem::run_elastodynamics (bar));
      MPI_Barrier (c.comm);
      auto       history = testing::read_history (c.output + "/history.csv");
      const auto crossings =
        zero_crossings (history["time"], history["probe_x"]);
      std::cout << "  " << summary["steps"] << " steps of "
                << summary["time_step"] << " s (critical "
                << summary["critical_time_step"] << ", wave-speed estimate "
                << summary["wave_speed_time_step"] << "), "
                << summary["wall_time"] << " s" << std::endl;
      c.check.is_true ("three zero crossings of the tip",
                       crossings.size () >= 3);
      const double period =
        crossings.size () >= 3 ? crossings[2] - crossings[0] : 0;
      c.check.relative (
        "first longitudinal period vs 4 L / c", period, 4.0, 0.01);
      // Central difference conserves a shadow energy; the energy itself
      // oscillates by O((omega dt)^2), here below 1e-3 of the total.
      c.check.at_most ("max |E(t) - E(0)| / E(0), undamped",
                       summary["relative_energy_drift"],
                       1e-3);
      m.add ("period", period, 1e-10);
      m.add ("energy drift", summary["relative_energy_drift"], 1e-6);
    }
    {
      // Mass-proportional damping C = alpha M: the amplitude of every mode
      // decays as exp(-alpha t / 2).
      const double alpha = 0.05;
      const auto   prm   = parameters (
        c,
        "fem_bar_vibration.prm",
        {{"Material/Rayleigh mass coefficient", std::to_string (alpha)},
             {"Output/Directory", c.output + "/damped"},
             {"Output/VTU", "false"}});
      fem::Elasticity<2> bar (prm, c.comm);
      bar.setup ();
      const nlohmann::json energy = fem::run_elastodynamics (bar)["energy"];
      MPI_Barrier (c.comm);
      // The first mode from rest at full strain: dE/dt = -alpha 2 T with
      // T = E sin^2(omega t), so E(t) / E(0) = exp(-alpha t + alpha
      // sin(2 omega t) / (2 omega)), omega = pi c / (2 L), t = 5.5.
      const double omega = dealii::numbers::PI / 2, t_end = 5.5;
      const double e_end =
        energy["kinetic"].get<double> () + energy["strain"].get<double> ();
      c.check.relative (
        "damped: E(t_end) / E(0) vs exp(-alpha t + alpha sin(2 omega t) / "
        "(2 omega))",
        e_end / energy["initial"].get<double> (),
        std::exp (-alpha * t_end +
                  alpha * std::sin (2 * omega * t_end) / (2 * omega)),
        1e-3);
      c.check.at_most ("damped: energy balance E + D - E(0), relative",
                       energy["relative_balance_error"],
                       1e-3);
      auto history  = testing::read_history (c.output + "/damped/history.csv");
      const auto &t = history["time"], &u = history["probe_x"];
      double      peak = 0, peak_time = 0;
      for (unsigned int i = 0; i < t.size (); ++i)
        if (t[i] > 3 && t[i] < 5 && u[i] > peak)
        {
          peak      = u[i];
          peak_time = t[i];
        }
      c.check.relative ("damped amplitude after one period vs exp(-alpha t/2)",
                        peak / u[0],
                        std::exp (-alpha * peak_time / 2),
                        0.01);
      m.add ("damped peak", peak, 1e-10);
    }
    {
      // The end x = 0 pushed at constant speed v0 (time-dependent
      // Dirichlet): before the wave reaches x = L (t < L / c) the support
      // force is the impedance force rho c v0 H.
      const double v0 = 1e-3;
      const auto   prm =
        parameters (c,
                    "fem_bar_vibration.prm",
                    {{"Initial conditions/Displacement", ""},
                     {"Boundary condition 0/Function", "0.001*t; 0"},
                     {"Time/End time", "0.9"},
                     {"Output/Directory", c.output + "/pushed"},
                     {"Output/VTU", "false"}});
      fem::Elasticity<2> bar (prm, c.comm);
      bar.setup ();
      const nlohmann::json energy = fem::run_elastodynamics (bar)["energy"];
      MPI_Barrier (c.comm);
      // The support does the work rho c H v0^2 t, shared equally by the
      // kinetic and strain energy of the travelling wave.
      c.check.relative ("pushed bar: support work at t = 0.9 vs rho c H v0^2 t",
                        energy["support_work"],
                        0.05 * v0 * v0 * 0.9,
                        0.02);
      c.check.relative ("pushed bar: kinetic vs strain energy of the wave",
                        energy["kinetic"],
                        energy["strain"],
                        0.02);
      c.check.at_most ("pushed bar: energy balance E - W_support, relative",
                       energy["relative_balance_error"],
                       5e-3);
      auto   history = testing::read_history (c.output + "/pushed/history.csv");
      double sum     = 0;
      unsigned int n = 0;
      for (unsigned int i = 0; i < history["time"].size (); ++i)
        if (history["time"][i] > 0.2)
        {
          sum += history["force_0_x"][i];
          ++n;
        }
      c.check.relative ("pushed bar: mean support force, 0.2 < t < 0.9, vs "
                        "rho c v0 H",
                        sum / n,
                        v0 * 0.05,
                        0.02);
      m.add ("pushed bar force", sum / n, 1e-8);
    }
    return m;
  }

  double
  slab_series (const double x, const double t)
  {
    double sum = 0;
    for (unsigned int n = 0; n < 400; ++n)
    {
      const double k = (2 * n + 1) * dealii::numbers::PI / 2;
      sum += 2 / k * std::sin (k * x) * std::exp (-k * k * t);
    }
    return 1 - sum;
  }

  Measured
  heat_slab (const Context &c)
  {
    Measured m;
    struct Variant
    {
      std::string name;
      Overrides   overrides;
      double      tolerance;
    };
    // Implicit Euler's error at dt = 2.5e-4 is about 4e-4 (modes n <= 2);
    // the explicit Q1 run has a smaller step and a lumped-capacity error of
    // O(h^2).
    const std::vector<Variant> variants = {
      {"implicit Euler, Q2", {}, 1e-3},
      {"explicit, lumped Q1",
       {{"Heat/Scheme", "explicit"},
        {"Finite element/Degree", "1"},
        {"Mesh/Subdivisions", "40, 1"},
        {"Time/Time step", "0"},
        {"Output/Directory", c.output + "/explicit"}},
       1e-3}};
    for (const Variant &v : variants)
    {
      const auto prm = parameters (c, "fem_heat_slab.prm", v.overrides);
      fem::HeatConduction<2> slab (prm, c.comm);
      slab.setup ();
      const nlohmann::json summary = logged (slab.run ());
      double               error   = 0;
      for (unsigned int i = 1; i <= 10; ++i)
      {
        const double x = 0.1 * i;
        const double T = fem::evaluate_at_point (
          slab.dof_handler (), slab.solution (), {x, 0.025}) (0);
        error = std::max (error, std::abs (T - slab_series (x, prm.end_time)));
      }
      std::cout << "  " << v.name << ": " << summary["steps"] << " steps of "
                << summary["time_step"] << " s, " << summary["wall_time"]
                << " s" << std::endl;
      c.check.absolute ("slab " + v.name +
                          ": max |T - series| at x = 0.1 ... 1, t = 0.1",
                        error,
                        0,
                        v.tolerance);
      c.check.at_most ("slab " + v.name +
                         ": |heat content change - heat supplied| / content",
                       summary["energy"]["relative_balance_error"],
                       1e-12);
      m.add (v.name + " error", error, 1e-6);
    }
    {
      // Steady: linear profile, heat flow k H (T0 - T1) / L through x = 0.
      const auto prm =
        parameters (c,
                    "fem_heat_slab.prm",
                    {{"Heat/Scheme", "steady"},
                     {"Boundary condition 1/Boundary id", "1"},
                     {"Boundary condition 1/Function", "0"},
                     {"Output/Directory", c.output + "/steady"}});
      fem::HeatConduction<2> slab (prm, c.comm);
      slab.setup ();
      const nlohmann::json summary = logged (slab.run ());
      c.check.absolute ("steady heat flow in at x = 0",
                        summary["heat_flows"]["0"],
                        0.05,
                        1e-10);
      c.check.absolute ("steady heat flow in at x = L",
                        summary["heat_flows"]["1"],
                        -0.05,
                        1e-10);
      c.check.at_most ("steady: |sum of supplied heat flows| / sum |flow|",
                       summary["energy"]["relative_balance_error"],
                       1e-10);
      m.add ("steady flow", summary["heat_flows"]["0"], 1e-8);
    }
    return m;
  }

  /// Temporal orders of the theta scheme on fem_heat_decay.prm.
  Measured
  heat_theta (const Context &c)
  {
    Measured m;
    for (const double theta : {1.0, 0.5})
    {
      std::vector<double> l2;
      for (const unsigned int steps : {10u, 20u, 40u})
      {
        const auto summary = logged (fem::run_problem (
          parameters (c,
                      "fem_heat_decay.prm",
                      {{"Heat/Theta", std::to_string (theta)},
                       {"Time/Time step", std::to_string (0.05 / steps)}}),
          c.comm));
        l2.push_back (summary["l2_error"].get<double> ());
        std::cout << "  theta " << theta << ", " << steps
                  << " steps: L2 error at t = 0.05 " << l2.back () << std::endl;
        m.add ("theta " + std::to_string (theta) + " steps " +
                 std::to_string (steps),
               l2.back (),
               1e-6);
      }
      const double expected = theta == 1.0 ? 1 : 2;
      c.check.absolute ((theta == 1.0 ? "implicit Euler" : "Crank-Nicolson") +
                          std::string (" temporal L2 order (20 -> 40 steps)"),
                        order (l2[1], l2[2]),
                        expected,
                        0.1);
    }
    return m;
  }

  Measured
  gmsh_mesh (const Context &c)
  {
    // The unit-thickness strip 0 < x < 2, 0 < y < 1 of meshes/strip.msh:
    // physical line 10 at x = 0 (T = 1), 11 at x = 2 (T = 0), steady: heat
    // flow k H (T0 - T1) / L = 0.5.
    Measured   m;
    const auto summary = logged (
      fem::run_problem (parameters (c, "fem_heat_gmsh.prm", {}), c.comm));
    c.check.absolute ("cells after 2 refinements", summary["cells"], 32, 0);
    c.check.absolute ("Gmsh strip: heat flow in at id 10",
                      summary["heat_flows"]["10"],
                      0.5,
                      1e-10);
    c.check.absolute ("Gmsh strip: heat flow in at id 11",
                      summary["heat_flows"]["11"],
                      -0.5,
                      1e-10);
    m.add ("flow", summary["heat_flows"]["10"], 1e-8);
    return m;
  }

  Measured
  three_d (const Context &c)
  {
    Measured m;
    {
      // The cantilever with a square section, Q2, 40 x 2 x 2 cells.
      const auto prm =
        parameters (c,
                    "fem_cantilever_3d.prm",
                    {{"Output/Directory", c.output + "/cantilever"}});
      fem::Elasticity<3> beam (prm, c.comm);
      beam.setup ();
      const nlohmann::json summary = logged (beam.run_static ());
      const double         tip =
        -beam.point_value (beam.solution (), {20, 0.5, 0.5}) (1);
      std::cout << "  3D cantilever: " << summary["dofs"] << " dofs, "
                << summary["cg_iterations"] << " CG iterations, "
                << summary["wall_time"] << " s" << std::endl;
      c.check.relative (
        "3D tip deflection vs Timoshenko", tip, cantilever_timoshenko, 0.01);
      c.check.absolute ("3D clamp reaction y = P",
                        summary["boundary_forces"]["0"][1].get<double> (),
                        1.0,
                        1e-8);
      m.add ("3D tip deflection", tip, 1e-8);
    }
    {
      // Cylinder, linear temperature along the axis: flow k A_h / L with
      // A_h the regular n-gon of the n = 4 2^r boundary vertices.
      const auto prm =
        parameters (c,
                    "fem_heat_cylinder.prm",
                    {{"Mesh/Global refinements", "2"},
                     {"Output/Directory", c.output + "/cylinder"}});
      const auto   summary = logged (fem::run_problem (prm, c.comm));
      const double n       = 16;
      const double area = n / 2 * 0.25 * std::sin (2 * dealii::numbers::PI / n);
      c.check.relative ("cylinder: heat flow in at id 1 vs k A_h / L",
                        summary["heat_flows"]["1"].get<double> (),
                        area / 2,
                        1e-10);
      c.check.relative ("cylinder: heat flow in at id 2 vs -k A_h / L",
                        summary["heat_flows"]["2"].get<double> (),
                        -area / 2,
                        1e-10);
      m.add ("cylinder flow", summary["heat_flows"]["1"].get<double> (), 1e-8);
    }
    {
      // The fixed-free bar of fem_bar_vibration.prm in 3D (40 x 1 x 1 Q1).
      const auto prm = parameters (
        c,
        "fem_bar_vibration.prm",
        {{"Dimension", "3"},
         {"Mesh/Lower corner", "0, 0, 0"},
         {"Mesh/Upper corner", "1, 0.05, 0.05"},
         {"Mesh/Subdivisions", "40, 1, 1"},
         {"Initial conditions/Displacement", "0.01*sin(pi*x/2); 0; 0"},
         {"Boundary condition 0/Function", "0; 0; 0"},
         {"Output/Probe point", "1, 0, 0"},
         {"Output/VTU", "false"},
         {"Output/Directory", c.output + "/bar"}});
      fem::Elasticity<3> bar (prm, c.comm);
      bar.setup ();
      fem::run_elastodynamics (bar);
      MPI_Barrier (c.comm);
      auto history = testing::read_history (c.output + "/bar/history.csv");
      const auto crossings =
        zero_crossings (history["time"], history["probe_x"]);
      const double period =
        crossings.size () >= 3 ? crossings[2] - crossings[0] : 0;
      c.check.relative (
        "3D bar: first longitudinal period vs 4 L / c", period, 4.0, 0.01);
      m.add ("3D bar period", period, 1e-10);
    }
    return m;
  }

  /// The coupling hooks: loads given as nodal vectors instead of prm
  /// Neumann conditions.
  Measured
  nodal_loads (const Context &c)
  {
    Measured m;
    {
      // The cantilever's end load P = 1 as consistent nodal forces on id 1
      // (weights: integrals of the shape functions over the face).
      const auto prm = parameters (
        c,
        "fem_cantilever.prm",
        {{"Boundary condition 1/Boundary id", "-1"}, {"Output/VTU", "false"}});
      fem::Elasticity<2> beam (prm, c.comm);
      beam.setup ();
      const auto weights = fem::boundary_weights (beam.dof_handler (), 1, 1);
      beam.set_nodal_load (
        [&] (const double, fem::VectorType &load)
        {
          for (const auto &[dof, w] : weights)
            load[dof] += -1.0 * w; // traction -P/H, H = 1
        });
      const nlohmann::json summary = logged (beam.run_static ());
      const double tip = -beam.point_value (beam.solution (), {20, 0.5}) (1);
      c.check.relative ("nodal-load cantilever: tip deflection vs Timoshenko",
                        tip,
                        cantilever_timoshenko,
                        0.01);
      c.check.absolute ("nodal-load cantilever: clamp reaction y = P",
                        summary["boundary_forces"]["0"][1].get<double> (),
                        1.0,
                        1e-8);
      m.add ("nodal-load tip deflection", tip, 1e-8);
    }
    {
      // Steady slab, T = 0 at x = 0, heat q = 2 per area put in at x = L as
      // nodal heat: T(L) = q L / k, and the heat leaves through x = 0.
      const auto             prm = parameters (c,
                                   "fem_heat_slab.prm",
                                   {{"Heat/Scheme", "steady"},
                                                {"Boundary condition 0/Function", "0"},
                                                {"Output/Directory", c.output + "/heat"}});
      fem::HeatConduction<2> slab (prm, c.comm);
      slab.setup ();
      const auto weights = fem::boundary_weights (slab.dof_handler (), 1);
      slab.set_nodal_heat (
        [&] (const double, fem::VectorType &heat)
        {
          for (const auto &[dof, w] : weights)
            heat[dof] += 2.0 * w;
        });
      const nlohmann::json summary = logged (slab.run ());
      const double         T_end   = fem::evaluate_at_point (
        slab.dof_handler (), slab.solution (), {1, 0.025}) (0);
      c.check.relative ("nodal-heat slab: T(L) vs q L / k", T_end, 2.0, 1e-10);
      c.check.relative ("nodal-heat slab: heat flow at x = 0 vs -q H",
                        summary["heat_flows"]["0"].get<double> (),
                        -0.1,
                        1e-10);
      m.add ("nodal-heat T(L)", T_end, 1e-8);
    }
    return m;
  }

  const std::map<std::string, std::function<Measured (const Context &)>> cases =
    {{"elasticity_mms", elasticity_mms},
     {"heat_mms", heat_mms},
     {"cantilever", cantilever},
     {"dynamic_relaxation", dynamic_relaxation},
     {"bar_vibration", bar_vibration},
     {"heat_slab", heat_slab},
     {"gmsh_mesh", gmsh_mesh},
     {"heat_theta", heat_theta},
     {"three_d", three_d},
     {"nodal_loads", nodal_loads}};
} // namespace

int
main (int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi (argc, argv, 1);
  const unsigned int                       rank =
    dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD);
  if (rank != 0)
    std::cout.rdbuf (nullptr); // one report, from rank 0
  return testing::guarded_main (
    [&] ()
    {
      AssertThrow (
        (argc == 4 || argc == 5) && cases.count (argv[1]) > 0,
        dealii::ExcMessage (
          std::string ("usage: ") + argv[0] +
          " <case> <parameter_files dir> <output dir> [--compare-serial]"));
      const bool compare =
        argc == 5 && std::string (argv[4]) == "--compare-serial";
      // Only the serial verification run reports to DEMFE_VERIFY_LOG.
      Checker check (rank == 0 && !compare ? "fem." + std::string (argv[1])
                                           : std::string ());
      const Measured parallel =
        cases.at (argv[1]) ({argv[2], argv[3], MPI_COMM_WORLD, check});
      if (compare)
      {
        std::cout << "  the same case on one rank:" << std::endl;
        Checker         unused;
        std::streambuf *buffer = std::cout.rdbuf (nullptr);
        const Measured  serial = cases.at (argv[1]) (
          {argv[2],
            std::string (argv[3]) + "/serial_" + std::to_string (rank),
            MPI_COMM_SELF,
            unused});
        std::cout.rdbuf (buffer);
        for (unsigned int i = 0; i < parallel.values.size (); ++i)
          check.relative ("2 ranks vs 1 rank: " +
                            std::get<0> (parallel.values[i]),
                          std::get<1> (parallel.values[i]),
                          std::get<1> (serial.values[i]),
                          std::get<2> (parallel.values[i]));
      }
      return check.exit_code ();
    });
}
