#include <deal.II/base/parallel.h>

#include <demfe/dem/facet_geometry.h>
#include <demfe/dem/surface_detection.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace demfe::dem
{
  namespace
  {
    /// A closest point nearer than this (times R) to an edge of its facet
    /// lies on that edge: the square of it, 5e-11 R, separates the
    /// distances of neighbouring facets well above round-off.
    constexpr double feature_tolerance = 1e-5;

    /// Distances to two facets closer than this (times R) are equal.
    constexpr double distance_tolerance = 1e-12;

    /// Cells per direction stay below this, so that keys fit 64 bits.
    constexpr double max_cells = 1 << 20;

    /// The bounding-box and plane tests reject a candidate only when it is
    /// farther than R (1 + this): one computed differently from the closest
    /// point's distance must not decide a contact at R by round-off.
    constexpr double reject_margin = 1e-9;

    /// Footprint radius of a contact of a particle of radius @p r with a
    /// plane at overlap @p delta: the Hertz contact radius, a^2 = R* h
    /// (eq. 92, R* = r against a plane), also the length scale in 2D.
    double
    footprint (const double r, const double delta)
    {
      return std::sqrt (r * delta);
    }

    /// Contacts of one particle with one surface, contacts [first, end):
    /// where their footprints overlap, both count the same material. At a
    /// slightly concave kink the particle overlaps both facets by almost
    /// the same depth, and counting both doubles the force. Contact c keeps
    /// the share delta_c / (delta_c + sum_o g_co delta_o), with
    /// g_co = max(0, 1 - |x_c - x_o| / (a_c + a_o)) for normals less than
    /// 90 degrees apart (a the footprint radius, x the contact point): two
    /// coincident footprints of equal overlap count once together; apart
    /// (a V-groove) or alone, a contact counts fully; and the share varies
    /// continuously as contacts appear, move and vanish.
    template <int dim>
    void
    share_footprints (std::vector<FacetProximity<dim>> &contacts,
                      const std::size_t                 first,
                      const double                      r)
    {
      for (std::size_t c = first; c < contacts.size (); ++c)
      {
        const double delta_c = r - contacts[c].distance;
        const double a_c     = footprint (r, delta_c);
        double       sum     = delta_c;
        for (std::size_t o = first; o < contacts.size (); ++o)
        {
          if (o == c || contacts[c].normal * contacts[o].normal <= 0.)
            continue;
          const double delta_o = r - contacts[o].distance;
          const double g =
            1. - (contacts[c].point - contacts[o].point).norm () /
                   (a_c + footprint (r, delta_o));
          if (g > 0.)
            sum += g * delta_o;
        }
        contacts[c].share = delta_c / sum;
      }
    }

    template <int dim>
    std::array<dealii::Point<dim>, dim>
    corners (const SurfaceMesh<dim> &s, const unsigned int f)
    {
      std::array<dealii::Point<dim>, dim> v;
      for (unsigned int a = 0; a < dim; ++a)
        v[a] = s.vertices[s.facets[f][a]];
      return v;
    }
  } // namespace

  template <int dim>
  void
  SurfaceContactDetector<dim>::update_grid (Grid                   &g,
                                            const SurfaceMesh<dim> &s,
                                            const double            r_max)
  {
    if (g.n_facets == s.facets.size () && g.vertices == s.vertices)
      return;
    ++builds;
    g.vertices = s.vertices;
    g.n_facets = s.facets.size ();
    g.entries.clear ();
    if (s.vertices.empty ())
      return;
    dealii::Point<dim> upper = s.vertices[0];
    g.lower                  = upper;
    for (const dealii::Point<dim> &v : s.vertices)
      for (unsigned int d = 0; d < dim; ++d)
      {
        g.lower[d] = std::min (g.lower[d], v[d]);
        upper[d]   = std::max (upper[d], v[d]);
      }
    double mean_extent = 0., extent = 0.;
    for (unsigned int f = 0; f < s.facets.size (); ++f)
    {
      const auto v = corners (s, f);
      double     e = 0.;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const auto [lo, hi] = std::minmax ({v[0][d], v[1][d], v[dim - 1][d]});
        e                   = std::max (e, hi - lo);
      }
      mean_extent += e / s.facets.size ();
    }
    for (unsigned int d = 0; d < dim; ++d)
      extent = std::max (extent, upper[d] - g.lower[d]);
    g.bounds.resize (s.facets.size ());
    for (unsigned int f = 0; f < s.facets.size (); ++f)
    {
      const auto   v = corners (s, f);
      FacetBounds &b = g.bounds[f];
      for (unsigned int d = 0; d < dim; ++d)
        std::tie (b.lower[d], b.upper[d]) =
          std::minmax ({v[0][d], v[1][d], v[dim - 1][d]});
      b.normal    = facet_normal (v);
      b.has_plane = std::isfinite (b.normal.norm_square ());
      b.offset    = b.has_plane ? b.normal * v[0] : 0.;
    }
    g.cell = std::max ({mean_extent, 2. * r_max, extent / max_cells});
    if (g.cell == 0.)
      g.cell = 1.;
    for (unsigned int d = 0; d < dim; ++d)
      g.n_cells[d] =
        static_cast<std::int64_t> ((upper[d] - g.lower[d]) / g.cell) + 1;

    for (unsigned int f = 0; f < s.facets.size (); ++f)
    {
      const auto                    v = corners (s, f);
      std::array<std::int64_t, dim> lo, hi;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const auto [a, b] = std::minmax ({v[0][d], v[1][d], v[dim - 1][d]});
        lo[d] =
          std::min<std::int64_t> ((a - g.lower[d]) / g.cell, g.n_cells[d] - 1);
        hi[d] =
          std::min<std::int64_t> ((b - g.lower[d]) / g.cell, g.n_cells[d] - 1);
      }
      std::array<std::int64_t, dim> c = lo;
      while (true)
      {
        std::uint64_t key = 0;
        for (int d = dim - 1; d >= 0; --d)
          key = key * g.n_cells[d] + c[d];
        g.entries.emplace_back (key, f);
        unsigned int d = 0;
        for (; d < dim && ++c[d] > hi[d]; ++d)
          c[d] = lo[d];
        if (d == dim)
          break;
      }
    }
    std::sort (g.entries.begin (), g.entries.end ());
  }

  template <int dim>
  bool
  SurfaceContactDetector<dim>::near (const FacetBounds        &b,
                                     const dealii::Point<dim> &x,
                                     const double              reach)
  {
    // Farther than reach from the facet's box or plane: no contact.
    bool inside = true;
    for (unsigned int d = 0; d < dim; ++d)
      inside = inside && x[d] > b.lower[d] - reach && x[d] < b.upper[d] + reach;
    return inside &&
           (!b.has_plane || std::abs (b.normal * x - b.offset) < reach);
  }

  template <int dim>
  void
  SurfaceContactDetector<dim>::candidates (
    const Grid                &g,
    const dealii::Point<dim>  &x,
    const double               reach,
    std::vector<unsigned int> &facets) const
  {
    if (g.entries.empty ())
      return;
    const std::size_t             first = facets.size ();
    std::array<std::int64_t, dim> lo, hi;
    for (unsigned int d = 0; d < dim; ++d)
    {
      const double a = std::floor ((x[d] - reach - g.lower[d]) / g.cell);
      const double b = std::floor ((x[d] + reach - g.lower[d]) / g.cell);
      if (b < 0. || a >= g.n_cells[d])
        return;
      lo[d] = std::max (0., a);
      hi[d] = std::min<double> (b, g.n_cells[d] - 1);
    }
    std::array<std::int64_t, dim> c = lo;
    while (true)
    {
      std::uint64_t key = 0;
      for (int d = dim - 1; d >= 0; --d)
        key = key * g.n_cells[d] + c[d];
      for (auto e = std::lower_bound (
             g.entries.begin (), g.entries.end (), std::make_pair (key, 0u));
           e != g.entries.end () && e->first == key;
           ++e)
        if (near (g.bounds[e->second], x, reach))
          facets.push_back (e->second);
      unsigned int d = 0;
      for (; d < dim && ++c[d] > hi[d]; ++d)
        c[d] = lo[d];
      if (d == dim)
        break;
    }
    std::sort (facets.begin () + first, facets.end ());
    facets.erase (std::unique (facets.begin () + first, facets.end ()),
                  facets.end ());
  }

  template <int dim>
  void
  SurfaceContactDetector<dim>::look_up (
    const std::vector<dealii::Point<dim>> &x,
    const std::vector<double>             &r,
    const unsigned int                     first,
    const unsigned int                     last,
    const double                           skin,
    Block                                 &b) const
  {
    ++b.lookups;
    b.x_kept.assign (x.begin () + first, x.begin () + last);
    b.r_kept.assign (r.begin () + first, r.begin () + last);
    b.start.clear ();
    b.kept.clear ();
    for (unsigned int i = first; i < last; ++i)
      for (const Grid &g : grids)
      {
        b.start.push_back (b.kept.size ());
        candidates (g, x[i], r[i] * (1. + reject_margin) + skin, b.kept);
      }
    b.start.push_back (b.kept.size ());
  }

  template <int dim>
  void
  SurfaceContactDetector<dim>::detect (
    const unsigned int                   i,
    const unsigned int                   k,
    const dealii::Point<dim>            &x,
    const double                         r,
    const std::vector<SurfaceMesh<dim>> &surfaces,
    Block                               &b) const
  {
    constexpr unsigned char interior = (1u << dim) - 1;
    const double            reach    = r * (1. + reject_margin);
    for (unsigned int s = 0; s < surfaces.size (); ++s)
    {
      const SurfaceMesh<dim> &mesh = surfaces[s];
      // The kept candidates that pass the tests now: those a fresh lookup
      // would give, in the same order.
      b.scratch.clear ();
      const unsigned int n = k * surfaces.size () + s;
      for (unsigned int c = b.start[n]; c < b.start[n + 1]; ++c)
        if (near (grids[s].bounds[b.kept[c]], x, reach))
          b.scratch.push_back (b.kept[c]);
      b.group.clear ();
      b.feature.clear ();
      for (const unsigned int f : b.scratch)
      {
        const auto             v        = corners (mesh, f);
        const FacetPoint<dim>  fp       = closest_point (v, x);
        dealii::Tensor<1, dim> d        = x - fp.point;
        const double           distance = d.norm ();
        if (distance >= r)
          continue;
        dealii::Tensor<1, dim> velocity;
        if (!mesh.velocities.empty ())
          for (unsigned int a = 0; a < dim; ++a)
            velocity += fp.weights[a] * mesh.velocities[mesh.facets[f][a]];
        b.group.push_back ({i,
                            s,
                            f,
                            fp.weights,
                            fp.point,
                            distance > 0. ? d / distance : facet_normal (v),
                            distance,
                            velocity});
        // The vertices whose weight is not negligible span the feature
        // (facet, edge or vertex) the closest point lies on.
        const auto    h    = vertex_heights (v);
        unsigned char mask = 0;
        for (unsigned int a = 0; a < dim; ++a)
          if (fp.weights[a] * h[a] > feature_tolerance * r)
            mask |= 1u << a;
        b.feature.push_back (mask);
      }
      const std::size_t first = b.contacts.size ();
      for (unsigned int c = 0; c < b.group.size (); ++c)
      {
        const FacetProximity<dim> &self    = b.group[c];
        bool                       dropped = false;
        for (unsigned int o = 0; o < b.group.size () && !dropped; ++o)
        {
          if (b.feature[c] == interior)
            break;
          const FacetProximity<dim> &other = b.group[o];
          if (o == c)
            continue;
          bool shares = true;
          for (unsigned int a = 0; a < dim; ++a)
            if (b.feature[c] & (1u << a))
            {
              const auto &of = mesh.facets[other.facet];
              shares &= std::find (of.begin (),
                                   of.end (),
                                   mesh.facets[self.facet][a]) != of.end ();
            }
          const double tolerance = distance_tolerance * r;
          dropped                = shares &&
                    (other.distance < self.distance - tolerance ||
                     (std::abs (other.distance - self.distance) <= tolerance &&
                      other.facet < self.facet));
        }
        if (!dropped)
          b.contacts.push_back (self);
      }
      if (b.contacts.size () > first + 1)
        share_footprints (b.contacts, first, r);
    }
  }

  template <int dim>
  void
  SurfaceContactDetector<dim>::find (
    const std::vector<dealii::Point<dim>> &x,
    const std::vector<double>             &r,
    const std::vector<SurfaceMesh<dim>>   &surfaces,
    std::vector<FacetProximity<dim>>      &contacts,
    const double                           skin)
  {
    contacts.clear ();
    const bool new_surfaces = grids.size () != surfaces.size ();
    grids.resize (surfaces.size ());
    const double r_max =
      r.empty () ? 0. : *std::max_element (r.begin (), r.end ());
    for (unsigned int s = 0; s < surfaces.size (); ++s)
      update_grid (grids[s], surfaces[s], r_max);
    const bool voided = new_surfaces || builds != builds_seen;
    builds_seen       = builds;

    // Each particle on its own: threads do not change what is found.
    constexpr unsigned int block_size = 256;
    blocks.resize ((x.size () + block_size - 1) / block_size);
    const double half_skin = 0.5 * skin;
    dealii::parallel::apply_to_subranges (
      0u,
      static_cast<unsigned int> (blocks.size ()),
      [&] (const unsigned int begin, const unsigned int end)
      {
        for (unsigned int k = begin; k < end; ++k)
        {
          Block &b = blocks[k];
          b.contacts.clear ();
          const unsigned int first = k * block_size;
          const unsigned int last =
            std::min<std::size_t> ((k + 1) * block_size, x.size ());
          // A particle still finds its facets among the kept ones while its
          // move plus its growth stays within half the skin.
          bool kept = !voided && b.x_kept.size () == last - first;
          for (unsigned int i = first; kept && i < last; ++i)
          {
            const double grown = std::max (r[i] - b.r_kept[i - first], 0.);
            const double room  = half_skin - grown;
            kept               = room >= 0. &&
                   (x[i] - b.x_kept[i - first]).norm_square () <= room * room;
          }
          if (!kept)
            look_up (x, r, first, last, skin, b);
          for (unsigned int i = first; i < last; ++i)
            detect (i, i - first, x[i], r[i], surfaces, b);
        }
      },
      1);
    for (const Block &b : blocks)
      contacts.insert (contacts.end (), b.contacts.begin (), b.contacts.end ());
  }

  template <int dim>
  std::size_t
  SurfaceContactDetector<dim>::n_lookups () const
  {
    std::size_t n = 0;
    for (const Block &b : blocks)
      n += b.lookups;
    return n;
  }

  template class SurfaceContactDetector<2>;
  template class SurfaceContactDetector<3>;
} // namespace demfe::dem
