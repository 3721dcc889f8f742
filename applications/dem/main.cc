// demfe-dem: the DEM application (see demfe::dem::run_application).
#include <demfe/core/error_handling.h>
#include <demfe/dem/application.h>

int
main (int argc, char **argv)
{
  const std::vector<std::string> arguments (argv + 1, argv + argc);
  return demfe::core::run_guarded (
    "demfe-dem", [&] () { demfe::dem::run_application (arguments); });
}
