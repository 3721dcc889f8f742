#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>

#include <demfe/fem/explicit_dynamics.h>

#include <cmath>

namespace demfe::fem
{
  template <int dim>
  ExplicitDynamics<dim>::ExplicitDynamics (Elasticity<dim> &elasticity,
                                           const double     dt,
                                           const double     mass_scale)
      : elasticity (elasticity)
      , dt (dt)
      , mass (elasticity.lumped_mass ())
  {
    mass *= mass_scale;
    const auto &dofs = elasticity.dof_handler ();
    for (unsigned int c = 0; c < dim; ++c)
    {
      std::vector<bool> mask (dim, false);
      mask[c] = true;
      const dealii::IndexSet selected =
        dealii::DoFTools::extract_dofs (dofs, dealii::ComponentMask (mask));
      VectorType e = elasticity.make_vector ();
      for (const auto i : selected)
        if (e.locally_owned_elements ().is_element (i))
          e[i] = 1.;
      e.compress (dealii::VectorOperation::insert);
      component.push_back (e);
    }
    f_int     = elasticity.make_vector ();
    a         = elasticity.make_vector ();
    load      = elasticity.make_vector ();
    base_load = elasticity.make_vector ();
    free      = elasticity.make_vector ();
    free      = 1.;
    elasticity.dirichlet_nodes ().set_zero (free);
    fixed = elasticity.make_vector ();
    fixed = 1.;
    fixed -= free;
    v_mean = elasticity.make_vector ();
  }

  template <int dim>
  void
  ExplicitDynamics<dim>::start (const VectorType &f_c)
  {
    const FemParameters &prm = elasticity.parameters ();
    u      = elasticity.interpolate ("Initial conditions/Displacement",
                                prm.initial_displacement);
    v_half = elasticity.interpolate ("Initial conditions/Velocity",
                                     prm.initial_velocity);
    elasticity.dirichlet_nodes ().apply (0., u);
    t = 0.;
    // a^0 from v^0 (the damping sees v^0), then v^{1/2} = v^0 + dt/2 a^0.
    const double step = dt;
    dt                = 0.5 * step;
    accelerate (f_c);
    dt = step;
    elasticity.dirichlet_nodes ().prescribe_velocity (u, dt, dt, v_half);
    account = Energy ();
    update_stored_energy ();
    account.initial = account.kinetic + account.strain;
    started         = true;
  }

  template <int dim>
  void
  ExplicitDynamics<dim>::move ()
  {
    u.add (dt, v_half);
    t += dt;
    elasticity.dirichlet_nodes ().apply (t, u);
  }

  template <int dim>
  void
  ExplicitDynamics<dim>::accelerate (const VectorType &f_c)
  {
    if (t == 0. || elasticity.loads_depend_on_time () ||
        elasticity.get_load_factor () != base_load_factor)
    {
      elasticity.external_force (t, base_load);
      base_load_factor = elasticity.get_load_factor ();
    }
    load = base_load;
    load += f_c;
    elasticity.internal_force (u, f_int);
    a = load;
    a -= f_int;
    elasticity.dirichlet_nodes ().set_zero (a);
    auto m = mass.begin ();
    for (auto x = a.begin (); x != a.end (); ++x, ++m)
      *x /= *m;
    if (started)
      v_mean = v_half;
    // Damping on the mean of the two half-step velocities: stable for any
    // alpha (alpha dt < 2 would bound damping on v^{n-1/2} alone).
    v_half.sadd (
      (2. - alpha * dt) / (2. + alpha * dt), 2. * dt / (2. + alpha * dt), a);
    if (t > 0.)
      elasticity.dirichlet_nodes ().prescribe_velocity (u, t + dt, dt, v_half);
    if (!started)
      return;

    // The increments of the energy account over (t^{n-1/2}, t^{n+1/2}]:
    // per dof the kinetic energy change M (v^{n+1/2} - v^{n-1/2}) vbar.
    VectorType change (v_half);
    change -= v_mean;
    v_mean += v_half;
    v_mean *= 0.5;
    change.scale (v_mean);
    change.scale (mass);
    account.external_work += dt * (v_mean * base_load);
    account.contact_work += dt * (v_mean * f_c);
    VectorType part (v_mean);
    part.scale (free);
    VectorType momentum (part);
    momentum.scale (mass);
    account.damping += alpha * dt * (part * momentum);
    // On the Dirichlet dofs the prescribed motion replaces the equation of
    // motion: the condition supplies their kinetic energy change and
    // dt vbar.(K u - f).
    part = v_mean;
    part.scale (fixed);
    VectorType imbalance (f_int);
    imbalance -= load;
    account.support_work += dt * (part * imbalance) + fixed * change;
    update_stored_energy ();
  }

  template <int dim>
  void
  ExplicitDynamics<dim>::update_stored_energy ()
  {
    VectorType mv (v_half);
    mv.scale (mass);
    account.kinetic = 0.5 * (mv * v_half);
    // u^{n+1} = u^n + dt v^{n+1/2}
    account.strain = 0.5 * (u * f_int) + 0.5 * dt * (v_half * f_int);
  }

  template <int dim>
  const typename ExplicitDynamics<dim>::Energy &
  ExplicitDynamics<dim>::energy () const
  {
    return account;
  }

  template <int dim>
  void
  ExplicitDynamics<dim>::set_damping (const double a)
  {
    alpha = a;
  }

  template <int dim>
  double
  ExplicitDynamics<dim>::time () const
  {
    return t;
  }

  template <int dim>
  double
  ExplicitDynamics<dim>::time_step () const
  {
    return dt;
  }

  template <int dim>
  const VectorType &
  ExplicitDynamics<dim>::displacement () const
  {
    return u;
  }

  template <int dim>
  const VectorType &
  ExplicitDynamics<dim>::half_step_velocity () const
  {
    return v_half;
  }

  template <int dim>
  VectorType
  ExplicitDynamics<dim>::velocity () const
  {
    VectorType v (v_half);
    v.add (-0.5 * dt, a);
    return v;
  }

  template <int dim>
  double
  ExplicitDynamics<dim>::kinetic_energy () const
  {
    VectorType       mv = velocity ();
    const VectorType v (mv);
    mv.scale (mass);
    return 0.5 * (mv * v);
  }

  template <int dim>
  double
  ExplicitDynamics<dim>::strain_energy () const
  {
    return 0.5 * (u * f_int);
  }

  template <int dim>
  dealii::Tensor<1, dim>
  ExplicitDynamics<dim>::momentum () const
  {
    VectorType mv = velocity ();
    mv.scale (mass);
    dealii::Tensor<1, dim> p;
    for (unsigned int c = 0; c < dim; ++c)
      p[c] = mv * component[c];
    return p;
  }

  template <int dim>
  std::pair<double, double>
  ExplicitDynamics<dim>::residual () const
  {
    VectorType r (load);
    r -= f_int;
    r.scale (free);
    VectorType applied (load);
    applied.scale (free);
    return {r.l2_norm (), applied.l2_norm ()};
  }

  template <int dim>
  double
  ExplicitDynamics<dim>::rayleigh_frequency () const
  {
    VectorType uf (u);
    uf.scale (free);
    VectorType mu (uf);
    mu.scale (mass);
    const double umu = mu * uf;
    return umu > 0. ? std::sqrt (std::max (0., (uf * f_int) / umu)) : 0.;
  }

  template <int dim>
  std::vector<std::vector<double>>
  ExplicitDynamics<dim>::reactions () const
  {
    VectorType r (f_int);
    r -= load;
    return elasticity.dirichlet_nodes ().sum_per_condition (r, dim);
  }

  template class ExplicitDynamics<2>;
  template class ExplicitDynamics<3>;
} // namespace demfe::fem
