#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/dem/insertion_input.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace demfe::dem
{
  using core::PrmScope;
  using core::Range;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {
    /// Rejection sampling of a truncated distribution must accept at least
    /// this fraction of the draws, or the window is nonsense for it.
    constexpr double min_accepted_mass = 1e-3;

    double
    standard_normal_cdf (const double x)
    {
      return 0.5 * std::erfc (-x / std::sqrt (2.));
    }

    /// Box-Muller without the cached second value, so that the engine is
    /// the whole state (checkpoints, reproducibility).
    double
    standard_normal (std::mt19937_64 &rng)
    {
      const double u1 = 1. - uniform_01 (rng); // in (0, 1]
      const double u2 = uniform_01 (rng);
      return std::sqrt (-2. * std::log (u1)) * std::cos (2. * M_PI * u2);
    }

    /// mu and sigma of ln R for a radius of mean @p m, deviation @p s.
    std::pair<double, double>
    log_normal_parameters (const double m, const double s)
    {
      const double sigma2 = std::log1p ((s / m) * (s / m));
      return {std::log (m) - 0.5 * sigma2, std::sqrt (sigma2)};
    }

    std::vector<double>
    parse_list (const PrmScope &s, const std::string &key)
    {
      std::vector<double> values;
      for (const std::string &item :
           dealii::Utilities::split_string_list (s.get (key), ','))
      {
        double v = 0.;
        try
        {
          v = dealii::Utilities::string_to_double (item);
        }
        catch (...)
        {
          AssertThrow (false,
                       dealii::ExcMessage ("parameter '" + s.path (key) +
                                           "' = '" + s.get (key) +
                                           "' must be a comma separated "
                                           "list of numbers"));
        }
        values.push_back (v);
      }
      return values;
    }
  } // namespace

  double
  RadiusDistribution::smallest () const
  {
    return kind == Kind::discrete
             ? *std::min_element (radii.begin (), radii.end ())
             : minimum;
  }

  double
  RadiusDistribution::largest () const
  {
    return kind == Kind::discrete
             ? *std::max_element (radii.begin (), radii.end ())
             : maximum;
  }

  double
  RadiusDistribution::sample (std::mt19937_64 &rng) const
  {
    switch (kind)
    {
    case Kind::uniform:
      return minimum + (maximum - minimum) * uniform_01 (rng);
    case Kind::discrete:
    {
      const double u   = uniform_01 (rng);
      double       sum = 0.;
      for (unsigned int k = 0; k + 1 < radii.size (); ++k)
        if (u < (sum += fractions[k]))
          return radii[k];
      return radii.back ();
    }
    case Kind::normal:
    case Kind::log_normal:
    {
      const auto [mu, sigma] =
        kind == Kind::normal ? std::make_pair (mean, standard_deviation)
                             : log_normal_parameters (mean, standard_deviation);
      // The accepted mass is >= min_accepted_mass (checked on input).
      for (;;)
      {
        const double z = mu + sigma * standard_normal (rng);
        const double r = kind == Kind::normal ? z : std::exp (z);
        if (r >= minimum && r <= maximum)
          return r;
      }
    }
    }
    return minimum;
  }

  template <int dim>
  bool
  InsertionRegion<dim>::contains (const dealii::Point<dim> &x,
                                  const double              r) const
  {
    if (!cylinder)
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (whole_period[d] ? x[d] < lower[d] || x[d] >= upper[d]
                            : x[d] - r < lower[d] || x[d] + r > upper[d])
          return false;
      return true;
    }
    const double axial = x[dim - 1] - base[dim - 1];
    if (axial - r < 0. || axial + r > height)
      return false;
    double radial2 = 0.;
    for (unsigned int d = 0; d + 1 < dim; ++d)
      radial2 += (x[d] - base[d]) * (x[d] - base[d]);
    return radius - r >= 0. && radial2 <= (radius - r) * (radius - r);
  }

  template <int dim>
  dealii::Point<dim>
  InsertionRegion<dim>::sample (std::mt19937_64 &rng, const double r) const
  {
    // Uniform in the bounding box shrunk by r, rejected outside a cylinder
    // (accepts pi/4 of the draws in 3D).
    for (;;)
    {
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const double margin = whole_period[d] ? 0. : r;
        x[d]                = lower[d] + margin +
               (upper[d] - lower[d] - 2. * margin) * uniform_01 (rng);
      }
      if (contains (x, r))
        return x;
    }
  }

  template <int dim>
  double
  InsertionRegion<dim>::volume () const
  {
    if (cylinder)
      return dim == 3 ? M_PI * radius * radius * height : 2. * radius * height;
    double v = 1.;
    for (unsigned int d = 0; d < dim; ++d)
      v *= upper[d] - lower[d];
    return v;
  }

  template <int dim>
  std::pair<dealii::Point<dim>, dealii::Point<dim>>
  parse_box (const PrmScope &s, const std::string &key)
  {
    const std::string value = s.get (key);
    const std::string message =
      "parameter '" + s.path (key) + "' = '" + value +
      "' must be 'lower corner; upper corner', " + std::to_string (dim) +
      " comma separated numbers each, with lower < upper in every component";
    const std::vector<std::string> corners =
      dealii::Utilities::split_string_list (value, ';');
    AssertThrow (corners.size () == 2, dealii::ExcMessage (message));
    std::pair<dealii::Point<dim>, dealii::Point<dim>> box;
    for (unsigned int c = 0; c < 2; ++c)
    {
      const std::vector<std::string> items =
        dealii::Utilities::split_string_list (corners[c], ',');
      AssertThrow (items.size () == dim, dealii::ExcMessage (message));
      for (unsigned int d = 0; d < dim; ++d)
      {
        double v = 0.;
        try
        {
          v = dealii::Utilities::string_to_double (items[d]);
        }
        catch (...)
        {
          AssertThrow (false, dealii::ExcMessage (message));
        }
        AssertThrow (std::isfinite (v), dealii::ExcMessage (message));
        (c == 0 ? box.first : box.second)[d] = v;
      }
    }
    for (unsigned int d = 0; d < dim; ++d)
      AssertThrow (box.first[d] < box.second[d], dealii::ExcMessage (message));
    return box;
  }

  void
  declare_insertion_parameters (dealii::ParameterHandler &prm,
                                const unsigned int        dimension)
  {
    const std::string zero_vector = dimension == 2 ? "0, 0" : "0, 0, 0";
    prm.enter_subsection ("Insertion");
    prm.declare_entry (
      "Method",
      "none",
      Selection ("none|lattice|random"),
      "none; lattice: particles on a cubic or hexagonal lattice in the "
      "region; random: non-overlapping at random positions in the region.");
    prm.declare_entry (
      "Number of particles",
      "0",
      Integer (0),
      "Particles to insert (in total when pouring); lattice: 0 fills every "
      "site; random: > 0.");
    prm.declare_entry ("Region",
                       "box",
                       Selection ("box|cylinder"),
                       "box, or a cylinder along the last coordinate.");
    prm.declare_entry ("Box",
                       zero_vector + "; " +
                         (dimension == 2 ? "1, 1" : "1, 1, 1"),
                       Anything (),
                       "Region box: 'xmin, ymin[, zmin]; xmax, ymax[, zmax]' "
                       "[m]. Along a periodic axis of Walls/Box it must lie "
                       "within the periodic extent; spanning all of it, "
                       "spheres may cross the periodic faces.");
    prm.declare_entry ("Cylinder base centre",
                       zero_vector,
                       Anything (),
                       "Centre of the cylinder's base [m]; its axis is the "
                       "last coordinate (2D: the rectangle |x - x_c| <= R).");
    prm.declare_entry (
      "Cylinder radius", "1", Double (), "Cylinder radius [m], > 0.");
    prm.declare_entry (
      "Cylinder height", "1", Double (), "Cylinder height [m], > 0.");
    prm.declare_entry ("Lattice",
                       "cubic",
                       Selection ("cubic|hexagonal"),
                       "cubic, or hexagonal (triangular rows; in 3D "
                       "hexagonal close packing, layers ABAB).");
    prm.declare_entry ("Lattice spacing",
                       "0",
                       Double (),
                       "Distance of neighbouring sites [m], >= 2 x the "
                       "largest radius; 0: 2 x the largest radius.");
    prm.declare_entry ("Radius distribution",
                       "uniform",
                       Selection ("uniform|normal|log-normal|discrete"),
                       "uniform on [Radius minimum, Radius maximum]; normal "
                       "or log-normal of Radius mean and Radius standard "
                       "deviation truncated to [Radius minimum, Radius "
                       "maximum]; discrete: Discrete radii with Discrete "
                       "fractions (by number).");
    prm.declare_entry ("Radius minimum", "0.01", Double (), "[m], > 0.");
    prm.declare_entry (
      "Radius maximum", "0.01", Double (), "[m], >= Radius minimum.");
    prm.declare_entry ("Radius mean",
                       "0.01",
                       Double (),
                       "Mean of the radius before truncation [m] (normal, "
                       "log-normal), in [Radius minimum, Radius maximum].");
    prm.declare_entry ("Radius standard deviation",
                       "0.001",
                       Double (),
                       "Standard deviation of the radius before truncation "
                       "[m] (normal, log-normal), > 0.");
    prm.declare_entry (
      "Discrete radii", "0.01", Anything (), "Radii [m], comma separated.");
    prm.declare_entry ("Discrete fractions",
                       "1",
                       Anything (),
                       "Number fraction of each discrete radius, >= 0, sum 1.");
    prm.declare_entry (
      "Material", "0", Integer (0), "Material of the inserted particles.");
    prm.declare_entry (
      "Velocity", zero_vector, Anything (), "Initial velocity [m/s].");
    prm.declare_entry ("Velocity spread",
                       "0",
                       Double (),
                       "Each velocity component gets a uniform random part "
                       "in [-spread, spread] [m/s], >= 0.");
    prm.declare_entry ("Temperature",
                       "293.15",
                       Double (),
                       "Initial temperature [K] (thermal physics), > 0.");
    prm.declare_entry ("Seed",
                       "0",
                       Integer (0),
                       "Seed of the random numbers (std::mt19937_64): the "
                       "same seed gives the same particles.");
    prm.declare_entry ("Maximum attempts",
                       "1000",
                       Integer (1),
                       "Random positions tried per particle before the "
                       "insertion gives up and stops the run.");
    prm.declare_entry ("Insertion interval",
                       "0",
                       Double (),
                       "Pouring (random only): insert a batch every this "
                       "many seconds from t = 0 until Number of particles "
                       "are in [s], >= 0; 0: all at t = 0.");
    prm.declare_entry ("Particles per insertion",
                       "100",
                       Integer (1),
                       "Batch size when pouring.");
    prm.leave_subsection ();
  }

  template <int dim>
  InsertionInput<dim>
  parse_insertion_parameters (dealii::ParameterHandler &prm,
                              const unsigned int        n_materials)
  {
    PrmScope            s (prm, "Insertion");
    InsertionInput<dim> in;
    const std::string   method = s.get ("Method");
    in.method                  = method == "none"      ? InsertionMethod::none
                                 : method == "lattice" ? InsertionMethod::lattice
                                                       : InsertionMethod::random;
    if (in.method == InsertionMethod::none)
      return in;

    in.n_particles = s.get_integer ("Number of particles");
    AssertThrow (in.method == InsertionMethod::lattice || in.n_particles > 0,
                 dealii::ExcMessage ("parameter '" +
                                     s.path ("Number of particles") +
                                     "' = 0 is out of range for random "
                                     "insertion; allowed range: [1, inf)"));
    in.region.cylinder = s.get ("Region") == "cylinder";
    if (in.region.cylinder)
    {
      in.region.base =
        dealii::Point<dim> (s.get_tensor<dim> ("Cylinder base centre"));
      in.region.radius = s.get_double ("Cylinder radius", Range::positive ());
      in.region.height = s.get_double ("Cylinder height", Range::positive ());
      in.region.lower  = in.region.base;
      in.region.upper  = in.region.base;
      for (unsigned int d = 0; d + 1 < dim; ++d)
      {
        in.region.lower[d] -= in.region.radius;
        in.region.upper[d] += in.region.radius;
      }
      in.region.upper[dim - 1] += in.region.height;
    }
    else
      std::tie (in.region.lower, in.region.upper) = parse_box<dim> (s, "Box");
    in.hexagonal = s.get ("Lattice") == "hexagonal";
    in.spacing   = s.get_double ("Lattice spacing", Range::non_negative ());

    RadiusDistribution &r    = in.radius;
    const std::string   kind = s.get ("Radius distribution");
    r.kind = kind == "uniform"      ? RadiusDistribution::Kind::uniform
             : kind == "normal"     ? RadiusDistribution::Kind::normal
             : kind == "log-normal" ? RadiusDistribution::Kind::log_normal
                                    : RadiusDistribution::Kind::discrete;
    if (r.kind == RadiusDistribution::Kind::discrete)
    {
      r.radii     = parse_list (s, "Discrete radii");
      r.fractions = parse_list (s, "Discrete fractions");
      AssertThrow (!r.radii.empty () && r.radii.size () == r.fractions.size (),
                   dealii::ExcMessage ("parameter '" +
                                       s.path ("Discrete fractions") + "' = '" +
                                       s.get ("Discrete fractions") +
                                       "' must have one entry "
                                       "per entry of '" +
                                       s.path ("Discrete radii") + "' (" +
                                       std::to_string (r.radii.size ()) + ")"));
      for (unsigned int k = 0; k < r.radii.size (); ++k)
      {
        core::check_parameter (s.path ("Discrete radii") + "[" +
                                 std::to_string (k) + "]",
                               r.radii[k],
                               Range::positive ());
        core::check_parameter (s.path ("Discrete fractions") + "[" +
                                 std::to_string (k) + "]",
                               r.fractions[k],
                               Range::closed (0., 1.));
      }
      const double sum =
        std::accumulate (r.fractions.begin (), r.fractions.end (), 0.);
      AssertThrow (
        std::abs (sum - 1.) <= 1e-6,
        dealii::ExcMessage ("parameter '" + s.path ("Discrete fractions") +
                            "' = '" + s.get ("Discrete fractions") +
                            "' sums to " + core::format_number (sum) +
                            "; the number fractions must sum to 1"));
    }
    else
    {
      r.minimum = s.get_double ("Radius minimum", Range::positive ());
      r.maximum = s.get_double (
        "Radius maximum",
        Range{
          r.minimum, std::numeric_limits<double>::infinity (), true, false});
      if (r.kind != RadiusDistribution::Kind::uniform)
      {
        r.mean =
          s.get_double ("Radius mean", Range::closed (r.minimum, r.maximum));
        r.standard_deviation =
          s.get_double ("Radius standard deviation", Range::positive ());
        const auto [mu, sigma] =
          r.kind == RadiusDistribution::Kind::normal
            ? std::make_pair (r.mean, r.standard_deviation)
            : log_normal_parameters (r.mean, r.standard_deviation);
        const double a    = r.kind == RadiusDistribution::Kind::normal
                              ? r.minimum
                              : std::log (r.minimum);
        const double b    = r.kind == RadiusDistribution::Kind::normal
                              ? r.maximum
                              : std::log (r.maximum);
        const double mass = standard_normal_cdf ((b - mu) / sigma) -
                            standard_normal_cdf ((a - mu) / sigma);
        AssertThrow (
          mass >= min_accepted_mass,
          dealii::ExcMessage (
            "parameters '" + s.path ("Radius minimum") +
            "' = " + core::format_number (r.minimum) +
            " and 'Radius maximum' = " + core::format_number (r.maximum) +
            " keep only " + core::format_number (mass) + " of the " + kind +
            " distribution of mean " + core::format_number (r.mean) +
            " and standard deviation " +
            core::format_number (r.standard_deviation) +
            "; allowed: a window holding at least " +
            core::format_number (min_accepted_mass) + " of it"));
      }
    }
    {
      dealii::Point<dim> centre;
      for (unsigned int d = 0; d < dim; ++d)
        centre[d] = 0.5 * (in.region.lower[d] + in.region.upper[d]);
      if (in.region.cylinder)
        centre[dim - 1] = in.region.base[dim - 1] + 0.5 * in.region.height;
      AssertThrow (in.region.contains (centre, r.largest ()),
                   dealii::ExcMessage (
                     "parameter '" +
                     s.path (in.region.cylinder ? "Cylinder radius" : "Box") +
                     "' = '" +
                     s.get (in.region.cylinder ? "Cylinder radius" : "Box") +
                     "': the region cannot hold a particle of the largest "
                     "radius " +
                     core::format_number (r.largest ())));
    }
    AssertThrow (in.spacing == 0. || in.spacing >= 2. * r.largest (),
                 dealii::ExcMessage (
                   "parameter '" + s.path ("Lattice spacing") +
                   "' = " + core::format_number (in.spacing) +
                   " would overlap the particles; allowed range: 0 or [" +
                   core::format_number (2. * r.largest ()) + ", inf)"));
    const long int m = s.get_integer ("Material");
    AssertThrow (m < static_cast<long int> (n_materials),
                 dealii::ExcMessage ("parameter '" + s.path ("Material") +
                                     "' = " + std::to_string (m) +
                                     " is out of range; allowed range: [0, " +
                                     std::to_string (n_materials - 1) + "]"));
    in.material = m;
    in.velocity = s.get_tensor<dim> ("Velocity");
    in.velocity_spread =
      s.get_double ("Velocity spread", Range::non_negative ());
    in.temperature  = s.get_double ("Temperature", Range::positive ());
    in.seed         = s.get_integer ("Seed");
    in.max_attempts = s.get_integer ("Maximum attempts");
    in.interval = s.get_double ("Insertion interval", Range::non_negative ());
    in.particles_per_batch = s.get_integer ("Particles per insertion");
    AssertThrow (
      in.interval == 0. || in.method == InsertionMethod::random,
      dealii::ExcMessage ("parameter '" + s.path ("Insertion interval") +
                          "' = " + core::format_number (in.interval) +
                          " (pouring) needs 'Method = random'; "
                          "allowed for a lattice: 0"));
    return in;
  }

  template struct InsertionRegion<2>;
  template struct InsertionRegion<3>;
  template std::pair<dealii::Point<2>, dealii::Point<2>>
  parse_box<2> (const PrmScope &, const std::string &);
  template std::pair<dealii::Point<3>, dealii::Point<3>>
  parse_box<3> (const PrmScope &, const std::string &);
  template InsertionInput<2>
  parse_insertion_parameters<2> (dealii::ParameterHandler &, unsigned int);
  template InsertionInput<3>
  parse_insertion_parameters<3> (dealii::ParameterHandler &, unsigned int);
} // namespace demfe::dem
