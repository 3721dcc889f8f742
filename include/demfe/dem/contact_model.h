#ifndef demfe_dem_contact_model_h
#define demfe_dem_contact_model_h

#include <demfe/dem/central_difference.h>
#include <demfe/dem/checkpoint.h>
#include <demfe/dem/contact_energy.h>
#include <demfe/dem/contact_force.h>
#include <demfe/dem/contact_law_input.h>
#include <demfe/dem/contact_side.h>
#include <demfe/dem/material.h>
#include <demfe/dem/particles.h>
#include <demfe/dem/periodic.h>
#include <demfe/dem/surface_mesh.h>
#include <demfe/dem/walls.h>

#include <cstddef>
#include <memory>
#include <tuple>
#include <vector>

namespace demfe::dem
{
  /// A contact whose force is kept each step for output.
  template <int dim> struct ContactProbe
  {
    unsigned int      first;
    unsigned int      second;
    bool              with_wall;
    bool              in_contact;
    ContactForce<dim> force;
  };

  /// One contact of a step as the force-chain output shows it.
  template <int dim> struct ContactRecord
  {
    /// 0: two particles, 1: an analytic wall (plane or cylinder), 2: a
    /// surface facet.
    unsigned int kind;
    bool         bonded;
    unsigned int i;
    /// Partner particle, wall or surface index.
    unsigned int j;
    /// The far end of the line: centre of j, or the contact point on the
    /// wall or facet.
    dealii::Point<dim> end;
    /// n_ij, from i towards j (eq. 18).
    dealii::Tensor<1, dim> normal;
    /// -F_n = -(F_ne + F_nd), positive in compression (the chapter's F_n,
    /// eq. 37, is negative there), and F_t on i.
    double                 normal_force;
    dealii::Tensor<1, dim> tangential_force;
    /// h = -g (eq. 29).
    double overlap;
  };

  /// What particle i of a contact touches.
  enum class Partner : unsigned char
  {
    particle,
    wall,
    surface
  };

  /// "particle", "wall" or "surface", as a message names it.
  constexpr const char *
  partner_name (const Partner partner)
  {
    return partner == Partner::particle ? "particle"
           : partner == Partner::wall   ? "wall"
                                        : "surface";
  }

  /// The contact of a step whose normal oscillator is the fastest, with the
  /// critical step of eqs. 14-16 at its current tangent stiffness.
  struct StiffestContact
  {
    bool         any = false;
    unsigned int i;
    /// Partner particle, wall or surface index.
    unsigned int j;
    Partner      partner;
    double       overlap;
    double       normal_stiffness;
    double       critical_time_step;
  };

  /// What ContactModel::integrate_and_compute() did.
  struct FusedStep
  {
    /// The motion of the step's drift, which moved every particle.
    StepMotion motion;
    /// Whether it computed the forces too: if not (a particle was faster
    /// than the neighbour list allows), the step goes on as after
    /// central_difference_step(), with ExternalLoads::apply() and compute().
    bool computed;
  };

  /// How the integrate_and_compute() calls so far went.
  struct FusedStepCounts
  {
    /// Steps moved and computed in one sweep.
    std::size_t fused = 0;
    /// Steps that moved a particle faster than the neighbour list allowed
    /// and went on in separate passes.
    std::size_t given_up = 0;
    /// Steps that fuses_next_step() refused: the list's check or rebuild,
    /// or the contacts, kept them from fusing.
    std::size_t separate = 0;
  };

  /**
   * @brief The contacts of a scene with the law it chose: detection, the
   * contact loop and what the engine asks of the law. The engine calls it
   * once per step through this interface; the loop over contacts behind it
   * is a template over the composed law (ContactLoop), with no virtual call
   * per contact. Keeping the engine out of the template keeps the build
   * small: only the loop is instantiated for every law composition.
   */
  template <int dim> class ContactModel
  {
  public:
    virtual ~ContactModel () = default;

    /// Returns the index to pass to probe().
    virtual unsigned int
    add_probe (const unsigned int first,
               const unsigned int second,
               const bool         with_wall) = 0;

    virtual const ContactProbe<dim> &
    probe (const unsigned int index) const = 0;

    /// Point probe @p index at particle @p first and particle (or wall)
    /// @p second again, as after a restart that renumbered them;
    /// numbers::invalid_unsigned_int as @p first: a particle of it is gone
    /// (removal), and it records nothing more. renumber() moves the probes
    /// itself.
    virtual void
    move_probe (const unsigned int index,
                const unsigned int first,
                const unsigned int second) = 0;

    /// Find the contacts of the current positions, evaluate the law and add
    /// contact forces and moments to p.force and p.torque.
    virtual void
    compute (Particles<dim>               &p,
             const std::vector<Wall<dim>> &walls,
             const double                  dt) = 0;

    /**
     * A whole step of free particles under gravity alone, after the first:
     * the kick and drift of central_difference_step() (with dt) and then
     * ExternalLoads::apply() and compute(), bit for bit, in one sweep: a
     * particle is moved and its resultants started at m @p gravity just
     * before the first contact that reads it, so that at sizes beyond the
     * caches the state streams from memory once a step rather than three
     * times (doc/engine.md). Only for a step that fuses_next_step()
     * accepted. When a particle turns out faster than the list allows, it
     * moves every particle and leaves the forces to the caller (computed
     * false).
     */
    virtual FusedStep
    integrate_and_compute (Particles<dim>               &p,
                           const std::vector<Wall<dim>> &walls,
                           const double                  dt,
                           const dealii::Tensor<1, dim> &gravity) = 0;

    /// Whether integrate_and_compute() may take the next step of @p p: a
    /// purely mechanical step of a law that vectorizes, without periodic
    /// images, whose neighbour list keeps room for more than the last
    /// step's motion. A step it refuses counts as separate
    /// (fused_step_counts()).
    virtual bool
    fuses_next_step (const Particles<dim> &p) = 0;

    /// Contact the particles with @p surfaces from now on (nullptr: none).
    /// The model keeps the pointer; the owner may change vertex data
    /// between compute() calls, but not the facet topology.
    virtual void
    set_surfaces (const std::vector<SurfaceMesh<dim>> *surfaces) = 0;

    /// The particle-surface contacts of this step, sorted by (particle,
    /// surface, facet).
    virtual const std::vector<SurfaceContact<dim>> &
    surface_contacts () const = 0;

    /// Bond every pair of particles, and every particle and wall, whose gap
    /// is at most the prm's bond gap (section 4.6); call once before the
    /// first step.
    virtual void
    create_bonds (const Particles<dim>         &p,
                  const std::vector<Wall<dim>> &walls) = 0;

    /// Verlet skin of the contact detection [m] (section 9); 0, the default,
    /// rebuilds the neighbour list whenever a particle moved. The contact
    /// pass reads the pairs within @p inner_fraction of it (NeighbourList).
    virtual void
    set_neighbour_skin (const double skin, const double inner_fraction) = 0;

    /// Every centre moved by at most @p distance since the last compute()
    /// and no radius changed: the neighbour list may skip its check
    /// (NeighbourList::bound_motion).
    virtual void
    bound_motion (const double distance) = 0;

    /// The particles were renumbered (removal): particle i is now
    /// @p new_index[i], or numbers::invalid_unsigned_int when removed. The
    /// contact histories and bonds follow; those of removed particles go.
    virtual void
    renumber (const std::vector<unsigned int> &new_index) = 0;

    /// Threads for the pair loop (1: serial); results do not depend on it.
    virtual void
    set_threads (const unsigned int n) = 0;

    /// Steps whose pairs were evaluated by the threaded loop so far.
    virtual std::size_t
    n_threaded_steps () const = 0;

    virtual FusedStepCounts
    fused_step_counts () const = 0;

    /// Steps whose surface contacts were evaluated on threads so far.
    virtual std::size_t
    n_threaded_surface_steps () const = 0;

    /// Pairs interact through their minimum image across the periodic
    /// faces of @p b from now on (periodic.h).
    virtual void
    set_periodic (const PeriodicBoundaries<dim> &b) = 0;

    /// Neighbour-list builds so far.
    virtual std::size_t
    n_neighbour_builds () const = 0;

    /// Steps whose neighbour-list check the motion bound spared so far.
    virtual std::size_t
    n_spared_neighbour_checks () const = 0;

    /// Sub-lists the neighbour list filtered for the contact pass so far.
    virtual std::size_t
    n_neighbour_filters () const = 0;

    /// Bonds created, and bonds broken so far.
    virtual std::size_t
    n_bonds () const = 0;

    virtual std::size_t
    n_broken_bonds () const = 0;

    virtual std::size_t
    n_pair_contacts () const = 0;

    virtual std::size_t
    n_wall_contacts () const = 0;

    /// Largest overlap of this step relative to the smaller radius, and where.
    virtual double
    max_relative_overlap () const = 0;

    virtual std::tuple<unsigned int, unsigned int, Partner>
    most_overlapping_contact () const = 0;

    /// The contact of this step with the largest k_n / m* (tangent
    /// stiffness), and its critical step at that state; bonds excluded.
    virtual StiffestContact
    stiffest_contact (const Particles<dim>         &p,
                      const std::vector<Wall<dim>> &walls) const = 0;

    /// From now on, keep what contact_power() and stored_energy() need
    /// (nothing is kept or computed for energy otherwise), and with
    /// @p per_contact each contact's stored energy for
    /// stored_energy_leaving() (a scene that removes particles).
    virtual void
    track_energy (bool per_contact) = 0;

    /// Power the contacts of this step absorb at the particle velocities
    /// @p v and @p omega (synchronized with the forces); needs track_energy().
    virtual ContactPower
    contact_power (const std::vector<dealii::Tensor<1, dim>> &v,
                   const std::vector<AngularVector<dim>>     &omega) const = 0;

    /// Evaluate the law at each contact's temperature from now on: E of both
    /// sides and mu times the factors (functions of T), T the mean of the
    /// two sides' @p temperature (a particle's own against a wall).
    virtual void
    make_temperature_dependent (const std::vector<double> &temperature,
                                const std::string &youngs_modulus_factor,
                                const std::string &friction_factor) = 0;

    /// From now on, list every contact of a step for the thermal model.
    virtual void
    track_heat () = 0;

    /// The contacts of this step; needs track_heat().
    virtual const std::vector<HeatRecord> &
    heat_records () const = 0;

    /// Elastic energy stored by the contacts of this step.
    virtual const StoredEnergy &
    stored_energy () const = 0;

    /// Elastic energy stored by the contacts of this step that touch a
    /// particle flagged in @p removed; needs track_energy (true).
    virtual StoredEnergy
    stored_energy_leaving (const std::vector<bool> &removed) const = 0;

    /// Slip work of this step as the tangential slots' return mapping
    /// reports it (eqs. 41-43).
    virtual double
    slip_dissipation () const = 0;

    /// Force the particles exert on wall @p w in this step.
    virtual const dealii::Tensor<1, dim> &
    force_on_wall (const unsigned int w) const = 0;

    /// Critical time step of eqs. 14-16 over the scene's particle kinds and
    /// the materials of its walls and surfaces (critical_time_step.h), after
    /// refusing parameters the law cannot serve.
    virtual double
    critical_time_step (const Particles<dim>         &p,
                        const std::vector<Wall<dim>> &walls,
                        const double impact_velocity) const = 0;

    /// Stiffest state of a contact between @p i and @p j (materials
    /// @p material_i, @p material_j) at @p impact_velocity.
    virtual ContactExtreme
    extreme (const ContactSide &i,
             const ContactSide &j,
             const unsigned int material_i,
             const unsigned int material_j,
             const double       impact_velocity) const = 0;

    virtual double
    damping_ratio (const unsigned int material_i,
                   const unsigned int material_j) const = 0;

    /// Keep a ContactRecord per contact of the following compute() calls
    /// (or stop keeping them): the force-chain output asks for the steps
    /// it writes.
    virtual void
    record_contacts (const bool on) = 0;

    /// The contacts of the last compute() while recording, in the order
    /// pairs (sorted by (i, j)), plane walls, surfaces.
    virtual const std::vector<ContactRecord<dim>> &
    contact_records () const = 0;

    /// The state a restart needs: the contacts with their histories, the
    /// bonds, the count of broken ones and the last step's heat records (a
    /// thermal update may still be due on them). The neighbour list is rebuilt
    /// at the first step after a restart: the loop visits the contacts in (i,
    /// j) order whatever the list holds, so the forces are the same.
    virtual void
    save (CheckpointWriter &out) const = 0;

    virtual void
    load (CheckpointReader &in) = 0;
  };

  /// The contact model of the composition that @p input chooses.
  template <int dim>
  std::unique_ptr<ContactModel<dim>>
  make_contact_model (const std::vector<Material> &materials,
                      const ContactLawInput       &input);
} // namespace demfe::dem

#endif
