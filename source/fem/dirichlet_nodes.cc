#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/vector_text.h>
#include <demfe/fem/dirichlet_nodes.h>
#include <demfe/fem/finite_values.h>
#include <demfe/fem/function_parsing.h>

#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

namespace demfe::fem
{
  template <int dim>
  DirichletNodes<dim>::DirichletNodes (
    const dealii::DoFHandler<dim>        &dof_handler,
    const std::vector<BoundaryCondition> &conditions)
      : comm (dof_handler.get_communicator ())
      , time_dependent (false)
  {
    const dealii::FiniteElement<dim> &fe = dof_handler.get_fe ();
    std::map<dealii::types::boundary_id, unsigned int> condition_of;
    for (unsigned int c = 0; c < conditions.size (); ++c)
    {
      functions.push_back (parse_function<dim> ("Boundary condition/Function",
                                                conditions[c].expression,
                                                fe.n_components ()));
      expressions.push_back (conditions[c].expression);
      if (conditions[c].type == BoundaryType::dirichlet)
      {
        condition_of.emplace (conditions[c].boundary_id, c);
        time_dependent =
          time_dependent || fem::depends_on_time (conditions[c].expression);
      }
    }
    const dealii::Quadrature<dim - 1> support (
      fe.get_unit_face_support_points ());
    dealii::FEFaceValues<dim> face_values (
      fe, support, dealii::update_quadrature_points);
    std::vector<dealii::types::global_dof_index> dofs (fe.n_dofs_per_face ());
    const dealii::IndexSet owned = dof_handler.locally_owned_dofs ();
    std::map<dealii::types::global_dof_index, Node> found;
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (!cell->is_artificial ())
        for (const unsigned int f : cell->face_indices ())
          if (cell->face (f)->at_boundary () &&
              condition_of.count (cell->face (f)->boundary_id ()) > 0)
          {
            const unsigned int c = condition_of[cell->face (f)->boundary_id ()];
            face_values.reinit (cell, f);
            cell->face (f)->get_dof_indices (dofs);
            for (unsigned int i = 0; i < dofs.size (); ++i)
            {
              const unsigned int component =
                fe.face_system_to_component_index (i).first;
              if (!conditions[c].components[component])
                continue;
              auto it = found.find (dofs[i]);
              if (it == found.end () || it->second.condition > c)
                found[dofs[i]] = Node{dofs[i],
                                      c,
                                      component,
                                      face_values.quadrature_point (i),
                                      owned.is_element (dofs[i])};
            }
          }
    for (const auto &[dof, node] : found)
      list.push_back (node);
  }

  template <int dim>
  void
  DirichletNodes<dim>::make_constraints (
    const double                       time,
    const dealii::IndexSet            &locally_relevant,
    dealii::AffineConstraints<double> &constraints,
    const bool                         homogeneous) const
  {
    constraints.clear ();
    constraints.reinit (locally_relevant);
    for (const auto &f : functions)
      f->set_time (time);
    NonFiniteValue<dim> bad;
    for (const Node &node : list)
    {
      constraints.add_line (node.dof);
      if (!homogeneous)
        constraints.set_inhomogeneity (node.dof, value_at (node, bad));
    }
    bad.check (comm, time, "on the boundary");
    constraints.close ();
  }

  template <int dim>
  void
  DirichletNodes<dim>::apply (const double                           time,
                              dealii::TrilinosWrappers::MPI::Vector &u) const
  {
    for (const auto &f : functions)
      f->set_time (time);
    NonFiniteValue<dim> bad;
    for (const Node &node : list)
      if (node.owned)
        u[node.dof] = value_at (node, bad);
    bad.check (comm, time, "on the boundary");
    u.compress (dealii::VectorOperation::insert);
  }

  template <int dim>
  double
  DirichletNodes<dim>::value_at (const Node          &node,
                                 NonFiniteValue<dim> &bad) const
  {
    return bad.note (
      functions[node.condition]->value (node.point, node.component),
      "Boundary condition " + std::to_string (node.condition) + "/Function",
      expressions[node.condition],
      node.point);
  }

  template <int dim>
  std::string
  DirichletNodes<dim>::free_rigid_motion () const
  {
    constexpr unsigned int n_modes = dim + dim * (dim - 1) / 2;
    // Rotations about the centre of the prescribed nodes, scaled by their
    // spread, weigh as much as the translations in the Gram matrix below.
    std::vector<double> sums (dim + 1, 0.);
    for (const Node &node : list)
      if (node.owned)
      {
        for (unsigned int d = 0; d < dim; ++d)
          sums[d] += node.point[d];
        sums[dim] += 1;
      }
    dealii::Utilities::MPI::sum (sums, comm, sums);
    if (sums[dim] == 0)
      return "every translation and rotation (no node is prescribed)";
    dealii::Point<dim> centre;
    for (unsigned int d = 0; d < dim; ++d)
      centre[d] = sums[d] / sums[dim];
    double spread = 0;
    for (const Node &node : list)
      if (node.owned)
        spread = std::max (spread, node.point.distance (centre));
    spread = dealii::Utilities::MPI::max (spread, comm);
    if (spread == 0)
      spread = 1;

    // G = sum over prescribed dofs of r r^T, r the modes' values there: a
    // mode is free exactly when G has it in its null space.
    std::vector<double> gram (n_modes * n_modes, 0.);
    for (const Node &node : list)
      if (node.owned)
      {
        const dealii::Tensor<1, dim> p = (node.point - centre) / spread;
        std::array<double, n_modes>  r{};
        r[node.component] = 1;
        if constexpr (dim == 2)
          r[2] = node.component == 0 ? -p[1] : p[0];
        else
          // Rotation about axis a: (e_a x p)_c.
          for (unsigned int a = 0; a < 3; ++a)
            r[3 + a] = node.component == (a + 1) % 3   ? -p[(a + 2) % 3]
                       : node.component == (a + 2) % 3 ? p[(a + 1) % 3]
                                                       : 0.;
        for (unsigned int i = 0; i < n_modes; ++i)
          for (unsigned int j = 0; j < n_modes; ++j)
            gram[i * n_modes + j] += r[i] * r[j];
      }
    dealii::Utilities::MPI::sum (gram, comm, gram);
    dealii::LAPACKFullMatrix<double> g (n_modes);
    double                           trace = 0;
    for (unsigned int i = 0; i < n_modes; ++i)
    {
      trace += gram[i * n_modes + i];
      for (unsigned int j = 0; j < n_modes; ++j)
        g (i, j) = gram[i * n_modes + j];
    }
    dealii::Vector<double>     eigenvalues;
    dealii::FullMatrix<double> eigenvectors;
    g.compute_eigenvalues_symmetric (
      -1., 2 * trace + 1, 0., eigenvalues, eigenvectors);
    // Name the modes that carry each free motion.
    const std::array<std::string, n_modes> names = []
    {
      if constexpr (dim == 2)
        return std::array<std::string, 3>{{"translation in x",
                                           "translation in y",
                                           "rotation in the x-y plane"}};
      else
        return std::array<std::string, 6>{{"translation in x",
                                           "translation in y",
                                           "translation in z",
                                           "rotation about x",
                                           "rotation about y",
                                           "rotation about z"}};
    }();
    // The free unit modes when they span the null space (a deterministic
    // answer), otherwise the null eigenvectors' dominant modes.
    const double              zero = 1e-10 * eigenvalues (n_modes - 1);
    std::vector<unsigned int> unit_modes;
    unsigned int              nullity = 0;
    for (unsigned int m = 0; m < n_modes; ++m)
    {
      nullity += eigenvalues (m) <= zero;
      if (gram[m * n_modes + m] <= zero)
        unit_modes.push_back (m);
    }
    std::vector<std::vector<unsigned int>> free_motions;
    if (unit_modes.size () == nullity)
      for (const unsigned int k : unit_modes)
        free_motions.push_back ({k});
    else
      for (unsigned int m = 0; m < nullity; ++m)
      {
        double largest = 0;
        for (unsigned int k = 0; k < n_modes; ++k)
          largest = std::max (largest, std::abs (eigenvectors (k, m)));
        free_motions.emplace_back ();
        for (unsigned int k = 0; k < n_modes; ++k)
          if (std::abs (eigenvectors (k, m)) > 0.5 * largest)
            free_motions.back ().push_back (k);
      }
    std::string motions;
    bool        rotation = false;
    for (const auto &modes : free_motions)
    {
      std::string motion;
      for (const unsigned int k : modes)
      {
        motion += (motion.empty () ? "" : " with ") + names[k];
        rotation = rotation || k >= dim;
      }
      motions += (motions.empty () ? "" : "; ") + motion;
    }
    if (rotation)
    {
      motions += " (rotations about " + core::vector_text (centre) +
                 ", the centre of the prescribed nodes)";
    }
    return motions;
  }

  template <int dim>
  void
  DirichletNodes<dim>::prescribe_velocity (
    const dealii::TrilinosWrappers::MPI::Vector &u,
    const double                                 next_time,
    const double                                 dt,
    dealii::TrilinosWrappers::MPI::Vector       &v) const
  {
    if (!time_dependent)
    {
      set_zero (v);
      return;
    }
    dealii::TrilinosWrappers::MPI::Vector next (u);
    apply (next_time, next);
    for (const Node &node : list)
      if (node.owned)
        v[node.dof] = (next[node.dof] - u[node.dof]) / dt;
    v.compress (dealii::VectorOperation::insert);
  }

  template <int dim>
  void
  DirichletNodes<dim>::set_zero (dealii::TrilinosWrappers::MPI::Vector &v) const
  {
    for (const Node &node : list)
      if (node.owned)
        v[node.dof] = 0;
    v.compress (dealii::VectorOperation::insert);
  }

  template <int dim>
  std::vector<std::vector<double>>
  DirichletNodes<dim>::sum_per_condition (
    const dealii::TrilinosWrappers::MPI::Vector &r,
    const unsigned int                           n_components) const
  {
    std::vector<double> local (functions.size () * n_components, 0.0);
    for (const Node &node : list)
      if (node.owned)
        local[node.condition * n_components + node.component] += r[node.dof];
    std::vector<double> global (local.size ());
    dealii::Utilities::MPI::sum (local, comm, global);
    std::vector<std::vector<double>> sums (functions.size ());
    for (unsigned int c = 0; c < functions.size (); ++c)
      sums[c].assign (global.begin () + c * n_components,
                      global.begin () + (c + 1) * n_components);
    return sums;
  }

  template <int dim>
  const std::vector<typename DirichletNodes<dim>::Node> &
  DirichletNodes<dim>::nodes () const
  {
    return list;
  }

  template <int dim>
  bool
  DirichletNodes<dim>::depends_on_time () const
  {
    return time_dependent;
  }

  double
  largest_element_eigenvalue (const dealii::FullMatrix<double> &stiffness,
                              const std::vector<double>        &lumped_mass)
  {
    const unsigned int               n = stiffness.m ();
    dealii::LAPACKFullMatrix<double> a (n, n);
    // M^-1/2 K M^-1/2 with the roots taken apart: m_i m_j under- or
    // overflowed at densities of 1e-160 or 1e160.
    std::vector<double> scale (n);
    for (unsigned int i = 0; i < n; ++i)
      scale[i] = 1. / std::sqrt (lumped_mass[i]);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
      {
        a (i, j) = scale[i] * stiffness (i, j) * scale[j];
        // LAPACK ends the program on non-finite input: the caller names
        // the material values instead.
        if (!std::isfinite (a (i, j)))
          return std::numeric_limits<double>::infinity ();
      }
    dealii::FullMatrix<double> vectors;
    dealii::Vector<double>     values;
    a.compute_eigenvalues_symmetric (-1e300, 1e300, 0.0, values, vectors);
    double largest = 0;
    for (const double v : values)
      largest = std::max (largest, v);
    return largest;
  }

  bool
  depends_on_time (const std::string &expression)
  {
    for (std::size_t i = 0; i < expression.size ();)
      if (std::isalpha (expression[i]) || expression[i] == '_')
      {
        std::size_t j = i;
        while (j < expression.size () &&
               (std::isalnum (expression[j]) || expression[j] == '_'))
          ++j;
        if (expression.substr (i, j - i) == "t")
          return true;
        i = j;
      }
      else
        ++i;
    return false;
  }

  template class DirichletNodes<2>;
  template class DirichletNodes<3>;
} // namespace demfe::fem
