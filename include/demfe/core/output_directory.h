#ifndef demfe_core_output_directory_h
#define demfe_core_output_directory_h

#include <string>

namespace demfe::core
{
  /// "output/<stem of the prm file>", the default output directory.
  std::string
  default_output_directory (const std::string &prm_file);

  /// Create @p directory (and parents); a clear error if that fails.
  void
  create_output_directory (const std::string &directory);
} // namespace demfe::core

#endif
