#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/prm_scope.h>
#include <demfe/core/run_requests.h>
#include <demfe/dem/application.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/simulation.h>

#include <iostream>

namespace demfe::dem
{
  namespace
  {
    const std::string usage =
      "usage: demfe-dem file.prm | demfe-dem --print-parameters [2|3]";

    void
    print_results (const nlohmann::json &summary)
    {
      std::cout << "demfe-dem: done in " << summary["wall_time"].get<double> ()
                << " s wall time";
      for (const auto &[label, contact] : summary["contacts"].items ())
        if (contact.contains ("coefficient_of_restitution"))
          std::cout << "\n  contact " << label << ": COR "
                    << contact["coefficient_of_restitution"].get<double> ()
                    << ", duration "
                    << contact["contact_duration"].get<double> ()
                    << " s, max overlap "
                    << contact["max_overlap"].get<double> () << " m, max force "
                    << contact["max_compressive_force"].get<double> () << " N";
      std::cout << std::endl;
    }

    template <int dim>
    void
    run_scene (const std::string &prm_file)
    {
      Simulation<dim> simulation (read_scene_parameters<dim> (prm_file));
      const SceneParameters<dim> &parameters = simulation.scene ();
      std::cout << "demfe-dem: " << prm_file << ": "
                << simulation.description () << std::endl;
      core::install_run_request_handlers ();
      const nlohmann::json summary = simulation.run ();
      print_results (summary);
      std::cout << "demfe-dem: output in " << parameters.output_directory
                << "/ (history.csv, summary.json"
                << (parameters.snapshot_interval > 0 ? ", particles.pvd" : "")
                << (parameters.snapshot_interval > 0 &&
                        !parameters.walls.empty ()
                      ? ", walls.pvd"
                      : "")
                << (parameters.snapshot_interval > 0 &&
                        !parameters.surfaces.empty ()
                      ? ", surfaces.pvd"
                      : "")
                << ")" << std::endl;
      AssertThrow (summary["status"] != "interrupted",
                   dealii::ExcMessage (
                     "stopped by " + summary["stopped_by"].get<std::string> () +
                     " at t = " +
                     core::format_number (summary["end_time"].get<double> ()) +
                     " s (step " +
                     std::to_string (summary["steps"].get<unsigned long> ()) +
                     ") before the end time; the state is in " +
                     parameters.output_directory +
                     "/checkpoint.bin: continue with 'Restart/File'"));
    }
  } // namespace

  void
  run_application (const std::vector<std::string> &arguments)
  {
    AssertThrow (!arguments.empty () && arguments.size () <= 2,
                 dealii::ExcMessage (usage));
    if (arguments[0] == "--print-parameters")
    {
      SceneCounts counts;
      counts.dimension = arguments.size () == 2 ? std::stoi (arguments[1]) : 3;
      AssertThrow (counts.dimension == 2 || counts.dimension == 3,
                   dealii::ExcMessage (usage));
      counts.n_particles = 1;
      counts.n_walls     = 1;
      counts.n_cylinders = 1;
      counts.n_surfaces  = 1;
      dealii::ParameterHandler prm;
      declare_scene_parameters (prm, counts);
      prm.print_parameters (std::cout, dealii::ParameterHandler::PRM);
      return;
    }
    AssertThrow (arguments.size () == 1, dealii::ExcMessage (usage));
    const std::string &prm_file = arguments[0];
    if (SceneCounts::read (prm_file).dimension == 2)
      run_scene<2> (prm_file);
    else
      run_scene<3> (prm_file);
  }
} // namespace demfe::dem
