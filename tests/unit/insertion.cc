// Insertion (issue 4) and the Walls/Box shorthand.
//  - Radius distributions: 10^4 samples each; the sample mean and standard
//    deviation match the requested ones within 4 standard errors
//    (SE(mean) = s / sqrt(n), SE(s) = sqrt(m4 - s^4) / (2 s sqrt(n)) with
//    the sample's fourth central moment m4). Normal and log-normal are
//    truncated far out (the window keeps 1 - 1e-9 of the mass), so the
//    truncation moves the moments by far less than that.
//  - Random fills in a box (3D, 2D) and a cylinder: exact counts, every
//    particle inside the region, no two overlap (all pairs tested here),
//    the same seed gives the same particles; too many particles are refused
//    with the count reached.
//  - Periodic boxes: a fill of a fully periodic 3D box and of a 2D box
//    periodic along x, then a poured batch into the 3D one: no two
//    particles overlap at their minimum image, and spheres cross every
//    periodic face (none the walled one).
//  - Lattices: cubic 10 x 10 x 10 sites, hexagonal 2D rows of 10 and 9.
//  - Walls/Box with an open top equals the five explicit planes.
//  - Particle files (particle_file_*.csv): a header naming the columns in
//    any order, each positional form (4, 5, 10 and 11 values in 3D; 7 in
//    2D), and one read through a prm after a 'Particle k': every field
//    equals the value written in the file (the same decimal literal, so
//    exactly); absent columns are zero. A 2D file written by
//    write_particle_file() from particles whose indices are not in id
//    order reads back in id order with every double unchanged.
#include "../test_tools.h"

#include <demfe/dem/insertion.h>
#include <demfe/dem/particle_file.h>

#include <filesystem>

using namespace demfe;

namespace
{
  struct Moments
  {
    double mean, deviation, se_mean, se_deviation;
  };

  Moments
  moments (const std::vector<double> &x)
  {
    const double n    = x.size ();
    double       mean = 0.;
    for (const double v : x)
      mean += v / n;
    double m2 = 0., m4 = 0.;
    for (const double v : x)
    {
      m2 += (v - mean) * (v - mean) / n;
      m4 += std::pow (v - mean, 4) / n;
    }
    const double s = std::sqrt (m2);
    return {mean,
            s,
            s / std::sqrt (n),
            std::sqrt (std::max (m4 - m2 * m2, 0.)) / (2. * s * std::sqrt (n))};
  }

  template <int dim>
  dem::InsertionInput<dim>
  random_input (const unsigned int n, const double r_min, const double r_max)
  {
    dem::InsertionInput<dim> in;
    in.method         = dem::InsertionMethod::random;
    in.n_particles    = n;
    in.radius.minimum = r_min;
    in.radius.maximum = r_max;
    in.seed           = 11;
    for (unsigned int d = 0; d < dim; ++d)
      in.region.upper[d] = 1.;
    return in;
  }

  /// Overlapping pairs and particles outside the region, all pairs tested
  /// (touching lattice neighbours may be closer by round-off).
  template <int dim>
  std::pair<unsigned int, unsigned int>
  defects (const std::vector<dem::ParticleInput<dim>> &p,
           const dem::InsertionRegion<dim>            &region)
  {
    unsigned int overlaps = 0, outside = 0;
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      outside += region.contains (p[i].position, p[i].radius) ? 0 : 1;
      for (unsigned int j = i + 1; j < p.size (); ++j)
        overlaps += p[i].position.distance (p[j].position) <
                        (p[i].radius + p[j].radius) * (1. - 1e-12)
                      ? 1
                      : 0;
    }
    return {overlaps, outside};
  }

  template <int dim>
  dealii::Point<dim>
  unit_corner ()
  {
    dealii::Point<dim> x;
    for (unsigned int d = 0; d < dim; ++d)
      x[d] = 1.;
    return x;
  }

  /// Pairs overlapping at their minimum image (all pairs tested), and the
  /// particles whose sphere crosses the lower or upper face along each
  /// axis of the box from the origin to @p upper.
  template <int dim>
  std::pair<unsigned int, std::array<unsigned int, dim>>
  periodic_defects (const std::vector<dem::ParticleInput<dim>> &p,
                    const dem::PeriodicBoundaries<dim>         &periodic,
                    const dealii::Point<dim> &upper = unit_corner<dim> ())
  {
    unsigned int                  overlaps = 0;
    std::array<unsigned int, dim> crossing{};
    for (unsigned int i = 0; i < p.size (); ++i)
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (p[i].position[d] < p[i].radius ||
            p[i].position[d] > upper[d] - p[i].radius)
          ++crossing[d];
      for (unsigned int j = i + 1; j < p.size (); ++j)
        overlaps +=
          periodic.minimum_image (p[j].position - p[i].position).norm () <
              (p[i].radius + p[j].radius) * (1. - 1e-12)
            ? 1
            : 0;
    }
    return {overlaps, crossing};
  }

  template <int dim>
  dem::PeriodicBoundaries<dim>
  unit_periodic_box (const unsigned int n_axes)
  {
    dem::PeriodicBoundaries<dim> periodic;
    for (unsigned int d = 0; d < dim; ++d)
    {
      periodic.axis[d]   = d < n_axes;
      periodic.length[d] = 1.;
    }
    return periodic;
  }

  /// Fill (and for a fully periodic box pour into) the unit box with
  /// @p n_axes periodic axes at a solid fraction where random spheres
  /// often cross the faces.
  template <int dim>
  void
  check_periodic_fill (testing::Checker  &check,
                       const unsigned int n_axes,
                       const unsigned int n)
  {
    const dem::PeriodicBoundaries<dim> periodic =
      unit_periodic_box<dim> (n_axes);
    dem::InsertionInput<dim> in =
      random_input<dim> (n, 0.01 * (dim - 1), 0.02 * (dim - 1));
    auto              p    = dem::Insertion<dim> (in, periodic).fill ({});
    const std::string name = std::to_string (dim) + "D box periodic along " +
                             (n_axes == dim ? "all axes" : "x");
    const auto check_defects = [&] (const std::string &what)
    {
      const auto [overlaps, crossing] = periodic_defects<dim> (p, periodic);
      check.absolute (
        what + ": pairs overlapping at their minimum image", overlaps, 0., 0.);
      for (unsigned int d = 0; d < dim; ++d)
      {
        const std::string axis (1, "xyz"[d]);
        if (periodic.axis[d])
          check.is_true (what + ": spheres cross the periodic faces along " +
                           axis + " (" + std::to_string (crossing[d]) + ")",
                         crossing[d] > 0);
        else
          check.absolute (what + ": spheres crossing the walled faces along " +
                            axis,
                          crossing[d],
                          0.,
                          0.);
      }
    };
    check.absolute (name + ": particles placed", p.size (), n, 0.);
    check_defects (name);
    if (n_axes < dim)
      return;
    in.interval            = 0.01;
    in.particles_per_batch = n / 4;
    in.n_particles         = n / 4;
    std::vector<dealii::Point<dim>> x;
    std::vector<double>             r;
    for (const auto &q : p)
    {
      x.push_back (q.position);
      r.push_back (q.radius);
    }
    const auto batch = dem::Insertion<dim> (in, periodic).pour (0., 1e-3, x, r);
    check.absolute (name + ": poured particles", batch.size (), n / 4, 0.);
    p.insert (p.end (), batch.begin (), batch.end ());
    check_defects (name + ", with a poured batch");
  }

  template <int dim>
  void
  check_fill (testing::Checker               &check,
              const std::string              &name,
              const dem::InsertionInput<dim> &in)
  {
    const auto p         = dem::Insertion<dim> (in).fill ({});
    const auto again     = dem::Insertion<dim> (in).fill ({});
    const auto [ov, out] = defects<dim> (p, in.region);
    bool reproduced      = again.size () == p.size ();
    for (unsigned int i = 0; reproduced && i < p.size (); ++i)
      reproduced =
        p[i].position == again[i].position && p[i].radius == again[i].radius;
    check.absolute (name + ": particles placed", p.size (), in.n_particles, 0.);
    check.absolute (name + ": overlapping pairs", ov, 0., 0.);
    check.absolute (name + ": particles outside the region", out, 0., 0.);
    check.is_true (name + ": the same seed gives the same particles",
                   reproduced);
  }
  /// A particle read from a file against the values written there.
  template <int dim>
  bool
  read_as (const dem::ParticleInput<dim> &p,
           const dealii::Point<dim>      &x,
           const double                   r,
           const dealii::Tensor<1, dim>  &v,
           const dem::AngularVector<dim>  omega,
           const unsigned int             material)
  {
    const bool same = p.radius == r && p.material == material &&
                      p.angular_velocity == omega && p.temperature == 293.15 &&
                      p.motion == dem::PrescribedMotion::free;
    return same && p.position == x && p.velocity == v;
  }

  void
  check_particle_files (testing::Checker  &check,
                        const std::string &scenes,
                        const std::string &output)
  {
    const auto header = dem::read_particle_file<3> (
      scenes + "/particle_file_header.csv", "test", 2, 293.15);
    check.absolute ("header file: particles", header.size (), 2., 0.);
    check.is_true (
      "header file (material; r; Z; x; y; vz; wx; wy; wz): line 1 as written, "
      "vx = vy = 0",
      header.size () == 2 &&
        read_as<3> (header[0],
                    dealii::Point<3> (0.25, -0.125, 0.5),
                    0.002,
                    dealii::Tensor<1, 3> ({0., 0., -3.5}),
                    dem::AngularVector<3> ({10., -20., 30.}),
                    1));
    check.is_true ("header file: line 2 at rest, material 0",
                   header.size () == 2 &&
                     read_as<3> (header[1],
                                 dealii::Point<3> (0.2, 0.3, 0.1),
                                 0.001,
                                 dealii::Tensor<1, 3> (),
                                 dem::AngularVector<3> (),
                                 0));

    const auto positional = dem::read_particle_file<3> (
      scenes + "/particle_file_positional.csv", "test", 2, 293.15);
    const dealii::Point<3>      x (0.1, 0.2, 0.3);
    const dealii::Tensor<1, 3>  v ({1.5, -2.5, 0.75}), rest;
    const dem::AngularVector<3> omega ({4., -5., 6.});
    check.is_true (
      "positional file: 4, 5, 10 and 11 values give x y z r, + material, "
      "+ v omega, + both",
      positional.size () == 4 &&
        read_as<3> (positional[0], x, 0.01, rest, {}, 0) &&
        read_as<3> (positional[1], x, 0.01, rest, {}, 1) &&
        read_as<3> (positional[2], x, 0.01, v, omega, 0) &&
        read_as<3> (positional[3], x, 0.01, v, omega, 1));

    const auto plane = dem::read_particle_file<2> (
      scenes + "/particle_file_2d.csv", "test", 2, 293.15);
    check.is_true ("2D file: x y r vx vy wz material",
                   plane.size () == 1 &&
                     read_as<2> (plane[0],
                                 dealii::Point<2> (0.1, 0.2),
                                 0.01,
                                 dealii::Tensor<1, 2> ({1.5, -2.5}),
                                 dem::AngularVector<2> ({7.}),
                                 1));

    // The writer's 2D form read back: in the order of the ids, not of the
    // indices, and every double as it was (17 digits).
    dem::Particles<2> written;
    written.add (dealii::Point<2> (0.1, 1. / 3.),
                 0.01,
                 2500.,
                 0.01,
                 1,
                 dealii::Tensor<1, 2> ({M_PI, -2.5e-17}),
                 dem::AngularVector<2> ({7.}));
    written.add (dealii::Point<2> (-2e-7, 5.),
                 std::sqrt (2.) * 1e-3,
                 2500.,
                 0.01,
                 0,
                 dealii::Tensor<1, 2> (),
                 dem::AngularVector<2> ({-1e300}));
    written.reorder ({1, 0});
    std::filesystem::create_directories (output);
    dem::write_particle_file<2> (output + "/written_2d.csv",
                                 written,
                                 written.velocity,
                                 written.angular_velocity);
    const auto again = dem::read_particle_file<2> (
      output + "/written_2d.csv", "test", 2, 293.15);
    check.is_true ("2D file written and read back: id order, the same doubles",
                   again.size () == 2 &&
                     read_as<2> (again[0],
                                 dealii::Point<2> (0.1, 1. / 3.),
                                 0.01,
                                 dealii::Tensor<1, 2> ({M_PI, -2.5e-17}),
                                 dem::AngularVector<2> ({7.}),
                                 1) &&
                     read_as<2> (again[1],
                                 dealii::Point<2> (-2e-7, 5.),
                                 std::sqrt (2.) * 1e-3,
                                 dealii::Tensor<1, 2> (),
                                 dem::AngularVector<2> ({-1e300}),
                                 0));

    // Through a prm: after its 'Particle 0', the path relative to the prm.
    const auto scene =
      dem::read_scene_parameters<3> (scenes + "/particle_file.prm");
    check.is_true ("prm with a particle file: Particle 0, then the file's "
                   "two, the first moving and spinning",
                   scene.particles.size () == 3 &&
                     scene.particles[0].radius == 0.003 &&
                     read_as<3> (scene.particles[1],
                                 dealii::Point<3> (0.25, -0.125, 0.5),
                                 0.002,
                                 dealii::Tensor<1, 3> ({0., 0., -3.5}),
                                 dem::AngularVector<3> ({10., -20., 30.}),
                                 1));
  }
} // namespace

int
main (int argc, char **argv)
{
  return testing::guarded_main (
    [&] ()
    {
      AssertThrow (
        argc == 3,
        dealii::ExcMessage ("usage: test_insertion <scene dir> <output dir>"));
      const std::string      scenes = argv[1];
      testing::Checker       check;
      constexpr unsigned int n = 10000;
      using Kind               = dem::RadiusDistribution::Kind;

      // Radius distributions against their requested moments.
      const auto distribution = [&] (const std::string             &name,
                                     const dem::RadiusDistribution &r,
                                     const double                   mean,
                                     const double                   deviation)
      {
        std::mt19937_64     rng (5);
        std::vector<double> x;
        for (unsigned int k = 0; k < n; ++k)
          x.push_back (r.sample (rng));
        const Moments m = moments (x);
        check.absolute (name + ": mean radius (4 standard errors)",
                        m.mean,
                        mean,
                        4. * m.se_mean);
        check.absolute (name + ": standard deviation (4 standard errors)",
                        m.deviation,
                        deviation,
                        4. * m.se_deviation);
        check.is_true (
          name + ": all samples in [min, max]",
          *std::min_element (x.begin (), x.end ()) >= r.smallest () &&
            *std::max_element (x.begin (), x.end ()) <= r.largest ());
        return x;
      };
      {
        dem::RadiusDistribution r;
        r.kind    = Kind::uniform;
        r.minimum = 1e-3;
        r.maximum = 2e-3;
        distribution ("uniform", r, 1.5e-3, 1e-3 / std::sqrt (12.));
      }
      {
        dem::RadiusDistribution r;
        r.kind               = Kind::normal;
        r.mean               = 1e-3;
        r.standard_deviation = 1e-4;
        r.minimum            = 1e-3 - 6.1e-4;
        r.maximum            = 1e-3 + 6.1e-4;
        distribution ("normal", r, 1e-3, 1e-4);
      }
      {
        dem::RadiusDistribution r;
        r.kind               = Kind::log_normal;
        r.mean               = 1e-3;
        r.standard_deviation = 3e-4;
        r.minimum            = 1e-5;
        r.maximum            = 1e-2;
        distribution ("log-normal", r, 1e-3, 3e-4);
      }
      {
        // Number fractions 0.2, 0.5, 0.3 of radii 1, 2, 3 mm: mean 2.1 mm,
        // variance 4.9 - 4.41 = 0.49 mm^2.
        dem::RadiusDistribution r;
        r.kind      = Kind::discrete;
        r.radii     = {1e-3, 2e-3, 3e-3};
        r.fractions = {0.2, 0.5, 0.3};
        const std::vector<double> x =
          distribution ("discrete", r, 2.1e-3, 0.7e-3);
        for (unsigned int k = 0; k < 3; ++k)
        {
          const double f = std::count (x.begin (), x.end (), r.radii[k]) /
                           static_cast<double> (n);
          const double p = r.fractions[k];
          check.absolute ("discrete: number fraction of radius " +
                            std::to_string (k) + " (4 standard errors)",
                          f,
                          p,
                          4. * std::sqrt (p * (1. - p) / n));
        }
      }

      // Random fills.
      check_fill<3> (check, "box 3D", random_input<3> (2000, 0.01, 0.03));
      check_fill<2> (check, "box 2D", random_input<2> (1000, 0.005, 0.015));
      {
        dem::InsertionInput<3> in = random_input<3> (1000, 0.01, 0.03);
        in.region.cylinder        = true;
        in.region.base            = dealii::Point<3> (0.5, 0.5, 0.);
        in.region.radius          = 0.5;
        in.region.height          = 1.;
        check_fill<3> (check, "cylinder 3D", in);
      }
      {
        // 10^4 balls of R = 0.05 would fill 5.2 times the unit box.
        dem::InsertionInput<3> in = random_input<3> (10000, 0.05, 0.05);
        in.max_attempts           = 200;
        std::string message;
        try
        {
          dem::Insertion<3> (in).fill ({});
        }
        catch (const std::exception &e)
        {
          message = core::message_of (e);
        }
        const std::size_t start = message.find ("Insertion:");
        check.is_true (
          "an impossible count is refused with the count "
          "reached and the packing fraction: " +
            (start == std::string::npos ? message : message.substr (start)),
          message.find ("could be placed") != std::string::npos &&
            message.find ("packing fraction") != std::string::npos);
      }

      check_periodic_fill<3> (check, 3, 1200);
      check_periodic_fill<2> (check, 1, 500);
      {
        // The same through the prm: Walls/Box periodic along x and y.
        const auto s =
          dem::read_scene_parameters<3> (scenes + "/periodic_fill.prm");
        const std::string name          = "periodic_fill.prm";
        const auto [overlaps, crossing] = periodic_defects<3> (
          s.particles, s.periodic, dealii::Point<3> (0.04, 0.04, 0.02));
        check.absolute (name + ": particles", s.particles.size (), 300., 0.);
        check.absolute (name + ": pairs overlapping at their minimum image",
                        overlaps,
                        0.,
                        0.);
        check.is_true (name +
                         ": spheres cross the periodic faces along x "
                         "and y (" +
                         std::to_string (crossing[0]) + ", " +
                         std::to_string (crossing[1]) + ")",
                       crossing[0] > 0 && crossing[1] > 0);
        check.absolute (name + ": spheres crossing the walled faces along z",
                        crossing[2],
                        0.,
                        0.);
      }

      // Lattices: R = 0.05, spacing 0.1 in the unit box: cubic 10^3 sites;
      // hexagonal 2D rows at y = 0.05 + k 0.0866 (k = 0..10), even rows 10
      // sites, odd rows (shifted by 0.05) 9: 6 x 10 + 5 x 9 = 105.
      {
        dem::InsertionInput<3> in = random_input<3> (0, 0.05, 0.05);
        in.method                 = dem::InsertionMethod::lattice;
        const auto p              = dem::Insertion<3> (in).fill ({});
        check.absolute ("cubic lattice: sites", p.size (), 1000., 0.);
        check.absolute ("cubic lattice: overlapping pairs",
                        defects<3> (p, in.region).first,
                        0.,
                        0.);
        in.n_particles = 1001;
        bool refused   = false;
        try
        {
          dem::Insertion<3> (in).fill ({});
        }
        catch (const std::exception &e)
        {
          refused =
            core::message_of (e).find ("1000 free sites") != std::string::npos;
        }
        check.is_true ("cubic lattice: 1001 particles are refused", refused);
        dem::InsertionInput<2> hex = random_input<2> (0, 0.05, 0.05);
        hex.method                 = dem::InsertionMethod::lattice;
        hex.hexagonal              = true;
        const auto q               = dem::Insertion<2> (hex).fill ({});
        check.absolute ("hexagonal 2D lattice: sites", q.size (), 105., 0.);
        check.absolute ("hexagonal 2D lattice: overlapping pairs",
                        defects<2> (q, hex.region).first,
                        0.,
                        0.);
      }

      // Walls/Box with an open top against the five planes written out.
      {
        const auto box =
          dem::read_scene_parameters<3> (scenes + "/box_walls.prm");
        const auto explicit_planes =
          dem::read_scene_parameters<3> (scenes + "/box_walls_explicit.prm");
        bool same = box.walls.size () == explicit_planes.walls.size ();
        for (unsigned int w = 0; same && w < box.walls.size (); ++w)
          same = box.walls[w].point == explicit_planes.walls[w].point &&
                 box.walls[w].normal == explicit_planes.walls[w].normal &&
                 box.walls[w].material == explicit_planes.walls[w].material;
        check.is_true ("Walls/Box with an open top equals the 5 explicit "
                       "planes (" +
                         std::to_string (box.walls.size ()) + " walls)",
                       same && box.walls.size () == 5);
      }
      check_particle_files (check, scenes, argv[2]);
      return check.exit_code ();
    });
}
