#ifndef demfe_dem_insertion_h
#define demfe_dem_insertion_h

#include <demfe/dem/checkpoint.h>
#include <demfe/dem/insertion_input.h>
#include <demfe/dem/periodic.h>
#include <demfe/dem/scene_parameters.h>

#include <random>
#include <vector>

namespace demfe::dem
{
  /**
   * @brief Particles inserted by the prm's Insertion subsection: a lattice or
   * a random non-overlapping fill at t = 0, or batches poured every
   * Insertion interval. Overlaps with the particles already there are found
   * on a grid of cells two largest radii wide (each candidate tests the
   * 3^dim cells around it), not by testing all pairs. All random numbers
   * come from one std::mt19937_64 seeded by the prm, so a seed gives the
   * same particles; save() and load() carry its state across a restart.
   *
   * With periodic boundaries the overlap test sees the particles across
   * the periodic faces, and a box that spans a whole period along a
   * periodic axis (InsertionRegion::whole_period) places centres anywhere
   * in it, so that the fill has no seam at the faces.
   */
  template <int dim> class Insertion
  {
  public:
    explicit Insertion (const InsertionInput<dim>     &input,
                        const PeriodicBoundaries<dim> &periodic = {});

    /// The lattice or random fill, avoiding @p existing; refuses (naming
    /// the count reached and the packing fraction) when it cannot place
    /// them all.
    std::vector<ParticleInput<dim>>
    fill (const std::vector<ParticleInput<dim>> &existing);

    /// Pouring: the batch due at @p time (a step of @p dt), avoiding the
    /// particles at @p x with radii @p r; empty when none is due.
    std::vector<ParticleInput<dim>>
    pour (const double                           time,
          const double                           dt,
          const std::vector<dealii::Point<dim>> &x,
          const std::vector<double>             &r);

    unsigned int
    n_inserted () const;

    /// Random-number state and counters.
    void
    save (CheckpointWriter &out) const;

    void
    load (CheckpointReader &in);

  private:
    std::vector<ParticleInput<dim>>
    lattice (const std::vector<dealii::Point<dim>> &x,
             const std::vector<double>             &r);

    std::vector<ParticleInput<dim>>
    random (const std::vector<dealii::Point<dim>> &x,
            const std::vector<double>             &r,
            const unsigned int                     count,
            const std::string                     &what);

    ParticleInput<dim>
    make_particle (const dealii::Point<dim> &x, const double radius);

    InsertionInput<dim>     input;
    PeriodicBoundaries<dim> periodic;
    std::mt19937_64         rng;
    unsigned int            inserted = 0;
    unsigned long           batches  = 0;
  };
} // namespace demfe::dem

#endif
