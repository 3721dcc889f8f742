#ifndef demfe_tests_test_tools_h
#define demfe_tests_test_tools_h

// Shared by the test programs: checks that print what they compare and
// count failures, and a runner for prm scenes with overrides.

#include <demfe/core/error_handling.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/simulation.h>

#include <cmath>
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
  class Checker
  {
  public:
    /// |computed - reference| <= tolerance |reference|
    void
    relative (const std::string &what,
              const double       computed,
              const double       reference,
              const double       tolerance)
    {
      const double error =
        std::abs (computed - reference) / std::abs (reference);
      report (what,
              error <= tolerance,
              computed,
              reference,
              "rel. error",
              error,
              tolerance);
    }

    void
    absolute (const std::string &what,
              const double       computed,
              const double       reference,
              const double       tolerance)
    {
      const double error = std::abs (computed - reference);
      report (what,
              error <= tolerance,
              computed,
              reference,
              "abs. error",
              error,
              tolerance);
    }

    /// computed <= bound
    void
    at_most (const std::string &what, const double computed, const double bound)
    {
      std::cout << (computed <= bound ? "PASS " : "FAIL ") << what << ": "
                << std::setprecision (8) << computed << " <= " << bound
                << std::endl;
      failures += computed <= bound ? 0 : 1;
    }

    void
    is_true (const std::string &what, const bool condition)
    {
      std::cout << (condition ? "PASS " : "FAIL ") << what << std::endl;
      failures += condition ? 0 : 1;
    }

    int
    exit_code () const
    {
      std::cout << (failures == 0
                      ? "all checks passed"
                      : std::to_string (failures) + " check(s) failed")
                << std::endl;
      return failures == 0 ? 0 : 1;
    }

  private:
    void
    report (const std::string &what,
            const bool         pass,
            const double       computed,
            const double       reference,
            const char        *kind,
            const double       error,
            const double       tolerance)
    {
      std::cout << (pass ? "PASS " : "FAIL ") << what << ": computed "
                << std::setprecision (10) << computed << ", reference "
                << reference << ", " << kind << " " << std::setprecision (3)
                << error << " (tolerance " << tolerance << ")" << std::endl;
      failures += pass ? 0 : 1;
    }

    int failures = 0;
  };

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
    std::cout << "  run " << prm_file << " -> " << output_dir
              << ": dt = " << summary["time_step"] << " s ("
              << summary["time_step_to_critical"] << " x critical), "
              << summary["steps"] << " steps, wall time "
              << summary["wall_time"] << " s" << std::endl;
    return summary;
  }

  /// The columns of a history.csv by name.
  inline std::map<std::string, std::vector<double>>
  read_history (const std::string &filename)
  {
    std::ifstream in (filename);
    AssertThrow (in, dealii::ExcMessage ("cannot read " + filename));
    std::string line;
    std::getline (in, line);
    std::vector<std::string> names;
    std::stringstream        header (line);
    for (std::string name; std::getline (header, name, ',');)
      names.push_back (name);
    std::map<std::string, std::vector<double>> columns;
    while (std::getline (in, line))
    {
      std::stringstream row (line);
      std::string       x;
      for (unsigned int c = 0; std::getline (row, x, ','); ++c)
        columns[names[c]].push_back (std::stod (x));
    }
    return columns;
  }

  /// main() of a test program: exceptions count as failure.
  inline int
  guarded_main (const std::function<int ()> &body)
  {
    int result = 1;
    if (core::run_guarded ("test", [&] () { result = body (); }) != 0)
      return 1;
    return result;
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
        Checker check;
        body (argv[1], argv[2], check);
        return check.exit_code ();
      });
  }
} // namespace demfe::testing

#endif
