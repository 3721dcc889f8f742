#include <deal.II/base/exceptions.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/insertion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace demfe::dem
{
  namespace
  {
    /**
     * Cells of edge >= twice the largest radius over the region grown by
     * that radius: a sphere that can touch one inside the region has its
     * centre there, and any overlapping pair sits in adjacent cells. Along
     * a periodic axis the region is grown by twice the largest radius (a
     * centre may lie on the face) and a particle within that distance of a
     * periodic face is also added at its images across the faces, so that
     * the test sees every pair at its minimum image.
     */
    template <int dim> class OverlapGrid
    {
    public:
      OverlapGrid (const InsertionRegion<dim>    &region,
                   const PeriodicBoundaries<dim> &periodic,
                   const double                   largest_radius,
                   const std::size_t              expected)
          : lower (region.lower)
          , edge (2. * largest_radius)
          , reach (2. * largest_radius)
          , periodic (periodic)
      {
        std::array<double, dim> grown;
        for (unsigned int d = 0; d < dim; ++d)
        {
          grown[d] = (periodic.axis[d] ? 2. : 1.) * largest_radius;
          lower[d] -= grown[d];
        }
        const double max_cells = std::max (8. * expected, 4096.);
        for (;;)
        {
          double total = 1.;
          for (unsigned int d = 0; d < dim; ++d)
          {
            const double extent =
              region.upper[d] - region.lower[d] + 2. * grown[d];
            n[d] = static_cast<unsigned int> (
                     std::min (std::floor (extent / edge), 1e6)) +
                   1;
            total *= n[d];
          }
          if (total <= max_cells)
            break;
          edge *= 2.;
        }
        unsigned int total = 1;
        for (unsigned int d = 0; d < dim; ++d)
          total *= n[d];
        cells.resize (total);
      }

      void
      add (const dealii::Point<dim> &x, const double r)
      {
        add_one (x, r);
        if (!periodic.any ())
          return;
        // The images shifted by -1, 0 or +1 period along each periodic
        // axis, where x is near the face that shift crosses.
        unsigned int n_images = 1;
        for (unsigned int d = 0; d < dim; ++d)
          n_images *= 3;
        for (unsigned int m = 1; m < n_images; ++m)
        {
          dealii::Point<dim> image = x;
          bool               near  = true;
          for (unsigned int d = 0, code = m; d < dim; ++d, code /= 3)
          {
            const int shift = static_cast<int> (code % 3) - 1;
            if (shift == 0)
              continue;
            const double face =
              periodic.lower[d] + (shift > 0 ? periodic.length[d] : 0.);
            near = near && periodic.axis[d] && std::abs (x[d] - face) < reach;
            image[d] -= shift * periodic.length[d];
          }
          if (near)
            add_one (image, r);
        }
      }

      bool
      overlaps (const dealii::Point<dim> &x, const double r) const
      {
        std::array<int, dim> c;
        coordinates (x, c);
        std::array<int, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
        for (unsigned int d = 0; d < dim; ++d)
        {
          lo[d] = std::max (c[d] - 1, 0);
          hi[d] = std::min (c[d] + 1, static_cast<int> (n[d]) - 1);
        }
        std::array<int, dim> q;
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i)
            {
              const std::array<int, 3> ijk{{i, j, k}};
              for (unsigned int d = 0; d < dim; ++d)
                q[d] = ijk[d];
              for (const unsigned int p : cells[index (q)])
              {
                const double reach = r + radii[p];
                if ((points[p] - x).norm_square () < reach * reach)
                  return true;
              }
            }
        return false;
      }

    private:
      void
      add_one (const dealii::Point<dim> &x, const double r)
      {
        std::array<int, dim> c;
        if (!coordinates (x, c))
          return; // too far away to touch anything inside the region
        cells[index (c)].push_back (points.size ());
        points.push_back (x);
        radii.push_back (r);
      }

      /// Cell of @p x, clamped; false when @p x is outside the grid.
      bool
      coordinates (const dealii::Point<dim> &x, std::array<int, dim> &c) const
      {
        bool inside = true;
        for (unsigned int d = 0; d < dim; ++d)
        {
          const double s = std::floor ((x[d] - lower[d]) / edge);
          inside         = inside && s >= 0. && s < n[d];
          c[d]           = static_cast<int> (
            std::clamp (s, 0., static_cast<double> (n[d] - 1)));
        }
        return inside;
      }

      std::size_t
      index (const std::array<int, dim> &c) const
      {
        std::size_t k = 0;
        for (int d = dim - 1; d >= 0; --d)
          k = k * n[d] + c[d];
        return k;
      }

      dealii::Point<dim> lower;
      double             edge;
      /// The largest distance at which two centres can overlap.
      double                                 reach;
      PeriodicBoundaries<dim>                periodic;
      std::array<unsigned int, dim>          n;
      std::vector<std::vector<unsigned int>> cells;
      std::vector<dealii::Point<dim>>        points;
      std::vector<double>                    radii;
    };

    template <int dim>
    double
    volume_of (const double r)
    {
      return dim == 2 ? M_PI * r * r : 4. / 3. * M_PI * r * r * r;
    }
  } // namespace

  template <int dim>
  Insertion<dim>::Insertion (const InsertionInput<dim>     &input,
                             const PeriodicBoundaries<dim> &periodic)
      : input (input)
      , periodic (periodic)
      , rng (input.seed)
  {
    InsertionRegion<dim> &region = this->input.region;
    for (unsigned int d = 0; d < dim; ++d)
    {
      const double period_end = periodic.lower[d] + periodic.length[d];
      const double slack      = 1e-12 * periodic.length[d];
      region.whole_period[d] =
        !region.cylinder && periodic.axis[d] &&
        std::abs (region.lower[d] - periodic.lower[d]) <= slack &&
        std::abs (region.upper[d] - period_end) <= slack;
      if (region.whole_period[d])
      {
        region.lower[d] = periodic.lower[d];
        region.upper[d] = period_end;
      }
    }
  }

  template <int dim>
  unsigned int
  Insertion<dim>::n_inserted () const
  {
    return inserted;
  }

  template <int dim>
  ParticleInput<dim>
  Insertion<dim>::make_particle (const dealii::Point<dim> &x,
                                 const double              radius)
  {
    const std::string  zero_function = dim == 2 ? "0; 0" : "0; 0; 0";
    ParticleInput<dim> p;
    p.position = x;
    p.radius   = radius;
    p.velocity = input.velocity;
    if (input.velocity_spread > 0.)
      for (unsigned int d = 0; d < dim; ++d)
        p.velocity[d] += input.velocity_spread * (2. * uniform_01 (rng) - 1.);
    p.material       = input.material;
    p.force          = zero_function;
    p.moment         = dim == 2 ? "0" : zero_function;
    p.motion         = PrescribedMotion::free;
    p.prescribed     = zero_function;
    p.fixed_rotation = false;
    p.temperature    = input.temperature;
    p.heat_source    = "0";
    return p;
  }

  template <int dim>
  std::vector<ParticleInput<dim>>
  Insertion<dim>::fill (const std::vector<ParticleInput<dim>> &existing)
  {
    std::vector<dealii::Point<dim>> x;
    std::vector<double>             r;
    for (const ParticleInput<dim> &p : existing)
    {
      x.push_back (p.position);
      r.push_back (p.radius);
    }
    std::vector<ParticleInput<dim>> added =
      input.method == InsertionMethod::lattice
        ? lattice (x, r)
        : random (x, r, input.n_particles, "'Insertion/Number of particles'");
    inserted += added.size ();
    return added;
  }

  template <int dim>
  std::vector<ParticleInput<dim>>
  Insertion<dim>::pour (const double                           time,
                        const double                           dt,
                        const std::vector<dealii::Point<dim>> &x,
                        const std::vector<double>             &r)
  {
    if (inserted >= input.n_particles ||
        time + 0.5 * dt < batches * input.interval)
      return {};
    const unsigned int count =
      std::min (input.particles_per_batch, input.n_particles - inserted);
    std::vector<ParticleInput<dim>> added =
      random (x,
              r,
              count,
              "batch " + std::to_string (batches) +
                " at t = " + core::format_number (time) +
                " s ('Insertion/Particles per insertion')");
    inserted += added.size ();
    ++batches;
    return added;
  }

  template <int dim>
  std::vector<ParticleInput<dim>>
  Insertion<dim>::lattice (const std::vector<dealii::Point<dim>> &x,
                           const std::vector<double>             &r)
  {
    const InsertionRegion<dim> &region  = input.region;
    const double                largest = input.radius.largest ();
    const double a = input.spacing > 0. ? input.spacing : 2. * largest;
    double       existing_largest = largest;
    for (const double q : r)
      existing_largest = std::max (existing_largest, q);
    OverlapGrid<dim> grid (region, periodic, existing_largest, x.size ());
    for (unsigned int i = 0; i < x.size (); ++i)
      grid.add (x[i], r[i]);

    // Steps between rows and layers; hexagonal rows are staggered by a/2,
    // the B layers of the close packing by (a/2, a/(2 sqrt 3)).
    std::array<double, 3> step{{a, a, a}};
    if (input.hexagonal)
    {
      step[1] = a * std::sqrt (3.) / 2.;
      step[2] = a * std::sqrt (2. / 3.);
    }
    // The sites are counted in doubles first: a region of many spacings
    // would overflow the counts and the memory (about 1 kB per particle).
    constexpr double            max_sites = 1e8;
    std::array<double, 3>       extent{{1., 1., 1.}};
    std::array<unsigned int, 3> count{{1, 1, 1}};
    for (unsigned int d = 0; d < dim; ++d)
      extent[d] =
        std::floor ((region.upper[d] - region.lower[d]) / step[d]) + 2.;
    const double n_sites = extent[0] * extent[1] * extent[2];
    AssertThrow (
      n_sites <= max_sites,
      dealii::ExcMessage (
        "the lattice of spacing " + core::format_number (a) +
        " m ('Insertion/Lattice spacing', 0: the largest diameter) has " +
        core::format_number (n_sites) +
        " sites in the insertion region; allowed: at most " +
        core::format_number (max_sites) +
        " (a larger spacing or a smaller region)"));
    for (unsigned int d = 0; d < dim; ++d)
      count[d] = static_cast<unsigned int> (extent[d]);

    std::vector<ParticleInput<dim>> added;
    const unsigned int              wanted = input.n_particles;
    unsigned int                    sites  = 0;
    for (unsigned int k = 0; k < count[2]; ++k)
      for (unsigned int j = 0; j < count[1]; ++j)
        for (unsigned int i = 0; i < count[0]; ++i)
        {
          const std::array<unsigned int, 3> c{{i, j, k}};
          dealii::Point<dim>                site;
          for (unsigned int d = 0; d < dim; ++d)
            site[d] = region.lower[d] + largest + c[d] * step[d];
          if (input.hexagonal)
          {
            site[0] += (j % 2) * 0.5 * a;
            if (dim == 3 && k % 2 == 1)
            {
              site[0] += 0.5 * a;
              site[1] += a / (2. * std::sqrt (3.));
            }
          }
          // A relative slack so that round-off in the site coordinates
          // does not drop the last row at a face.
          if (!region.contains (site, largest * (1. - 1e-9)) ||
              grid.overlaps (site, largest))
            continue;
          ++sites;
          if (wanted > 0 && added.size () == wanted)
            continue;
          const double radius = input.radius.sample (rng);
          added.push_back (make_particle (site, radius));
        }
    AssertThrow (
      wanted == 0 || added.size () == wanted,
      dealii::ExcMessage ("parameter 'Insertion/Number of particles' = " +
                          std::to_string (wanted) + " is more than the " +
                          std::to_string (sites) +
                          " free sites of the lattice of "
                          "spacing " +
                          core::format_number (a) +
                          " m in the region; allowed range: [0, " +
                          std::to_string (sites) + "]"));
    return added;
  }

  template <int dim>
  std::vector<ParticleInput<dim>>
  Insertion<dim>::random (const std::vector<dealii::Point<dim>> &x,
                          const std::vector<double>             &r,
                          const unsigned int                     count,
                          const std::string                     &what)
  {
    const InsertionRegion<dim> &region  = input.region;
    double                      largest = input.radius.largest ();
    for (const double q : r)
      largest = std::max (largest, q);
    OverlapGrid<dim> grid (region, periodic, largest, x.size () + count);
    for (unsigned int i = 0; i < x.size (); ++i)
      grid.add (x[i], r[i]);

    std::vector<ParticleInput<dim>> added;
    double                          volume = 0.;
    while (added.size () < count)
    {
      const double radius = input.radius.sample (rng);
      bool         placed = false;
      for (unsigned int attempt = 0; attempt < input.max_attempts && !placed;
           ++attempt)
      {
        const dealii::Point<dim> c = region.sample (rng, radius);
        if (grid.overlaps (c, radius))
          continue;
        grid.add (c, radius);
        added.push_back (make_particle (c, radius));
        volume += volume_of<dim> (radius);
        placed = true;
      }
      AssertThrow (
        placed,
        dealii::ExcMessage (
          "Insertion: " + what + " asks for " + std::to_string (count) +
          " particles but only " + std::to_string (added.size ()) +
          " could be placed without overlap (packing fraction of those in "
          "the region " +
          core::format_number (volume / region.volume ()) +
          ", 'Insertion/"
          "Maximum attempts' = " +
          std::to_string (input.max_attempts) +
          " per particle); enlarge the region, insert fewer particles or "
          "allow more attempts"));
    }
    return added;
  }

  template <int dim>
  void
  Insertion<dim>::save (CheckpointWriter &out) const
  {
    std::ostringstream state;
    state << rng;
    out.put (state.str ());
    out.put (inserted);
    out.put (batches);
  }

  template <int dim>
  void
  Insertion<dim>::load (CheckpointReader &in)
  {
    std::string state;
    in.get (state);
    std::istringstream engine (state);
    engine >> rng;
    AssertThrow (engine,
                 dealii::ExcMessage ("the checkpoint is inconsistent: "
                                     "bad random-number state"));
    in.get (inserted);
    in.get (batches);
  }

  template class Insertion<2>;
  template class Insertion<3>;
} // namespace demfe::dem
