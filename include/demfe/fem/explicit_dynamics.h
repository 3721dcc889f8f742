#ifndef demfe_fem_explicit_dynamics_h
#define demfe_fem_explicit_dynamics_h

#include <deal.II/base/tensor.h>

#include <demfe/fem/elasticity.h>

namespace demfe::fem
{
  /**
   * @brief Central difference on an Elasticity body, one step at a time, for
   * a driver that adds its own nodal load each step (the coupling):
   * M a^n = f_ext(t^n) + f_c^n - K u^n,
   * (v^{n+1/2} - v^{n-1/2}) / dt = a^n - alpha (v^{n+1/2} + v^{n-1/2}) / 2,
   * u^{n+1} = u^n + dt v^{n+1/2}, with the lumped mass M, optionally scaled
   * (mass scaling for dynamic relaxation), and mass-proportional damping
   * alpha on the mean velocity (stable for any alpha, as in Underwood's
   * dynamic relaxation). f_ext is assembled once unless the FE loads depend
   * on time.
   *
   * Energy account: with the mean velocity vbar^n = (v^{n-1/2} + v^{n+1/2})
   * / 2 = (u^{n+1} - u^{n-1}) / (2 dt), the scheme conserves exactly the
   * pair T^{n+1/2} = v^{n+1/2}.M v^{n+1/2} / 2 and S^{n+1/2} = u^{n+1}.K u^n
   * / 2 (K symmetric): T + S + D = T^{1/2} + S^{1/2} + W_ext + W_c + W_s
   * with the increments dt vbar.f_ext, dt vbar.f_c, the damping dt alpha
   * vbar.M vbar and what the Dirichlet conditions supply on their dofs. The
   * balance error of a linear body is round-off, so what remains in a
   * coupled balance is the DEM's own and the interface's.
   */
  template <int dim> class ExplicitDynamics
  {
  public:
    /// The energy account of the steps so far [J] (see the class
    /// documentation); kinetic energy with the (scaled) mass the scheme
    /// integrates.
    struct Energy
    {
      double kinetic       = 0.;
      double strain        = 0.;
      double initial       = 0.;
      double external_work = 0.;
      double contact_work  = 0.;
      double support_work  = 0.;
      double damping       = 0.;

      /// T + S + D - (T^{1/2} + S^{1/2} + W_ext + W_c + W_s).
      double
      balance_error () const
      {
        return kinetic + strain + damping -
               (initial + external_work + contact_work + support_work);
      }
    };

    /// Steps of @p dt on @p elasticity (set up), mass times @p mass_scale.
    ExplicitDynamics (Elasticity<dim> &elasticity,
                      const double     dt,
                      const double     mass_scale = 1.);

    /// u^0, v^0 from the initial conditions, a^0 with the load @p f_c, and
    /// v^{1/2}.
    void
    start (const VectorType &f_c);

    /// u^{n+1} = u^n + dt v^{n+1/2}; time becomes t^{n+1}.
    void
    move ();

    /// a^{n+1} with the load @p f_c, then v^{n+3/2}.
    void
    accelerate (const VectorType &f_c);

    void
    set_damping (const double alpha);

    double
    time () const;

    double
    time_step () const;

    const VectorType &
    displacement () const;

    /// v^{n+1/2} after accelerate().
    const VectorType &
    half_step_velocity () const;

    /// v^n = v^{n+1/2} - dt/2 a^n, at the time of the last accelerate().
    VectorType
    velocity () const;

    double
    kinetic_energy () const;

    double
    strain_energy () const;

    const Energy &
    energy () const;

    /// Sum of M v^n per component.
    dealii::Tensor<1, dim>
    momentum () const;

    /// |f_ext + f_c - K u| over the free dofs at the last accelerate(),
    /// and |f_ext + f_c| there.
    std::pair<double, double>
    residual () const;

    /// Force exerted on the body through each Dirichlet condition at the
    /// last accelerate(), K u - f_ext - f_c summed over its nodes:
    /// [condition][component] (the prescribed nodes' inertia left out).
    std::vector<std::vector<double>>
    reactions () const;

    /// (u.K u / u.M u)^{1/2} on the free dofs: Underwood's estimate of the
    /// lowest active frequency, for adaptive damping 2 omega.
    double
    rayleigh_frequency () const;

  private:
    /// T^{n+1/2} and S^{n+1/2} after accelerate().
    void
    update_stored_energy ();

    Elasticity<dim> &elasticity;
    double           dt;
    double           t     = 0.;
    double           alpha = 0.;
    VectorType       mass;
    VectorType       u, v_half, a, f_int, load, base_load;
    /// v^{n-1/2} during accelerate(), then the mean velocity vbar^n.
    VectorType v_mean;
    Energy     account;
    bool       started = false;
    /// The Elasticity load factor base_load was assembled with.
    double base_load_factor = 1.;
    /// One per dof of each component (momentum), zero on prescribed dofs
    /// (residual).
    std::vector<VectorType> component;
    VectorType              free;
    /// 1 - free: the Dirichlet dofs.
    VectorType fixed;
  };
} // namespace demfe::fem

#endif
