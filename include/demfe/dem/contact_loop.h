#ifndef demfe_dem_contact_loop_h
#define demfe_dem_contact_loop_h

#include <deal.II/base/parallel.h>

#include <demfe/core/time_function.h>
#include <demfe/dem/central_difference.h>
#include <demfe/dem/contact_kinematics.h>
#include <demfe/dem/contact_law.h>
#include <demfe/dem/contact_model.h>
#include <demfe/dem/critical_time_step.h>
#include <demfe/dem/laws/brittle_bond.h>
#include <demfe/dem/neighbour_list.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/surface_detection.h>
#include <demfe/dem/wall_reach.h>
#include <demfe/dem/walls.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <set>
#include <tuple>
#include <type_traits>
#include <vector>

// A hot loop is one function with everything it calls inlined, except
// the cold paths, which stay calls so that they do not crowd its registers.
#if defined(__GNUC__)
#define DEMFE_FLATTEN __attribute__ ((flatten))
#define DEMFE_HOT_LOOP __attribute__ ((flatten, noinline))
#define DEMFE_COLD __attribute__ ((noinline, cold))
#define DEMFE_NOINLINE __attribute__ ((noinline))
#else
#define DEMFE_FLATTEN
#define DEMFE_HOT_LOOP
#define DEMFE_COLD
#define DEMFE_NOINLINE
#endif

namespace demfe::dem
{
  /**
   * @brief Contact detection and the contact loop for one composed law.
   *
   * Contacts are kept sorted by (i, j) with their history; each step builds
   * the new list in the same order and carries a contact's history over by a
   * merge with the old list, so no map is needed. Each pair is visited once
   * and Newton's third law applied (eq. 7 for the moments).
   *
   * Candidate pairs come from a Verlet list built by linked cells
   * (NeighbourList), row by row in (i, j) order; pairs with an intact bond
   * are added to it, so a bond acting beyond contact is still visited.
   * With periodic boundaries j acts from its minimum image x_i +
   * min_image(x_j - x_i); the history stays keyed by (i, j).
   *
   * With more than one thread (set_threads) the pairs and walls of a purely
   * mechanical step (no bonds, heat, temperature-dependent laws, probes or
   * recorded contacts) are evaluated in parallel over chunks of rows. A
   * chunk adds a contact's force at once to a particle whose first
   * contributing row (NeighbourList::first_row) is its own, in the serial
   * loop's order; what it owes a particle first reached by a lower chunk
   * it keeps, and a second parallel pass adds it after the lower chunks'
   * sums, in chunk order, before the walls. Each particle's forces are thus
   * summed in the order of the serial loop, so the result is bitwise the
   * same for any number of threads. The contacts a chunk finds stay in its
   * lists for the next threaded step while its rows stay the same; anything
   * else that reads them joins them first (join_chunk_contacts()).
   *
   * Analytic walls (planes and cylinders) are evaluated at their closest
   * point (closest_point, wall_kinematics) with the wall's velocity there;
   * a particle tests only the walls in its reach at the last neighbour
   * build (WallReach).
   * Surface contacts (SurfaceContactDetector) are evaluated like them at
   * the closest point of the facet, moving with the interpolated
   * vertex velocity. A surface contact's history is carried over from the
   * contact of the same particle and surface in the previous step whose
   * normal is closest to the new one (within 30 degrees), so that rolling
   * across an edge keeps the tangential spring. With threads they are
   * evaluated in chunks of whole particles, bitwise as on one thread.
   */
  template <int dim, typename Law>
  class ContactLoop final : public ContactModel<dim>
  {
  public:
    using History    = typename Law::History;
    using Parameters = typename Law::Parameters;

    using Probe = ContactProbe<dim>;

    ContactLoop (const std::vector<Material> &materials,
                 const ContactLawInput       &input)
        : materials (materials)
        , input (input)
        , n_materials (materials.size ())
        , bond_gap (input.bond_gap)
    {
      for (const Material &a : materials)
        for (const Material &b : materials)
        {
          table.push_back (Law::make_parameters (a, b, input));
          if (input.bonds)
            bond_table.push_back (laws::BrittleBond::make (a, b, input));
        }
      if constexpr (Law::batched)
      {
        static_assert (slot_bytes % sizeof (double) == 0,
                       "a batched law's slot parameters are whole words");
        table_words.resize (n_words * table.size ());
        for (std::size_t k = 0; k < table.size (); ++k)
          std::memcpy (&table_words[n_words * k], &table[k], slot_bytes);
      }
    }

    const Parameters &
    parameters (const unsigned int material_i,
                const unsigned int material_j) const
    {
      return table[material_i * n_materials + material_j];
    }

    /// Particle @p i's material, not loaded when there is one: the batched
    /// pair pass does not read it then, so in a bed beyond the caches a
    /// wall contact waited for it from memory (doc/benchmarks_log.md).
    unsigned int
    material_of (const Particles<dim> &p, const unsigned int i) const
    {
      return n_materials == 1 ? 0u : p.material[i];
    }

    /// Returns the index to pass to probe().
    unsigned int
    add_probe (const unsigned int first,
               const unsigned int second,
               const bool         with_wall) override
    {
      probes.push_back ({first, second, with_wall, false, {}});
      (with_wall ? wall_probe_order : pair_probe_order)
        .push_back (probes.size () - 1);
      sort_probes ();
      return probes.size () - 1;
    }

    void
    move_probe (const unsigned int index,
                const unsigned int first,
                const unsigned int second) override
    {
      const unsigned int gone = dealii::numbers::invalid_unsigned_int;
      probes[index].first     = first;
      probes[index].second    = first == gone ? gone : second;
      sort_probes ();
    }

    const Probe &
    probe (const unsigned int index) const override
    {
      return probes[index];
    }

    /// Find the contacts of the current positions, evaluate the law and add
    /// contact forces and moments to p.force and p.torque. The loops are
    /// flattened: at -O2 GCC leaves the kinematics and slot helpers as calls,
    /// a third of the time of a packed bed (perf); inlining does not change
    /// the arithmetic.
    void
    compute (Particles<dim>               &p,
             const std::vector<Wall<dim>> &walls,
             const double                  dt) override
    {
      start_step ();
      const bool rebuilt = update_neighbours (p);
      wall_reach.update (
        p, walls, neighbours.skin (), rebuilt, periodic, !wall_bonds.empty ());
      wall_force.assign (walls.size (), dealii::Tensor<1, dim> ());
      // Threads take the pairs and the walls of a purely mechanical step.
      const bool threaded = n_threads > 1 && bonds.empty () &&
                            wall_bonds.empty () && !tracking_heat &&
                            !recording && probes.empty () &&
                            temperature == nullptr;
      if (threaded)
      {
        compute_threaded (p, walls, dt);
        ++threaded_steps;
      }
      else
      {
        join_chunk_contacts ();
        if (bonds.empty () && wall_bonds.empty () && !observing () &&
            temperature == nullptr && !periodic_any)
        {
          if constexpr (Law::batched)
            compute_batched_pairs (p, walls, dt);
          else
          {
            compute_pairs<true> (p, dt);
            compute_walls<true> (p, walls, dt);
          }
        }
        else
        {
          compute_pairs<false> (p, dt);
          compute_walls<false> (p, walls, dt);
        }
      }
      finish_step (p, dt);
    }

    bool
    fuses_next_step (const Particles<dim> &p) override
    {
      // A step after one that moved nearly as far as the list now allows
      // would most likely be given up half done: not started.
      if (Law::batched && bonds.empty () && wall_bonds.empty () &&
          !observing () && temperature == nullptr && !periodic_any &&
          neighbours.spared_motion (p.size ()) > 1.1 * last_motion)
        return true;
      ++fused_steps.separate;
      return false;
    }

    FusedStep
    integrate_and_compute (Particles<dim>               &p,
                           const std::vector<Wall<dim>> &walls,
                           const double                  dt,
                           const dealii::Tensor<1, dim> &gravity) override
    {
      Drift drift;
      drift.dt      = dt;
      drift.gravity = gravity;
      drift.weighed = gravity.norm_square () > 0.;
      // 0.999: room for the rounding of dt |u'| against the bound.
      const double spared = neighbours.spared_motion (p.size ());
      AssertThrow (Law::batched && spared > 1.1 * last_motion,
                   dealii::ExcMessage ("internal: integrate_and_compute() "
                                       "for a step that fuses_next_step() "
                                       "refused"));
      drift.allowed_v2 = std::pow (0.999 * spared / dt, 2);
      start_step ();
      wall_reach.update (p, walls, neighbours.skin (), false, periodic, false);
      wall_force.assign (walls.size (), dealii::Tensor<1, dim> ());
      const std::size_t filters_before = neighbours.n_filters ();
      bool              done           = false;
      if constexpr (Law::batched)
      {
        if (n_threads > 1)
          done = compute_threaded (p, walls, dt, &drift);
        else
        {
          join_chunk_contacts ();
          done = compute_batched_pairs (p, walls, dt, &drift);
        }
      }
      const StepMotion motion = drift.motion ();
      if (!done)
      {
        ++fused_steps.given_up;
        return {motion, false};
      }
      bound_motion (dt * motion.fastest_speed);
      const bool rebuilt = update_neighbours (p);
      AssertThrow (!rebuilt && neighbours.n_filters () == filters_before,
                   dealii::ExcMessage ("internal: a fused step's motion "
                                       "left the neighbour list's reach"));
      if (n_threads > 1)
        ++threaded_steps;
      ++fused_steps.fused;
      finish_step (p, dt);
      return {motion, true};
    }

    void
    set_surfaces (const std::vector<SurfaceMesh<dim>> *s) override
    {
      surfaces = s;
    }

    const std::vector<SurfaceContact<dim>> &
    surface_contacts () const override
    {
      return surface_out;
    }

    void
    record_contacts (const bool on) override
    {
      recording = on;
    }

    const std::vector<ContactRecord<dim>> &
    contact_records () const override
    {
      return records;
    }

    void
    record (const ContactKinematics<dim> &k,
            const unsigned int            kind,
            const bool                    bonded,
            const unsigned int            i,
            const unsigned int            j,
            const dealii::Point<dim>     &end,
            const ContactForce<dim>      &f)
    {
      records.push_back ({kind,
                          bonded,
                          i,
                          j,
                          end,
                          k.normal,
                          -f.normal (),
                          f.tangential,
                          k.overlap});
    }

    void
    create_bonds (const Particles<dim>         &p,
                  const std::vector<Wall<dim>> &walls) override
    {
      AssertThrow (!bond_table.empty (),
                   dealii::ExcMessage ("internal: bonds were not enabled"));
      for (unsigned int i = 0; i < p.size (); ++i)
        for (unsigned int j = i + 1; j < p.size (); ++j)
          if ((image_of (p.position[i], p.position[j]) - p.position[i])
                  .norm () -
                p.radius[i] - p.radius[j] <=
              bond_gap)
            bonds.push_back ({i, j, true, dealii::Tensor<1, dim> ()});
      for (unsigned int i = 0; i < p.size (); ++i)
        for (unsigned int w = 0; w < walls.size (); ++w)
        {
          const double distance =
            closest_point (walls[w], p.position[i]).distance;
          if (distance > 0. && distance - p.radius[i] <= bond_gap)
            wall_bonds.push_back ({i, w, true, dealii::Tensor<1, dim> ()});
        }
    }

    void
    set_neighbour_skin (const double skin, const double inner_fraction) override
    {
      neighbours = NeighbourList<dim> (skin, inner_fraction);
      neighbours.set_periodic (periodic);
      neighbours.keep_first_rows (n_threads > 1);
    }

    void
    renumber (const std::vector<unsigned int> &new_index) override
    {
      const unsigned int gone = dealii::numbers::invalid_unsigned_int;
      // A probe of a removed particle is gone: (gone, gone) sorts last and
      // matches no contact.
      for (Probe &pr : probes)
        if (pr.first != gone)
        {
          const unsigned int first = new_index[pr.first];
          const unsigned int second =
            pr.with_wall ? pr.second : new_index[pr.second];
          const bool lost = first == gone || second == gone;
          pr.first        = lost ? gone : first;
          pr.second       = lost ? gone : second;
        }
      sort_probes ();
      // Renumbering keeps the order of the survivors, so the lists stay
      // sorted by (i, j) as the history merge needs.
      join_chunk_contacts ();
      const auto follow = [&] (auto &list, auto &&i_of, auto &&j_of)
      {
        std::size_t k = 0;
        for (std::size_t c = 0; c < list.size (); ++c)
        {
          unsigned int &i = i_of (list[c]);
          if (new_index[i] == gone ||
              (j_of (list[c]) != nullptr && new_index[*j_of (list[c])] == gone))
            continue;
          i = new_index[i];
          if (unsigned int *j = j_of (list[c]))
            *j = new_index[*j];
          list[k++] = list[c];
        }
        list.resize (k);
      };
      const auto pair_j = [] (auto &c) { return &c.j; };
      const auto no_j   = [] (auto &) -> unsigned int   *{ return nullptr; };
      follow (
        pairs, [] (Contact &c) -> unsigned int & { return c.i; }, pair_j);
      follow (
        wall_contacts, [] (Contact &c) -> unsigned int & { return c.i; }, no_j);
      follow (
        bonds,
        [] (laws::BrittleBond::State<dim> &b) -> unsigned int & { return b.i; },
        pair_j);
      follow (
        wall_bonds,
        [] (laws::BrittleBond::State<dim> &b) -> unsigned int & { return b.i; },
        no_j);
      follow (
        surface_states,
        [] (SurfaceState &c) -> unsigned int & { return c.i; },
        no_j);
      follow (
        surface_out,
        [] (SurfaceContact<dim> &c) -> unsigned int & { return c.particle; },
        no_j);
      // This step's records are made again by the next compute().
      heat.clear ();
      records.clear ();
      energy_records.clear ();
      contact_energy.clear ();
      neighbours.invalidate ();
    }

    void
    set_periodic (const PeriodicBoundaries<dim> &b) override
    {
      periodic     = b;
      periodic_any = b.any ();
      neighbours.set_periodic (b);
    }

    void
    set_threads (const unsigned int n) override
    {
      n_threads = std::max (1u, n);
      neighbours.keep_first_rows (n_threads > 1);
    }

    FusedStepCounts
    fused_step_counts () const override
    {
      return fused_steps;
    }

    std::size_t
    n_threaded_steps () const override
    {
      return threaded_steps;
    }

    std::size_t
    n_threaded_surface_steps () const override
    {
      return threaded_surface_steps;
    }

    void
    bound_motion (const double distance) override
    {
      neighbours.bound_motion (distance);
      last_motion = distance;
    }

    std::size_t
    n_neighbour_builds () const override
    {
      return neighbours.n_builds ();
    }

    std::size_t
    n_spared_neighbour_checks () const override
    {
      return neighbours.n_spared_checks ();
    }

    std::size_t
    n_neighbour_filters () const override
    {
      return neighbours.n_filters ();
    }

    std::size_t
    n_bonds () const override
    {
      return bonds.size () + wall_bonds.size ();
    }

    std::size_t
    n_broken_bonds () const override
    {
      return n_broken;
    }

    std::size_t
    n_pair_contacts () const override
    {
      return contacts_in_chunks ? in_chunks (&Chunk::previous_pairs)
                                : pairs.size ();
    }

    std::size_t
    n_wall_contacts () const override
    {
      return contacts_in_chunks ? in_chunks (&Chunk::previous_walls)
                                : wall_contacts.size ();
    }

    /// Largest overlap of this step relative to the smaller radius, and where.
    double
    max_relative_overlap () const override
    {
      return largest_relative_overlap;
    }

    std::tuple<unsigned int, unsigned int, Partner>
    most_overlapping_contact () const override
    {
      return worst_contact;
    }

    StiffestContact
    stiffest_contact (const Particles<dim>         &p,
                      const std::vector<Wall<dim>> &walls) const override
    {
      if (largest_squared_frequency == 0.)
        return {};
      StiffestContact   c = stiffest;
      const ContactSide i{p.radius[c.i],
                          p.inverse_mass[c.i],
                          1. / (inertia_factor<dim> * p.mass[c.i])};
      const bool        rigid = c.partner != Partner::particle;
      const ContactSide j =
        rigid ? ContactSide{std::numeric_limits<double>::infinity (), 0., 0.}
              : ContactSide{p.radius[c.j],
                            p.inverse_mass[c.j],
                            1. / (inertia_factor<dim> * p.mass[c.j])};
      const unsigned int material_j =
        c.partner == Partner::particle ? p.material[c.j]
        : c.partner == Partner::wall   ? walls[c.j].material
                                       : (*surfaces)[c.j].material;
      c.critical_time_step =
        Law::critical_time_step_at (i,
                                    j,
                                    parameters (p.material[c.i], material_j),
                                    {c.overlap, c.normal_stiffness});
      return c;
    }

    void
    track_energy (const bool per_contact) override
    {
      tracking_energy        = true;
      keeping_contact_energy = per_contact;
    }

    ContactPower
    contact_power (const std::vector<dealii::Tensor<1, dim>> &v,
                   const std::vector<AngularVector<dim>> &omega) const override
    {
      AssertThrow (tracking_energy,
                   dealii::ExcMessage ("internal: energy is not tracked"));
      ContactPower power;
      for (const EnergyRecord &r : energy_records)
      {
        // v_r at the contact point (eq. 25).
        dealii::Tensor<1, dim> v_r =
          r.wall_velocity -
          (v[r.i] + rotational_velocity (omega[r.i], r.arm_i));
        AngularVector<dim> omega_r = omega[r.i];
        if (!r.wall)
        {
          v_r += v[r.j] + rotational_velocity (omega[r.j], r.arm_j);
          omega_r -= omega[r.j];
        }
        const double v_n = v_r * r.normal;
        if (r.bond)
          power.bond += r.force.normal () * v_n + r.force.tangential * v_r;
        else
        {
          power.normal_elastic += r.force.normal_elastic * v_n;
          power.normal_damping += r.force.normal_damping * v_n;
          power.tangential += r.force.tangential * v_r;
          power.rolling -= r.force.moment * omega_r;
        }
        if (r.wall)
          power.surfaces += r.force.on_i (r.normal) * r.wall_velocity;
      }
      return power;
    }

    void
    make_temperature_dependent (const std::vector<double> &theta,
                                const std::string &youngs_modulus_factor,
                                const std::string &friction_factor) override
    {
      temperature    = &theta;
      modulus_factor = std::make_unique<core::TimeFunction> (
        "Thermal/Young modulus factor", youngs_modulus_factor, 1, "T");
      mu_factor = std::make_unique<core::TimeFunction> (
        "Thermal/Friction factor", friction_factor, 1, "T");
    }

    void
    track_heat () override
    {
      tracking_heat = true;
    }

    const std::vector<HeatRecord> &
    heat_records () const override
    {
      return heat;
    }

    const StoredEnergy &
    stored_energy () const override
    {
      return stored;
    }

    StoredEnergy
    stored_energy_leaving (const std::vector<bool> &removed) const override
    {
      AssertThrow (keeping_contact_energy,
                   dealii::ExcMessage (
                     "internal: the contacts' stored energy is not kept"));
      StoredEnergy leaving;
      for (const ContactEnergy &c : contact_energy)
        if (removed[c.i] || (!c.wall && removed[c.j]))
          leaving += c.energy;
      return leaving;
    }

    double
    slip_dissipation () const override
    {
      return slip_work_step;
    }

    /// Force the particles exert on wall @p w in this step.
    const dealii::Tensor<1, dim> &
    force_on_wall (const unsigned int w) const override
    {
      return wall_force[w];
    }

    double
    critical_time_step (const Particles<dim>         &p,
                        const std::vector<Wall<dim>> &walls,
                        const double impact_velocity) const override
    {
      std::set<unsigned int> wall_materials;
      for (const Wall<dim> &w : walls)
        wall_materials.insert (w.material);
      if (surfaces != nullptr)
        for (const SurfaceMesh<dim> &s : *surfaces)
          wall_materials.insert (s.material);
      return estimate_critical_time_step<dim, Law> (
        p,
        wall_materials,
        [this] (const unsigned int a, const unsigned int b)
        { return parameters (a, b); },
        impact_velocity,
        [this] (const unsigned int a,
                const unsigned int b) -> const laws::BrittleBond::Parameters * {
          return bond_table.empty () ? nullptr
                                     : &bond_table[a * n_materials + b];
        });
    }

    ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const unsigned int material_i,
             const unsigned int material_j,
             const double       impact_velocity) const override
    {
      return Law::NormalSlot::extreme (
        i, j, parameters (material_i, material_j).normal, impact_velocity);
    }

    double
    damping_ratio (const unsigned int material_i,
                   const unsigned int material_j) const override
    {
      return Law::DampingSlot::damping_ratio (
        parameters (material_i, material_j).damping);
    }

  private:
    /// Where j acts on i: its minimum image.
    dealii::Point<dim>
    image_of (const dealii::Point<dim> &x_i,
              const dealii::Point<dim> &x_j) const
    {
      return x_i + periodic.minimum_image (x_j - x_i);
    }

    /// Empty what a step's contacts fill.
    void
    start_step ()
    {
      for (Probe &pr : probes)
        pr.in_contact = false;
      largest_relative_overlap  = 0.;
      worst_contact             = {0, 0, Partner::particle};
      largest_squared_frequency = 0.;
      if (tracking_heat)
        heat.clear ();
      records.clear ();
      if (tracking_energy)
      {
        energy_records.clear ();
        contact_energy.clear ();
        stored         = StoredEnergy ();
        slip_work_step = 0.;
      }
    }

    /// The surface contacts, after the pairs and walls.
    void
    finish_step (Particles<dim> &p, const double dt)
    {
      if (surfaces != nullptr && !surfaces->empty ())
        compute_surfaces (p, dt);
      else if (!surface_states.empty ())
      {
        surface_out.clear ();
        surface_states.clear ();
      }
    }

    /// Rebuild the list if needed, with the intact bonds as extra pairs.
    /// Returns true when the list was rebuilt.
    bool
    update_neighbours (const Particles<dim> &p)
    {
      bonded_pairs.clear ();
      for (const laws::BrittleBond::State<dim> &b : bonds)
        if (b.intact)
          bonded_pairs.emplace_back (b.i, b.j);
      return neighbours.update (p, bonded_pairs);
    }

    struct Contact
    {
      unsigned int i;
      unsigned int j;
      History      history;

      /// The members for a checkpoint: a law without history has an empty
      /// History, one undefined byte.
      template <typename Archive, typename Record>
      static void
      checkpoint_fields (Archive &a, Record &c)
      {
        a.fields (c.i, c.j);
        if constexpr (!std::is_empty_v<History>)
          a.fields (c.history);
      }
    };

    /// Candidates of one row that touch it, found before any is evaluated,
    /// with their centre distances and the inverses (eqs. 18 and 21).
    struct TouchingBlock
    {
      static constexpr unsigned int  size = 64;
      std::array<unsigned int, size> j;
      std::array<double, size>       distance;
      std::array<double, size>       inverse_distance;
      unsigned int                   n;
    };

    /// The forces and moments of particle i's own row (its contacts (i, j),
    /// j > i), summed before they are added to it: the serial and the
    /// threaded loop then form the same sums.
    struct RowSum
    {
      dealii::Tensor<1, dim> force;
      AngularVector<dim>     torque;
    };

    /// The law's parameters at the contact temperature @p theta, kept in
    /// @p storage. A call, not inlined, so that the plain loop does not carry
    /// it; not cold, since thermal scenes call it for every contact.
    DEMFE_NOINLINE const Parameters &
    at_temperature (const unsigned int material_i,
                    const unsigned int material_j,
                    const double       theta,
                    Parameters        &storage) const
    {
      Material a = materials[material_i], b = materials[material_j];
      // A factor of 0 gave NaN, a negative one attraction.
      const double f =
        modulus_factor->value_in (theta, 0, core::Range::positive ());
      a.youngs_modulus *= f;
      b.youngs_modulus *= f;
      ContactLawInput in = input;
      in.friction *=
        mu_factor->value_in (theta, 0, core::Range::non_negative ());
      storage = Law::make_parameters (a, b, in);
      return storage;
    }

    /// What contact_power() needs of a contact evaluated this step.
    struct EnergyRecord
    {
      unsigned int           i;
      unsigned int           j;
      bool                   wall;
      bool                   bond;
      dealii::Tensor<1, dim> normal;
      dealii::Tensor<1, dim> arm_i;
      dealii::Tensor<1, dim> arm_j;
      ContactForce<dim>      force;
      /// Velocity of the wall at the contact point (zero on planes).
      dealii::Tensor<1, dim> wall_velocity;
    };

    /// The elastic energy a contact of (i, j) stores, in the total and,
    /// when kept, per contact.
    void
    add_stored (const unsigned int  i,
                const unsigned int  j,
                const bool          wall,
                const StoredEnergy &e)
    {
      stored += e;
      if (keeping_contact_energy)
        contact_energy.push_back ({i, j, wall, e});
    }

    /// The energy records of a chunk, in its order: the sums are then the
    /// serial loop's.
    void
    add_energy (const std::vector<EnergyRecord> &records,
                const std::vector<StoredEnergy> &energy)
    {
      for (std::size_t c = 0; c < records.size (); ++c)
      {
        energy_records.push_back (records[c]);
        slip_work_step += records[c].force.slip_dissipation;
        add_stored (records[c].i, records[c].j, records[c].wall, energy[c]);
      }
    }

    void
    record_energy (const ContactKinematics<dim> &k,
                   const unsigned int            i,
                   const unsigned int            j,
                   const bool                    wall,
                   const bool                    bond,
                   const ContactForce<dim>      &f,
                   const dealii::Tensor<1, dim> &wall_velocity = {})
    {
      energy_records.push_back (
        {i, j, wall, bond, k.normal, k.arm_i, k.arm_j, f, wall_velocity});
      slip_work_step += f.slip_dissipation;
    }

    /// The most overlapping and the stiffest contact of a set.
    struct Extremes
    {
      double                                          relative_overlap  = 0.;
      std::tuple<unsigned int, unsigned int, Partner> worst             = {};
      double                                          squared_frequency = 0.;
      StiffestContact                                 stiffest;

      /// Keeps the first of equal values, as a serial pass does.
      void
      note (const ContactKinematics<dim> &k,
            const unsigned int            i,
            const unsigned int            j,
            const Partner                 partner,
            const NormalElasticResult    &elastic)
      {
        note (i,
              j,
              partner,
              k.overlap,
              k.overlap / std::min (k.radius_i, k.radius_j),
              elastic.stiffness,
              elastic.stiffness / k.effective_mass);
      }

      void
      note (const unsigned int i,
            const unsigned int j,
            const Partner      partner,
            const double       overlap,
            const double       relative,
            const double       stiffness,
            const double       omega2)
      {
        if (relative > relative_overlap)
        {
          relative_overlap = relative;
          worst            = {i, j, partner};
        }
        if (omega2 > squared_frequency)
        {
          squared_frequency = omega2;
          stiffest          = {true, i, j, partner, overlap, stiffness, 0.};
        }
      }
    };

    void
    note_overlap (const ContactKinematics<dim> &k,
                  const unsigned int            i,
                  const unsigned int            j,
                  const Partner                 partner,
                  const NormalElasticResult    &elastic)
    {
      Extremes e{largest_relative_overlap,
                 worst_contact,
                 largest_squared_frequency,
                 stiffest};
      e.note (k, i, j, partner, elastic);
      take (e);
    }

    void
    take (const Extremes &e)
    {
      if (e.relative_overlap > largest_relative_overlap)
      {
        largest_relative_overlap = e.relative_overlap;
        worst_contact            = e.worst;
      }
      if (e.squared_frequency > largest_squared_frequency)
      {
        largest_squared_frequency = e.squared_frequency;
        stiffest                  = e.stiffest;
      }
    }

    /// The particle pairs of a serial step, contact by contact, in (i, j)
    /// order.
    ///
    /// A @p plain step, one with nothing but the law (no bonds, observers,
    /// temperature-dependent law or periodic images), is its own function
    /// without their branches and calls: with them compiled in but switched
    /// off a plain step ran about 15 % slower (doc/benchmarks_log.md, item 7).
    /// A plain step of a law that vectorizes is compute_batched_pairs().
    /// The calls are out of line and take their arguments by value, so that
    /// no address of the loop's locals escapes and GCC keeps the
    /// kinematics, history and force in registers.
    template <bool plain>
    DEMFE_HOT_LOOP void
    compute_pairs (Particles<dim> &p, const double dt)
    {
      const bool with_bonds  = !plain && !bonds.empty ();
      const bool observed    = !plain && observing ();
      const bool thermal_law = !plain && temperature != nullptr;
      const bool images      = !plain && periodic_any;
      next_pairs.clear ();
      std::size_t   old          = 0;
      std::size_t   bond_cursor  = 0;
      unsigned int  probe_cursor = 0;
      TouchingBlock touching;
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        RowSum row;
        for (std::size_t b = neighbours.row_begin (i);
             b < neighbours.row_end (i);
             b += TouchingBlock::size)
        {
          // With bonds every candidate goes on: a bond holds apart pairs.
          find_touching (p, i, b, images, with_bonds, touching);
          for (unsigned int t = 0; t < touching.n; ++t)
          {
            const unsigned int       j   = touching.j[t];
            const dealii::Point<dim> x_j = partner_position (p, i, j, images);
            // find_touching() passed only overlapping pairs unless bonds
            // made it pass them all.
            const bool overlapping = !with_bonds || overlap (p, i, j, x_j);
            laws::BrittleBond::State<dim> *bond =
              with_bonds ? intact_bond (bonds, bond_cursor, i, j) : nullptr;
            if (!overlapping && bond == nullptr)
              continue;
            const ContactKinematics<dim> k =
              pair_kinematics (p, i, x_j, touching, t);
            if (bond != nullptr)
            {
              const unsigned int m =
                p.material[i] * n_materials + p.material[j];
              const ContactForce<dim> f = bond_force (k, m, *bond, dt);
              if (bond->intact)
              {
                apply (p, k, j, f, row);
                if (observed)
                  probe_cursor = observe_bond (
                    k, false, i, j, x_j, f, m, *bond, {}, probe_cursor);
                continue;
              }
              ++n_broken; // the cohesionless law takes over from this step
              if (!overlapping)
                continue;
            }
            History           h = carried_history (pairs, old, i, j);
            const Parameters &law =
              thermal_law
                ? at_temperature (p.material[i],
                                  p.material[j],
                                  0.5 * ((*temperature)[i] + (*temperature)[j]),
                                  scaled)
                : parameters (material_of (p, i), material_of (p, j));
            NormalElasticResult     elastic;
            const ContactForce<dim> f = Law::evaluate (k, law, h, dt, &elastic);
            apply (p, k, j, f, row);
            if (observed)
              probe_cursor = observe (
                k, false, i, j, x_j, f, law, h, elastic, {}, probe_cursor);
            next_pairs.push_back ({i, j, h});
            note_overlap (k, i, j, Partner::particle, elastic);
          }
        }
        add (p, i, row);
      }
      pairs.swap (next_pairs);
    }

    /// What the contacts of a batch add (eq. 7): the force on i, the
    /// moments on i and on j (the latter with the opposite sign), and their
    /// shares of the step's extremes, one array per component, so that the
    /// vector loop stores whole vectors (as an array of structures it stored
    /// lane by lane: about 20 against 13 ns per contact in a standalone
    /// measurement, doc/engine.md).
    struct BatchForces
    {
      static constexpr int rd = rotation_dim<dim>;
      /// The first component of each quantity.
      static constexpr int force_on_i        = 0;
      static constexpr int moment_on_i       = dim;
      static constexpr int moment_on_j       = dim + rd;
      static constexpr int overlap           = dim + 2 * rd;
      static constexpr int relative_overlap  = overlap + 1;
      static constexpr int stiffness         = overlap + 2;
      static constexpr int squared_frequency = overlap + 3;
      static constexpr int n_components      = overlap + 4;

      /// Component c of contact s is at c * stride + s.
      std::vector<double> values;
      int                 stride = 0;

      void
      fit (const std::size_t n)
      {
        if (static_cast<std::size_t> (stride) < n)
        {
          stride = static_cast<int> (n);
          values.resize (n_components * n);
        }
      }
    };

    /// Contacts evaluated together by evaluate_batch(): enough for its
    /// vector loop, few enough that the batch stays in the L1 cache.
    static constexpr std::size_t batch_size = 128;

    /// How many candidates (or last contacts) ahead stage_rows() fetches.
    static constexpr std::size_t prefetch_distance = 16;

    /// The touching candidates of a batch's rows before their histories are
    /// merged: rows, partners and squared centre distances (eq. 18).
    struct Staging
    {
      std::vector<unsigned int> i;
      std::vector<unsigned int> j;
      std::vector<double>       squared_distance;

      void
      fit (const std::size_t n)
      {
        if (j.size () < n)
        {
          i.resize (n);
          j.resize (n);
          squared_distance.resize (n);
        }
      }
    };

    /// The motion of a fused step (integrate_and_compute()) that a chunk's
    /// rows run ahead of: the particles before front have moved.
    struct Drift
    {
      double                 dt = 0.;
      dealii::Tensor<1, dim> gravity;
      bool                   weighed = false;
      /// The largest squared speed for which the neighbour list holds.
      double       allowed_v2 = 0.;
      unsigned int front      = 0;
      /// The largest squared speed and the sum of |x|^2 + |v|^2 of the
      /// particles moved (drift_particle()).
      double v2       = 0.;
      double sum      = 0.;
      bool   too_fast = false;

      StepMotion
      motion () const
      {
        return {std::sqrt (v2), std::isfinite (sum)};
      }
    };

    /// How many particles a fused step moves at least at once: in longer
    /// loops than a row's few, and a call less per row.
    static constexpr unsigned int move_block = 64;

    /// How many particles ahead move_until() fetches their state.
    static constexpr unsigned int move_ahead = 32;

    /// Kick, drift and start the resultants (what central_difference_step()
    /// and ExternalLoads::apply() do) of the particles from drift.front to
    /// @p end, except those that a row below @p first reads (moved before
    /// the chunk's pass: move_shared()). The sums are locals: as members of
    /// the drift they went to memory for every particle.
    DEMFE_NOINLINE void
    move_until (Particles<dim>    &p,
                Drift             &drift,
                const unsigned int end,
                const unsigned int first = 0) const
    {
      const double                 dt      = drift.dt;
      const dealii::Tensor<1, dim> gravity = drift.gravity;
      const bool                   weighed = drift.weighed;
      double                       v2 = drift.v2, sum = drift.sum;
      const auto                   move = [&] (const unsigned int k)
      {
        // In a bed beyond the caches the state comes from memory: fetch a
        // later particle's (doc/benchmarks_log.md).
        if (k + move_ahead < p.size ())
        {
          const unsigned int a = k + move_ahead;
          __builtin_prefetch (&p.velocity[a], 1);
          __builtin_prefetch (&p.angular_velocity[a], 1);
          __builtin_prefetch (&p.position[a], 1);
          __builtin_prefetch (&p.force[a], 1);
          __builtin_prefetch (&p.torque[a], 1);
          __builtin_prefetch (&p.inverse_mass[a]);
          __builtin_prefetch (&p.inverse_inertia[a]);
          __builtin_prefetch (&p.mass[a]);
        }
        kick_particle (p, k, dt);
        drift_particle (p, k, dt, v2, sum);
        start_resultants (p, k, gravity, weighed);
      };
      if (first == 0)
        for (unsigned int k = drift.front; k < end; ++k)
          move (k);
      else
        for (unsigned int k = drift.front; k < end; ++k)
          if (neighbours.first_row (k) >= first)
            move (k);
      drift.front    = std::max (drift.front, end);
      drift.v2       = v2;
      drift.sum      = sum;
      drift.too_fast = drift.too_fast || v2 > drift.allowed_v2;
    }

    /// Move the particles of rows @p first to @p end that a row below
    /// @p first reads: two chunks read them.
    void
    move_shared (Particles<dim>    &p,
                 Drift             &drift,
                 const unsigned int first,
                 const unsigned int end) const
    {
      // They come in runs (the first slabs of the rows).
      const unsigned int front = drift.front;
      for (unsigned int k = first; k < end;)
        if (neighbours.first_row (k) < first)
        {
          unsigned int run_end = k + 1;
          while (run_end < end && neighbours.first_row (run_end) < first)
            ++run_end;
          drift.front = k;
          move_until (p, drift, run_end);
          k = run_end;
        }
        else
          ++k;
      drift.front = front;
    }

    /// Append the touching pairs of rows @p first on to @p contacts, with the
    /// history they carry from @p last (@p old walks it), until a batch is
    /// full or @p end is reached; their
    /// squared centre distances go to @p staging. Returns the row after the
    /// last one staged.
    ///
    /// Every candidate is written and the count advances only for those that
    /// touch (about half in a packed bed, so a branch would be a coin toss).
    /// The count is a local: as a member of the candidate block it aliased
    /// the stored indices and went to memory for every candidate.
    ///
    /// With @p drift (a fused step), the particles that a row reads are
    /// moved before it (the chunk's from @p chunk_first on); stops at once
    /// when one was too fast.
    unsigned int
    stage_rows (Particles<dim>             &p,
                const unsigned int          first,
                const unsigned int          end,
                const std::vector<Contact> &last,
                std::size_t                &old,
                std::vector<Contact>       &contacts,
                Staging                    &staging,
                Drift                      *drift,
                const unsigned int          chunk_first) const
    {
      const unsigned int *__restrict candidates =
        neighbours.neighbours ().data ();
      const std::size_t n_candidates         = neighbours.neighbours ().size ();
      const dealii::Point<dim> *__restrict x = p.position.data ();
      const double *__restrict r             = p.radius.data ();
      unsigned int n                         = 0;
      unsigned int i                         = first;
      for (; i < end && n < batch_size; ++i)
      {
        const std::size_t begin = neighbours.row_begin (i);
        const std::size_t stop  = neighbours.row_end (i);
        if (drift != nullptr)
        {
          // A row's partners are sorted: the last is the farthest ahead.
          // Those of later chunks were moved before the pass.
          const unsigned int need =
            std::min (stop > begin ? candidates[stop - 1] + 1 : i + 1, end);
          if (need > drift->front)
          {
            move_until (
              p,
              *drift,
              std::min (std::max (need, drift->front + move_block), end),
              chunk_first);
            if (drift->too_fast)
              return i;
          }
        }
        staging.fit (n + (stop - begin));
        unsigned int *__restrict staged_i = staging.i.data ();
        unsigned int *__restrict staged_j = staging.j.data ();
        double *__restrict staged_d2      = staging.squared_distance.data ();
        const dealii::Point<dim> x_i      = x[i];
        const double             r_i      = r[i];
        for (std::size_t c = begin; c < stop; ++c)
        {
          const unsigned int j = candidates[c];
          // In a bed beyond the L2 cache the partners' rows miss it
          // (doc/benchmarks_log.md): fetch a later candidate's position and
          // radius, and what the batch's law and scatter read of this one.
          if (c + prefetch_distance < n_candidates)
          {
            __builtin_prefetch (&x[candidates[c + prefetch_distance]]);
            __builtin_prefetch (&r[candidates[c + prefetch_distance]]);
          }
          __builtin_prefetch (&p.velocity[j], 0, 2);
          __builtin_prefetch (&p.angular_velocity[j], 0, 2);
          __builtin_prefetch (&p.force[j], 1, 2);
          __builtin_prefetch (&p.torque[j], 1, 2);
          const double d2    = (x[j] - x_i).norm_square ();
          const double reach = r_i + r[j];
          staged_i[n]        = i;
          staged_j[n]        = j;
          staged_d2[n]       = d2;
          n += d2 < reach * reach;
        }
      }
      for (unsigned int s = 0; s < n; ++s)
      {
        if (old + prefetch_distance < last.size ())
          __builtin_prefetch (&last[old + prefetch_distance]);
        contacts.push_back (
          {staging.i[s],
           staging.j[s],
           carried_history (last, old, staging.i[s], staging.j[s])});
      }
      return i;
    }

    /// The laws of @p n staged pair contacts, in one loop without calls or
    /// branches that GCC vectorizes (contact_model_*.cc are compiled for
    /// the build machine's vector unit, doc/engine.md). Each lane does the
    /// arithmetic of compute_pairs() in the same order, so the forces and
    /// histories are bit for bit those of a contact evaluated alone.
    /// Updates the histories in place.
    void
    evaluate_batch (const Particles<dim> &p,
                    Contact              *staged,
                    const double         *squared_distance,
                    const std::size_t     n,
                    BatchForces          &out,
                    const double          dt) const
    {
      const auto evaluate = n_materials == 1
                              ? &ContactLoop::evaluate_batch<true>
                              : &ContactLoop::evaluate_batch<false>;
      (this->*evaluate) (p,
                         table.data (),
                         table_words.data (),
                         staged,
                         squared_distance,
                         n,
                         out.values.data (),
                         out.stride,
                         dt);
    }

    /// evaluate_batch() for one material (the parameters are the loop's
    /// invariants) or several (@p law_table indexed per contact).
    template <bool one_material>
    DEMFE_HOT_LOOP void
    evaluate_batch (const Particles<dim> &p,
                    const Parameters *__restrict law_table,
                    const double *__restrict law_words,
                    Contact *__restrict staged,
                    const double *__restrict squared_distance,
                    const std::size_t n,
                    double *__restrict out,
                    const int    stride,
                    const double dt) const
    {
      using B = BatchForces;
      // The particle arrays as doubles: GCC gathers from an array of
      // doubles, not from one of Tensors.
      static_assert (sizeof (dealii::Point<dim>) == dim * sizeof (double) &&
                     sizeof (AngularVector<dim>) ==
                       rotation_dim<dim> * sizeof (double));
      constexpr int rd = rotation_dim<dim>;
      const double *__restrict x =
        reinterpret_cast<const double *> (p.position.data ());
      const double *__restrict v =
        reinterpret_cast<const double *> (p.velocity.data ());
      const double *__restrict w =
        reinterpret_cast<const double *> (p.angular_velocity.data ());
      const double *__restrict r              = p.radius.data ();
      const double *__restrict m              = p.mass.data ();
      const unsigned int *__restrict material = p.material.data ();
      const unsigned int n_kinds              = n_materials;
      const Parameters   first                = law_table[0];
      // An int counter and int indices: GCC gathers with 32-bit indices.
      const int n_staged = static_cast<int> (n);
#pragma GCC ivdep
      for (int s = 0; s < n_staged; ++s)
      {
        const int              i = static_cast<int> (staged[s].i);
        const int              j = static_cast<int> (staged[s].j);
        dealii::Point<dim>     x_i, x_j;
        dealii::Tensor<1, dim> v_i, v_j;
        AngularVector<dim>     w_i, w_j;
        for (int d = 0; d < dim; ++d)
        {
          x_i[d] = x[dim * i + d];
          x_j[d] = x[dim * j + d];
          v_i[d] = v[dim * i + d];
          v_j[d] = v[dim * j + d];
        }
        for (int d = 0; d < rd; ++d)
        {
          w_i[d] = w[rd * i + d];
          w_j[d] = w[rd * j + d];
        }
        const double                 distance = std::sqrt (squared_distance[s]);
        const ContactKinematics<dim> k        = particle_kinematics (x_i,
                                                              v_i,
                                                              w_i,
                                                              r[i],
                                                              m[i],
                                                              x_j,
                                                              v_j,
                                                              w_j,
                                                              r[j],
                                                              m[j],
                                                              distance,
                                                              1. / distance);
        // Several materials: the pair's slot parameters word by word, which
        // GCC gathers (a member of law_table[kind] at an offset it does
        // not, so the loop stayed scalar: 25-30 % slower steps of the 10k
        // bed with a second material).
        Parameters law = first;
        if constexpr (!one_material)
        {
          const int kind =
            static_cast<int> (material[i] * n_kinds + material[j]);
          double words[n_words];
          for (int w = 0; w < n_words; ++w)
            words[w] = law_words[kind * n_words + w];
          std::memcpy (&law, words, slot_bytes);
        }
        History                 h = staged[s].history;
        NormalElasticResult     elastic;
        const ContactForce<dim> f = Law::evaluate (k, law, h, dt, &elastic);
        staged[s].history         = h;
        const dealii::Tensor<1, dim> f_ij = f.on_i (k.normal);
        const AngularVector<dim> on_i = moment_of (k.arm_i, f_ij) + f.moment;
        const AngularVector<dim> on_j = moment_of (k.arm_j, f_ij) + f.moment;
        for (int d = 0; d < dim; ++d)
          out[(B::force_on_i + d) * stride + s] = f_ij[d];
        for (int d = 0; d < rd; ++d)
        {
          out[(B::moment_on_i + d) * stride + s] = on_i[d];
          out[(B::moment_on_j + d) * stride + s] = on_j[d];
        }
        out[B::overlap * stride + s] = k.overlap;
        out[B::relative_overlap * stride + s] =
          k.overlap / std::min (k.radius_i, k.radius_j);
        out[B::stiffness * stride + s] = elastic.stiffness;
        out[B::squared_frequency * stride + s] =
          elastic.stiffness / k.effective_mass;
      }
    }

    /// The pairs and walls of a serial step with nothing but the law: the
    /// batched pass of a threaded step (evaluate_batched_pairs()) over one
    /// chunk of all rows, which adds every force at once (there is no lower
    /// chunk to owe), with each batch's walls right after its pairs, while
    /// the batch's particles are in the cache. A particle's pair forces are
    /// all in after its own row (its partners come later), so its forces are
    /// summed as in compute_pairs() and then compute_walls<true>(): the
    /// result is bitwise theirs.
    ///
    /// With @p drift (a fused step) the particles move ahead of the rows;
    /// returns false when one was too fast, with every particle moved and
    /// nothing else kept.
    bool
    compute_batched_pairs (Particles<dim>               &p,
                           const std::vector<Wall<dim>> &walls,
                           const double                  dt,
                           Drift                        *drift = nullptr)
    {
      serial_chunk.first_row = 0;
      serial_chunk.end_row   = p.size ();
      serial_chunk.start_walls ();
      evaluate_batched_pairs (serial_chunk, p, dt, &walls, drift);
      if (drift != nullptr && drift->too_fast)
      {
        move_until (p, *drift, p.size ());
        return false;
      }
      take (serial_chunk.extremes);
      take_walls (serial_chunk);
      pairs.swap (serial_chunk.contacts);
      wall_contacts.swap (serial_chunk.wall_contacts);
      return true;
    }

    /// The walls of a serial step, in (i, w) order, like compute_pairs().
    template <bool plain>
    DEMFE_HOT_LOOP void
    compute_walls (Particles<dim>               &p,
                   const std::vector<Wall<dim>> &walls,
                   const double                  dt)
    {
      const bool with_bonds  = !plain && !wall_bonds.empty ();
      const bool observed    = !plain && observing ();
      const bool thermal_law = !plain && temperature != nullptr;
      next_walls.clear ();
      std::size_t  old          = 0;
      unsigned int probe_cursor = 0;
      std::size_t  bond_cursor  = 0;
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        const std::uint64_t reach = wall_reach.of (i);
        if (WallReach<dim>::reaches_none (reach, walls.size ()))
          continue;
        for (unsigned int w = 0; w < walls.size (); ++w)
        {
          if (!WallReach<dim>::includes (reach, w))
            continue;
          const WallPoint<dim> c = closest_point (walls[w], p.position[i]);
          const bool           overlapping = c.distance < p.radius[i];
          laws::BrittleBond::State<dim> *bond =
            with_bonds ? intact_bond (wall_bonds, bond_cursor, i, w) : nullptr;
          if (!overlapping && bond == nullptr)
            continue;
          const ContactKinematics<dim> k =
            particle_wall_kinematics (p, i, walls[w], c);
          if (bond != nullptr)
          {
            const unsigned int m =
              p.material[i] * n_materials + walls[w].material;
            const ContactForce<dim> f = bond_force (k, m, *bond, dt);
            if (bond->intact)
            {
              apply_to_wall (p, k, i, w, f);
              if (observed)
                probe_cursor = observe_bond (k,
                                             true,
                                             i,
                                             w,
                                             p.position[i] + k.arm_i,
                                             f,
                                             m,
                                             *bond,
                                             c.velocity,
                                             probe_cursor);
              continue;
            }
            ++n_broken;
            if (!overlapping)
              continue;
          }
          History           h = carried_history (wall_contacts, old, i, w);
          const Parameters &law =
            thermal_law
              ? at_temperature (
                  p.material[i], walls[w].material, (*temperature)[i], scaled)
              : parameters (material_of (p, i), walls[w].material);
          NormalElasticResult     elastic;
          const ContactForce<dim> f = Law::evaluate (k, law, h, dt, &elastic);
          apply_to_wall (p, k, i, w, f);
          if (observed)
            probe_cursor = observe (k,
                                    true,
                                    i,
                                    w,
                                    p.position[i] + k.arm_i,
                                    f,
                                    law,
                                    h,
                                    elastic,
                                    c.velocity,
                                    probe_cursor);
          next_walls.push_back ({i, w, h});
          note_overlap (k, i, w, Partner::wall, elastic);
        }
      }
      wall_contacts.swap (next_walls);
    }

    /// Whether a serial step has per-contact work besides the law.
    bool
    observing () const
    {
      return recording || tracking_heat || tracking_energy || !probes.empty ();
    }

    /// The observers of a law contact of i with particle or wall @p j in a
    /// serial step: its record (ending at @p end), heat source, energy and
    /// probe. Returns the probe cursor advanced to (i, j). The arguments are
    /// values: an address of the loop's locals would keep them in memory.
    DEMFE_COLD unsigned int
    observe (const ContactKinematics<dim> k,
             const bool                   wall,
             const unsigned int           i,
             const unsigned int           j,
             const dealii::Point<dim>     end,
             const ContactForce<dim>      f,
             const Parameters            &law,
             const History                h,
             const NormalElasticResult    elastic,
             const dealii::Tensor<1, dim> wall_velocity,
             const unsigned int           probe_cursor)
    {
      if (tracking_energy)
        add_stored (i, j, wall, Law::stored_energy (k, law, h, elastic));
      return observe_contact (k,
                              wall,
                              false,
                              i,
                              j,
                              end,
                              f,
                              f.slip_dissipation,
                              wall_velocity,
                              probe_cursor);
    }

    /// The same for an intact bond of material pair @p m, which does not
    /// slip: no heat source.
    DEMFE_COLD unsigned int
    observe_bond (const ContactKinematics<dim>         k,
                  const bool                           wall,
                  const unsigned int                   i,
                  const unsigned int                   j,
                  const dealii::Point<dim>             end,
                  const ContactForce<dim>              f,
                  const unsigned int                   m,
                  const laws::BrittleBond::State<dim> &bond,
                  const dealii::Tensor<1, dim>         wall_velocity,
                  const unsigned int                   probe_cursor)
    {
      if (tracking_energy)
      {
        StoredEnergy e;
        e.bond = laws::BrittleBond::stored_energy (k, bond_table[m], bond);
        add_stored (i, j, wall, e);
      }
      return observe_contact (
        k, wall, true, i, j, end, f, 0., wall_velocity, probe_cursor);
    }

    /// What observe() and observe_bond() share: the record, the heat source
    /// @p slip_heat, the energy record and the probe.
    unsigned int
    observe_contact (const ContactKinematics<dim> &k,
                     const bool                    wall,
                     const bool                    bonded,
                     const unsigned int            i,
                     const unsigned int            j,
                     const dealii::Point<dim>     &end,
                     const ContactForce<dim>      &f,
                     const double                  slip_heat,
                     const dealii::Tensor<1, dim> &wall_velocity,
                     unsigned int                  probe_cursor)
    {
      if (recording)
        record (k, wall ? 1 : 0, bonded, i, j, end, f);
      if (tracking_heat)
        heat.push_back ({i, j, wall, k.effective_radius, slip_heat});
      if (tracking_energy)
        record_energy (k, i, j, wall, bonded, f, wall_velocity);
      record_if_probed (
        wall ? wall_probe_order : pair_probe_order, probe_cursor, i, j, f);
      return probe_cursor;
    }

    /// The force of a bond of material pair @p m; updates the bond's state.
    DEMFE_COLD ContactForce<dim>
               bond_force (const ContactKinematics<dim>   k,
                           const unsigned int             m,
                           laws::BrittleBond::State<dim> &bond,
                           const double                   dt) const
    {
      return laws::BrittleBond::evaluate (k, bond_table[m], bond, dt);
    }

    /// Where j acts on i: its minimum image when @p images (periodic
    /// boundaries in the scene and in the loop's instantiation).
    dealii::Point<dim>
    partner_position (const Particles<dim> &p,
                      const unsigned int    i,
                      const unsigned int    j,
                      const bool            images) const
    {
      return images ? image_of (p.position[i], p.position[j]) : p.position[j];
    }

    /// The candidates of row i from @p begin on (at most a block) that
    /// overlap i, or all of them when @p all. Without a branch per
    /// candidate: about half the candidates of a packed bed touch, so the
    /// branch was a coin toss (doc/engine.md).
    /// Leaves d^2 in @p block.distance.
    void
    touching_candidates (const Particles<dim> &p,
                         const unsigned int    i,
                         const std::size_t     begin,
                         const bool            images,
                         const bool            all,
                         TouchingBlock        &block) const
    {
      const std::size_t end =
        std::min (begin + TouchingBlock::size, neighbours.row_end (i));
      const std::vector<unsigned int> &candidates = neighbours.neighbours ();
      block.n                                     = 0;
      for (std::size_t c = begin; c < end; ++c)
      {
        const unsigned int j = candidates[c];
        const double       d2 =
          (partner_position (p, i, j, images) - p.position[i]).norm_square ();
        const double reach      = p.radius[i] + p.radius[j];
        block.j[block.n]        = j;
        block.distance[block.n] = d2;
        block.n += all || d2 < reach * reach;
      }
    }

    /// The candidates as touching_candidates(), with the centre distances
    /// and their inverses. The square roots and divisions of the block are
    /// independent of each other; taken one per contact they were a latency
    /// chain of about 10 % of the pair pass (perf, doc/benchmarks.md, "What
    /// limits it").
    void
    find_touching (const Particles<dim> &p,
                   const unsigned int    i,
                   const std::size_t     begin,
                   const bool            images,
                   const bool            all,
                   TouchingBlock        &block) const
    {
      touching_candidates (p, i, begin, images, all, block);
      for (unsigned int t = 0; t < block.n; ++t)
        block.distance[t] = std::sqrt (block.distance[t]);
      for (unsigned int t = 0; t < block.n; ++t)
        block.inverse_distance[t] = 1. / block.distance[t];
    }

    static bool
    overlap (const Particles<dim>     &p,
             const unsigned int        i,
             const unsigned int        j,
             const dealii::Point<dim> &x_j)
    {
      const double reach = p.radius[i] + p.radius[j];
      return (x_j - p.position[i]).norm_square () < reach * reach;
    }

    /// The kinematics of the @p t th contact of @p block.
    static ContactKinematics<dim>
    pair_kinematics (const Particles<dim>     &p,
                     const unsigned int        i,
                     const dealii::Point<dim> &x_j,
                     const TouchingBlock      &block,
                     const unsigned int        t)
    {
      const unsigned int j = block.j[t];
      return particle_kinematics (p.position[i],
                                  p.velocity[i],
                                  p.angular_velocity[i],
                                  p.radius[i],
                                  p.mass[i],
                                  x_j,
                                  p.velocity[j],
                                  p.angular_velocity[j],
                                  p.radius[j],
                                  p.mass[j],
                                  block.distance[t],
                                  block.inverse_distance[t]);
    }

    static ContactKinematics<dim>
    particle_wall_kinematics (const Particles<dim> &p,
                              const unsigned int    i,
                              const Wall<dim>      &wall,
                              const WallPoint<dim> &c)
    {
      return wall_kinematics (p.position[i],
                              p.velocity[i],
                              p.angular_velocity[i],
                              p.radius[i],
                              p.mass[i],
                              wall,
                              c);
    }

    /// Both probe orders sorted by (first, second), as record_if_probed()
    /// walks them.
    void
    sort_probes ()
    {
      const auto by_key = [this] (const unsigned int a, const unsigned int b)
      {
        return std::tie (probes[a].first, probes[a].second) <
               std::tie (probes[b].first, probes[b].second);
      };
      std::sort (pair_probe_order.begin (), pair_probe_order.end (), by_key);
      std::sort (wall_probe_order.begin (), wall_probe_order.end (), by_key);
    }

    /// The first contact of row @p i or later in the sorted @p contacts.
    static std::size_t
    first_of_row (const std::vector<Contact> &contacts, const unsigned int i)
    {
      return std::lower_bound (contacts.begin (),
                               contacts.end (),
                               i,
                               [] (const Contact &a, const unsigned int row)
                               { return a.i < row; }) -
             contacts.begin ();
    }

    /// What a pair contact adds to the particle j of its row (eq. 7, with
    /// the opposite sign).
    struct PairContribution
    {
      dealii::Tensor<1, dim> force_on_i;
      AngularVector<dim>     moment_on_j;
    };

    /// A force and moment a chunk owes particle k, added in the second
    /// pass (x + (-y) is x - y, bit for bit).
    struct Owed
    {
      unsigned int           k;
      dealii::Tensor<1, dim> force;
      AngularVector<dim>     torque;
    };

    /// What a thread found for a range of rows, in (i, j) and (i, w) order.
    /// Aligned to a cache line: the threads write to their chunks' vectors
    /// (each push moves an end pointer), and two chunks must not share a
    /// line.
    struct alignas (64) Chunk
    {
      unsigned int first_row = 0;
      unsigned int end_row   = 0;
      /// What the chunk owes the particles of its rows and of later rows,
      /// in the order it found them.
      std::vector<Owed>         owed;
      std::vector<Owed>         owed_later;
      std::vector<Contact>      contacts;
      Staging                   staging;
      BatchForces               batch_forces;
      std::vector<EnergyRecord> energy;
      std::vector<StoredEnergy> stored;
      Extremes                  extremes;
      std::vector<Contact>      wall_contacts;
      /// The wall and the force on the particle of each wall contact.
      std::vector<std::pair<unsigned int, dealii::Tensor<1, dim>>> wall_forces;
      std::vector<EnergyRecord>                                    wall_energy;
      std::vector<StoredEnergy>                                    wall_stored;
      Extremes wall_extremes;
      /// The pair and wall contacts of the chunk's rows in the last threaded
      /// step, kept here rather than copied into place while the chunks'
      /// rows stay the same (contacts_in_chunks).
      std::vector<Contact> previous_pairs;
      std::vector<Contact> previous_walls;
      /// The particles this chunk moves in a fused step.
      Drift drift;

      /// Empty what the first pass fills.
      void
      start_pairs ()
      {
        owed.clear ();
        owed_later.clear ();
        contacts.clear ();
        energy.clear ();
        stored.clear ();
        extremes = Extremes ();
      }

      /// Empty what the wall contacts fill.
      void
      start_walls ()
      {
        wall_contacts.clear ();
        wall_forces.clear ();
        wall_energy.clear ();
        wall_stored.clear ();
        wall_extremes = Extremes ();
      }
    };

    /// A threaded step (see the class documentation) in two parallel
    /// passes over chunks of rows: the pair laws; the owed forces, then the
    /// walls.
    ///
    /// With @p drift (a fused step), each chunk first moves the particles of
    /// its rows that a lower chunk reads, then the others ahead of its
    /// rows; returns false when one was too fast, with every particle moved
    /// and nothing else kept. The moves' motion is merged into @p drift.
    bool
    compute_threaded (Particles<dim>               &p,
                      const std::vector<Wall<dim>> &walls,
                      const double                  dt,
                      Drift                        *drift = nullptr)
    {
      // Chunks of about equal candidate counts, two per thread: more chunks
      // balance uneven rows, but each owes more forces to the next one's
      // particles (10k bed on two threads: 9.6e6 particle-steps/s with two
      // per thread, 9.2e6 with four, 9.1e6 with eight).
      const unsigned int n_rows = p.size ();
      const unsigned int n_chunks =
        std::max (1u, std::min (2 * n_threads, n_rows));
      const std::size_t total = neighbours.row_begin (n_rows);
      if (chunks.size () != n_chunks)
        join_chunk_contacts ();
      chunks.resize (n_chunks);
      unsigned int row        = 0;
      bool         rows_moved = false;
      for (unsigned int c = 0; c < n_chunks; ++c)
      {
        const std::size_t until =
          c + 1 == n_chunks ? total : total * (c + 1) / n_chunks;
        const unsigned int first = row;
        // A binary search: walking row by row was serial work over all
        // particles in every step.
        row =
          c + 1 == n_chunks ? n_rows : neighbours.first_row_from (until, row);
        rows_moved |= first != chunks[c].first_row || row != chunks[c].end_row;
        chunks[c].first_row = first;
        chunks[c].end_row   = row;
      }
      // A chunk's last contacts are those of its rows only while its rows
      // stay (between rebuilds of the list, as a rule).
      if (rows_moved)
        join_chunk_contacts ();
      const auto each_chunk = [this, n_chunks] (const auto &work)
      {
        dealii::parallel::apply_to_subranges (
          0u,
          n_chunks,
          [&] (const unsigned int begin, const unsigned int end)
          {
            for (unsigned int c = begin; c < end; ++c)
              work (chunks[c]);
          },
          1);
      };
      const auto pairs_one_by_one = [&] ()
      { each_chunk ([&] (Chunk &chunk) { evaluate_pairs (chunk, p, dt); }); };
      if constexpr (Law::batched)
      {
        if (periodic_any || tracking_energy)
          pairs_one_by_one ();
        else if (drift != nullptr)
        {
          for (Chunk &chunk : chunks)
          {
            chunk.drift       = *drift;
            chunk.drift.front = chunk.first_row;
          }
          // Every shared particle moves before any row reads it.
          each_chunk (
            [&] (Chunk &chunk)
            { move_shared (p, chunk.drift, chunk.first_row, chunk.end_row); });
          each_chunk (
            [&] (Chunk &chunk)
            { evaluate_batched_pairs (chunk, p, dt, nullptr, &chunk.drift); });
          bool too_fast = false;
          for (const Chunk &chunk : chunks)
            too_fast = too_fast || chunk.drift.too_fast;
          if (too_fast)
            each_chunk (
              [&] (Chunk &chunk)
              { move_until (p, chunk.drift, chunk.end_row, chunk.first_row); });
          drift->front = n_rows;
          for (const Chunk &chunk : chunks)
          {
            drift->v2 = std::max (drift->v2, chunk.drift.v2);
            drift->sum += chunk.drift.sum;
          }
          drift->too_fast = too_fast;
          if (too_fast)
            return false;
        }
        else
          each_chunk ([&] (Chunk &chunk)
                      { evaluate_batched_pairs (chunk, p, dt); });
      }
      else
        pairs_one_by_one ();

      each_chunk ([&] (Chunk &chunk)
                  { add_owed_and_walls (chunk, p, walls, dt); });
      // The new contacts stay in the chunks: copying them into one list
      // cost 3.75 % of a two-thread step of the 50k bed (perf).
      for (Chunk &chunk : chunks)
      {
        chunk.previous_pairs.swap (chunk.contacts);
        chunk.previous_walls.swap (chunk.wall_contacts);
      }
      if (!contacts_in_chunks)
      {
        pairs.clear ();
        wall_contacts.clear ();
        contacts_in_chunks = true;
      }

      // The serial order of the sums: all pairs, then all walls.
      for (const Chunk &chunk : chunks)
      {
        add_energy (chunk.energy, chunk.stored);
        take (chunk.extremes);
      }
      for (const Chunk &chunk : chunks)
        take_walls (chunk);
      return true;
    }

    /// The pair contacts of the last step that @p chunk's rows carry on.
    const std::vector<Contact> &
    last_pairs (const Chunk &chunk) const
    {
      return contacts_in_chunks ? chunk.previous_pairs : pairs;
    }

    /// The wall contacts of the last step that @p chunk's rows carry on.
    const std::vector<Contact> &
    last_walls (const Chunk &chunk) const
    {
      return contacts_in_chunks ? chunk.previous_walls : wall_contacts;
    }

    /// The chunks' lists of @p member, one after another: all contacts in
    /// (i, j) or (i, w) order, since the chunks' rows follow each other.
    std::vector<Contact>
    joined (std::vector<Contact> Chunk::*member) const
    {
      std::vector<Contact> all;
      all.reserve (in_chunks (member));
      for (const Chunk &chunk : chunks)
        all.insert (
          all.end (), (chunk.*member).begin (), (chunk.*member).end ());
      return all;
    }

    /// How many contacts the chunks' lists of @p member hold.
    std::size_t
    in_chunks (std::vector<Contact> Chunk::*member) const
    {
      std::size_t n = 0;
      for (const Chunk &chunk : chunks)
        n += (chunk.*member).size ();
      return n;
    }

    /// Put the contacts that threaded steps left in the chunks back into
    /// pairs and wall_contacts, for whatever reads them next.
    void
    join_chunk_contacts ()
    {
      if (!contacts_in_chunks)
        return;
      pairs              = joined (&Chunk::previous_pairs);
      wall_contacts      = joined (&Chunk::previous_walls);
      contacts_in_chunks = false;
    }

    /// What a chunk's wall contacts add to the step: their energy records,
    /// extremes and forces on the walls, in the chunk's order.
    void
    take_walls (const Chunk &chunk)
    {
      add_energy (chunk.wall_energy, chunk.wall_stored);
      take (chunk.wall_extremes);
      for (const auto &[w, f_ij] : chunk.wall_forces)
        wall_force[w] -= f_ij;
    }

    /// First pass of a threaded step: the pair contacts of the chunk's rows,
    /// with the same arithmetic as compute_pairs(). A particle first reached
    /// by this chunk's rows receives its forces at once, as in the serial
    /// loop; the others are owed them.
    DEMFE_FLATTEN void
    evaluate_pairs (Chunk &chunk, Particles<dim> &p, const double dt)
    {
      chunk.start_pairs ();
      const std::vector<Contact> &last = last_pairs (chunk);
      std::size_t                 old  = first_of_row (last, chunk.first_row);
      TouchingBlock               touching;
      for (unsigned int i = chunk.first_row; i < chunk.end_row; ++i)
      {
        RowSum row;
        for (std::size_t b = neighbours.row_begin (i);
             b < neighbours.row_end (i);
             b += TouchingBlock::size)
        {
          find_touching (p, i, b, periodic_any, false, touching);
          for (unsigned int t = 0; t < touching.n; ++t)
          {
            const unsigned int       j = touching.j[t];
            const dealii::Point<dim> x_j =
              partner_position (p, i, j, periodic_any);
            const ContactKinematics<dim> k =
              pair_kinematics (p, i, x_j, touching, t);
            History           h = carried_history (last, old, i, j);
            const Parameters &law =
              parameters (material_of (p, i), material_of (p, j));
            NormalElasticResult     elastic;
            const ContactForce<dim> f = Law::evaluate (k, law, h, dt, &elastic);
            const PairContribution  to_j = add_to_row (row, k, f);
            if (neighbours.first_row (j) >= chunk.first_row)
            {
              p.force[j] -= to_j.force_on_i;
              p.torque[j] -= to_j.moment_on_j;
            }
            else
              (j < chunk.end_row ? chunk.owed : chunk.owed_later)
                .push_back ({j, -to_j.force_on_i, -to_j.moment_on_j});
            if (tracking_energy)
            {
              chunk.energy.push_back (
                {i, j, false, false, k.normal, k.arm_i, k.arm_j, f, {}});
              chunk.stored.push_back (Law::stored_energy (k, law, h, elastic));
            }
            chunk.contacts.push_back ({i, j, h});
            chunk.extremes.note (k, i, j, Partner::particle, elastic);
          }
        }
        if (neighbours.first_row (i) >= chunk.first_row)
          add (p, i, row);
        else
          chunk.owed.push_back ({i, row.force, row.torque});
      }
    }

    /// The first pass of a threaded step without periodic images or energy
    /// records: evaluate_pairs() with the chunk's contacts staged and
    /// evaluated in batches, as compute_batched_pairs() does. With @p walls
    /// (a chunk that owes nothing), each batch's wall contacts follow it.
    /// With @p drift, the particles move ahead of the rows (stage_rows());
    /// returns at once when one was too fast.
    DEMFE_HOT_LOOP void
    evaluate_batched_pairs (Chunk                        &chunk,
                            Particles<dim>               &p,
                            const double                  dt,
                            const std::vector<Wall<dim>> *walls = nullptr,
                            Drift                        *drift = nullptr)
    {
      Assert (walls == nullptr || chunk.first_row == 0,
              dealii::ExcMessage ("a chunk's walls wait for its owed forces"));
      chunk.start_pairs ();
      if (drift != nullptr && drift->too_fast)
        return;
      std::size_t old_wall = 0;
      // The first chunk owes nothing: no particle is first reached before
      // row 0. So the serial step, one chunk of all rows, needs no first
      // rows of the neighbour list.
      const bool                  may_owe = chunk.first_row > 0;
      const std::vector<Contact> &last    = last_pairs (chunk);
      std::size_t                 old = first_of_row (last, chunk.first_row);
      unsigned int                i   = chunk.first_row;
      while (i < chunk.end_row)
      {
        const std::size_t  start     = chunk.contacts.size ();
        const unsigned int batch_row = i;
        const unsigned int end       = stage_rows (p,
                                             i,
                                             chunk.end_row,
                                             last,
                                             old,
                                             chunk.contacts,
                                             chunk.staging,
                                             drift,
                                             chunk.first_row);
        if (drift != nullptr && drift->too_fast)
          return;
        const std::size_t n = chunk.contacts.size () - start;
        BatchForces      &g = chunk.batch_forces;
        g.fit (n);
        evaluate_batch (p,
                        chunk.contacts.data () + start,
                        chunk.staging.squared_distance.data (),
                        n,
                        g,
                        dt);
        // Locals, so that no store of the scatter makes GCC reload them
        // (add() writes the forces too, so they are not restrict).
        dealii::Tensor<1, dim> *const force  = p.force.data ();
        AngularVector<dim> *const     torque = p.torque.data ();
        const Contact *__restrict staged     = chunk.contacts.data ();
        const double *__restrict values      = g.values.data ();
        const std::size_t stride             = g.stride;
        const auto        component = [&] (const int c, const std::size_t t)
        { return values[c * stride + t]; };
        const std::size_t stop = start + n;
        std::size_t       s    = start;
        for (; i < end; ++i)
        {
          RowSum row;
          for (; s < stop && staged[s].i == i; ++s)
          {
            const std::size_t      t = s - start;
            const unsigned int     j = staged[s].j;
            dealii::Tensor<1, dim> f_ij;
            AngularVector<dim>     on_i, on_j;
            for (int d = 0; d < dim; ++d)
              f_ij[d] = component (BatchForces::force_on_i + d, t);
            for (int d = 0; d < BatchForces::rd; ++d)
            {
              on_i[d] = component (BatchForces::moment_on_i + d, t);
              on_j[d] = component (BatchForces::moment_on_j + d, t);
            }
            row.force += f_ij;
            row.torque += on_i;
            if (!may_owe || neighbours.first_row (j) >= chunk.first_row)
            {
              force[j] -= f_ij;
              torque[j] -= on_j;
            }
            else
              (j < chunk.end_row ? chunk.owed : chunk.owed_later)
                .push_back ({j, -f_ij, -on_j});
            chunk.extremes.note (i,
                                 j,
                                 Partner::particle,
                                 component (BatchForces::overlap, t),
                                 component (BatchForces::relative_overlap, t),
                                 component (BatchForces::stiffness, t),
                                 component (BatchForces::squared_frequency, t));
          }
          if (!may_owe || neighbours.first_row (i) >= chunk.first_row)
            add (p, i, row);
          else
            chunk.owed.push_back ({i, row.force, row.torque});
        }
        if (walls != nullptr)
          add_walls (chunk, p, *walls, batch_row, end, old_wall, dt);
      }
    }

    /// Second pass: what the lower chunks and this one owe the particles of
    /// the chunk's rows, in chunk order (so each particle's sum is in the
    /// serial loop's order), then their walls, evaluated as in
    /// compute_walls().
    DEMFE_FLATTEN void
    add_owed_and_walls (Chunk                        &chunk,
                        Particles<dim>               &p,
                        const std::vector<Wall<dim>> &walls,
                        const double                  dt)
    {
      const auto pay = [&p] (const Owed &o)
      {
        p.force[o.k] += o.force;
        p.torque[o.k] += o.torque;
      };
      for (const Chunk *lower = chunks.data (); lower != &chunk; ++lower)
        for (const Owed &o : lower->owed_later)
          if (o.k >= chunk.first_row && o.k < chunk.end_row)
            pay (o);
      for (const Owed &o : chunk.owed)
        pay (o);
      chunk.start_walls ();
      std::size_t old = first_of_row (last_walls (chunk), chunk.first_row);
      add_walls (chunk, p, walls, chunk.first_row, chunk.end_row, old, dt);
    }

    /// The wall contacts of rows @p first to @p end, whose pair forces are
    /// all in, evaluated as in compute_walls() into the chunk's wall lists;
    /// @p old walks the last step's wall contacts (last_walls()).
    DEMFE_HOT_LOOP void
    add_walls (Chunk                        &chunk,
               Particles<dim>               &p,
               const std::vector<Wall<dim>> &walls,
               const unsigned int            first,
               const unsigned int            end,
               std::size_t                  &old,
               const double                  dt)
    {
      const std::vector<Contact> &last = last_walls (chunk);
      for (unsigned int i = first; i < end; ++i)
      {
        const std::uint64_t reach = wall_reach.of (i);
        if (WallReach<dim>::reaches_none (reach, walls.size ()))
          continue;
        for (unsigned int w = 0; w < walls.size (); ++w)
        {
          if (!WallReach<dim>::includes (reach, w))
            continue;
          const WallPoint<dim> c = closest_point (walls[w], p.position[i]);
          if (!(c.distance < p.radius[i]))
            continue;
          const ContactKinematics<dim> k =
            particle_wall_kinematics (p, i, walls[w], c);
          History           h = carried_history (last, old, i, w);
          const Parameters &law =
            parameters (material_of (p, i), walls[w].material);
          NormalElasticResult     elastic;
          const ContactForce<dim> f = Law::evaluate (k, law, h, dt, &elastic);
          if (tracking_energy)
          {
            chunk.wall_energy.push_back (
              {i, w, true, false, k.normal, k.arm_i, k.arm_j, f, c.velocity});
            chunk.wall_stored.push_back (
              Law::stored_energy (k, law, h, elastic));
          }
          const dealii::Tensor<1, dim> f_ij = f.on_i (k.normal);
          p.force[i] += f_ij;
          p.torque[i] += moment_of (k.arm_i, f_ij) + f.moment;
          // Component by component: passed by reference, f_ij went to the
          // stack in three stores that the pair's 16-byte load then waited
          // for (a failed store forwarding, an eighth of this loop).
          auto &[wall, on_particle] = chunk.wall_forces.emplace_back ();
          wall                      = w;
          for (int d = 0; d < dim; ++d)
            on_particle[d] = f_ij[d];
          chunk.wall_contacts.push_back ({i, w, h});
          chunk.wall_extremes.note (k, i, w, Partner::wall, elastic);
        }
      }
    }

    /// Add the force and moment of a contact between particles i and j on
    /// i (eq. 7) to i's @p row sum; returns what j receives, with the
    /// opposite sign (Newton's third law).
    static PairContribution
    add_to_row (RowSum                       &row,
                const ContactKinematics<dim> &k,
                const ContactForce<dim>      &f)
    {
      const dealii::Tensor<1, dim> f_ij = f.on_i (k.normal);
      row.force += f_ij;
      row.torque += moment_of (k.arm_i, f_ij) + f.moment;
      return {f_ij, moment_of (k.arm_j, f_ij) + f.moment};
    }

    /// Add the force of a contact between particles i and j: to j at once,
    /// to i's @p row sum.
    static void
    apply (Particles<dim>               &p,
           const ContactKinematics<dim> &k,
           const unsigned int            j,
           const ContactForce<dim>      &f,
           RowSum                       &row)
    {
      const PairContribution received_by_j = add_to_row (row, k, f);
      p.force[j] -= received_by_j.force_on_i;
      p.torque[j] -= received_by_j.moment_on_j;
    }

    static void
    add (Particles<dim> &p, const unsigned int i, const RowSum &row)
    {
      p.force[i] += row.force;
      p.torque[i] += row.torque;
    }

    /// Add the force of the contact of particle i with wall w.
    void
    apply_to_wall (Particles<dim>               &p,
                   const ContactKinematics<dim> &k,
                   const unsigned int            i,
                   const unsigned int            w,
                   const ContactForce<dim>      &f)
    {
      const dealii::Tensor<1, dim> f_ij = f.on_i (k.normal);
      p.force[i] += f_ij;
      p.torque[i] += moment_of (k.arm_i, f_ij) + f.moment;
      wall_force[w] -= f_ij;
    }

    /// A surface contact's state: its normal identifies it in the next step.
    struct SurfaceState
    {
      unsigned int           i;
      unsigned int           surface;
      dealii::Tensor<1, dim> normal;
      History                history;

      /// The members for a checkpoint, as Contact's.
      template <typename Archive, typename Record>
      static void
      checkpoint_fields (Archive &a, Record &c)
      {
        a.fields (c.i, c.surface, c.normal);
        if constexpr (!std::is_empty_v<History>)
          a.fields (c.history);
      }
    };

    /// A range of the proximity list that holds whole particles, and what
    /// its contacts give, joined in chunk order.
    struct SurfaceChunk
    {
      std::size_t                      begin;
      std::size_t                      end;
      std::vector<SurfaceContact<dim>> contacts;
      std::vector<SurfaceState>        states;
      std::vector<EnergyRecord>        energy;
      std::vector<StoredEnergy>        stored;
      Extremes                         extremes;
    };

    /// The contacts of the particles with the surfaces (see the class
    /// documentation). With threads the proximity list is cut into chunks
    /// of whole particles: each particle's forces are summed in the serial
    /// order, so the result does not depend on the thread count. Force
    /// chains and temperature-dependent laws keep one chunk, since they
    /// write shared storage.
    void
    compute_surfaces (Particles<dim> &p, const double dt)
    {
      detector.find (
        p.position, p.radius, *surfaces, proximity, neighbours.skin ());
      taken.assign (surface_states.size (), 0);
      // A parallel region costs about 8 us here, a surface contact about
      // 0.1 us: from a few hundred contacts on, two threads gain.
      const bool threaded = n_threads > 1 && !recording &&
                            temperature == nullptr && proximity.size () >= 256;
      const std::size_t n_chunks = threaded ? 2 * n_threads : 1;
      surface_chunks.resize (n_chunks);
      std::size_t start = 0;
      for (std::size_t c = 0; c < n_chunks; ++c)
      {
        std::size_t end =
          c + 1 == n_chunks
            ? proximity.size ()
            : std::max (start, proximity.size () * (c + 1) / n_chunks);
        while (end > 0 && end < proximity.size () &&
               proximity[end].particle == proximity[end - 1].particle)
          ++end;
        surface_chunks[c].begin = start;
        surface_chunks[c].end   = end;
        start                   = end;
      }
      if (threaded)
      {
        ++threaded_surface_steps;
        dealii::parallel::apply_to_subranges (
          std::size_t (0),
          n_chunks,
          [&] (const std::size_t begin, const std::size_t end)
          {
            for (std::size_t c = begin; c < end; ++c)
              evaluate_surfaces (surface_chunks[c], p, dt);
          },
          1);
      }
      else
        evaluate_surfaces (surface_chunks[0], p, dt);

      surface_out.clear ();
      next_surface_states.clear ();
      for (const SurfaceChunk &chunk : surface_chunks)
      {
        surface_out.insert (
          surface_out.end (), chunk.contacts.begin (), chunk.contacts.end ());
        next_surface_states.insert (next_surface_states.end (),
                                    chunk.states.begin (),
                                    chunk.states.end ());
        add_energy (chunk.energy, chunk.stored);
        take (chunk.extremes);
      }
      surface_states.swap (next_surface_states);
    }

    /// The surface contacts of one chunk, in proximity order.
    DEMFE_HOT_LOOP void
    evaluate_surfaces (SurfaceChunk &chunk, Particles<dim> &p, const double dt)
    {
      // cos 30 degrees: the least alignment of the normals of one contact
      // in consecutive steps.
      const double same_contact = std::sqrt (3.) / 2.;
      chunk.contacts.clear ();
      chunk.states.clear ();
      chunk.energy.clear ();
      chunk.stored.clear ();
      chunk.extremes = Extremes ();
      if (chunk.begin == chunk.end)
        return;
      // The old states of this chunk's first particle onwards.
      std::size_t old =
        std::lower_bound (surface_states.begin (),
                          surface_states.end (),
                          proximity[chunk.begin].particle,
                          [] (const SurfaceState &s, const unsigned int i)
                          { return s.i < i; }) -
        surface_states.begin ();
      for (std::size_t n = chunk.begin; n < chunk.end; ++n)
      {
        const FacetProximity<dim> &c = proximity[n];
        const unsigned int         i = c.particle;
        while (old < surface_states.size () &&
               std::tie (surface_states[old].i, surface_states[old].surface) <
                 std::tie (i, c.surface))
          ++old;
        // c.normal points to the particle; the kinematics' n_ij away from it.
        std::size_t best      = surface_states.size ();
        double      alignment = same_contact;
        for (std::size_t o = old;
             o < surface_states.size () && surface_states[o].i == i &&
             surface_states[o].surface == c.surface;
             ++o)
          if (taken[o] == 0 &&
              -(surface_states[o].normal * c.normal) > alignment)
          {
            alignment = -(surface_states[o].normal * c.normal);
            best      = o;
          }
        History h{};
        if (best < surface_states.size ())
        {
          taken[best] = 1;
          h           = surface_states[best].history;
        }
        const unsigned int           material = (*surfaces)[c.surface].material;
        const ContactKinematics<dim> k =
          plane_kinematics (p.position[i],
                            p.velocity[i],
                            p.angular_velocity[i],
                            p.radius[i],
                            p.mass[i],
                            c.point,
                            c.normal,
                            c.velocity);
        const Parameters &law =
          temperature ? at_temperature (
                          p.material[i], material, (*temperature)[i], scaled)
                      : parameters (material_of (p, i), material);
        NormalElasticResult elastic;
        ContactForce<dim>   f = Law::evaluate (k, law, h, dt, &elastic);
        // The whole contact's overlap and stiffness: a facet's share of it
        // does not make it softer.
        chunk.extremes.note (k, i, c.surface, Partner::surface, elastic);
        if (c.share < 1.)
          f.scale (c.share);
        if (tracking_energy)
        {
          chunk.energy.push_back ({i,
                                   c.surface,
                                   true,
                                   false,
                                   k.normal,
                                   k.arm_i,
                                   k.arm_j,
                                   f,
                                   c.velocity});
          StoredEnergy e = Law::stored_energy (k, law, h, elastic);
          e *= c.share;
          chunk.stored.push_back (e);
        }
        const dealii::Tensor<1, dim> f_ij = f.on_i (k.normal);
        if (recording)
          record (k, 2, false, i, c.surface, c.point, f);
        p.force[i] += f_ij;
        p.torque[i] += moment_of (k.arm_i, f_ij) + f.moment;
        chunk.contacts.push_back ({i,
                                   c.surface,
                                   c.facet,
                                   c.weights,
                                   c.point,
                                   -f_ij,
                                   -f.moment,
                                   f.slip_dissipation,
                                   c.share});
        chunk.states.push_back ({i, c.surface, k.normal, h});
      }
    }

    /// The intact bond of (i, j) in the (i, j)-sorted list @p bonds, or
    /// nullptr; advances @p cursor.
    static laws::BrittleBond::State<dim> *
    intact_bond (std::vector<laws::BrittleBond::State<dim>> &bonds,
                 std::size_t                                &cursor,
                 const unsigned int                          i,
                 const unsigned int                          j)
    {
      while (cursor < bonds.size () &&
             std::tie (bonds[cursor].i, bonds[cursor].j) < std::tie (i, j))
        ++cursor;
      return (cursor < bonds.size () && bonds[cursor].i == i &&
              bonds[cursor].j == j && bonds[cursor].intact)
               ? &bonds[cursor]
               : nullptr;
    }

    /// History of contact (i, j) in the sorted list @p old_contacts,
    /// advancing @p cursor (past it when found: the callers ask for each
    /// contact once, in order, so the next contact that held is then the
    /// first one tested); an empty history for a new contact.
    static History
    carried_history (const std::vector<Contact> &old_contacts,
                     std::size_t                &cursor,
                     const unsigned int          i,
                     const unsigned int          j)
    {
      while (cursor < old_contacts.size () &&
             std::tie (old_contacts[cursor].i, old_contacts[cursor].j) <
               std::tie (i, j))
        ++cursor;
      return (cursor < old_contacts.size () && old_contacts[cursor].i == i &&
              old_contacts[cursor].j == j)
               ? old_contacts[cursor++].history
               : History{};
    }

    /// Keep the force of contact (i, j) when it is probed; @p order lists
    /// the probes sorted like the contacts, @p cursor walks it.
    void
    record_if_probed (const std::vector<unsigned int> &order,
                      unsigned int                    &cursor,
                      const unsigned int               i,
                      const unsigned int               j,
                      const ContactForce<dim>         &f)
    {
      while (cursor < order.size () &&
             std::tie (probes[order[cursor]].first,
                       probes[order[cursor]].second) < std::tie (i, j))
        ++cursor;
      if (cursor < order.size ())
        record (probes[order[cursor]], i, j, f);
    }

    static void
    record (Probe                   &pr,
            const unsigned int       i,
            const unsigned int       j,
            const ContactForce<dim> &f)
    {
      if (pr.first == i && pr.second == j)
      {
        pr.in_contact = true;
        pr.force      = f;
      }
    }

    std::vector<Material>               materials;
    ContactLawInput                     input;
    const std::vector<double>          *temperature = nullptr;
    std::unique_ptr<core::TimeFunction> modulus_factor;
    std::unique_ptr<core::TimeFunction> mu_factor;
    Parameters                          scaled;
    std::size_t                         n_materials;
    std::vector<Parameters>             table;
    /// The slots' parameters of each pair of materials as words, for the
    /// batch loop to gather (clip_tension, after them, is the same for all).
    std::vector<double>          table_words;
    static constexpr std::size_t slot_bytes =
      offsetof (Parameters, clip_tension);
    static constexpr int n_words = slot_bytes / sizeof (double);
    double               bond_gap;
    std::vector<laws::BrittleBond::Parameters> bond_table;
    std::vector<laws::BrittleBond::State<dim>> bonds;
    std::vector<laws::BrittleBond::State<dim>> wall_bonds;
    std::size_t                                n_broken = 0;
    NeighbourList<dim>                         neighbours;
    WallReach<dim>                             wall_reach;
    unsigned int                               n_threads              = 1;
    std::size_t                                threaded_steps         = 0;
    std::size_t                                threaded_surface_steps = 0;
    FusedStepCounts                            fused_steps;
    /// The motion bound of the last step (bound_motion()).
    double             last_motion = 0.;
    std::vector<Chunk> chunks;
    /// Whether the last step's contacts are in the chunks' previous lists
    /// (after a threaded step) rather than in pairs and wall_contacts.
    bool                    contacts_in_chunks = false;
    PeriodicBoundaries<dim> periodic;
    bool                    periodic_any = false;
    std::vector<std::pair<unsigned int, unsigned int>> bonded_pairs;
    std::vector<Contact>                               pairs;
    std::vector<Contact>                               next_pairs;
    /// The one chunk of a serial plain step (compute_batched_pairs()).
    Chunk                                serial_chunk;
    std::vector<Contact>                 wall_contacts;
    const std::vector<SurfaceMesh<dim>> *surfaces = nullptr;
    SurfaceContactDetector<dim>          detector;
    std::vector<FacetProximity<dim>>     proximity;
    std::vector<SurfaceContact<dim>>     surface_out;
    std::vector<SurfaceState>            surface_states;
    std::vector<SurfaceState>            next_surface_states;
    /// Whether an old surface state was carried over this step (a byte per
    /// state: chunks on threads set them side by side).
    std::vector<unsigned char>          taken;
    std::vector<SurfaceChunk>           surface_chunks;
    std::vector<Contact>                next_walls;
    std::vector<dealii::Tensor<1, dim>> wall_force;
    std::vector<Probe>                  probes;
    std::vector<unsigned int>           pair_probe_order;
    std::vector<unsigned int>           wall_probe_order;
    double                              largest_relative_overlap = 0.;
    std::tuple<unsigned int, unsigned int, Partner> worst_contact;
    double                          largest_squared_frequency = 0.;
    StiffestContact                 stiffest;
    bool                            tracking_energy = false;
    bool                            tracking_heat   = false;
    bool                            recording       = false;
    std::vector<ContactRecord<dim>> records;
    std::vector<HeatRecord>         heat;
    std::vector<EnergyRecord>       energy_records;
    StoredEnergy                    stored;
    double                          slip_work_step = 0.;
    /// The stored energy of each contact of this step, for removals
    /// (track_energy (true)); partner j is a wall or surface when @p wall.
    struct ContactEnergy
    {
      unsigned int i;
      unsigned int j;
      bool         wall;
      StoredEnergy energy;

      /// The members for a checkpoint, without the padding after wall.
      template <typename Archive, typename Record>
      static void
      checkpoint_fields (Archive &a, Record &r)
      {
        a.fields (r.i, r.j, r.wall, r.energy);
      }
    };
    bool                       keeping_contact_energy = false;
    std::vector<ContactEnergy> contact_energy;

  public:
    void
    save (CheckpointWriter &out) const override
    {
      if (contacts_in_chunks)
      {
        out.put (joined (&Chunk::previous_pairs));
        out.put (joined (&Chunk::previous_walls));
      }
      else
      {
        out.put (pairs);
        out.put (wall_contacts);
      }
      out.put (bonds);
      out.put (wall_bonds);
      out.put<std::uint64_t> (n_broken);
      out.put (heat);
      // The surface contacts' histories, and this step's contacts, which
      // the thermal update owed at the checkpoint step reads.
      out.put (surface_states);
      out.put (surface_out);
      // What a removal right after the restart takes out of the contacts.
      out.put (contact_energy);
    }

    void
    load (CheckpointReader &in) override
    {
      in.get (pairs);
      in.get (wall_contacts);
      contacts_in_chunks = false;
      in.get (bonds);
      in.get (wall_bonds);
      std::uint64_t broken = 0;
      in.get (broken);
      n_broken = broken;
      in.get (heat);
      in.get (surface_states);
      in.get (surface_out);
      in.get (contact_energy);
    }
  };
} // namespace demfe::dem

#endif
