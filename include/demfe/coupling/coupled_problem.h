#ifndef demfe_coupling_coupled_problem_h
#define demfe_coupling_coupled_problem_h

#include <demfe/coupling/coupled_parameters.h>

#include <nlohmann/json.hpp>

#include <mpi.h>

namespace demfe::coupling
{
  /**
   * @brief A DEM scene and an FE body that touch on the coupling boundary
   * ids (DESIGN.md section 6, doc/coupling.md), stepped by the staggered
   * scheme: the FE body leads by one step, the DEM sub-steps through it
   * against the boundary interpolated linearly between the FE positions
   * (so at the FE half-step velocity), and the impulse the particles give
   * the body over the sub-steps, averaged, is the nodal load of the next
   * FE step. Heat goes the same way into the FE heat equation, and the FE
   * temperature at the surface is the wall temperature the particles see.
   * Quasi-static problems run the same scheme damped (dynamic relaxation)
   * or alternate DEM relaxation with static FE solves, until the unbalanced
   * forces of both sides are below the tolerance. The DEM runs identically
   * on every rank, the FE is distributed. Writes history.csv, summary.json
   * and coupled.pvd (particles and FE fields as one ParaView time series)
   * in the output directory, the sides' own output in dem/, fem/, heat/.
   */
  nlohmann::json
  run_coupled (const CoupledParameters &parameters, const MPI_Comm comm);
} // namespace demfe::coupling

#endif
