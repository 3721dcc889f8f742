#ifndef demfe_dem_external_loads_h
#define demfe_dem_external_loads_h

#include <demfe/core/time_function.h>
#include <demfe/dem/central_difference.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/scene_parameters.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief The non-contact terms of eqs. 6-7: external point forces and
   * moments (functions of t), gravity, and background damping. Only the
   * particles with a non-zero load carry a function.
   */
  template <int dim> class ExternalLoads
  {
  public:
    explicit ExternalLoads (const SceneParameters<dim> &scene);

    /// Start the resultants of a step: F_i = F_i^ext (with gravity) and
    /// T_i = T_i^ext at time @p time; the contacts add to them.
    void
    apply (const double time, Particles<dim> &p) const;

    /// F_i^ext (with gravity) of particle @p i, for output.
    dealii::Tensor<1, dim>
    force (const unsigned int    i,
           const double          time,
           const Particles<dim> &p) const;

    /// Add F_i^damp and T_i^damp, from the current velocities and the
    /// resultants accumulated so far (call last).
    void
    apply_background_damping (Particles<dim> &p) const;

    /// Scale gravity and the prescribed forces and moments by @p factor
    /// (load increments of a quasi-static run).
    void
    set_load_factor (const double factor);

    /// g scaled by the load factor: the weight per mass of apply().
    const dealii::Tensor<1, dim> &
    scaled_gravity () const
    {
      return gravity;
    }

    /// Whether any particle carries a point force or moment.
    bool
    has_point_loads () const
    {
      return !loads.empty ();
    }

    /// Find the loaded particles again among the current ones of @p p by
    /// their global ids, after a removal or a restart; a removed particle's
    /// load goes with it.
    void
    follow (const Particles<dim> &p);

  private:
    struct Load
    {
      /// The global id (the prm index), and the current index.
      std::uint64_t                       id;
      unsigned int                        particle;
      std::unique_ptr<core::TimeFunction> force;
      std::unique_ptr<core::TimeFunction> moment;
    };

    std::vector<Load>      loads;
    std::vector<int>       load_of_particle;
    dealii::Tensor<1, dim> full_gravity;
    dealii::Tensor<1, dim> gravity;
    double                 load_factor = 1.;
    BackgroundDamping      damping;
    double                 damping_coefficient;
  };

  /**
   * @brief Particles whose centre follows a prescribed velocity or
   * displacement (a function of t) instead of eq. 9; they still feel and
   * report contact forces, and rotate freely.
   */
  template <int dim> class PrescribedMotions
  {
  public:
    explicit PrescribedMotions (const SceneParameters<dim> &scene);

    /// Place the driven particles at t = 0 (reference position + u(0)).
    void
    initialize (Particles<dim> &p) const;

    /// Overwrite the half-step velocity u'^{n+1/2} of the driven particles:
    /// v(t + dt/2), or (u(t + dt) - u(t)) / dt for a prescribed displacement.
    void
    set_velocities (const double    time,
                    const double    dt,
                    Particles<dim> &p) const;

    /// The velocity of driven particle @p i at the step time @p time:
    /// v(t), or the central difference (u(t + dt) - u(t - dt)) / (2 dt).
    dealii::Tensor<1, dim>
    velocity (const unsigned int i, const double time, const double dt) const;

    bool
    is_driven (const unsigned int i) const;

    /// Whether any particle is driven.
    bool
    any () const
    {
      return !motions.empty ();
    }

    /// As ExternalLoads::follow: a removed particle's motion goes with it.
    void
    follow (const Particles<dim> &p);

  private:
    struct Motion
    {
      /// The global id (the prm index), and the current index.
      std::uint64_t                       id;
      unsigned int                        particle;
      bool                                displacement;
      dealii::Point<dim>                  reference;
      std::unique_ptr<core::TimeFunction> function;
    };

    std::vector<Motion> motions;
    std::vector<int>    motion_of_particle;
  };

  /// One step of the central-difference scheme (StepMotion) for every
  /// particle, the driven ones at their prescribed velocities.
  template <int dim>
  StepMotion
  central_difference_step (Particles<dim>               &p,
                           const PrescribedMotions<dim> &prescribed,
                           const double                  time,
                           const double                  dt,
                           const bool                    first_step);
} // namespace demfe::dem

#endif
