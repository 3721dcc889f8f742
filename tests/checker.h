#ifndef demfe_tests_checker_h
#define demfe_tests_checker_h

// Shared by all test programs (no module headers): checks that print what
// they compare and count failures, a history.csv reader, a guarded main().

#include <demfe/core/error_handling.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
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
} // namespace demfe::testing

#endif
