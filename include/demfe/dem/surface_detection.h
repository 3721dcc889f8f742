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
   * bulk fail them. Blocks of particles are searched in parallel (TBB
   * through deal.II), each into its own list; the lists are joined in
   * order, so the result does not depend on the number of threads.
   */
  template <int dim> class SurfaceContactDetector
  {
  public:
    /// The contacts of the particles at @p x with radii @p r.
    void
    find (const std::vector<dealii::Point<dim>> &x,
          const std::vector<double>             &r,
          const std::vector<SurfaceMesh<dim>>   &surfaces,
          std::vector<FacetProximity<dim>>      &contacts);

    /// Grid builds so far (for tests).
    std::size_t
    n_builds () const
    {
      return builds;
    }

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

    void
    candidates (const Grid                &g,
                const dealii::Point<dim>  &x,
                const double               r,
                std::vector<unsigned int> &facets) const;

    /// The contacts of a block of particles, and the work space of its
    /// search (kept from step to step).
    struct Block
    {
      std::vector<unsigned int>        scratch;
      std::vector<FacetProximity<dim>> group;
      std::vector<unsigned char>       feature;
      std::vector<FacetProximity<dim>> contacts;
    };

    /// Append the contacts of particle @p i at @p x, radius @p r, to
    /// @p b.contacts.
    void
    detect (const unsigned int                   i,
            const dealii::Point<dim>            &x,
            const double                         r,
            const std::vector<SurfaceMesh<dim>> &surfaces,
            Block                               &b) const;

    std::vector<Grid>  grids;
    std::vector<Block> blocks;
    std::size_t        builds = 0;
  };
} // namespace demfe::dem

#endif
