#ifndef demfe_fem_run_output_h
#define demfe_fem_run_output_h

#include <deal.II/base/mpi.h>

#include <demfe/core/csv_writer.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace demfe::fem
{
  /**
   * @brief The files of one FE run, written by rank 0: history.csv,
   * summary.json and the PVD record that lists the (p)VTU snapshots.
   */
  class RunOutput
  {
  public:
    /// Creates @p directory (rank 0).
    RunOutput (const std::string &directory, const MPI_Comm comm);

    void
    open_history (const std::vector<std::string> &columns);
    void
    history_row (const std::vector<double> &values);
    /// Add @p pvtu_file (relative to the directory) at @p time to
    /// solution.pvd and rewrite it.
    void
    add_snapshot (const double time, const std::string &pvtu_file);
    void
    write_summary (const nlohmann::json &summary) const;

    const std::string &
    directory () const;
    bool
    is_root () const;

  private:
    std::string                                 dir;
    MPI_Comm                                    comm;
    std::unique_ptr<core::CsvWriter>            history;
    std::vector<std::pair<double, std::string>> snapshots;
  };
} // namespace demfe::fem

#endif
