#ifndef demfe_dem_insertion_input_h
#define demfe_dem_insertion_input_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <demfe/core/prm_scope.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace demfe::dem
{
  /// A uniform number in [0, 1) from the top 53 bits of @p rng: the same
  /// sequence on every platform, and no hidden state besides the engine's.
  inline double
  uniform_01 (std::mt19937_64 &rng)
  {
    return static_cast<double> (rng () >> 11) * 0x1.0p-53;
  }

  /**
   * @brief Radii of inserted particles: uniform on [min, max]; normal or
   * log-normal of a given mean and standard deviation of the radius,
   * truncated to [min, max] by rejection; or a discrete list of radii with
   * number fractions.
   */
  struct RadiusDistribution
  {
    enum class Kind
    {
      uniform,
      normal,
      log_normal,
      discrete
    };

    Kind                kind               = Kind::uniform;
    double              minimum            = 0.;
    double              maximum            = 0.;
    double              mean               = 0.;
    double              standard_deviation = 0.;
    std::vector<double> radii;
    std::vector<double> fractions;

    double
    smallest () const;

    double
    largest () const;

    /// One radius; draws from @p rng only (no cached state elsewhere).
    double
    sample (std::mt19937_64 &rng) const;
  };

  /**
   * @brief Where particles are inserted: an axis-aligned box, or a cylinder
   * whose axis is the last coordinate (z in 3D; in 2D a rectangle
   * |x - x_c| <= R). A particle is inside when its whole sphere is, except
   * along an axis where a box spans a whole period of periodic boundaries
   * (whole_period): there any centre in [lower, upper) is inside, and the
   * sphere may cross the periodic face.
   */
  template <int dim> struct InsertionRegion
  {
    bool               cylinder = false;
    dealii::Point<dim> lower;
    dealii::Point<dim> upper;
    /// Box only: the axes along which [lower, upper) is one period.
    std::array<bool, dim> whole_period{};
    /// Cylinder: centre of the base, radius, height.
    dealii::Point<dim> base;
    double             radius = 0.;
    double             height = 0.;

    bool
    contains (const dealii::Point<dim> &x, const double r) const;

    /// A uniformly random centre at which a sphere of radius @p r is inside.
    dealii::Point<dim>
    sample (std::mt19937_64 &rng, const double r) const;

    double
    volume () const;
  };

  enum class InsertionMethod
  {
    none,
    lattice,
    random
  };

  /// The prm subsection Insertion (doc/engine.md, Insertion).
  template <int dim> struct InsertionInput
  {
    InsertionMethod method      = InsertionMethod::none;
    unsigned int    n_particles = 0;
    bool            hexagonal   = false;
    /// Lattice spacing [m]; 0: twice the largest radius.
    double                 spacing = 0.;
    InsertionRegion<dim>   region;
    RadiusDistribution     radius;
    unsigned int           material = 0;
    dealii::Tensor<1, dim> velocity;
    /// Each velocity component gets a uniform random part in [-s, s].
    double        velocity_spread = 0.;
    double        temperature     = 293.15;
    std::uint64_t seed            = 0;
    unsigned int  max_attempts    = 1000;
    /// Pouring: a batch every @p interval seconds from t = 0; 0: all at once.
    double       interval            = 0.;
    unsigned int particles_per_batch = 0;

    bool
    pouring () const
    {
      return method == InsertionMethod::random && interval > 0.;
    }
  };

  /// Parse "xmin, ymin[, zmin]; xmax, ymax[, zmax]" of key @p key in @p s;
  /// refuses a malformed value or an empty box naming the key.
  template <int dim>
  std::pair<dealii::Point<dim>, dealii::Point<dim>>
  parse_box (const core::PrmScope &s, const std::string &key);

  void
  declare_insertion_parameters (dealii::ParameterHandler &prm,
                                const unsigned int        dimension);

  /// Read and check the subsection Insertion.
  template <int dim>
  InsertionInput<dim>
  parse_insertion_parameters (dealii::ParameterHandler &prm,
                              const unsigned int        n_materials);
} // namespace demfe::dem

#endif
