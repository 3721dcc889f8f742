#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/run_requests.h>
#include <demfe/coupling/application.h>
#include <demfe/coupling/coupled_problem.h>

#include <iostream>

namespace demfe::coupling
{
  void
  run_application (const std::vector<std::string> &arguments)
  {
    AssertThrow (
      arguments.size () == 1,
      dealii::ExcMessage ("usage: demfe-coupled file.prm | demfe-coupled "
                          "--print-parameters"));
    if (arguments[0] == "--print-parameters")
    {
      dealii::ParameterHandler prm;
      declare_coupled_parameters (prm);
      prm.print_parameters (std::cout, dealii::ParameterHandler::PRM);
      return;
    }
    const CoupledParameters p = read_coupled_parameters (arguments[0]);
    core::install_run_request_handlers ();
    const nlohmann::json summary = run_coupled (p, MPI_COMM_WORLD);
    if (dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0)
      std::cout << "demfe-coupled: " << arguments[0] << ": "
                << summary["scheme"].get<std::string> () << ", "
                << summary["fe_steps"] << " FE steps of "
                << summary["sub_steps"] << " DEM steps, done in "
                << summary["wall_time"].get<double> () << " s\n"
                << "demfe-coupled: output in " << p.output_directory
                << "/ (history.csv, summary.json, coupled.pvd)" << std::endl;
    AssertThrow (
      summary["status"] != "interrupted",
      dealii::ExcMessage (
        "stopped by " + summary["stopped_by"].get<std::string> () +
        " at t = " + core::format_number (summary["end_time"].get<double> ()) +
        " s (FE step " +
        std::to_string (summary["fe_steps"].get<unsigned long> ()) +
        ") before the end time; a coupled run cannot be restarted (no "
        "checkpoint holds the FE state), its output up to then is in " +
        p.output_directory + "/"));
    if (summary.contains ("quasi_static"))
    {
      const nlohmann::json &q = summary["quasi_static"];
      AssertThrow (
        q["converged"].get<bool> (),
        dealii::ExcMessage (
          "the quasi-static run did not converge: " +
          std::to_string (q["increments"].size ()) + " of " +
          std::to_string (q["load_increments"].get<unsigned int> ()) +
          " load increments converged, residuals FE " +
          core::format_number (q["fe_residual"].get<double> ()) + ", DEM " +
          core::format_number (q["dem_residual"].get<double> ()) +
          " against 'Coupling/Quasi-static/Tolerance' = " +
          core::format_number (q["tolerance"].get<double> ()) +
          "; raise 'Coupling/End time' or 'Quasi-static/Max FE steps' "
          "(summary.json marks the run not converged)"));
    }
  }
} // namespace demfe::coupling
