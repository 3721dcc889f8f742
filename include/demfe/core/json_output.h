#ifndef demfe_core_json_output_h
#define demfe_core_json_output_h

#include <nlohmann/json.hpp>

#include <string>

namespace demfe::core
{
  /// Write @p data to @p filename through a temporary file and a rename, so
  /// that a reader never sees a half-written summary.
  void
  write_json (const std::string &filename, const nlohmann::json &data);

  /// Read a JSON file (used by tests and tools).
  nlohmann::json
  read_json (const std::string &filename);
} // namespace demfe::core

#endif
