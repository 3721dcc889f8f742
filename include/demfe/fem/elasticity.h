#ifndef demfe_fem_elasticity_h
#define demfe_fem_elasticity_h

#include <deal.II/base/function_parser.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <demfe/fem/dirichlet_nodes.h>
#include <demfe/fem/fem_parameters.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>

namespace demfe::fem
{
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  /**
   * @brief Small-strain isotropic linear elasticity on a p4est mesh with
   * Q<degree> elements: sigma = lambda tr(eps) I + 2 mu eps,
   * -div sigma = b, u = g on Dirichlet ids, sigma n = t on Neumann ids.
   * Holds the unconstrained stiffness K, the lumped mass and the external
   * force, which the quasi-static solve (here) and the explicit schemes
   * (elastodynamics.h) share.
   */
  template <int dim> class Elasticity
  {
  public:
    /**
     * Extra nodal forces added to the external force at time t (the
     * coupling's contact forces): add into @p load, a zeroed vector with the
     * locally owned layout.
     */
    using NodalLoad = std::function<void (const double time, VectorType &load)>;

    Elasticity (const FemParameters &parameters, const MPI_Comm comm);

    /// Mesh, dofs, K, lumped mass and the critical step.
    void
    setup ();

    void
    set_nodal_load (const NodalLoad &load);

    /// Scale the body force and the Neumann tractions (not the nodal load)
    /// by @p factor: load increments of a quasi-static run.
    void
    set_load_factor (const double factor);

    double
    get_load_factor () const;

    /// f_ext(t): body force and Neumann tractions (times the load factor),
    /// and the nodal load.
    void
    external_force (const double time, VectorType &force);
    /// f_int = K u (@p u owned layout).
    void
    internal_force (const VectorType &u, VectorType &force) const;
    /// True when f_ext changes in time (a load names t, or a nodal load).
    bool
    loads_depend_on_time () const;

    /// Solve K u = f_ext(t) with u = g(t) on the Dirichlet ids (CG + AMG);
    /// returns the CG iterations. The result is in solution().
    unsigned int
    solve_static (const double time);

    /// Force exerted on the body through each boundary condition's id:
    /// the reaction f_int - f_ext for Dirichlet ids, the integral of the
    /// traction for Neumann ids: [condition][component].
    std::vector<std::vector<double>>
    boundary_forces (const VectorType &u, const double time);

    /// Strain energy U = u.K u / 2 and the work W = (u.f_ext + u.R) / 2 of
    /// the loads at @p time applied in proportion from rest, R = K u - f_ext
    /// on the Dirichlet dofs (Clapeyron: U = W at equilibrium), as the
    /// `energy` block of a static summary.
    nlohmann::json
    static_energy (const VectorType &u, const double time);

    /// The integral of each Neumann traction at the last external_force():
    /// [condition][component] (zero for Dirichlet conditions).
    const std::vector<std::vector<double>> &
    applied_tractions () const;

    /// L2 and H1-seminorm errors against Verification/Exact solution.
    std::pair<double, double>
    errors (const VectorType &u, const double time) const;

    /// u(x) at @p point (found on the owning rank, broadcast to all).
    dealii::Vector<double>
    point_value (const VectorType &u, const dealii::Point<dim> &point) const;

    /// solution_<index>.pvtu (displacement, stress, rank) in @p directory;
    /// returns the pvtu file name.
    std::string
    write_vtu (const VectorType  &u,
               const std::string &directory,
               const unsigned int index) const;

    /// Quasi-static run (Problem = elasticity): loads at End time, or at
    /// every Time step up to it; history.csv, summary.json, VTU.
    nlohmann::json
    run_static ();

    /// 2 / omega_max from the largest element eigenvalue (lumped mass).
    double
    critical_time_step () const;
    /// The wave-speed estimate h_min / c_p, reported for comparison.
    double
    wave_speed_time_step () const;

    const VectorType &
    lumped_mass () const;
    const DirichletNodes<dim> &
    dirichlet_nodes () const;
    const dealii::DoFHandler<dim> &
    dof_handler () const;
    const dealii::TrilinosWrappers::SparseMatrix &
    stiffness_matrix () const;
    VectorType &
    solution ();
    const FemParameters &
    parameters () const;
    MPI_Comm
    communicator () const;
    /// A vector with the locally owned layout.
    VectorType
    make_vector () const;
    /// Interpolate a parsed vector function (e.g. an initial condition).
    VectorType
    interpolate (const std::string &key, const std::string &expression) const;
    /// Column names of boundary_forces(): force_<id>_x, ...
    std::vector<std::string>
    force_columns () const;

    double lambda;
    double mu;

  private:
    FemParameters                                             prm;
    MPI_Comm                                                  comm;
    dealii::parallel::distributed::Triangulation<dim>         triangulation;
    dealii::FESystem<dim>                                     fe;
    dealii::DoFHandler<dim>                                   dofs;
    dealii::IndexSet                                          owned;
    dealii::IndexSet                                          relevant;
    std::unique_ptr<DirichletNodes<dim>>                      dirichlet;
    dealii::TrilinosWrappers::SparseMatrix                    stiffness;
    VectorType                                                mass;
    VectorType                                                displacement;
    std::unique_ptr<dealii::FunctionParser<dim>>              body_force;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>> tractions;
    /// Integral of each Neumann traction at the last external_force().
    std::vector<std::vector<double>> traction_integrals;
    NodalLoad                        nodal_load;
    double                           load_factor   = 1.;
    double                           critical_step = 0;
    double                           wave_step     = 0;
  };
} // namespace demfe::fem

#endif
