#ifndef demfe_fem_heat_conduction_h
#define demfe_fem_heat_conduction_h

#include <deal.II/base/function_parser.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <demfe/fem/dirichlet_nodes.h>
#include <demfe/fem/fem_parameters.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>

namespace demfe::fem
{
  /**
   * @brief Heat conduction rho c dT/dt - div(k grad T) = s with T = g on
   * Dirichlet ids and k grad T . n = q (inward flux) on Neumann ids.
   * Steady (K T = F), theta scheme (M + theta dt K) T^{n+1} =
   * (M - (1 - theta) dt K) T^n + dt (theta F^{n+1} + (1 - theta) F^n), or
   * forward Euler with the lumped capacity M_L.
   */
  template <int dim> class HeatConduction
  {
  public:
    using VectorType = dealii::TrilinosWrappers::MPI::Vector;
    /// Extra nodal heat (W) added to F at time t (the coupling's contact
    /// heat): add into @p heat, a zeroed vector with the owned layout.
    using NodalHeat = std::function<void (const double time, VectorType &heat)>;

    HeatConduction (const FemParameters &parameters, const MPI_Comm comm);

    void
    setup ();
    void
    set_nodal_heat (const NodalHeat &heat);

    /// The whole run (steady or transient); history.csv, summary.json, VTU.
    nlohmann::json
    run ();

    /// For a driver that steps the equation (the coupling): T from the
    /// initial condition and the theta-scheme matrix for steps of @p dt.
    void
    start_transient (const double dt);

    /// One theta step from @p time to time + dt; returns CG iterations.
    unsigned int
    advance (const double time);

    /// Heat content sum_i M_L,i T_i (rho c T integrated, [J] per unit
    /// thickness in 2D).
    double
    heat_content () const;

    /// Heat entering through each Dirichlet condition in the last advance()
    /// [W] (zero for Neumann conditions).
    std::vector<double>
    dirichlet_heat_flows () const;

    /// solution_<index>.pvtu (temperature, rank) in @p directory.
    std::string
    write_vtu (const VectorType  &T,
               const std::string &directory,
               const unsigned int index) const;

    /// F(t): source, Neumann fluxes and the nodal heat.
    void
    heat_input (const double time, VectorType &f);

    /// L2 and H1-seminorm errors against Verification/Exact solution.
    std::pair<double, double>
    errors (const VectorType &T, const double time) const;

    /// Critical step of the explicit scheme, 2 / lambda_max(M_L^-1 K).
    double
    critical_time_step () const;

    VectorType &
    solution ();
    const dealii::DoFHandler<dim> &
    dof_handler () const;

  private:
    unsigned int
    solve (const dealii::TrilinosWrappers::SparseMatrix &matrix,
           const VectorType                             &rhs,
           VectorType                                   &x);
    /// Build the matrix w_m M + w_k K with the Dirichlet rows and columns
    /// eliminated (homogeneous constraints) and its AMG.
    void
    build_system (const double w_m, const double w_k);
    /// Solve (w_m M + w_k K) T = rhs with T = g(t) on the Dirichlet nodes.
    unsigned int
    solve_with_dirichlet (const double w_m,
                          const double w_k,
                          const double time,
                          VectorType  &rhs,
                          VectorType  &T);
    /// T^n -> T^{n+1} at @p time by the theta scheme with F^n = @p f_old,
    /// F^{n+1} = @p f_new; @p reaction: heat entering through the Dirichlet
    /// nodes. Returns CG iterations.
    unsigned int
    theta_step (const double      time,
                const double      dt,
                const VectorType &f_old,
                const VectorType &f_new,
                VectorType       &T,
                VectorType       &reaction);

    FemParameters                                              prm;
    MPI_Comm                                                   comm;
    dealii::parallel::distributed::Triangulation<dim>          triangulation;
    dealii::FE_Q<dim>                                          fe;
    dealii::DoFHandler<dim>                                    dofs;
    dealii::IndexSet                                           owned;
    dealii::IndexSet                                           relevant;
    std::unique_ptr<DirichletNodes<dim>>                       dirichlet;
    dealii::TrilinosWrappers::SparseMatrix                     stiffness;
    dealii::TrilinosWrappers::SparseMatrix                     capacity;
    dealii::TrilinosWrappers::SparseMatrix                     system;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> amg;
    VectorType                                                 lumped;
    VectorType                                                 temperature;
    std::unique_ptr<dealii::FunctionParser<dim>>               source;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>>  fluxes;
    std::vector<double>                                        applied_fluxes;
    NodalHeat                                                  nodal_heat;
    double critical_step = 0;
    /// State of start_transient() / advance().
    double     step = 0;
    VectorType step_input;
    VectorType step_reaction;
  };
} // namespace demfe::fem

#endif
