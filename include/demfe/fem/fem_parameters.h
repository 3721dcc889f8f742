#ifndef demfe_fem_fem_parameters_h
#define demfe_fem_fem_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <utility>
#include <vector>

namespace demfe::fem
{
  /// What `demfe-fem` solves (prm key `Problem`).
  enum class Problem
  {
    elasticity,
    elastodynamics,
    dynamic_relaxation,
    heat
  };

  enum class HeatScheme
  {
    steady,
    theta,
    explicit_lumped
  };

  enum class RelaxationDamping
  {
    kinetic,
    viscous
  };

  /**
   * @brief The mesh: a deal.II GridGenerator shape or a Gmsh file, then
   * global refinement. Boundary ids are documented in doc/fem/elasticity.md.
   */
  struct MeshParameters
  {
    /// box (aliases beam, plate), cylinder, gmsh
    std::string               shape;
    std::vector<double>       lower_corner;
    std::vector<double>       upper_corner;
    std::vector<unsigned int> subdivisions;
    double                    radius;
    double                    length;
    std::string               file;
    unsigned int              global_refinements;
  };

  enum class BoundaryType
  {
    dirichlet,
    neumann
  };

  /**
   * @brief One boundary condition on one boundary id. @p expression holds
   * one muParser expression of x, y, z, t per solution component separated
   * by ';' (displacement or traction for elasticity, temperature or inward
   * heat flux for heat); @p components selects the Dirichlet components.
   */
  struct BoundaryCondition
  {
    unsigned int      boundary_id;
    BoundaryType      type;
    std::vector<bool> components;
    std::string       expression;
  };

  /// Every input of `demfe-fem`, checked when read.
  struct FemParameters
  {
    std::string  prm_file;
    Problem      problem;
    unsigned int dimension;
    unsigned int degree;

    MeshParameters                 mesh;
    std::vector<BoundaryCondition> boundary_conditions;

    // Elasticity
    double      youngs_modulus;
    double      poisson_ratio;
    double      density;
    std::string body_force;
    std::string initial_displacement;
    std::string initial_velocity;
    double      rayleigh_mass;
    double      rayleigh_stiffness;

    // Heat
    double      conductivity;
    double      heat_capacity;
    std::string heat_source;
    std::string initial_temperature;
    HeatScheme  heat_scheme;
    double      theta;

    // Time stepping (elastodynamics, transient heat)
    double end_time;
    /// 0: the critical step times the Courant number (explicit schemes).
    double time_step;
    double courant_number;

    // Dynamic relaxation
    RelaxationDamping relaxation_damping;
    double            relaxation_tolerance;
    unsigned int      relaxation_max_iterations;
    unsigned int      relaxation_increments;

    // Linear solver
    double       solver_tolerance;
    unsigned int solver_max_iterations;

    /// Exact solution for error norms; empty: none.
    std::string exact_solution;

    std::string  output_directory;
    bool         write_vtu;
    unsigned int output_interval;
    unsigned int history_interval;
    /// Point whose nearest node's displacement history.csv records
    /// (explicit runs); empty: the box's upper corner.
    std::vector<double> probe_point;

    /// Number of solution components (dim for elasticity, 1 for heat).
    unsigned int
    n_components () const;
  };

  /// The number of `Boundary condition <i>` subsections.
  constexpr unsigned int max_boundary_conditions = 8;

  void
  declare_fem_parameters (dealii::ParameterHandler &prm);

  /**
   * @brief Read and check @p prm_file; @p overrides ("Section/Key", value)
   * replace values after reading (used by the tests' sweeps). Throws with a
   * message naming key, value and allowed range on bad input.
   */
  FemParameters
  read_fem_parameters (
    const std::string                                      &prm_file,
    const std::vector<std::pair<std::string, std::string>> &overrides = {});
} // namespace demfe::fem

#endif
