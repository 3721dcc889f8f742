#include <deal.II/base/parallel.h>
#include <deal.II/base/utilities.h>

#include <demfe/dem/external_loads.h>
#include <demfe/dem/particle_blocks.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace demfe::dem
{
  namespace
  {
    std::string
    particle_key (const unsigned int i, const std::string &key)
    {
      return "Particles/Particle " + std::to_string (i) + "/" + key;
    }

    /// Point @p entries (made for global ids) at the current indices of
    /// the particles @p p, dropping those whose particle is gone, and
    /// rebuild @p of_particle for them.
    template <typename Entry, int dim>
    void
    follow_ids (std::vector<Entry>   &entries,
                std::vector<int>     &of_particle,
                const Particles<dim> &p)
    {
      std::size_t kept = 0;
      for (std::size_t k = 0; k < entries.size (); ++k)
      {
        const std::optional<unsigned int> index = p.index_of (entries[k].id);
        if (!index)
          continue;
        entries[k].particle = *index;
        if (kept != k)
          entries[kept] = std::move (entries[k]);
        ++kept;
      }
      entries.erase (entries.begin () + kept, entries.end ());
      of_particle.assign (p.size (), -1);
      for (std::size_t k = 0; k < entries.size (); ++k)
        of_particle[entries[k].particle] = k;
    }

    /// sign(v) with sign(0) = 0: a particle at rest feels no local damping.
    double
    sign (const double v)
    {
      return (v > 0.) - (v < 0.);
    }
  } // namespace

  template <int dim>
  ExternalLoads<dim>::ExternalLoads (const SceneParameters<dim> &scene)
      : load_of_particle (scene.particles.size (), -1)
      , full_gravity (scene.gravity)
      , gravity (scene.gravity)
      , damping (scene.background_damping)
      , damping_coefficient (scene.background_damping_coefficient)
  {
    // Literal zeros (the default of every particle of a file) need no
    // parser: building one per particle was most of the setup of a bed.
    const auto literal_zero =
      [] (const std::string &expression, const unsigned int n_components)
    {
      const std::vector<std::string> c =
        dealii::Utilities::split_string_list (expression, ';');
      return c.size () == n_components &&
             std::all_of (c.begin (),
                          c.end (),
                          [] (const std::string &x) { return x == "0"; });
    };
    for (unsigned int i = 0; i < scene.particles.size (); ++i)
    {
      if (literal_zero (scene.particles[i].force, dim) &&
          literal_zero (scene.particles[i].moment, rotation_dim<dim>))
        continue;
      auto force = std::make_unique<core::TimeFunction> (
        particle_key (i, "Force"), scene.particles[i].force, dim);
      auto moment =
        std::make_unique<core::TimeFunction> (particle_key (i, "Moment"),
                                              scene.particles[i].moment,
                                              rotation_dim<dim>);
      if (force->is_zero () && moment->is_zero ())
        continue;
      load_of_particle[i] = loads.size ();
      loads.push_back ({i,
                        i,
                        force->is_zero () ? nullptr : std::move (force),
                        moment->is_zero () ? nullptr : std::move (moment)});
    }
  }

  template <int dim>
  void
  ExternalLoads<dim>::apply (const double time, Particles<dim> &p) const
  {
    // One pass on the threads.
    const bool weighed = gravity.norm_square () > 0.;
    dealii::parallel::apply_to_subranges (
      0u,
      p.size (),
      [&] (const unsigned int begin, const unsigned int end)
      {
        for (unsigned int i = begin; i < end; ++i)
          start_resultants (p, i, gravity, weighed);
      },
      4096);
    for (const Load &l : loads)
    {
      if (l.force)
        for (unsigned int d = 0; d < dim; ++d)
          p.force[l.particle][d] += load_factor * l.force->value (time, d);
      if (l.moment)
        for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
          p.torque[l.particle][d] += load_factor * l.moment->value (time, d);
    }
  }

  template <int dim>
  dealii::Tensor<1, dim>
  ExternalLoads<dim>::force (const unsigned int    i,
                             const double          time,
                             const Particles<dim> &p) const
  {
    dealii::Tensor<1, dim> f = p.mass[i] * gravity;
    // Particles inserted during the run carry no load.
    if (i < load_of_particle.size () && load_of_particle[i] >= 0 &&
        loads[load_of_particle[i]].force)
      for (unsigned int d = 0; d < dim; ++d)
        f[d] += load_factor * loads[load_of_particle[i]].force->value (time, d);
    return f;
  }

  template <int dim>
  void
  ExternalLoads<dim>::follow (const Particles<dim> &p)
  {
    follow_ids (loads, load_of_particle, p);
  }

  template <int dim>
  void
  ExternalLoads<dim>::set_load_factor (const double factor)
  {
    load_factor = factor;
    gravity     = factor * full_gravity;
  }

  template <int dim>
  void
  ExternalLoads<dim>::apply_background_damping (Particles<dim> &p) const
  {
    if (damping == BackgroundDamping::none || damping_coefficient == 0.)
      return;
    const double c = damping_coefficient;
    for (unsigned int i = 0; i < p.size (); ++i)
      if (damping == BackgroundDamping::viscous)
      {
        p.force[i] -= c * p.mass[i] * p.velocity[i];
        if (p.inverse_inertia[i] > 0.)
          p.torque[i] -= c / p.inverse_inertia[i] * p.angular_velocity[i];
      }
      else
      {
        // Local non-viscous damping: each component of the resultant is
        // reduced by the fraction c against the motion.
        for (unsigned int d = 0; d < dim; ++d)
          p.force[i][d] -=
            c * std::abs (p.force[i][d]) * sign (p.velocity[i][d]);
        for (unsigned int d = 0; d < rotation_dim<dim>; ++d)
          p.torque[i][d] -=
            c * std::abs (p.torque[i][d]) * sign (p.angular_velocity[i][d]);
      }
  }

  template <int dim>
  PrescribedMotions<dim>::PrescribedMotions (const SceneParameters<dim> &scene)
      : motion_of_particle (scene.particles.size (), -1)
  {
    for (unsigned int i = 0; i < scene.particles.size (); ++i)
    {
      const ParticleInput<dim> &in = scene.particles[i];
      if (in.motion == PrescribedMotion::free)
        continue;
      motion_of_particle[i] = motions.size ();
      motions.push_back (
        {i,
         i,
         in.motion == PrescribedMotion::displacement,
         in.position,
         std::make_unique<core::TimeFunction> (
           particle_key (i, "Prescribed motion"), in.prescribed, dim)});
    }
  }

  template <int dim>
  void
  PrescribedMotions<dim>::initialize (Particles<dim> &p) const
  {
    for (const Motion &m : motions)
    {
      dealii::Tensor<1, dim> v;
      for (unsigned int d = 0; d < dim; ++d)
        v[d] = m.function->value (0., d);
      if (m.displacement)
        p.position[m.particle] = m.reference + v;
      else
        p.velocity[m.particle] = v;
    }
  }

  template <int dim>
  void
  PrescribedMotions<dim>::set_velocities (const double    time,
                                          const double    dt,
                                          Particles<dim> &p) const
  {
    for (const Motion &m : motions)
      for (unsigned int d = 0; d < dim; ++d)
        p.velocity[m.particle][d] =
          m.displacement
            ? (m.function->value (time + dt, d) - m.function->value (time, d)) /
                dt
            : m.function->value (time + 0.5 * dt, d);
  }

  template <int dim>
  dealii::Tensor<1, dim>
  PrescribedMotions<dim>::velocity (const unsigned int i,
                                    const double       time,
                                    const double       dt) const
  {
    Assert (is_driven (i), dealii::ExcInternalError ());
    const Motion          &m = motions[motion_of_particle[i]];
    dealii::Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      v[d] = m.displacement ? (m.function->value (time + dt, d) -
                               m.function->value (time - dt, d)) /
                                (2. * dt)
                            : m.function->value (time, d);
    return v;
  }

  template <int dim>
  void
  PrescribedMotions<dim>::follow (const Particles<dim> &p)
  {
    follow_ids (motions, motion_of_particle, p);
  }

  template <int dim>
  bool
  PrescribedMotions<dim>::is_driven (const unsigned int i) const
  {
    // Particles inserted during the run are free.
    return i < motion_of_particle.size () && motion_of_particle[i] >= 0;
  }

  template <int dim>
  StepMotion
  central_difference_step (Particles<dim>               &p,
                           const PrescribedMotions<dim> &prescribed,
                           const double                  time,
                           const double                  dt,
                           const bool                    first_step)
  {
    const double kick = first_step ? 0.5 * dt : dt;
    // Blocks of particles, each on its own: threads do not change the
    // arithmetic, and the blocks' fastest speeds merge exactly. Small
    // enough that two threads share a 10k bed evenly.
    constexpr unsigned int block    = 1024;
    const unsigned int     n_blocks = n_particle_blocks (p.size (), block);
    std::vector<double>    fastest (n_blocks, 0.); // squared speeds
    // The sum of |x|^2 + |v|^2 of a block: not finite when any term is not
    // (the squares are not negative, so no infinities cancel).
    std::vector<double> squares (n_blocks, 0.);
    const auto          each_particle = [&] (const auto &update)
    {
      for_each_particle_block (p.size (),
                               block,
                               [&] (const unsigned int b,
                                    const unsigned int begin,
                                    const unsigned int end)
                               {
                                 double v2 = 0., sum = 0.;
                                 for (unsigned int i = begin; i < end; ++i)
                                   update (i, v2, sum);
                                 fastest[b] = v2;
                                 squares[b] = sum;
                               });
    };
    const auto drift = [&] (const unsigned int i, double &v2, double &sum)
    { drift_particle (p, i, dt, v2, sum); };
    // Driven velocities replace the kicked ones before the drift; without
    // them both halves go in one pass over the particles.
    if (prescribed.any ())
    {
      each_particle ([&] (const unsigned int i, double &, double &)
                     { kick_particle (p, i, kick); });
      prescribed.set_velocities (time, dt, p);
      each_particle (drift);
    }
    else
      each_particle (
        [&] (const unsigned int i, double &v2, double &sum)
        {
          kick_particle (p, i, kick);
          drift_particle (p, i, dt, v2, sum);
        });
    double sum = 0.;
    for (const double s : squares)
      sum += s;
    return {fastest.empty () ? 0.
                             : std::sqrt (*std::max_element (fastest.begin (),
                                                             fastest.end ())),
            std::isfinite (sum)};
  }

  template class ExternalLoads<2>;
  template class ExternalLoads<3>;
  template class PrescribedMotions<2>;
  template class PrescribedMotions<3>;
  template StepMotion
  central_difference_step<2> (
    Particles<2> &, const PrescribedMotions<2> &, double, double, bool);
  template StepMotion
  central_difference_step<3> (
    Particles<3> &, const PrescribedMotions<3> &, double, double, bool);
} // namespace demfe::dem
