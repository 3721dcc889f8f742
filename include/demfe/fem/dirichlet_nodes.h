#ifndef demfe_fem_dirichlet_nodes_h
#define demfe_fem_dirichlet_nodes_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <demfe/fem/fem_parameters.h>
#include <demfe/fem/finite_values.h>

#include <memory>
#include <string>
#include <vector>

namespace demfe::fem
{
  /**
   * @brief The degrees of freedom prescribed by the Dirichlet conditions,
   * with their support point and component, on the locally relevant set
   * (faces of owned and ghost cells), so that the same list serves the
   * constraints of an implicit solve and the explicit schemes. A node on two
   * Dirichlet boundaries belongs to the lower slot.
   */
  template <int dim> class DirichletNodes
  {
  public:
    struct Node
    {
      dealii::types::global_dof_index dof;
      unsigned int                    condition;
      unsigned int                    component;
      dealii::Point<dim>              point;
      bool                            owned;
    };

    DirichletNodes (const dealii::DoFHandler<dim>        &dof_handler,
                    const std::vector<BoundaryCondition> &conditions);

    /// Constraints u_i = g(x_i, t) (u_i = 0 if @p homogeneous) on the
    /// locally relevant dofs.
    void
    make_constraints (const double                       time,
                      const dealii::IndexSet            &locally_relevant,
                      dealii::AffineConstraints<double> &constraints,
                      const bool homogeneous = false) const;

    /// Overwrite the owned prescribed entries of @p u with g(x_i, t).
    void
    apply (const double time, dealii::TrilinosWrappers::MPI::Vector &u) const;

    /// v_i = (g(x_i, t + dt) - u_i) / dt at the owned prescribed nodes:
    /// the half-step velocity of central difference that lands on the
    /// prescribed values at @p next_time.
    void
    prescribe_velocity (const dealii::TrilinosWrappers::MPI::Vector &u,
                        const double                                 next_time,
                        const double                                 dt,
                        dealii::TrilinosWrappers::MPI::Vector       &v) const;

    /// Zero the owned prescribed entries of @p v.
    void
    set_zero (dealii::TrilinosWrappers::MPI::Vector &v) const;

    /**
     * Sum of the owned entries of @p r over the nodes of each condition,
     * per component, summed over all ranks: [condition][component]. With r
     * = f_int - f_ext this is the reaction exerted through the boundary.
     */
    std::vector<std::vector<double>>
    sum_per_condition (const dealii::TrilinosWrappers::MPI::Vector &r,
                       const unsigned int n_components) const;

    const std::vector<Node> &
    nodes () const;

    /// True when a Dirichlet expression names t.
    bool
    depends_on_time () const;

    /// A rigid-body motion of a vector problem (dim translations, dim (dim -
    /// 1) / 2 rotations) that vanishes at every prescribed node, so that
    /// the static stiffness is singular: its description, or empty when
    /// the conditions fix the body. Collective.
    std::string
    free_rigid_motion () const;

  private:
    /// The prescribed value of @p node at the time last set; a non-finite
    /// one (a function parsed at the origin but singular at the node) is
    /// noted in @p bad.
    double
    value_at (const Node &node, NonFiniteValue<dim> &bad) const;

    std::vector<Node>                                         list;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>> functions;
    std::vector<std::string>                                  expressions;
    MPI_Comm                                                  comm;
    bool                                                      time_dependent;
  };

  /**
   * @brief Largest eigenvalue of K phi = lambda M phi for one element with
   * the diagonal (lumped) M: an upper bound of the mesh's largest one, hence
   * a safe base for the critical step of an explicit scheme; infinity when
   * M^-1/2 K M^-1/2 overflows a double.
   */
  double
  largest_element_eigenvalue (const dealii::FullMatrix<double> &stiffness,
                              const std::vector<double>        &lumped_mass);

  /// True when @p expression names the variable t.
  bool
  depends_on_time (const std::string &expression);
} // namespace demfe::fem

#endif
