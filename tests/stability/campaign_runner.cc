// Runs the stability campaign's prm files in one process (starting the
// application costs more than most cases), for scripts/stability_campaign.py:
//   test_campaign_runner <output dir> <record file> <prm file>...
// For each file it appends one JSON line to the record file: "refused"
// with the message when the scene is refused before the run, "stopped" with
// the message when a runtime guard ends the run, "completed" otherwise; the
// run's own files go to <output dir>/<prm name>/. A crash ends the program:
// the script names the case whose start was printed last.

#include <demfe/core/error_handling.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/simulation.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

using namespace demfe;

int
main (int argc, char **argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0]
              << " <output dir> <record file> <prm file>..." << std::endl;
    return 2;
  }
  for (int a = 3; a < argc; ++a)
  {
    const std::string prm  = argv[a];
    const std::string name = std::filesystem::path (prm).stem ().string ();
    std::cout << "start " << name << std::endl;
    nlohmann::json                    record = {{"case", name},
                                                {"output", std::string (argv[1]) + "/" + name}};
    std::optional<dem::Simulation<3>> simulation;
    try
    {
      AssertThrow (dem::SceneCounts::read (prm).dimension == 3,
                   dealii::ExcMessage ("the campaign runs 3D scenes only"));
      simulation.emplace (dem::read_scene_parameters<3> (
        prm,
        {{"Output/Directory", record["output"].get<std::string> ()},
         {"Output/Progress interval", "0"}}));
      record["outcome"] = "running";
      simulation->run ();
      record["outcome"] = "completed";
    }
    catch (const std::exception &exc)
    {
      record["outcome"] = record.contains ("outcome") ? "stopped" : "refused";
      record["message"] = core::message_of (exc);
    }
    std::ofstream (argv[2], std::ios::app) << record.dump () << std::endl;
  }
  return 0;
}
