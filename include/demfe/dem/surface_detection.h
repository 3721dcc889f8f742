#ifndef demfe_dem_surface_detection_h
#define demfe_dem_surface_detection_h

#include <deal.II/base/point.h>

#include <demfe/dem/surface_mesh.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace demfe::dem
{
  /// A particle closer to a facet than its radius: the geometry of the
  /// contact the law then evaluates.
  template <int dim> struct FacetProximity
  {
    unsigned int            particle;
    unsigned int            surface;
    unsigned int            facet;
    std::array<double, dim> weights;
    dealii::Point<dim>      point;
    /// Unit vector from the contact point to the particle centre.
    dealii::Tensor<1, dim> normal;
    double                 distance;
    /// The weights-interpolated vertex velocity at the contact point.
    dealii::Tensor<1, dim> velocity;
    /// The fraction of a full contact this one counts for: below 1 when its
    /// footprint overlaps that of another contact of the particle with the
    /// same surface (a slightly concave kink), see share_footprints().
    double share = 1.;
  };

  /**
   * @brief Contacts of spheres (discs) with surface meshes: candidate facets
   * from a uniform grid of facet bounding boxes (rebuilt when vertices
   * moved), the closest point of each facet, then de-duplication across
   * edges and vertices. A contact whose closest point lies on an edge or a
   * vertex of its facet (within a length tolerance relative to R) is
   * dropped when another facet containing that edge or vertex is closer to
   * the particle, or as close (within a round-off tolerance relative to R)
   * and of lower index. A flat surface thus gives one contact, a convex
   * ridge one, a concave valley two. The result is sorted by (particle,
   * surface, facet) and does not depend on anything but the input.
   * Before its closest point is computed, a candidate must pass two tests
   * that never reject a contact: the particle's box of half-width R must
   * overlap the facet's bounding box, and its centre must lie within R of
   * the facet's plane (line in 2D); most candidates of a particle in the
   * bulk fail them. The grid lookup is done once per block of particles
   * and kept, like a Verlet list: a block keeps each particle's facets
   * that pass both tests with R + skin at the positions of its last
   * lookup, and looks them up again only when one of its particles moved
   * by more than half the skin (growth of its radius counted in), the
   * particles changed, or a grid was rebuilt. The kept facets are a
   * superset of those the tests pass now, tested again in the same order,
   * so the contacts are the same as with a fresh lookup. Blocks of
   * particles are searched in parallel (TBB through deal.II), each into its
   * own list; the lists are joined in order, so the result does not depend
   * on the number of threads.
   */
  template <int dim> class SurfaceContactDetector
  {
  public:
    /// The contacts of the particles at @p x with radii @p r; candidate
    /// facets are kept for moves of up to @p skin / 2 (>= 0).
    void
    find (const std::vector<dealii::Point<dim>> &x,
          const std::vector<double>             &r,
          const std::vector<SurfaceMesh<dim>>   &surfaces,
          std::vector<FacetProximity<dim>>      &contacts,
          double                                 skin = 0.);

    /// Grid builds so far (for tests).
    std::size_t
    n_builds () const
    {
      return builds;
    }

    /// Grid lookups of a block of particles so far (for tests).
    std::size_t
    n_lookups () const;

  private:
    /// A facet's bounding box and plane (unit normal n, offset n . v_0).
    struct FacetBounds
    {
      dealii::Point<dim>     lower;
      dealii::Point<dim>     upper;
      dealii::Tensor<1, dim> normal;
      double                 offset;
      /// False for a degenerate facet, whose plane is not defined.
      bool has_plane;
    };

    /// Facets per grid cell, as (cell key, facet) pairs sorted by key.
    struct Grid
    {
      std::vector<dealii::Point<dim>>                 vertices;
      std::size_t                                     n_facets = 0;
      dealii::Point<dim>                              lower;
      double                                          cell = 1.;
      std::array<std::int64_t, dim>                   n_cells;
      std::vector<std::pair<std::uint64_t, unsigned>> entries;
      std::vector<FacetBounds>                        bounds;
    };

    void
    update_grid (Grid &g, const SurfaceMesh<dim> &s, const double r_max);

    /// Append to @p facets the facets of @p g that pass both tests at @p x
    /// with @p reach, sorted and unique.
    void
    candidates (const Grid                &g,
                const dealii::Point<dim>  &x,
                const double               reach,
                std::vector<unsigned int> &facets) const;

    /// Whether a facet with bounds @p b passes both tests at @p x.
    static bool
    near (const FacetBounds &b, const dealii::Point<dim> &x, double reach);

    /// The contacts of a block of particles, its kept candidates and the
    /// work space of its search (kept from step to step).
    struct Block
    {
      /// Positions and radii at the last lookup.
      std::vector<dealii::Point<dim>> x_kept;
      std::vector<double>             r_kept;
      /// Candidates of particle k of the block with surface s:
      /// kept[start[k S + s], start[k S + s + 1]).
      std::vector<unsigned int>        start;
      std::vector<unsigned int>        kept;
      std::size_t                      lookups = 0;
      std::vector<unsigned int>        scratch;
      std::vector<FacetProximity<dim>> group;
      std::vector<unsigned char>       feature;
      std::vector<FacetProximity<dim>> contacts;
    };

    /// Look up the candidates of particles [first, last) in the grids.
    void
    look_up (const std::vector<dealii::Point<dim>> &x,
             const std::vector<double>             &r,
             unsigned int                           first,
             unsigned int                           last,
             double                                 skin,
             Block                                 &b) const;

    /// Append the contacts of particle @p i at @p x, radius @p r, with its
    /// kept candidates @p k of the block, to @p b.contacts.
    void
    detect (const unsigned int                   i,
            const unsigned int                   k,
            const dealii::Point<dim>            &x,
            const double                         r,
            const std::vector<SurfaceMesh<dim>> &surfaces,
            Block                               &b) const;

    std::vector<Grid>  grids;
    std::vector<Block> blocks;
    std::size_t        builds = 0;
    /// Grid builds at the last find(): a new build voids every block.
    std::size_t builds_seen = 0;
  };
} // namespace demfe::dem

#endif
