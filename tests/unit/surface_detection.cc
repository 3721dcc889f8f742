// Contact detection with surface meshes (doc/walls.md): over a flat
// triangle mesh and a straight polyline a particle has exactly one contact
// wherever it is (facet interiors, edges, vertices of six triangles, points
// within round-off of them), at the analytic foot point and distance; a
// convex ridge gives one contact, a concave valley two; at a slightly
// concave kink the two contacts share their footprint and count once;
// candidates kept between steps give the same contacts as a fresh search.
#include "checker.h"

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/surface_detection.h>

#include <algorithm>
#include <random>

using namespace demfe;

namespace
{
  /// n x n squares of side a from the origin in z = 0, split along the
  /// diagonal of increasing x and y.
  dem::SurfaceMesh<3>
  flat_mesh (const unsigned int n, const double a)
  {
    dem::SurfaceMesh<3> m;
    m.material = 0;
    for (unsigned int j = 0; j <= n; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        m.vertices.emplace_back (i * a, j * a, 0.);
    const auto v = [n] (const unsigned int i, const unsigned int j)
    { return j * (n + 1) + i; };
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
      {
        m.facets.push_back ({{v (i, j), v (i + 1, j), v (i + 1, j + 1)}});
        m.facets.push_back ({{v (i, j), v (i + 1, j + 1), v (i, j + 1)}});
      }
    return m;
  }
} // namespace

int
main ()
{
  return testing::guarded_main (
    [] ()
    {
      testing::Checker                       check;
      const double                           a = 0.01, R = 0.004, z = 0.0039;
      const std::vector<dem::SurfaceMesh<3>> flat{flat_mesh (6, a)};
      std::vector<dealii::Point<3>>          x;
      // Vertices, edge midpoints, diagonal points, and random points, some
      // moved by round-off from the edges.
      for (unsigned int i = 2; i <= 4; ++i)
        for (unsigned int j = 2; j <= 4; ++j)
        {
          x.emplace_back (i * a, j * a, z);
          x.emplace_back ((i + 0.5) * a, j * a, z);
          x.emplace_back (i * a, (j + 0.5) * a, z);
          x.emplace_back ((i + 0.5) * a, (j + 0.5) * a, z);
          x.emplace_back (i * a * (1. + 1e-15), j * a * (1. - 1e-15), z);
        }
      std::mt19937                           random (7);
      std::uniform_real_distribution<double> u (2. * a, 4. * a);
      for (unsigned int k = 0; k < 2000; ++k)
        x.emplace_back (u (random), u (random), z);
      const std::vector<double>           r (x.size (), R);
      dem::SurfaceContactDetector<3>      detector;
      std::vector<dem::FacetProximity<3>> found;
      detector.find (x, r, flat, found);
      std::vector<unsigned int> per_particle (x.size (), 0);
      double                    worst_point = 0., worst_weights = 0.;
      for (const auto &c : found)
      {
        ++per_particle[c.particle];
        const dealii::Point<3> foot (x[c.particle][0], x[c.particle][1], 0.);
        worst_point = std::max (worst_point, (c.point - foot).norm ());
        worst_weights =
          std::max (worst_weights,
                    std::abs (c.weights[0] + c.weights[1] + c.weights[2] - 1.));
      }
      check.is_true (
        "flat triangle mesh: one contact for each of " +
          std::to_string (x.size ()) + " positions",
        *std::min_element (per_particle.begin (), per_particle.end ()) == 1 &&
          *std::max_element (per_particle.begin (), per_particle.end ()) == 1);
      check.absolute ("flat triangle mesh: contact point = foot point [m]",
                      worst_point,
                      0.,
                      1e-16);
      check.absolute (
        "flat triangle mesh: weights sum to 1", worst_weights, 0., 1e-15);

      // A straight polyline of unequal segments, and a ridge and a valley.
      const auto polyline = [] (const std::vector<dealii::Point<2>> &p)
      {
        dem::SurfaceMesh<2> m;
        m.material = 0;
        m.vertices = p;
        for (unsigned int k = 0; k + 1 < p.size (); ++k)
          m.facets.push_back ({{k, k + 1}});
        return std::vector<dem::SurfaceMesh<2>>{m};
      };
      const auto straight =
        polyline ({{0., 0.}, {0.013, 0.}, {0.02, 0.}, {0.037, 0.}, {0.05, 0.}});
      std::vector<dealii::Point<2>> y;
      for (const double s : {0.013, 0.02, 0.037, 0.025, 0.013 + 1e-17})
        y.emplace_back (s, z);
      for (unsigned int k = 0; k < 500; ++k)
        y.emplace_back (0.005 + 0.04 * k / 499., z);
      dem::SurfaceContactDetector<2>      detector_2d;
      std::vector<dem::FacetProximity<2>> found_2d;
      detector_2d.find (
        y, std::vector<double> (y.size (), R), straight, found_2d);
      check.is_true ("straight polyline: one contact for each of " +
                       std::to_string (y.size ()) + " positions",
                     found_2d.size () == y.size ());
      const double slope = 0.5;
      for (const double sign : {1., -1.})
      {
        const auto bent = polyline ({{-0.05, sign * 0.05 * slope},
                                     {0., 0.},
                                     {0.05, sign * 0.05 * slope}});
        // Above the kink: touching both faces in the valley, the kink on
        // the ridge.
        const double h =
          sign > 0. ? 0.9 * R * std::sqrt (1. + slope * slope) : 0.9 * R;
        detector_2d.find ({dealii::Point<2> (0., h)}, {R}, bent, found_2d);
        check.is_true (sign > 0. ? "valley: two contacts"
                                 : "ridge: one contact",
                       found_2d.size () == (sign > 0. ? 2u : 1u));
      }

      // A kink of small angle phi under a disc at overlap 0.1 R above its
      // vertex, from convex (phi < 0) through flat to concave (phi > 0).
      // Concave, the disc overlaps both faces by about the same depth; the
      // footprint shares make the two count once together, so the
      // Hertz-type resultant sum share_c delta_c^{3/2} n_c stays within
      // (the share's first-order term) 2 |phi| of the flat one instead of
      // doubling. The valley of slope 0.5 keeps two full contacts.
      const double flat_force = std::pow (0.1 * R, 1.5);
      double       worst_kink = 0.;
      for (const double phi : {-1e-2, -1e-3, -1e-4, 1e-4, 1e-3, 1e-2})
      {
        const double t = std::tan (phi);
        const auto   kink =
          polyline ({{-0.05, 0.05 * t}, {0., 0.}, {0.05, 0.05 * t}});
        detector_2d.find (
          {dealii::Point<2> (0., 0.9 * R)}, {R}, kink, found_2d);
        dealii::Tensor<1, 2> resultant;
        for (const auto &c : found_2d)
          resultant += c.share * std::pow (R - c.distance, 1.5) * c.normal;
        worst_kink = std::max (
          worst_kink,
          (resultant - flat_force * dealii::Tensor<1, 2> ({0., 1.})).norm () /
            (flat_force * std::abs (phi)));
        check.is_true ("kink at phi = " + core::format_number (phi) + ": " +
                         (phi > 0. ? "two contacts" : "one contact"),
                       found_2d.size () == (phi > 0. ? 2u : 1u));
      }
      check.at_most ("kink at |phi| <= 1e-2 rad: |resultant - flat| / (flat "
                     "|phi|)",
                     worst_kink,
                     2.);
      {
        const auto valley =
          polyline ({{-0.05, 0.05 * slope}, {0., 0.}, {0.05, 0.05 * slope}});
        detector_2d.find (
          {dealii::Point<2> (0., 0.9 * R * std::sqrt (1. + slope * slope))},
          {R},
          valley,
          found_2d);
        check.is_true ("valley of slope 0.5 at overlap 0.1 R: two contacts "
                       "of share 1 (their footprints apart)",
                       found_2d.size () == 2 && found_2d[0].share == 1. &&
                         found_2d[1].share == 1.);
      }

      // Kept candidates (a Verlet list of facets): 300 spheres drifting over
      // a bumpy mesh, some growing, the mesh raised R / 2 once, found with a
      // skin of R / 2 by one detector and afresh by a new one every step:
      // the same contacts, bit for bit, with fewer grid lookups. (Keeping
      // the candidates until a move of 2 skins fails the first check.)
      {
        // Bumps of wavelength R and height 0.4 R on facets of R / 6: each
        // sphere touches several bump tops.
        dem::SurfaceMesh<3> bumpy = flat_mesh (96, R / 6.);
        for (dealii::Point<3> &v : bumpy.vertices)
          v[2] = 0.2 * R * std::sin (2. * M_PI * v[0] / R) *
                 std::cos (2. * M_PI * v[1] / R);
        std::vector<dem::SurfaceMesh<3>>       mesh{bumpy};
        std::uniform_real_distribution<double> at (0.01, 0.03), step (-1., 1.);
        std::vector<dealii::Point<3>>          walkers;
        std::vector<double>                    radii;
        for (unsigned int k = 0; k < 300; ++k)
        {
          walkers.emplace_back (at (random), at (random), 0.9 * R);
          radii.push_back (R * (0.8 + 0.4 * k / 299.));
        }
        const double                        skin = 0.5 * R;
        dem::SurfaceContactDetector<3>      kept;
        std::vector<dem::FacetProximity<3>> with_kept, fresh;
        bool                                same       = true;
        std::size_t                         n_contacts = 0;
        const unsigned int                  n_steps    = 200;
        for (unsigned int n = 0; n < n_steps; ++n)
        {
          for (unsigned int k = 0; k < walkers.size (); ++k)
          {
            // A drift of about 6 R in all, across facets, and a jitter.
            walkers[k][0] += 0.03 * R * (1. + 0.5 * step (random));
            walkers[k][1] += 0.005 * R * step (random);
            walkers[k][2] += 0.005 * R * step (random);
            if (k % 7 == 0)
              radii[k] *= 1.002;
          }
          if (n == n_steps / 2)
            for (dealii::Point<3> &v : mesh[0].vertices)
              v[2] += 0.5 * R;
          kept.find (walkers, radii, mesh, with_kept, skin);
          dem::SurfaceContactDetector<3> ().find (walkers, radii, mesh, fresh);
          n_contacts += fresh.size ();
          same = same && with_kept.size () == fresh.size ();
          for (std::size_t c = 0; same && c < fresh.size (); ++c)
            same = with_kept[c].particle == fresh[c].particle &&
                   with_kept[c].facet == fresh[c].facet &&
                   with_kept[c].point == fresh[c].point &&
                   with_kept[c].normal == fresh[c].normal &&
                   with_kept[c].distance == fresh[c].distance &&
                   with_kept[c].share == fresh[c].share;
        }
        check.is_true ("kept candidates: the same " +
                         std::to_string (n_contacts) +
                         " contacts bit for bit as a fresh search, over " +
                         std::to_string (n_steps) + " steps",
                       same && n_contacts > 100 * n_steps);
        const std::size_t block_steps = 2 * n_steps; // 300 = 2 blocks
        check.is_true (
          "kept candidates: " + std::to_string (kept.n_lookups ()) +
            " grid lookups of " + std::to_string (block_steps) +
            " block-steps (at most a quarter)",
          4 * kept.n_lookups () <= block_steps);
      }
      return check.exit_code ();
    });
}
