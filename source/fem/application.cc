#include <deal.II/base/exceptions.h>

#include <demfe/fem/application.h>
#include <demfe/fem/elasticity.h>
#include <demfe/fem/elastodynamics.h>
#include <demfe/fem/heat_conduction.h>

#include <iostream>

namespace demfe::fem
{
  namespace
  {
    const std::string usage =
      "usage: demfe-fem file.prm | demfe-fem --print-parameters";

    template <int dim>
    nlohmann::json
    run (const FemParameters &prm, const MPI_Comm comm)
    {
      if (prm.problem == Problem::heat)
      {
        HeatConduction<dim> heat (prm, comm);
        heat.setup ();
        return heat.run ();
      }
      Elasticity<dim> elasticity (prm, comm);
      elasticity.setup ();
      if (prm.problem == Problem::elastodynamics)
        return run_elastodynamics (elasticity);
      if (prm.problem == Problem::dynamic_relaxation)
        return run_dynamic_relaxation (elasticity);
      return elasticity.run_static ();
    }
  } // namespace

  nlohmann::json
  run_problem (const FemParameters &parameters, const MPI_Comm comm)
  {
    return parameters.dimension == 2 ? run<2> (parameters, comm)
                                     : run<3> (parameters, comm);
  }

  void
  run_application (const std::vector<std::string> &arguments)
  {
    AssertThrow (arguments.size () == 1, dealii::ExcMessage (usage));
    if (arguments[0] == "--print-parameters")
    {
      dealii::ParameterHandler prm;
      declare_fem_parameters (prm);
      prm.print_parameters (std::cout, dealii::ParameterHandler::PRM);
      return;
    }
    const FemParameters parameters = read_fem_parameters (arguments[0]);
    const bool          root =
      dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0;
    const nlohmann::json summary = run_problem (parameters, MPI_COMM_WORLD);
    if (root)
      std::cout << "demfe-fem: " << arguments[0] << ": "
                << summary["problem"].get<std::string> () << ", "
                << summary["dofs"] << " dofs on " << summary["ranks"]
                << " rank(s), done in " << summary["wall_time"].get<double> ()
                << " s\ndemfe-fem: summary " << summary.dump ()
                << "\ndemfe-fem: output in " << parameters.output_directory
                << "/ (history.csv, summary.json"
                << (parameters.write_vtu ? ", solution.pvd" : "") << ")"
                << std::endl;
  }
} // namespace demfe::fem
