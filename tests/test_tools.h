#ifndef demfe_tests_test_tools_h
#define demfe_tests_test_tools_h

// Shared by the DEM test programs: a runner for prm scenes with overrides
// and the main() of a verification program (checks in checker.h).

#include "checker.h"

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/simulation.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace demfe::testing
{
  using Overrides = std::vector<std::pair<std::string, std::string>>;

  /// Run a prm scene through the normal engine, output into @p output_dir.
  template <int dim>
  nlohmann::json
  run_scene (const std::string &prm_file,
             const std::string &output_dir,
             Overrides          overrides = {})
  {
    // Snapshots off unless asked: a sweep at tiny steps would write thousands.
    overrides.insert (overrides.begin (), {"Output/Snapshot interval", "0"});
    overrides.emplace_back ("Output/Directory", output_dir);
    overrides.emplace_back ("Output/Progress interval", "0");
    dem::Simulation<dim> simulation (
      dem::read_scene_parameters<dim> (prm_file, overrides));
    nlohmann::json summary = simulation.run ();
    last_run ()            = {prm_file,
                              summary["time_step"].get<double> (),
                              summary["wall_time"].get<double> (),
                              ""}; // a DEM run: no FE mesh
    std::cout << "  run " << prm_file << " -> " << output_dir
              << ": dt = " << summary["time_step"] << " s ("
              << summary["time_step_to_critical"] << " x critical), "
              << summary["steps"] << " steps, wall time "
              << summary["wall_time"] << " s" << std::endl;
    return summary;
  }

  /// run_scene() for a work-precision sweep: a run of less than 0.1 s is
  /// repeated twice and its `stepping_wall_time` is the best of the three
  /// (such runs are dominated by timer and cache noise).
  template <int dim>
  nlohmann::json
  run_scene_timed (const std::string &prm_file,
                   const std::string &output_dir,
                   const Overrides   &overrides = {})
  {
    nlohmann::json summary = run_scene<dim> (prm_file, output_dir, overrides);
    double         best    = summary["stepping_wall_time"].get<double> ();
    for (unsigned int repeat = 1; repeat < 3 && best < 0.1; ++repeat)
    {
      const nlohmann::json again =
        run_scene<dim> (prm_file, output_dir, overrides);
      best = std::min (best, again["stepping_wall_time"].get<double> ());
    }
    summary["stepping_wall_time"] = best;
    return summary;
  }

  /// The final particle arrays and the summary of a 3D run.
  struct FinalState
  {
    std::vector<dealii::Point<3>>      position;
    std::vector<dealii::Tensor<1, 3>>  velocity;
    std::vector<dem::AngularVector<3>> angular_velocity;
    std::vector<dealii::Tensor<1, 3>>  force;
    std::vector<dem::AngularVector<3>> torque;
    std::vector<std::uint64_t>         id;
    /// Empty without thermal physics.
    std::vector<double> temperature;
    nlohmann::json      summary;
  };

  /// Run @p prm with @p overrides and keep what the run ends with.
  inline FinalState
  run_to_final_state (const std::string &prm, const Overrides &overrides)
  {
    dem::Simulation<3> simulation (
      dem::read_scene_parameters<3> (prm, overrides));
    FinalState s;
    s.summary                  = simulation.run ();
    const dem::Particles<3> &p = simulation.particle_data ();
    s.position                 = p.position;
    s.velocity                 = p.velocity;
    s.angular_velocity         = p.angular_velocity;
    s.force                    = p.force;
    s.torque                   = p.torque;
    s.id                       = p.id;
    if (const dem::ThermalModel<3> *thermal = simulation.thermal_model ())
      s.temperature = thermal->temperatures ();
    last_run () = {prm,
                   s.summary["time_step"].get<double> (),
                   s.summary["wall_time"].get<double> (),
                   ""};
    return s;
  }

  /// Whether two arrays hold the same bytes (doubles bit for bit).
  template <typename T>
  bool
  same_bits (const std::vector<T> &a, const std::vector<T> &b)
  {
    return a.size () == b.size () &&
           std::memcmp (a.data (), b.data (), a.size () * sizeof (T)) == 0;
  }

  /// Whether two final states (anything with the particle arrays below)
  /// agree bit for bit in positions, velocities, angular velocities,
  /// forces and torques.
  template <typename State>
  bool
  same_motion (const State &a, const State &b)
  {
    return same_bits (a.position, b.position) &&
           same_bits (a.velocity, b.velocity) &&
           same_bits (a.angular_velocity, b.angular_velocity) &&
           same_bits (a.force, b.force) && same_bits (a.torque, b.torque);
  }

  /**
   * main() of a verification program, called as
   * `<program> <parameter_files dir> <output dir>`: runs @p body with both
   * directories and a Checker, and returns non-zero on any failed check.
   */
  inline int
  verification_main (
    const int argc,
    char    **argv,
    const std::function<
      void (const std::string &, const std::string &, Checker &)> &body)
  {
    return guarded_main (
      [&] ()
      {
        AssertThrow (
          argc == 3,
          dealii::ExcMessage (std::string ("usage: ") + argv[0] +
                              " <parameter_files dir> <output dir>"));
        // The case is named after its output directory, as in ctest.
        const std::string output = argv[2];
        Checker           check (output.substr (output.find_last_of ('/') + 1));
        body (argv[1], argv[2], check);
        return check.exit_code ();
      });
  }
} // namespace demfe::testing

#endif
