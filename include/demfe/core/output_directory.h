#ifndef demfe_core_output_directory_h
#define demfe_core_output_directory_h

#include <mpi.h>

#include <functional>
#include <string>

namespace demfe::core
{
  /// "output/<stem of the prm file>", the default output directory.
  std::string
  default_output_directory (const std::string &prm_file);

  /// Create @p directory (and parents); a clear error, naming the prm
  /// @p key it came from, if that fails.
  void
  create_output_directory (const std::string &directory,
                           const std::string &key = "Output/Directory");

  /// Run @p prepare (create the output directories, open the files) on
  /// rank 0 of @p comm, and throw its error on every rank: the others would
  /// wait for rank 0 in their next collective call otherwise. Collective.
  void
  prepare_output_on_root (const MPI_Comm                comm,
                          const std::function<void ()> &prepare);
} // namespace demfe::core

#endif
