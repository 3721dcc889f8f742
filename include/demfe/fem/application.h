#ifndef demfe_fem_application_h
#define demfe_fem_application_h

#include <deal.II/base/mpi.h>

#include <demfe/fem/fem_parameters.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace demfe::fem
{
  /// Solve the problem @p parameters names on @p comm; the summary.
  nlohmann::json
  run_problem (const FemParameters &parameters, const MPI_Comm comm);

  /**
   * @brief The FE application: `demfe-fem file.prm` runs the problem,
   * `demfe-fem --print-parameters` prints every key with its default and
   * documentation. Throws on any error (see core::run_guarded).
   */
  void
  run_application (const std::vector<std::string> &arguments);
} // namespace demfe::fem

#endif
