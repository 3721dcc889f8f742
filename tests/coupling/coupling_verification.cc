// Verification of the DEM-FE coupling (issue 7) against analytic values:
// `test_coupling <case> <parameter_files dir> <output dir> [--compare-serial]`.
//   impact      ball on the end of a free elastic bar, explicit FE: momentum
//               conserved, energy error shrinking with the step (table),
//               and with the ball on a face node (shared footprints)
//   beam        particles on a clamped beam by dynamic relaxation: mid-span
//               deflection against Timoshenko, reactions against the weight,
//               against the static iteration
//   heat        a heated particle on an FE column: steady temperature
//               theta_base + Q (1/H + L/(k A)), heat out = heat in
// Every coupled run also checks its own force and heat balance (1e-12).
// With --compare-serial (label mpi) the case runs distributed and compares
// the serial run's key numbers.
#include <deal.II/base/mpi.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/coupling/coupled_problem.h>

#include <checker.h>

#include <cmath>
#include <deal.II/base/numbers.h>
#include <fstream>
#include <iostream>

using namespace demfe;

namespace
{
  struct Context
  {
    std::string      prm_dir;
    std::string      output_dir;
    bool             root;
    testing::Checker check;
  };

  nlohmann::json
  run (Context            &c,
       const std::string  &prm,
       const std::string  &name,
       coupling::Overrides overrides = {},
       const MPI_Comm      comm      = MPI_COMM_WORLD)
  {
    overrides.emplace_back ("Coupling/Output/Directory",
                            c.output_dir + "/" + name);
    overrides.emplace_back ("DEM/Output/Progress interval", "0");
    const coupling::CoupledParameters p = coupling::read_coupled_parameters (
      c.prm_dir + "/coupled/" + prm, overrides);
    const nlohmann::json summary = coupling::run_coupled (p, comm);
    // The checks that follow read this run (verification log, checker.h).
    testing::RunRecord &record = testing::last_run ();
    record.prm_file            = c.prm_dir + "/coupled/" + prm;
    record.time_step           = summary["dem_time_step"].get<double> ();
    record.wall_time           = summary["wall_time"].get<double> ();
    record.mesh =
      (summary.contains ("fe_dofs")
         ? std::to_string (summary["fe_dofs"].get<long> ()) + " FE dofs, "
         : std::string ()) +
      std::to_string (summary["sub_steps"].get<long> ()) +
      " DEM steps per FE step";
    if (c.root)
      std::cout << "  run " << prm << " -> " << name << ": "
                << summary["fe_steps"] << " FE steps of "
                << summary["sub_steps"] << " x " << summary["dem_time_step"]
                << " s, wall time " << summary["wall_time"] << " s"
                << std::endl;
    c.check.at_most (name + ": largest relative mismatch of nodal and contact "
                            "forces over the coupling steps",
                     summary["max_force_balance_error"].get<double> (),
                     1e-12);
    if (summary.contains ("max_heat_balance_error"))
      c.check.at_most (name + ": largest relative mismatch of nodal and "
                              "contact heat over the coupling steps",
                       summary["max_heat_balance_error"].get<double> (),
                       1e-12);
    return summary;
  }

  std::map<std::string, std::vector<double>>
  history (const Context &c, const std::string &name)
  {
    return testing::read_history (c.output_dir + "/" + name + "/history.csv");
  }

  void
  impact (Context &c)
  {
    // impact_bar_dem.prm: R = 5 mm, 1 m long, rho = 1000, v0 = 1 m/s.
    const double        m  = 1000. * dealii::numbers::PI * 0.005 * 0.005;
    const double        p0 = m * 1., e0 = 0.5 * m * 1.;
    std::vector<double> errors, interface_errors;
    for (const unsigned int k : {0u, 1u, 2u})
    {
      const double         dt   = 2e-6 / (1u << k);
      const std::string    name = "impact_" + std::to_string (k);
      const nlohmann::json energy =
        run (c,
             "impact_bar.prm",
             name,
             {{"Coupling/Sub-steps", "4"},
              {"Coupling/Output/Snapshot interval", "0"},
              {"DEM/Time/Time step", core::format_number (dt)}})["energy"];
      // The FE account is exact for a linear body (ExplicitDynamics); the
      // interface's is not: the DEM sees the surface at v^{n-1/2} over an
      // FE step, the FE works with (v^{n-1/2} + v^{n+1/2}) / 2.
      c.check.at_most (name + ": FE energy balance error / E0",
                       std::abs (energy["fe_balance_error"].get<double> ()) /
                         e0,
                       1e-12);
      interface_errors.push_back (
        std::abs (energy["interface_work_error"].get<double> ()) / e0);
      if (c.root)
        std::cout << "  interface work error / E0 = "
                  << interface_errors.back () << ", coupled balance error / "
                  << "energy in play = " << energy["relative_balance_error"]
                  << std::endl;
      if (k == 2)
        c.check.at_most (name + ": coupled energy balance error, relative",
                         energy["relative_balance_error"],
                         1e-4);
      const auto h     = history (c, name);
      const auto n     = h.at ("time").size ();
      double     worst = 0.;
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max (worst,
                          std::abs (h.at ("dem_kinetic_energy")[i] +
                                    h.at ("dem_contact_energy")[i] +
                                    h.at ("fe_kinetic_energy")[i] +
                                    h.at ("fe_strain_energy")[i] - e0) /
                            e0);
      errors.push_back (worst);
      const double p_end =
        h.at ("dem_momentum_x").back () + h.at ("fe_momentum_x").back ();
      c.check.is_true (name + ": the ball separated (no contact force at "
                              "the end, ball momentum below its initial)",
                       h.at ("contact_force_x").back () == 0. &&
                         h.at ("dem_momentum_x").back () < p0);
      c.check.relative (
        name + ": momentum of ball and bar at the end", p_end, p0, 1e-6);
      c.check.absolute (name + ": transverse momentum at the end",
                        h.at ("dem_momentum_y").back () +
                          h.at ("fe_momentum_y").back (),
                        0.,
                        1e-9 * p0);
      if (c.root)
        std::cout << "  dt_DEM = " << dt << " s, dt_FE = " << 4 * dt
                  << " s: max |E - E0| / E0 = " << worst << std::endl;
    }
    for (unsigned int k = 1; k < errors.size (); ++k)
      c.check.at_most ("impact: energy error shrinks when the steps halve "
                       "(error ratio coarse / fine >= 1.8): fine / coarse",
                       errors[k] / errors[k - 1],
                       1. / 1.8);
    c.check.at_most (
      "impact: energy error at the finest step", errors.back (), 1e-2);
    // The interface error dt^2 f.a / 2 per FE step sums to first order.
    for (unsigned int k = 1; k < interface_errors.size (); ++k)
      c.check.relative ("impact: interface work error ratio coarse / fine "
                        "when the steps halve (first order: 2)",
                        interface_errors[k - 1] / interface_errors[k],
                        2.,
                        0.1);

    // The ball centred on a face node (y = 0.01): the face kinks under it,
    // and the two contacts of a concave kink share their footprint
    // (doc/walls.md). Counted fully they created 2.6e-3 of the energy at
    // any step; shared, the error is the scheme's, as off the node.
    const std::string node = "impact_node";
    run (c,
         "impact_bar.prm",
         node,
         {{"Coupling/Sub-steps", "4"},
          {"Coupling/Output/Snapshot interval", "0"},
          {"DEM/Particles/Particle 0/Position", "-0.0052, 0.01"},
          {"DEM/Time/Time step", "5e-7"}});
    const auto h     = history (c, node);
    double     worst = 0.;
    for (std::size_t i = 0; i < h.at ("time").size (); ++i)
      worst = std::max (worst,
                        std::abs (h.at ("dem_kinetic_energy")[i] +
                                  h.at ("dem_contact_energy")[i] +
                                  h.at ("fe_kinetic_energy")[i] +
                                  h.at ("fe_strain_energy")[i] - e0) /
                          e0);
    c.check.at_most ("impact on a face node, dt_DEM = 5e-7 s: max |E - E0| "
                     "/ E0 (2.6e-3 without shared footprints)",
                     worst,
                     1e-4);
    c.check.relative (node + ": momentum of ball and bar at the end",
                      h.at ("dem_momentum_x").back () +
                        h.at ("fe_momentum_x").back (),
                      p0,
                      1e-6);
  }

  void
  beam (Context &c)
  {
    // beam_row*.prm: 10 cylinders R = 0.04 (1 m long), rho = 7800, g = 9.81,
    // on a beam L = 2, H = 0.1, E = 1e9, nu = 0, clamped at both ends.
    const double weight = 10 * 7800. * dealii::numbers::PI * 0.04 * 0.04 * 9.81;
    const double L = 2., H = 0.1, E = 1e9, G = E / 2., kappa = 5. / 6.;
    const double w = weight / L, I = H * H * H / 12.;
    const double deflection =
      w * std::pow (L, 4) / (384 * E * I) + w * L * L / (8 * kappa * G * H);

    const nlohmann::json s = run (c, "beam_row.prm", "beam");
    c.check.is_true ("beam: dynamic relaxation converged",
                     s["quasi_static"]["converged"].get<bool> ());
    const auto   h    = history (c, "beam");
    const double u_dr = -h.at ("probe_uy").back ();
    c.check.relative ("beam: mid-span deflection against Timoshenko for the "
                      "equivalent distributed load",
                      u_dr,
                      deflection,
                      0.02);
    c.check.relative ("beam: vertical reactions against the total weight",
                      h.at ("reaction_0_y").back () +
                        h.at ("reaction_1_y").back (),
                      weight,
                      1e-6);

    // The same load in 3 increments: each converged increment k carries
    // (k/3) of the weight, and the beam (linear) deflects by (k/3) of the
    // full deflection.
    const nlohmann::json si =
      run (c,
           "beam_row.prm",
           "beam_increments",
           {{"Coupling/Quasi-static/Load increments", "3"}});
    c.check.is_true ("beam in 3 load increments: all 3 converged",
                     si["quasi_static"]["converged"].get<bool> () &&
                       si["quasi_static"]["increments"].size () == 3);
    const auto hi = history (c, "beam_increments");
    for (unsigned int k = 1; k <= 3; ++k)
    {
      // The converged state of increment k: its last history row.
      std::size_t row = 0;
      for (std::size_t i = 0; i < hi.at ("increment").size (); ++i)
        if (hi.at ("increment")[i] == k)
          row = i;
      const std::string name = "beam, increment " + std::to_string (k) + "/3";
      c.check.relative (name + ": mid-span deflection against (k/3) x "
                               "Timoshenko",
                        -hi.at ("probe_uy")[row],
                        k / 3. * deflection,
                        0.02);
      c.check.relative (name + ": vertical reactions against (k/3) x the "
                               "total weight",
                        hi.at ("reaction_0_y")[row] +
                          hi.at ("reaction_1_y")[row],
                        k / 3. * weight,
                        1e-6);
    }
    c.check.relative ("beam: 3 load increments against one, mid-span "
                      "deflection",
                      -hi.at ("probe_uy").back (),
                      u_dr,
                      1e-4);

    const nlohmann::json st =
      run (c,
           "beam_row.prm",
           "beam_static",
           {{"Mechanics/Problem", "elasticity"},
            {"Coupling/Sub-steps", "2000"},
            {"Coupling/Quasi-static/Tolerance", "1e-7"}});
    c.check.is_true ("beam: static iteration converged",
                     st["quasi_static"]["converged"].get<bool> ());
    const auto hs = history (c, "beam_static");
    c.check.relative ("beam: dynamic relaxation against the static "
                      "iteration, mid-span deflection",
                      u_dr,
                      -hs.at ("probe_uy").back (),
                      1e-3);
  }
  void
  heat (Context &c)
  {
    // heat_column*.prm: Q = 1 W, H = 1 W/K, L = 0.05 m, k = 50 W/(m K),
    // A = 1 mm x 1 m, base at 300 K.
    const double         Q = 1., H = 1., L = 0.05, k = 50., A = 0.001;
    const nlohmann::json s = run (c, "heat_column.prm", "heat");
    const auto           h = history (c, "heat");
    c.check.relative ("heat: steady temperature rise of the particle against "
                      "Q (1/H + L/(k A))",
                      h.at ("particle_0_temperature").back () - 300.,
                      Q * (1. / H + L / (k * A)),
                      1e-2);
    c.check.relative ("heat: heat leaving through the column's base against Q",
                      -h.at ("fe_heat_flow_0").back (),
                      Q,
                      1e-2);
    std::ifstream        in (c.output_dir + "/heat/dem/summary.json");
    const nlohmann::json dem = nlohmann::json::parse (in);
    // What the particle lost to the surface is what the column received.
    c.check.relative ("heat: heat into the column against the heat the "
                      "particle gave its surface contacts",
                      s["heat_to_body"].get<double> (),
                      -dem["thermal"]["heat_from_surfaces"].get<double> (),
                      1e-12);
  }

  /// The case's scene on rank 0 alone, then on all ranks (FE distributed):
  /// the end states agree to the solver tolerance.
  void
  compare_serial (Context &c, const std::string &which)
  {
    // heat: the column of heat_column.prm, which hung on 2 ranks (a sum
    // over ranks called by rank 0 alone).
    const std::string   prm    = which == "beam"   ? "beam_row.prm"
                                 : which == "heat" ? "heat_column.prm"
                                                   : "impact_bar.prm";
    const std::string   column = which == "beam"   ? "probe_uy"
                                 : which == "heat" ? "particle_0_temperature"
                                                   : "fe_momentum_x";
    coupling::Overrides o      = {{"Coupling/Output/Snapshot interval", "0"}};
    MPI_Comm            self;
    MPI_Comm_split (MPI_COMM_WORLD, c.root ? 0 : 1, 0, &self);
    double serial = 0.;
    if (c.root)
    {
      run (c, prm, which + "_serial", o, self);
      serial = history (c, which + "_serial").at (column).back ();
    }
    MPI_Comm_free (&self);
    const nlohmann::json s = run (c, prm, which + "_distributed", o);
    c.check.is_true (which + ": ran on " +
                       std::to_string (s["ranks"].get<int> ()) + " ranks",
                     s["ranks"].get<int> () > 1);
    if (c.root)
      c.check.relative (which + ": " + column +
                          " at the end, distributed "
                          "against serial",
                        history (c, which + "_distributed").at (column).back (),
                        serial,
                        1e-9);
  }
} // namespace

int
main (int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi (argc, argv, 1);
  return testing::guarded_main (
    [&] ()
    {
      AssertThrow (argc >= 4,
                   dealii::ExcMessage (
                     std::string ("usage: ") + argv[0] +
                     " impact|beam|heat <parameter_files dir> <output dir>"));
      const std::string which = argv[1];
      Context           c{argv[2],
                argv[3],
                dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0,
                testing::Checker ("coupling." + which)};
      if (argc == 5 && std::string (argv[4]) == "--compare-serial")
      {
        compare_serial (c, which);
        return c.check.exit_code ();
      }
      if (which == "impact")
        impact (c);
      else if (which == "beam")
        beam (c);
      else if (which == "heat")
        heat (c);
      else
        AssertThrow (false, dealii::ExcMessage ("unknown case " + which));
      return c.check.exit_code ();
    });
}
