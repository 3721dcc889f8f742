#include <deal.II/base/data_out_base.h>

#include <demfe/core/json_output.h>
#include <demfe/core/output_directory.h>
#include <demfe/fem/run_output.h>

#include <fstream>

namespace demfe::fem
{
  RunOutput::RunOutput (const std::string &directory, const MPI_Comm comm)
      : dir (directory)
      , comm (comm)
  {
    // Nobody writes before the directory exists; all ranks stop if it
    // cannot be made.
    core::prepare_output_on_root (
      comm, [this] () { core::create_output_directory (dir); });
  }

  void
  RunOutput::open_history (const std::vector<std::string> &columns)
  {
    if (is_root ())
      history =
        std::make_unique<core::CsvWriter> (dir + "/history.csv", columns);
  }

  void
  RunOutput::history_row (const std::vector<double> &values)
  {
    if (history)
      history->write_row (values);
  }

  void
  RunOutput::add_snapshot (const double time, const std::string &pvtu_file)
  {
    snapshots.emplace_back (time, pvtu_file);
    if (is_root ())
    {
      std::ofstream out (dir + "/solution.pvd");
      dealii::DataOutBase::write_pvd_record (out, snapshots);
    }
  }

  void
  RunOutput::write_summary (const nlohmann::json &summary) const
  {
    if (is_root ())
      core::write_json (dir + "/summary.json", summary);
  }

  const std::string &
  RunOutput::directory () const
  {
    return dir;
  }

  bool
  RunOutput::is_root () const
  {
    return dealii::Utilities::MPI::this_mpi_process (comm) == 0;
  }
} // namespace demfe::fem
