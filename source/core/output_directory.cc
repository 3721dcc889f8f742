#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <demfe/core/error_handling.h>
#include <demfe/core/output_directory.h>

#include <filesystem>
#include <system_error>

namespace demfe::core
{
  std::string
  default_output_directory (const std::string &prm_file)
  {
    return "output/" + std::filesystem::path (prm_file).stem ().string ();
  }

  void
  create_output_directory (const std::string &directory, const std::string &key)
  {
    std::error_code error;
    std::filesystem::create_directories (directory, error);
    AssertThrow (!error,
                 dealii::ExcMessage ("parameter '" + key + "' = '" + directory +
                                     "': cannot create the directory (" +
                                     error.message () +
                                     "); allowed: a directory this process "
                                     "can create or write"));
  }

  void
  prepare_output_on_root (const MPI_Comm                comm,
                          const std::function<void ()> &prepare)
  {
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process (comm) == 0)
      try
      {
        prepare ();
      }
      catch (const std::exception &exc)
      {
        error = message_of (exc);
      }
    error = dealii::Utilities::MPI::broadcast (comm, error, 0);
    AssertThrow (error.empty (), dealii::ExcMessage (error));
  }
} // namespace demfe::core
