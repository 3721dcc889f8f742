// demfe-coupled: DEM particles on FE bodies (see demfe::coupling).
#include <deal.II/base/mpi.h>

#include <demfe/core/error_handling.h>
#include <demfe/coupling/application.h>

int
main (int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi (argc, argv, 1);
  const std::vector<std::string>           arguments (argv + 1, argv + argc);
  return demfe::core::run_guarded (
    "demfe-coupled", [&] () { demfe::coupling::run_application (arguments); });
}
