#ifndef demfe_tests_checker_h
#define demfe_tests_checker_h

// Shared by all test programs (no module headers): checks that print what
// they compare and count failures, a history.csv reader, a guarded main().

#include <demfe/core/error_handling.h>

#include <deal.II/base/exceptions.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace demfe::testing
{
  /// The latest run of a test program (run_scene() sets it), so that the
  /// checks that follow can name its step, prm file and wall time.
  struct RunRecord
  {
    std::string prm_file;
    double      time_step = 0.;
    double      wall_time = -1.;
    /// The discretization of an FE run (degree, dofs), when there is one.
    std::string mesh;
  };

  inline RunRecord &
  last_run ()
  {
    static RunRecord run;
    return run;
  }

  /**
   * Counts and prints checks; with a case name and the environment variable
   * DEMFE_VERIFY_LOG set, also appends one JSON line per check to that file
   * (scripts/verify.py builds doc/verification.md from them). The wall time
   * of a check is its run's, or the program's time since the previous check
   * when no scene was run.
   */
  class Checker
  {
  public:
    explicit Checker (const std::string &case_name = "")
        : case_name (case_name)
        , previous_check (std::chrono::steady_clock::now ())
    {
      const char *log = std::getenv ("DEMFE_VERIFY_LOG");
      if (log != nullptr && !case_name.empty ())
        log_file = log;
    }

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
      log ({{"quantity", what},
            {"pass", computed <= bound},
            {"computed", computed},
            {"reference", bound},
            {"kind", "bound"}});
    }

    void
    is_true (const std::string &what, const bool condition)
    {
      std::cout << (condition ? "PASS " : "FAIL ") << what << std::endl;
      failures += condition ? 0 : 1;
      log ({{"quantity", what}, {"pass", condition}, {"kind", "condition"}});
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
      log ({{"quantity", what},
            {"pass", pass},
            {"computed", computed},
            {"reference", reference},
            {"kind", kind},
            {"error", error},
            {"tolerance", tolerance}});
    }

    void
    log (nlohmann::json record)
    {
      const auto now = std::chrono::steady_clock::now ();
      if (log_file.empty ())
        return;
      record["case"]       = case_name;
      const RunRecord &run = last_run ();
      if (run.wall_time >= 0.)
      {
        record["wall_time"]      = run.wall_time;
        record["wall_time_kind"] = "run";
        record["time_step"]      = run.time_step;
        record["prm_file"]       = run.prm_file;
        if (!run.mesh.empty ())
          record["mesh"] = run.mesh;
      }
      else
      {
        record["wall_time"] =
          std::chrono::duration<double> (now - previous_check).count ();
        record["wall_time_kind"] = "program";
      }
      previous_check = now;
      // A non-finite number has no JSON form: keep it as text.
      for (const char *key : {"computed", "reference", "error"})
        if (record.contains (key) &&
            !std::isfinite (record[key].get<double> ()))
          record[key] = std::to_string (record[key].get<double> ());
      std::ofstream (log_file, std::ios::app) << record.dump () << std::endl;
    }

    int                                   failures = 0;
    std::string                           case_name;
    std::string                           log_file;
    std::chrono::steady_clock::time_point previous_check;
  };

  /// The bytes of @p file (a checkpoint, to compare two runs).
  inline std::string
  file_bytes (const std::string &file)
  {
    std::ifstream in (file, std::ios::binary);
    AssertThrow (in, dealii::ExcMessage ("cannot read " + file));
    return std::string ((std::istreambuf_iterator<char> (in)),
                        std::istreambuf_iterator<char> ());
  }

  /// The columns of a history.csv by name; an empty cell (a probed particle
  /// that was removed) reads as a quiet NaN.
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
      std::size_t begin = 0;
      for (const std::string &name : names)
      {
        const std::size_t end = std::min (line.find (',', begin), line.size ());
        columns[name].push_back (
          end > begin ? std::stod (line.substr (begin, end - begin))
                      : std::numeric_limits<double>::quiet_NaN ());
        begin = end + 1;
      }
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
} // namespace demfe::testing

#endif
