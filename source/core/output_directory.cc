#include <deal.II/base/exceptions.h>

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
  create_output_directory (const std::string &directory)
  {
    std::error_code error;
    std::filesystem::create_directories (directory, error);
    AssertThrow (!error,
                 dealii::ExcMessage ("cannot create output directory '" +
                                     directory + "': " + error.message ()));
  }
} // namespace demfe::core
