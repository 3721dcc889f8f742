#ifndef demfe_fem_elastodynamics_h
#define demfe_fem_elastodynamics_h

#include <demfe/fem/elasticity.h>

#include <nlohmann/json.hpp>

namespace demfe::fem
{
  /**
   * @brief Explicit elastodynamics, M a = f_ext - K u - C v with the lumped
   * mass M and C = alpha M + beta K (Rayleigh), integrated by central
   * difference (velocities at half steps, damping on the half-step
   * velocity). The step is Courant number times the critical step
   * (2 / omega_max)(sqrt(1 + xi^2) - xi), xi the damping ratio at omega_max,
   * unless given. history.csv holds time, kinetic, strain and total energy,
   * external work and the boundary forces.
   */
  template <int dim>
  nlohmann::json
  run_elastodynamics (Elasticity<dim> &elasticity);

  /**
   * @brief Dynamic relaxation to the static solution at End time: central
   * difference with the lumped mass, damped either by Underwood's adaptive
   * viscous damping c = 2 sqrt(u.K u / u.M u) or kinetic damping (velocities
   * reset at each kinetic-energy peak). Stops when |f_ext - K u| on the free
   * dofs falls below Tolerance times |f_ext|; history.csv holds the
   * residual history.
   */
  template <int dim>
  nlohmann::json
  run_dynamic_relaxation (Elasticity<dim> &elasticity);
} // namespace demfe::fem

#endif
