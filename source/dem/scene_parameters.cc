#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <demfe/core/output_directory.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/core/prm_scope.h>
#include <demfe/core/time_function.h>
#include <demfe/dem/contact_law_registry.h>
#include <demfe/dem/critical_time_step.h>
#include <demfe/dem/insertion.h>
#include <demfe/dem/laws/walton_braun.h>
#include <demfe/dem/particle_file.h>
#include <demfe/dem/scene_parameters.h>
#include <demfe/dem/stl_reader.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <limits>
#include <tuple>

namespace demfe::dem
{
  using core::PrmScope;
  using core::Range;
  using dealii::ParameterHandler;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {
    const std::string dimension_key = "Dimension";

    std::string
    numbered (const std::string &name, const unsigned int i)
    {
      return name + " " + std::to_string (i);
    }

    /// Parse "0, 1, 3" into particle indices below @p n.
    std::vector<unsigned int>
    parse_indices (const PrmScope    &s,
                   const std::string &key,
                   const unsigned int n,
                   const std::string &what = "particle")
    {
      std::vector<unsigned int> result;
      for (const std::string &item :
           dealii::Utilities::split_string_list (s.get (key), ','))
      {
        const int i = dealii::Utilities::string_to_int (item);
        AssertThrow (i >= 0 && static_cast<unsigned int> (i) < n,
                     dealii::ExcMessage ("parameter '" + s.path (key) +
                                         "' names " + what + " " + item +
                                         "; allowed range: [0, " +
                                         std::to_string (n) + ")"));
        // Each probe has its own history columns, named by its index.
        AssertThrow (
          std::find (result.begin (), result.end (), i) == result.end (),
          dealii::ExcMessage ("parameter '" + s.path (key) + "' names " + what +
                              " " + item + " twice; allowed: each " + what +
                              " once"));
        result.push_back (i);
      }
      return result;
    }

    /// Parse "0-1, 2-w0" (particle-particle and particle-wall contacts).
    std::vector<ContactProbeInput>
    parse_contact_probes (const PrmScope    &s,
                          const std::string &key,
                          const SceneCounts &c)
    {
      std::vector<ContactProbeInput> result;
      for (const std::string &item :
           dealii::Utilities::split_string_list (s.get (key), ','))
      {
        const std::vector<std::string> ends =
          dealii::Utilities::split_string_list (item, '-');
        const std::string message =
          "parameter '" + s.path (key) + "' entry '" + item +
          "' must be 'i-j' (particles i < j) or 'i-wk' "
          "(particle i, wall k: the Wall k, then the Cylinder k, then the "
          "Box planes) with i, j below " +
          std::to_string (c.n_particles) + " and k below " +
          std::to_string (c.n_walls + c.n_cylinders);
        AssertThrow (ends.size () == 2 && !ends[0].empty () &&
                       !ends[1].empty (),
                     dealii::ExcMessage (message));
        ContactProbeInput p;
        p.with_wall = ends[1][0] == 'w';
        try
        {
          p.first  = dealii::Utilities::string_to_int (ends[0]);
          p.second = dealii::Utilities::string_to_int (
            p.with_wall ? ends[1].substr (1) : ends[1]);
        }
        catch (...)
        {
          AssertThrow (false, dealii::ExcMessage (message));
        }
        AssertThrow (p.first < c.n_particles &&
                       (p.with_wall
                          ? p.second < c.n_walls + c.n_cylinders
                          : (p.second < c.n_particles && p.first < p.second)),
                     dealii::ExcMessage (message));
        // Each probe has its own history columns, named by the contact.
        AssertThrow (std::none_of (result.begin (),
                                   result.end (),
                                   [&] (const ContactProbeInput &q)
                                   { return q.label () == p.label (); }),
                     dealii::ExcMessage ("parameter '" + s.path (key) +
                                         "' entry '" + item +
                                         "' names contact " + p.label () +
                                         " twice; allowed: each contact "
                                         "once"));
        result.push_back (p);
      }
      return result;
    }

    /// A wall's or surface's Thermal boundary and Temperature entries;
    /// @p temperature documents the latter.
    void
    declare_thermal_boundary (ParameterHandler &prm, const char *temperature)
    {
      prm.declare_entry ("Thermal boundary",
                         "adiabatic",
                         Selection ("adiabatic|temperature"),
                         "adiabatic, or conducting at the prescribed "
                         "Temperature (thermal physics).");
      prm.declare_entry ("Temperature", "293.15", Anything (), temperature);
    }

    /// The entries of declare_thermal_boundary() of the subsection @p p.
    WallThermalInput
    read_thermal_boundary (const PrmScope &p)
    {
      WallThermalInput thermal{p.get ("Thermal boundary") == "adiabatic",
                               p.get ("Temperature"),
                               p.path ("")};
      thermal.key.pop_back (); // the subsection, without the trailing '/'
      core::TimeFunction (p.path ("Temperature"), thermal.temperature, 1);
      return thermal;
    }

    /// The unit vector along the entry @p key, which must not be zero.
    template <int dim>
    dealii::Tensor<1, dim>
    read_direction (const PrmScope &p, const std::string &key)
    {
      dealii::Tensor<1, dim> a       = p.get_tensor<dim> (key);
      double                 largest = 0.;
      for (unsigned int d = 0; d < dim; ++d)
        largest = std::max (largest, std::abs (a[d]));
      AssertThrow (largest > 0. && std::isfinite (largest),
                   dealii::ExcMessage ("parameter '" + p.path (key) + "' = '" +
                                       p.get (key) +
                                       "' must be a finite vector other than "
                                       "zero"));
      // Scaled first: the norm of (1e300, 0, 0) overflows, that of
      // (1e-170, 0, 0) underflows to 0.
      a /= largest;
      return a / a.norm ();
    }

    /// The planes of Walls/Box without its open faces, normals inwards.
    template <int dim>
    void
    add_box_walls (const PrmScope       &s,
                   const unsigned int    material,
                   SceneParameters<dim> &scene)
    {
      const auto [lower, upper]     = parse_box<dim> (s, "Box");
      const char *const names[3][2] = {
        {"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
      scene.periodic.lower  = lower;
      scene.periodic.length = upper - lower;
      // All its planes move together: translate, and turn about one pivot.
      const std::string velocity = s.get ("Box velocity");
      core::TimeFunction (s.path ("Box velocity"), velocity, dim);
      const std::string angular = s.get ("Box angular velocity");
      core::TimeFunction (
        s.path ("Box angular velocity"), angular, rotation_dim<dim>);
      const dealii::Point<dim> pivot =
        s.get ("Box pivot").empty ()
          ? dealii::Point<dim> (0.5 * (lower + upper))
          : dealii::Point<dim> (s.get_tensor<dim> ("Box pivot"));
      std::vector<std::string> open =
        dealii::Utilities::split_string_list (s.get ("Box open faces"), ',');
      for (std::string &face : open)
      {
        if (face == "bottom" || face == "top")
          face = names[dim - 1][face == "top" ? 1 : 0];
        bool known = false;
        for (unsigned int d = 0; d < dim; ++d)
          known = known || face == names[d][0] || face == names[d][1];
        AssertThrow (known,
                     dealii::ExcMessage (
                       "parameter '" + s.path ("Box open faces") +
                       "' names the face '" + face + "'; allowed: " +
                       (dim == 2 ? "xmin, xmax, ymin, ymax"
                                 : "xmin, xmax, ymin, ymax, zmin, zmax") +
                       ", top, bottom"));
      }
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int side = 0; side < 2; ++side)
        {
          if (std::find (open.begin (), open.end (), names[d][side]) !=
                open.end () ||
              scene.periodic.axis[d])
            continue;
          Wall<dim> wall;
          wall.point     = side == 0 ? lower : upper;
          wall.normal[d] = side == 0 ? 1. : -1.;
          wall.pivot     = pivot;
          wall.material  = material;
          scene.walls.push_back (wall);
          scene.wall_thermal.push_back ({true, "293.15", s.path ("Box")});
          scene.wall_motion.push_back ({velocity,
                                        angular,
                                        s.path ("Box velocity"),
                                        s.path ("Box angular velocity")});
        }
    }

    /// The axes of 'Walls/Box periodic axes'; they need the Box.
    template <int dim>
    std::array<bool, dim>
    parse_periodic_axes (const PrmScope &s)
    {
      const std::string     key  = "Box periodic axes";
      const std::string     text = s.get (key);
      std::array<bool, dim> axes{};
      for (const std::string &a : dealii::Utilities::split_string_list (text))
      {
        const std::size_t d = std::string ("xyz").find (a);
        AssertThrow (a.size () == 1 && d < dim,
                     dealii::ExcMessage (
                       "parameter '" + s.path (key) + "' = '" + text +
                       "' names the axis '" + a +
                       "'; allowed: " + (dim == 2 ? "x, y" : "x, y, z")));
        axes[d] = true;
      }
      AssertThrow (text.empty () || !s.get ("Box").empty (),
                   dealii::ExcMessage ("parameter '" + s.path (key) + "' = '" +
                                       text +
                                       "' needs 'Walls/Box' (the "
                                       "periodic domain); it is empty"));
      return axes;
    }

    /// Refuse a periodic extent in which a particle could reach two images
    /// of another: L < 2 (largest diameter + skin).
    template <int dim>
    void
    check_periodic_extent (const SceneParameters<dim> &s)
    {
      if (!s.periodic.any ())
        return;
      double largest = 0.;
      for (const ParticleInput<dim> &in : s.particles)
        largest = std::max (largest, in.radius);
      if (s.insertion.method != InsertionMethod::none)
        largest = std::max (largest, s.insertion.radius.largest ());
      const double least = 2. * (2. * largest + s.neighbour_skin);
      for (unsigned int d = 0; d < dim; ++d)
        AssertThrow (
          !s.periodic.axis[d] || s.periodic.length[d] >= least,
          dealii::ExcMessage (
            "parameter 'Walls/Box periodic axes': the periodic extent " +
            core::format_number (s.periodic.length[d]) + " m along " +
            std::string (1, "xyz"[d]) +
            " ('Walls/Box') is below 2 (largest diameter + skin) = " +
            core::format_number (least) +
            " m; allowed: extent >= " + core::format_number (least) +
            " m (a particle must not reach two images of another)"));
    }

    /// Refuse a Box narrower than a particle along an axis it closes with
    /// two planes (walls from index @p first_box_wall on): such a particle
    /// overlaps a plane from the start.
    template <int dim>
    void
    check_box_width (const PrmScope             &walls,
                     const SceneParameters<dim> &s,
                     const std::size_t           first_box_wall)
    {
      double largest = 0.;
      for (const ParticleInput<dim> &in : s.particles)
        largest = std::max (largest, in.radius);
      if (s.insertion.method != InsertionMethod::none)
        largest = std::max (largest, s.insertion.radius.largest ());
      for (unsigned int d = 0; d < dim; ++d)
      {
        unsigned int sides = 0;
        for (std::size_t w = first_box_wall; w < s.walls.size (); ++w)
          sides += s.walls[w].normal[d] != 0.;
        AssertThrow (
          sides < 2 || s.periodic.length[d] > 2. * largest,
          dealii::ExcMessage (
            "parameter '" + walls.path ("Box") + "' = '" + walls.get ("Box") +
            "' is " + core::format_number (s.periodic.length[d]) +
            " m wide along " + std::string (1, "xyz"[d]) +
            ", not above the largest particle diameter " +
            core::format_number (2. * largest) +
            " m; allowed: a width above it along every axis closed by two "
            "planes"));
      }
    }

    /// Constant Walton-Braun unloading needs k_U >= k_L of every contact:
    /// below it the residual overlap h0 = h_max (1 - k_L / k_U) of eq. 77
    /// is negative and an unloading contact gains energy. k_L grows with the
    /// radii (eqs. 52, 87), so the stiffest contact is that of the largest
    /// particle of a material with a wall or surface (R_j infinite), or
    /// with the largest particle of another material.
    template <int dim>
    void
    check_walton_braun_unloading (const PrmScope             &law,
                                  const SceneParameters<dim> &s)
    {
      const ContactLawInput &input = s.contact_law;
      if (input.choice.normal != NormalForceModel::walton_braun ||
          input.walton_braun_unloading != WaltonBraunUnloading::constant)
        return;
      std::vector<double> largest (s.materials.size (), 0.);
      for (const ParticleInput<dim> &in : s.particles)
        largest[in.material] = std::max (largest[in.material], in.radius);
      if (s.insertion.method != InsertionMethod::none)
        largest[s.insertion.material] = std::max (
          largest[s.insertion.material], s.insertion.radius.largest ());
      std::vector<bool> wall_material (s.materials.size (), false);
      for (const Wall<dim> &w : s.walls)
        wall_material[w.material] = true;
      for (const SurfaceInput<dim> &surface : s.surfaces)
        wall_material[surface.mesh.material] = true;
      const double infinite = std::numeric_limits<double>::infinity ();
      for (unsigned int a = 0; a < s.materials.size (); ++a)
        for (unsigned int b = 0; b < s.materials.size (); ++b)
        {
          const laws::WaltonBraunSpring::Parameters p =
            laws::WaltonBraunSpring::make (
              s.materials[a], s.materials[b], input);
          const double r_a = largest[a];
          double       k_l = 0.;
          if (r_a > 0. && wall_material[b])
            k_l = laws::WaltonBraunSpring::loading_stiffness (
              r_a, infinite, r_a, p);
          if (r_a > 0. && largest[b] > 0.)
            k_l = std::max (
              k_l,
              laws::WaltonBraunSpring::loading_stiffness (
                r_a, largest[b], r_a * largest[b] / (r_a + largest[b]), p));
          AssertThrow (
            input.walton_braun_unloading_stiffness >= k_l,
            dealii::ExcMessage (
              "parameter '" + law.path ("Walton-Braun unloading stiffness") +
              "' = " +
              core::format_number (input.walton_braun_unloading_stiffness) +
              " N/m is below the loading stiffness k_L = " +
              core::format_number (k_l) + " N/m of a particle of material " +
              std::to_string (a) + " and radius " + core::format_number (r_a) +
              " m against material " + std::to_string (b) +
              " (eqs. 52, 87): the residual overlap of eq. 77 would be "
              "negative; allowed range: [" +
              core::format_number (k_l) + ", inf)"));
        }
    }

    /// Refuse an insertion region that reaches beyond the periodic extent
    /// along a periodic axis: its particles would be wrapped onto others.
    template <int dim>
    void
    check_insertion_in_period (const SceneParameters<dim> &s)
    {
      const InsertionRegion<dim> &region = s.insertion.region;
      if (s.insertion.method == InsertionMethod::none || !s.periodic.any ())
        return;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const double lower = s.periodic.lower[d];
        const double upper = lower + s.periodic.length[d];
        const double slack = 1e-12 * s.periodic.length[d];
        AssertThrow (
          !s.periodic.axis[d] || (region.lower[d] >= lower - slack &&
                                  region.upper[d] <= upper + slack),
          dealii::ExcMessage (
            "parameter 'Insertion/" +
            std::string (region.cylinder ? "Cylinder base centre" : "Box") +
            "': the insertion region spans [" +
            core::format_number (region.lower[d]) + ", " +
            core::format_number (region.upper[d]) + "] m along the periodic " +
            std::string (1, "xyz"[d]) +
            " axis; allowed: within the periodic "
            "extent [" +
            core::format_number (lower) + ", " + core::format_number (upper) +
            "] m of 'Walls/Box'"));
      }
    }

    /// The Velocity and Angular velocity of a 'Wall k' or 'Cylinder k'
    /// subsection (@p rotation components), parsed now so that errors stop
    /// the run before it starts.
    inline WallMotionInput
    read_wall_motion (const PrmScope    &p,
                      const unsigned int dim,
                      const unsigned int rotation)
    {
      const WallMotionInput motion{p.get ("Velocity"),
                                   p.get ("Angular velocity"),
                                   p.path ("Velocity"),
                                   p.path ("Angular velocity")};
      core::TimeFunction (motion.velocity_key, motion.velocity, dim);
      core::TimeFunction (motion.angular_key, motion.angular_speed, rotation);
      return motion;
    }

    /// The wall of a 'Cylinder k' subsection, its thermal boundary and its
    /// motion.
    template <int dim, typename MaterialCheck>
    void
    add_cylinder (const PrmScope       &p,
                  const MaterialCheck  &check_material,
                  SceneParameters<dim> &scene)
    {
      Wall<dim> wall;
      wall.shape             = WallShape::cylinder;
      wall.point             = dealii::Point<dim> (p.get_tensor<dim> ("Point"));
      wall.pivot             = wall.point;
      wall.radius            = p.get_double ("Radius", Range::positive ());
      wall.inside            = p.get ("Side") == "inside";
      const std::string axis = p.get ("Axis");
      if constexpr (dim == 2)
      {
        AssertThrow (axis.empty (),
                     dealii::ExcMessage (
                       "parameter '" + p.path ("Axis") + "' = '" + axis +
                       "' is not used in 2D (the circle lies in the plane, "
                       "its axis is z); allowed: empty"));
      }
      else
      {
        AssertThrow (!axis.empty (),
                     dealii::ExcMessage ("parameter '" + p.path ("Axis") +
                                         "' = '' must be given in 3D: the "
                                         "axis direction 'ax, ay, az'"));
        wall.normal = read_direction<dim> (p, "Axis");
      }
      wall.material = check_material (p);
      scene.walls.push_back (wall);
      scene.wall_thermal.push_back (read_thermal_boundary (p));
      scene.wall_motion.push_back (read_wall_motion (p, dim, 1));
    }

    /// Refuse a particle of the initial state on the wrong side of a
    /// cylinder, or overlapping it beyond max_relative_overlap of its radius
    /// (the soft-contact limit the run enforces, section 3.3).
    template <int dim>
    void
    check_particles_against_cylinders (const SceneCounts          &counts,
                                       const SceneParameters<dim> &s)
    {
      for (unsigned int k = 0; k < counts.n_cylinders; ++k)
      {
        const Wall<dim>  &w   = s.walls[counts.n_walls + k];
        const std::string key = "Walls/" + numbered ("Cylinder", k);
        for (unsigned int i = 0; i < s.particles.size (); ++i)
        {
          const double r = s.particles[i].radius;
          const double d = closest_point (w, s.particles[i].position).distance;
          AssertThrow (
            d >= (1. - max_relative_overlap) * r,
            dealii::ExcMessage (
              "parameter '" + key +
              "/Radius' = " + core::format_number (w.radius) +
              " (Side = " + (w.inside ? "inside" : "outside") + "): particle " +
              std::to_string (i) + " of radius " + core::format_number (r) +
              " has its centre " +
              (d <= 0.
                 ? "on the wrong side of the surface, at " +
                     core::format_number (-d) + " m beyond it"
                 : "at " + core::format_number (d) +
                     " m from the surface, an overlap of " +
                     core::format_number ((r - d) / r) + " of its radius") +
              "; allowed: centres on the " + (w.inside ? "inside" : "outside") +
              " with an overlap of at most " +
              core::format_number (max_relative_overlap) + " of the radius"));
        }
      }
    }

    /// The mesh of a 'Surface k' subsection: an STL file in 3D, a polyline
    /// of 'Vertices' in 2D.
    template <int dim>
    SurfaceMesh<dim>
    read_surface_mesh (const PrmScope    &p,
                       const std::string &prm_file,
                       const unsigned int material)
    {
      // A unit conversion: beyond 12 orders of magnitude the facet normals
      // (cross products of edges) overflow or underflow a double.
      const double scale = p.get_double ("Scale", Range::closed (1e-12, 1e12));
      const dealii::Tensor<1, dim> offset = p.get_tensor<dim> ("Offset");
      const std::string            file   = p.get ("File");
      const std::string            points = p.get ("Vertices");
      if constexpr (dim == 3)
      {
        AssertThrow (!file.empty () && points.empty (),
                     dealii::ExcMessage (
                       "parameter '" + p.path ("File") + "' = '" + file +
                       "' and '" + p.path ("Vertices") + "' = '" + points +
                       "': a 3D surface needs an STL File and no Vertices"));
        std::filesystem::path path (file);
        if (path.is_relative ())
          path = std::filesystem::path (prm_file).parent_path () / path;
        return read_stl (
          path.string (), p.path ("File"), scale, offset, material);
      }
      else
      {
        AssertThrow (
          file.empty (),
          dealii::ExcMessage ("parameter '" + p.path ("File") + "' = '" + file +
                              "': STL files are 3D; a 2D surface is a polyline "
                              "given by 'Vertices'"));
        SurfaceMesh<dim> mesh;
        mesh.material = material;
        for (const std::string &item :
             dealii::Utilities::split_string_list (points, ';'))
        {
          const std::vector<std::string> xy =
            dealii::Utilities::split_string_list (item, ',');
          AssertThrow (xy.size () == 2,
                       dealii::ExcMessage ("parameter '" + p.path ("Vertices") +
                                           "' = '" + points + "': entry '" +
                                           item + "' must be 'x, y'"));
          dealii::Point<dim> x;
          for (unsigned int d = 0; d < 2; ++d)
            try
            {
              x[d] =
                scale * dealii::Utilities::string_to_double (xy[d]) + offset[d];
            }
            catch (...)
            {
              AssertThrow (false,
                           dealii::ExcMessage (
                             "parameter '" + p.path ("Vertices") + "' = '" +
                             points + "': '" + xy[d] + "' is not a number"));
            }
          AssertThrow (mesh.vertices.empty () || x != mesh.vertices.back (),
                       dealii::ExcMessage ("parameter '" + p.path ("Vertices") +
                                           "' = '" + points +
                                           "': consecutive points coincide"));
          if (!mesh.vertices.empty ())
            mesh.facets.push_back (
              {{static_cast<unsigned int> (mesh.vertices.size () - 1),
                static_cast<unsigned int> (mesh.vertices.size ())}});
          mesh.vertices.push_back (x);
        }
        AssertThrow (!mesh.facets.empty (),
                     dealii::ExcMessage (
                       "parameter '" + p.path ("Vertices") + "' = '" + points +
                       "' must list at least two points 'x0, y0; x1, y1'"));
        return mesh;
      }
    }
  } // namespace

  std::string
  ContactProbeInput::label () const
  {
    return "c" + std::to_string (first) + "_" + (with_wall ? "w" : "") +
           std::to_string (second);
  }

  SceneCounts
  SceneCounts::read (const std::string &prm_file)
  {
    ParameterHandler prm;
    prm.declare_entry ("Application", "dem", Anything ());
    // Declared as "to be set" only to learn whether the file sets it.
    prm.declare_entry (dimension_key, "3", Integer (2, 3), "", true);
    prm.enter_subsection ("Materials");
    prm.declare_entry ("Number of materials", "1", Integer (1));
    prm.leave_subsection ();
    prm.enter_subsection ("Particles");
    prm.declare_entry ("Number of particles", "0", Integer (0));
    prm.leave_subsection ();
    prm.enter_subsection ("Walls");
    prm.declare_entry ("Number of walls", "0", Integer (0));
    prm.declare_entry ("Number of cylinders", "0", Integer (0));
    prm.declare_entry ("Number of surfaces", "0", Integer (0));
    prm.leave_subsection ();
    core::read_parameter_file (prm, prm_file, true);

    SceneCounts c;
    c.dimension     = prm.get_integer (dimension_key);
    c.dimension_set = prm.get_entries_wrongly_not_set ().empty ();
    prm.enter_subsection ("Materials");
    c.n_materials = prm.get_integer ("Number of materials");
    prm.leave_subsection ();
    prm.enter_subsection ("Particles");
    c.n_particles = prm.get_integer ("Number of particles");
    prm.leave_subsection ();
    prm.enter_subsection ("Walls");
    c.n_walls     = prm.get_integer ("Number of walls");
    c.n_cylinders = prm.get_integer ("Number of cylinders");
    c.n_surfaces  = prm.get_integer ("Number of surfaces");
    prm.leave_subsection ();
    return c;
  }

  void
  declare_scene_parameters (ParameterHandler &prm, const SceneCounts &counts)
  {
    prm.declare_entry (
      "Application",
      "dem",
      Selection ("dem"),
      "The application that runs this file (./demfe run reads it).");
    prm.declare_entry (dimension_key,
                       "3",
                       Integer (2, 3),
                       "2: cylinders (discs) in the plane, 3: spheres.");

    prm.enter_subsection ("Time");
    prm.declare_entry (
      "End time", "1e-4", Double (), "Simulated time [s], > 0.");
    prm.declare_entry (
      "Time step",
      "0",
      Double (),
      "Time step [s]; 0 chooses Safety factor times the critical "
      "time step of eqs. 14-16.");
    prm.declare_entry (
      "Safety factor",
      "0.1",
      Double (),
      "Fraction of the critical time step used when Time step = 0, in (0, 1].");
    prm.declare_entry (
      "Allow time step above critical",
      "false",
      Bool (),
      "Run even when Time step exceeds the critical estimate.");
    prm.declare_entry (
      "Impact velocity",
      "0",
      Double (),
      "Relative impact speed [m/s] at which laws that stiffen with overlap "
      "(Hertz-type) are evaluated for the critical time step; 0: twice the "
      "largest initial particle speed (an overlap of 1 % of R* if all are at "
      "rest).");
    prm.declare_entry (
      "Adaptive time step",
      "false",
      Bool (),
      "Runtime check of the stiffest contact's critical step (eqs. 14-16 at "
      "its current tangent stiffness): true keeps the step at most Safety "
      "factor times it, shrinking the step as contacts stiffen; false stops "
      "the run when it falls below the time step. Not checked when Allow "
      "time step above critical is true.");
    prm.declare_entry (
      "Balance error limit",
      "0.5",
      Double (),
      "Stop the run when the energy balance error exceeds this fraction of "
      "the largest energy in play for 5 steps in a row (a blow-up signal; "
      "needs Output/Energy balance), in [0, 1); 0: no check. The trapezoidal "
      "remainder during a "
      "contact is about (omega dt)^2 / 4 of it, 0.01 at the default safety "
      "factor.");
    prm.leave_subsection ();

    prm.enter_subsection ("Output");
    prm.declare_entry (
      "Directory",
      "",
      Anything (),
      "Output directory; empty: output/<name of the prm file>.");
    prm.declare_entry ("History interval",
                       "1",
                       Integer (1),
                       "Write a row of history.csv every this many steps.");
    prm.declare_entry (
      "Snapshot interval",
      "0",
      Integer (0),
      "Write a VTU particle snapshot every this many steps; 0: none.");
    prm.declare_entry (
      "Contact network",
      "false",
      Bool (),
      "With snapshots, also write the force chains at the snapshot steps "
      "(contacts.pvd): one line per contact, centre to centre or centre to "
      "the contact point on a wall or surface, with the normal and "
      "tangential force and the overlap as cell data.");
    prm.declare_entry (
      "Energy balance",
      "true",
      Bool (),
      "Track kinetic, stored and dissipated energy and the work of external "
      "loads (summary.json, history.csv); false: nothing is computed for it.");
    prm.declare_entry (
      "Progress interval",
      "5",
      Double (0),
      "Print a progress line every this many seconds of wall time; 0: never.");
    prm.declare_entry (
      "Probe particles",
      "",
      Anything (),
      "Particles whose position, velocity, angular velocity, force and "
      "external force go to history.csv, e.g. '0, 1': indices of the "
      "particles present at t = 0 (prm, then file, then fill). A probe "
      "follows its particle through removals; its cells are empty once it "
      "is removed.");
    prm.declare_entry (
      "Probe walls",
      "",
      Anything (),
      "Analytic walls whose point and the force the particles exert on them "
      "go to history.csv, e.g. '0': the Wall k, then the Cylinder k, then "
      "the Box planes (xmin, xmax, ymin, ...).");
    prm.declare_entry (
      "Probe contacts",
      "",
      Anything (),
      "Contacts whose gap, normal velocity, normal forces (elastic, damping, "
      "total) and tangential force go to history.csv and whose collision "
      "results go to summary.json: 'i-j' for particles i < j, 'i-wk' for "
      "particle i and wall k, comma separated.");
    prm.declare_entry (
      "Checkpoint interval",
      "0",
      Integer (0),
      "Write the full state to <Directory>/checkpoint.bin every this many "
      "steps and at the end (atomically: a temporary file, fsync, rename); "
      "0: never.");
    prm.declare_entry (
      "Final particle file",
      "",
      Anything (),
      "After the last step write the particles to this file in <Directory>, "
      "a CSV that Particles/Particle file reads (x, y[, z], r, velocity, "
      "angular velocity at the end time, material; 17 digits, in the order "
      "of the particles' ids), e.g. to start another scene from a settled "
      "bed; a file name without a directory; empty: none. Temperatures, "
      "loads, contact histories and bonds are not in it (a checkpoint holds "
      "the full state).");
    prm.leave_subsection ();

    prm.enter_subsection ("Restart");
    prm.declare_entry (
      "File",
      "",
      Anything (),
      "Checkpoint to continue from (relative to the prm file), "
      "written by a run of the same scene and time step; empty: start at "
      "t = 0.");
    prm.leave_subsection ();

    prm.enter_subsection ("Removal");
    prm.declare_entry (
      "Box",
      "",
      Anything (),
      "Particles whose centre leaves this box, 'xmin, ymin[, zmin]; xmax, "
      "ymax[, zmax]' [m], are removed with their contacts and bonds (an "
      "outlet, the end of a domain); the others keep their global ids. "
      "Empty: none. Probes, point loads and prescribed motions follow the "
      "survivors' global ids; the energy and heat balances book what the "
      "removed particles and their contacts take away.");
    prm.leave_subsection ();

    prm.enter_subsection ("Contact detection");
    prm.declare_entry (
      "Skin",
      "0",
      Double (),
      "Verlet skin [m], >= 0: the neighbour list holds the pairs closer than "
      "the sum of the radii plus the skin and is rebuilt when particles may "
      "have closed it (displacement plus radius growth); 0: rebuilt whenever "
      "a particle moved. A tenth to a half of the typical radius is usual.");
    prm.declare_entry (
      "Inner skin fraction",
      "0.25",
      Double (),
      "In (0, 1]: the contact pass reads the pairs of the neighbour list "
      "within this fraction of the skin, filtered from the list without a "
      "cell search and again when particles may have closed that smaller "
      "gap: about one candidate per contact in a slow bed instead of two. A "
      "list that follows one that lived fewer than 3 / fraction steps (a "
      "fast flow), and a list with bonds, have none. 1: the pass reads the "
      "whole list. The contacts are the same either way.");
    prm.declare_entry (
      "Sort particles",
      "false",
      Bool (),
      "Reorder the particles present at t = 0 by cells of one mean diameter "
      "plus the skin, the longest axis of their bounding box slowest, so that "
      "the contact pass reads the partners' state from a few slabs of cells "
      "instead of whole layers: faster for large flat beds. Particles keep "
      "their global ids ('id' in the snapshots), which probes, loads, "
      "prescribed motions and temperatures follow; snapshots and checkpoints "
      "list them in the new order. Results agree with the unsorted run to "
      "round-off, not bitwise.");
    prm.declare_entry (
      "Fused step",
      "true",
      Bool (),
      "Move each particle (kick, drift, the start of its resultants at m g) "
      "within the contact pass, just before the first contact that reads "
      "it, in the steps after the first whose particles are free under "
      "gravity alone and whose neighbour list holds for their motion: the "
      "state then streams through memory once a step instead of three times "
      "(large beds). Not for scenes with point loads, prescribed motions, "
      "periodic boundaries, insertion, removal, bonds, thermal physics, the "
      "energy balance or probed contacts, nor at steps that record the "
      "contact network; those take separate passes. The results are bitwise "
      "those of the separate passes; false: always separate passes.");
    prm.leave_subsection ();

    prm.enter_subsection ("Parallel");
    prm.declare_entry (
      "Threads",
      "1",
      Integer (0),
      "Threads of the contact loop (pairs and walls), the integration and "
      "the neighbour-list check (TBB); 0: one per core. The results do not "
      "depend on it (bitwise); scenes with bonds, thermal physics, probed "
      "contacts or contact-network output evaluate their contacts on one "
      "thread. Pays off from a few thousand particles.");
    prm.leave_subsection ();

    prm.enter_subsection ("Thermal");
    prm.declare_entry ("Enabled",
                       "false",
                       Bool (),
                       "Particle temperatures (section 6); false: nothing "
                       "thermal is allocated or computed.");
    prm.declare_entry ("Conductance input",
                       "given",
                       Selection ("given|area"),
                       "given: H of eq. 127; area: H = h_cont beta R*^2 "
                       "(eqs. 125-126).");
    prm.declare_entry (
      "Contact conductance", "0", Double (), "H [W/K] of eq. 127, >= 0.");
    prm.declare_entry ("Contact conductance coefficient",
                       "0",
                       Double (),
                       "h_cont [W/(m^2 K)] of eq. 125, >= 0.");
    prm.declare_entry (
      "Contact area factor", "1", Double (), "beta of eq. 126, > 0.");
    prm.declare_entry (
      "Friction heat fraction", "0", Double (), "chi of eq. 134, in [0, 1].");
    prm.declare_entry ("Ambient temperature",
                       "293.15",
                       Double (),
                       "theta_inf for convection and radiation [K].");
    prm.declare_entry ("Convection coefficient",
                       "0",
                       Double (),
                       "h [W/(m^2 K)] of Q^conv = -h A (theta - theta_inf); "
                       "0: off.");
    prm.declare_entry ("Emissivity",
                       "0",
                       Double (),
                       "epsilon of Q^rad = -epsilon sigma A (theta^4 - "
                       "theta_inf^4), in [0, 1]; 0: off.");
    prm.declare_entry ("Thermal expansion",
                       "false",
                       Bool (),
                       "Radii follow R = R_0 (1 + alpha (theta - theta_0)), "
                       "mass conserved.");
    prm.declare_entry ("Update interval",
                       "0",
                       Integer (0),
                       "Mechanical steps per thermal update (forward Euler, "
                       "eq. 128); 0: the largest within Safety factor of the "
                       "thermal critical step.");
    prm.declare_entry (
      "Safety factor",
      "0.5",
      Double (),
      "Thermal step over the thermal critical step, in (0, 1].");
    prm.declare_entry ("Young modulus factor",
                       "1",
                       Anything (),
                       "Factor on E of both sides as a function of the "
                       "contact temperature T (mean of the two sides; a "
                       "particle's own against a wall).");
    prm.declare_entry ("Friction factor",
                       "1",
                       Anything (),
                       "Factor on mu as a function of the contact "
                       "temperature T.");
    prm.declare_entry ("Conductance factor",
                       "1",
                       Anything (),
                       "Factor on H as a function of the contact "
                       "temperature T.");
    prm.declare_entry ("Allow time step above critical",
                       "false",
                       Bool (),
                       "Run even when the thermal step exceeds its critical "
                       "step (the run then stops when temperatures oscillate "
                       "with growing amplitude).");
    prm.leave_subsection ();

    prm.enter_subsection ("Physics");
    prm.declare_entry (
      "Gravity",
      counts.dimension == 2 ? "0, 0" : "0, 0, 0",
      Anything (),
      "Gravitational acceleration [m/s^2], one component per dimension.");
    prm.declare_entry (
      "Background damping",
      "none",
      Selection ("none|viscous|local"),
      "Damping of eq. 6: viscous F = -c m v, T = -c J omega (c in 1/s); local "
      "(non-viscous) F_k = -c |F_k| sign(v_k), c in [0, 1).");
    prm.declare_entry ("Background damping coefficient",
                       "0",
                       Double (),
                       "c of the background damping.");
    prm.declare_entry (
      "Cylinder length",
      "1",
      Double (),
      "2D only: length of the cylinders [m], mass = rho pi R^2 L.");
    prm.leave_subsection ();

    prm.enter_subsection ("Contact law");
    prm.declare_entry (
      "Normal force",
      "linear",
      Selection (selection_pattern<NormalForceModel> ()),
      "Normal elastic slot: linear (spring, eq. 38), hertz (eqs. 64-66) "
      "walton_braun (eqs. 76-80), thornton (eqs. 89-104) or storakers "
      "(eqs. 83-88).");
    prm.declare_entry (
      "Normal damping",
      "linear",
      Selection (selection_pattern<NormalDampingModel> ()),
      "Normal damping slot: none, linear (eq. 39) or hunt_crossley "
      "(eqs. 67-69).");
    prm.declare_entry (
      "Tangential force",
      "coulomb",
      Selection (selection_pattern<TangentialForceModel> ()),
      "Tangential slot: none, coulomb (regularized Coulomb, eqs. 40-43) or "
      "mindlin (Mindlin-Deresiewicz after Tsuji, eqs. 70-75).");
    prm.declare_entry (
      "Bonds",
      "false",
      Bool (),
      "Bond particles whose gap at t = 0 is at most Bond gap "
      "(cohesive elastic-perfectly brittle model, section 4.6).");
    prm.declare_entry (
      "Bond gap", "0", Double (), "Largest gap [m] bonded at t = 0, >= 0.");
    prm.declare_entry (
      "Bond normal stiffness",
      "0",
      Double (),
      "k_n of eq. 105 [N/m]; 0: eqs. 52-54 from E and alpha, >= 0.");
    prm.declare_entry ("Bond tangential stiffness ratio",
                       "1",
                       Double (),
                       "k_t / k_n of eq. 106, >= 0.");
    prm.declare_entry (
      "Bond normal strength",
      "0",
      Double (),
      "R_n [N] of eq. 107: the bond breaks when F_n > R_n, > 0.");
    prm.declare_entry (
      "Bond tangential strength",
      "0",
      Double (),
      "R_t [N] of eq. 108: the bond breaks when |F_t| > R_t, > 0.");
    prm.declare_entry ("Rolling resistance",
                       "none",
                       Selection (selection_pattern<RollingResistanceModel> ()),
                       "Moment slot: none, or elastic_plastic rolling and "
                       "twisting resistance (section 5, eqs. 109-121).");
    prm.declare_entry (
      "Rolling resistance length",
      "0",
      Double (),
      "a_s [m]: rolling moment limit a_s |F_n| (eq. 119), >= 0.");
    prm.declare_entry (
      "Twisting resistance length",
      "0",
      Double (),
      "a_n [m]: twisting moment limit a_n mu |F_n| (eq. 116), >= 0.");
    prm.declare_entry ("Rolling stiffness factor",
                       "1",
                       Double (),
                       "k_s^rot / (k_n R*^2) (eq. 121), >= 0.");
    prm.declare_entry ("Twisting stiffness factor",
                       "1",
                       Double (),
                       "k_n^rot / (k_n R*^2) (eq. 120), >= 0.");
    prm.declare_entry ("Normal stiffness",
                       "0",
                       Double (),
                       "k_n [N/m]; 0 computes it from E and alpha of the "
                       "materials (eqs. 52-54).");
    prm.declare_entry ("Damping input",
                       "restitution",
                       Selection (selection_pattern<DampingInput> ()),
                       "Give the dashpot by its coefficient of restitution "
                       "(eq. 62) or its damping ratio.");
    prm.declare_entry (
      "Coefficient of restitution", "1", Double (), "e of eq. 63, in (0, 1].");
    prm.declare_entry (
      "Damping ratio", "0", Double (), "zeta of eq. 59, >= 0.");
    prm.declare_entry ("Tangential stiffness ratio",
                       "1",
                       Double (),
                       "beta = k_t / k_n (eq. 58), >= 0.");
    prm.declare_entry (
      "Friction coefficient", "0.5", Double (), "mu of eq. 27, >= 0.");
    prm.declare_entry ("Hunt-Crossley overlap exponent",
                       "0.25",
                       Double (),
                       "p of eq. 67 (Tsuji: 1/4), >= 0.");
    prm.declare_entry ("Hunt-Crossley velocity exponent",
                       "1",
                       Double (),
                       "q of eq. 67 (Tsuji: 1), > 0.");
    prm.declare_entry ("Mindlin two-thirds factor",
                       "false",
                       Bool (),
                       "Scale the Mindlin stiffness by 2/3 (Di Renzo and "
                       "Di Maio, eq. 75).");
    prm.declare_entry ("Yield stress",
                       "200e6",
                       Double (),
                       "Uniaxial yield stress sigma_Y [Pa] of the plastic "
                       "laws (eqs. 86-87, 98), > 0.");
    prm.declare_entry ("Contact yield stress",
                       "0",
                       Double (),
                       "Thornton's contact yield stress sigma_y [Pa]; 0: "
                       "Yield stress factor x Yield stress (eq. 98).");
    prm.declare_entry ("Yield stress factor",
                       "1.61",
                       Double (),
                       "A_Y of eq. 98 (1.61 for Huber-Mises and nu = 0.3, "
                       "1.74 for nu = 0.4), > 0.");
    prm.declare_entry ("Hardening exponent",
                       "0",
                       Double (),
                       "Storakers: m of the Hollomon law (eq. 83), in [0, 1).");
    prm.declare_entry ("Hollomon constant",
                       "0",
                       Double (),
                       "Storakers: sigma_0 [Pa] of eq. 83; 0: sigma_Y (E / "
                       "sigma_Y)^m, the curve through the yield point.");
    prm.declare_entry ("Walton-Braun loading stiffness",
                       "bar",
                       Selection ("bar|storakers"),
                       "k_L of eq. 76: bar (Normal stiffness, or eqs. 52-54 "
                       "when it is 0) or storakers (6 pi c^2 sigma_Y R*, "
                       "eq. 87).");
    prm.declare_entry ("Walton-Braun unloading",
                       "force",
                       Selection (selection_pattern<WaltonBraunUnloading> ()),
                       "k_U: constant (eq. 78), k_L + S F_max (eq. 79) or "
                       "k_L + B h_max (eq. 80).");
    prm.declare_entry ("Walton-Braun unloading stiffness",
                       "0",
                       Double (),
                       "Constant k_U [N/m] (>= k_L) for 'constant'.");
    prm.declare_entry ("Walton-Braun S",
                       "0",
                       Double (),
                       "S of eq. 79 [1/N] (the chapter writes 1/m), >= 0.");
    prm.declare_entry (
      "Walton-Braun B", "0", Double (), "B of eq. 80 [N/m^2], >= 0.");
    prm.declare_entry ("Clip tensile normal force",
                       "false",
                       Bool (),
                       "Cut the total normal force at zero, so the dashpot "
                       "never pulls the particles together (the chapter "
                       "lets it: Figs. 12, 17).");
    prm.leave_subsection ();

    prm.enter_subsection ("Materials");
    prm.declare_entry ("Number of materials",
                       "1",
                       Integer (1),
                       "Number of subsections 'Material k'.");
    for (unsigned int m = 0; m < counts.n_materials; ++m)
    {
      prm.enter_subsection (numbered ("Material", m));
      prm.declare_entry ("Density", "8000", Double (), "rho [kg/m^3], > 0.");
      prm.declare_entry ("Young modulus", "200e9", Double (), "E [Pa], > 0.");
      prm.declare_entry (
        "Poisson ratio", "0.3", Double (), "nu, in (-1, 0.5).");
      prm.declare_entry ("Stiffness area fraction",
                         "0.04",
                         Double (),
                         "alpha of eq. 46, in (0, 1].");
      prm.declare_entry ("Specific heat",
                         "500",
                         Double (),
                         "c [J/(kg K)], > 0 (thermal physics, eq. 122).");
      prm.declare_entry ("Thermal conductivity",
                         "50",
                         Double (),
                         "lambda [W/(m K)], > 0: effusivity (eq. 138) and "
                         "the continuum step estimate (eq. 130).");
      prm.declare_entry ("Thermal expansion coefficient",
                         "0",
                         Double (),
                         "Linear expansion coefficient [1/K], >= 0.");
      prm.declare_entry ("Heat generation",
                         "0",
                         Double (),
                         "Internal heat generation Q^gen per volume [W/m^3].");
      prm.leave_subsection ();
    }
    prm.leave_subsection ();

    const std::string zero_vector = counts.dimension == 2 ? "0, 0" : "0, 0, 0";
    const std::string zero_function =
      counts.dimension == 2 ? "0; 0" : "0; 0; 0";
    const std::string zero_rotation = counts.dimension == 2 ? "0" : "0, 0, 0";
    const std::string zero_moment_func =
      counts.dimension == 2 ? "0" : "0; 0; 0";
    prm.enter_subsection ("Particles");
    prm.declare_entry ("Number of particles",
                       "0",
                       Integer (0),
                       "Number of subsections 'Particle k'.");
    prm.declare_entry (
      "Particle file",
      "",
      Anything (),
      "CSV file of further particles, one a line: x, y[, z], r[, material] "
      "or x, y[, z], r, vx, vy[, vz], wx, wy, wz (wz only in 2D)"
      "[, material]; or any of these columns in any order under a header "
      "line naming them (x, y, z, r required). Free, at 293.15 K; a "
      "relative path is relative to the prm file. Numbered after the "
      "'Particle k' subsections.");
    for (unsigned int p = 0; p < counts.n_particles; ++p)
    {
      prm.enter_subsection (numbered ("Particle", p));
      prm.declare_entry (
        "Position", zero_vector, Anything (), "Centre at t = 0 [m].");
      prm.declare_entry ("Radius", "0.01", Double (), "R [m], > 0.");
      prm.declare_entry (
        "Velocity", zero_vector, Anything (), "Velocity at t = 0 [m/s].");
      prm.declare_entry ("Angular velocity",
                         zero_rotation,
                         Anything (),
                         "Angular velocity at t = 0 [rad/s]: 1 component "
                         "(about z) in 2D, 3 in 3D.");
      prm.declare_entry (
        "Material", "0", Integer (0), "Index of its material.");
      prm.declare_entry ("Force",
                         zero_function,
                         Anything (),
                         "External point force [N] as functions of t, "
                         "components separated by ';'.");
      prm.declare_entry (
        "Moment",
        zero_moment_func,
        Anything (),
        "External moment [N m] as functions of t (1 component in 2D).");
      prm.declare_entry (
        "Motion",
        "free",
        Selection ("free|velocity|displacement"),
        "free, or the centre follows a prescribed velocity or displacement.");
      prm.declare_entry (
        "Prescribed motion",
        zero_function,
        Anything (),
        "Velocity [m/s] or displacement from Position [m] as functions of t.");
      prm.declare_entry ("Rotation",
                         "free",
                         Selection ("free|fixed"),
                         "free (eqs. 11-12), or fixed: the angular velocity "
                         "keeps its initial value whatever the moments.");
      prm.declare_entry (
        "Temperature", "293.15", Double (), "Initial temperature [K].");
      prm.declare_entry ("Heat source",
                         "0",
                         Anything (),
                         "External heat source Q^ext [W] as a function of t.");
      prm.leave_subsection ();
    }
    prm.leave_subsection ();

    prm.enter_subsection ("Walls");
    prm.declare_entry (
      "Number of walls", "0", Integer (0), "Number of subsections 'Wall k'.");
    prm.declare_entry (
      "Box",
      "",
      Anything (),
      "Shorthand for the planes of a box, 'xmin, ymin[, zmin]; xmax, "
      "ymax[, zmax]' [m], normals inwards, numbered after the Wall k; "
      "empty: none.");
    prm.declare_entry ("Box open faces",
                       "",
                       Anything (),
                       "Faces of the Box left out, comma separated: xmin, "
                       "xmax, ymin, ymax, zmin, zmax; top and bottom are the "
                       "upper and lower face of the last coordinate.");
    prm.declare_entry (
      "Box material", "0", Integer (0), "Material of the Box planes.");
    prm.declare_entry ("Box velocity",
                       zero_function,
                       Anything (),
                       "Translation velocity of all Box planes [m/s] as "
                       "functions of t.");
    prm.declare_entry ("Box angular velocity",
                       zero_moment_func,
                       Anything (),
                       "Angular velocity [rad/s] of all Box planes about "
                       "Box pivot as functions of t: 1 component (about z) "
                       "in 2D, 3 in 3D.");
    prm.declare_entry ("Box pivot",
                       "",
                       Anything (),
                       "The point the Box turns about at t = 0 [m] (it "
                       "moves with Box velocity); empty: the Box centre.");
    prm.declare_entry ("Box periodic axes",
                       "",
                       Anything (),
                       "Axes along which the Box is periodic instead of "
                       "walled, comma separated: x, y[, z]; each needs an "
                       "extent of at least 2 (largest diameter + skin).");
    for (unsigned int w = 0; w < counts.n_walls; ++w)
    {
      prm.enter_subsection (numbered ("Wall", w));
      prm.declare_entry (
        "Point", zero_vector, Anything (), "A point of the plane [m].");
      prm.declare_entry (
        "Normal",
        counts.dimension == 2 ? "0, 1" : "0, 0, 1",
        Anything (),
        "Normal pointing to the particles' side (normalized on input).");
      prm.declare_entry (
        "Material", "0", Integer (0), "Index of its material.");
      prm.declare_entry ("Velocity",
                         zero_function,
                         Anything (),
                         "Translation velocity of the plane [m/s] as "
                         "functions of t.");
      prm.declare_entry (
        "Angular velocity",
        zero_moment_func,
        Anything (),
        "Angular velocity [rad/s] about Pivot (which moves with the "
        "Velocity) as functions of t: 1 component (about z) in 2D, 3 in 3D; "
        "the plane turns, its Normal with it.");
      prm.declare_entry ("Pivot",
                         "",
                         Anything (),
                         "The point the plane turns about at t = 0 [m]; "
                         "empty: Point.");
      declare_thermal_boundary (prm,
                                "Wall temperature [K] as a function of t.");
      prm.leave_subsection ();
    }
    prm.declare_entry ("Number of cylinders",
                       "0",
                       Integer (0),
                       "Number of subsections 'Cylinder k': infinite "
                       "circular cylinders (circles in 2D), numbered after "
                       "the Wall k (doc/walls.md).");
    for (unsigned int k = 0; k < counts.n_cylinders; ++k)
    {
      prm.enter_subsection (numbered ("Cylinder", k));
      prm.declare_entry (
        "Point",
        zero_vector,
        Anything (),
        "A point of the axis at t = 0 [m] (the centre in 2D).");
      prm.declare_entry ("Axis",
                         "",
                         Anything (),
                         "3D: direction of the axis (normalized on input); "
                         "2D: leave empty (the axis is z).");
      prm.declare_entry ("Radius", "1", Double (), "Radius [m], > 0.");
      prm.declare_entry ("Side",
                         "inside",
                         Selection ("inside|outside"),
                         "Where the particles are: inside (a drum) or "
                         "outside (a pillar).");
      prm.declare_entry (
        "Material", "0", Integer (0), "Index of its material.");
      prm.declare_entry ("Velocity",
                         zero_function,
                         Anything (),
                         "Translation velocity of the axis [m/s] as "
                         "functions of t.");
      prm.declare_entry ("Angular velocity",
                         "0",
                         Anything (),
                         "Angular speed about the axis [rad/s] as a function "
                         "of t, right-handed about Axis (about z in 2D).");
      declare_thermal_boundary (prm,
                                "Wall temperature [K] as a function of t.");
      prm.leave_subsection ();
    }
    prm.declare_entry ("Number of surfaces",
                       "0",
                       Integer (0),
                       "Number of subsections 'Surface k': walls made of "
                       "flat facets (doc/walls.md).");
    const std::string zero_spin = counts.dimension == 2 ? "0" : "0; 0; 0";
    for (unsigned int k = 0; k < counts.n_surfaces; ++k)
    {
      prm.enter_subsection (numbered ("Surface", k));
      prm.declare_entry ("File",
                         "",
                         Anything (),
                         "3D: STL file of the triangles (ASCII or binary), "
                         "relative to the prm file's directory.");
      prm.declare_entry (
        "Vertices",
        "",
        Anything (),
        "2D: the polyline's points 'x0, y0; x1, y1; ...' [m].");
      prm.declare_entry ("Scale",
                         "1",
                         Double (),
                         "Factor on the coordinates (e.g. 1e-3 for mm), in "
                         "[1e-12, 1e12].");
      prm.declare_entry ("Offset",
                         zero_vector,
                         Anything (),
                         "Added to the scaled coordinates [m].");
      prm.declare_entry (
        "Material", "0", Integer (0), "Index of its material.");
      prm.declare_entry ("Velocity",
                         zero_function,
                         Anything (),
                         "Translation velocity [m/s] as functions of t, "
                         "components separated by ';'.");
      prm.declare_entry ("Angular velocity",
                         zero_spin,
                         Anything (),
                         "Angular velocity [rad/s] about Centre as functions "
                         "of t (1 component in 2D).");
      prm.declare_entry ("Centre",
                         zero_vector,
                         Anything (),
                         "Centre of rotation at t = 0 [m]; it moves with "
                         "Velocity.");
      declare_thermal_boundary (
        prm, "Temperature of every vertex [K] as a function of t.");
      prm.leave_subsection ();
    }
    prm.leave_subsection ();

    declare_insertion_parameters (prm, counts.dimension);
  }

  template <int dim>
  SceneParameters<dim>
  parse_scene_parameters (ParameterHandler  &prm,
                          const SceneCounts &counts,
                          const std::string &prm_file)
  {
    AssertThrow (prm.get_integer (dimension_key) == dim,
                 dealii::ExcMessage ("internal: dimension mismatch"));
    SceneParameters<dim> s;
    s.prm_file = prm_file;
    {
      PrmScope t (prm, "Time");
      s.end_time  = t.get_double ("End time", Range::positive ());
      s.time_step = t.get_double ("Time step", Range::non_negative ());
      s.safety_factor =
        t.get_double ("Safety factor", Range::left_open (0., 1.));
      s.allow_step_above_critical =
        t.get_bool ("Allow time step above critical");
      s.impact_velocity =
        t.get_double ("Impact velocity", Range::non_negative ());
      s.adaptive_time_step = t.get_bool ("Adaptive time step");
      s.balance_error_limit =
        t.get_double ("Balance error limit", Range{0., 1., true, false});
    }
    {
      PrmScope d (prm, "Contact detection");
      s.neighbour_skin = d.get_double ("Skin", Range::non_negative ());
      s.inner_skin_fraction =
        d.get_double ("Inner skin fraction", Range::left_open (0., 1.));
      s.sort_particles = d.get_bool ("Sort particles");
      s.fused_step     = d.get_bool ("Fused step");
    }
    {
      PrmScope parallel (prm, "Parallel");
      s.threads = parallel.get_integer ("Threads");
    }
    {
      PrmScope o (prm, "Output");
      s.output_directory = o.get ("Directory");
      if (s.output_directory.empty ())
        s.output_directory = core::default_output_directory (prm_file);
      s.history_interval    = o.get_integer ("History interval");
      s.snapshot_interval   = o.get_integer ("Snapshot interval");
      s.contact_network     = o.get_bool ("Contact network");
      s.progress_interval   = o.get_double ("Progress interval");
      s.energy_balance      = o.get_bool ("Energy balance");
      s.checkpoint_interval = o.get_integer ("Checkpoint interval");
      s.final_particle_file = o.get ("Final particle file");
      const std::filesystem::path name (s.final_particle_file);
      AssertThrow (s.final_particle_file.empty () ||
                     (name == name.filename () && name != "." && name != ".."),
                   dealii::ExcMessage (
                     "parameter 'Output/Final particle file' = '" +
                     s.final_particle_file +
                     "': allowed: a file name without a directory (it is "
                     "written in Output/Directory), or empty for none"));
    }
    {
      PrmScope r (prm, "Restart");
      s.restart_file = r.get ("File");
      if (!s.restart_file.empty () &&
          std::filesystem::path (s.restart_file).is_relative ())
        s.restart_file =
          (std::filesystem::path (prm_file).parent_path () / s.restart_file)
            .string ();
    }
    {
      PrmScope      th (prm, "Thermal");
      ThermalInput &t         = s.thermal;
      t.enabled               = th.get_bool ("Enabled");
      t.conductance_from_area = th.get ("Conductance input") == "area";
      t.contact_conductance =
        th.get_double ("Contact conductance", Range::non_negative ());
      t.conductance_coefficient = th.get_double (
        "Contact conductance coefficient", Range::non_negative ());
      t.contact_area_factor =
        th.get_double ("Contact area factor", Range::positive ());
      t.friction_heat_fraction =
        th.get_double ("Friction heat fraction", Range::closed (0., 1.));
      t.ambient_temperature =
        th.get_double ("Ambient temperature", Range::positive ());
      t.convection_coefficient =
        th.get_double ("Convection coefficient", Range::non_negative ());
      t.emissivity = th.get_double ("Emissivity", Range::closed (0., 1.));
      t.thermal_expansion = th.get_bool ("Thermal expansion");
      t.update_interval   = th.get_integer ("Update interval");
      t.safety_factor =
        th.get_double ("Safety factor", Range::left_open (0., 1.));
      t.allow_step_above_critical =
        th.get_bool ("Allow time step above critical");
      t.youngs_modulus_factor = th.get ("Young modulus factor");
      t.friction_factor       = th.get ("Friction factor");
      t.conductance_factor    = th.get ("Conductance factor");
      for (const std::string key :
           {"Young modulus factor", "Friction factor", "Conductance factor"})
        core::TimeFunction (th.path (key), th.get (key), 1, "T");
    }
    {
      PrmScope p (prm, "Physics");
      s.gravity                 = p.get_tensor<dim> ("Gravity");
      const std::string damping = p.get ("Background damping");
      s.background_damping      = damping == "none" ? BackgroundDamping::none
                                  : damping == "viscous" ? BackgroundDamping::viscous
                                                         : BackgroundDamping::local;
      s.background_damping_coefficient =
        p.get_double ("Background damping coefficient",
                      s.background_damping == BackgroundDamping::local
                        ? Range{0., 1., true, false}
                        : Range::non_negative ());
      s.cylinder_length = p.get_double ("Cylinder length", Range::positive ());
    }
    {
      PrmScope         c (prm, "Contact law");
      ContactLawInput &law = s.contact_law;
      law.choice.normal    = parse_choice<NormalForceModel> (
        c.path ("Normal force"), c.get ("Normal force"));
      law.choice.damping = parse_choice<NormalDampingModel> (
        c.path ("Normal damping"), c.get ("Normal damping"));
      law.choice.tangential = parse_choice<TangentialForceModel> (
        c.path ("Tangential force"), c.get ("Tangential force"));
      law.normal_stiffness =
        c.get_double ("Normal stiffness", Range::non_negative ());
      law.damping_input = parse_choice<DampingInput> (c.path ("Damping input"),
                                                      c.get ("Damping input"));
      law.restitution =
        c.get_double ("Coefficient of restitution", Range::left_open (0., 1.));
      law.damping_ratio =
        c.get_double ("Damping ratio", Range::non_negative ());
      law.tangential_stiffness_ratio =
        c.get_double ("Tangential stiffness ratio", Range::non_negative ());
      law.friction =
        c.get_double ("Friction coefficient", Range::non_negative ());
      law.hunt_crossley_p =
        c.get_double ("Hunt-Crossley overlap exponent", Range::non_negative ());
      law.hunt_crossley_q =
        c.get_double ("Hunt-Crossley velocity exponent", Range::positive ());
      law.mindlin_two_thirds = c.get_bool ("Mindlin two-thirds factor");
      law.clip_tension       = c.get_bool ("Clip tensile normal force");
      law.yield_stress = c.get_double ("Yield stress", Range::positive ());
      law.contact_yield_stress =
        c.get_double ("Contact yield stress", Range::non_negative ());
      law.yield_stress_factor =
        c.get_double ("Yield stress factor", Range::positive ());
      law.bonds    = c.get_bool ("Bonds");
      law.bond_gap = c.get_double ("Bond gap", Range::non_negative ());
      law.bond_normal_stiffness =
        c.get_double ("Bond normal stiffness", Range::non_negative ());
      law.bond_tangential_stiffness_ratio = c.get_double (
        "Bond tangential stiffness ratio", Range::non_negative ());
      if (law.bonds)
      {
        law.bond_normal_strength =
          c.get_double ("Bond normal strength", Range::positive ());
        law.bond_tangential_strength =
          c.get_double ("Bond tangential strength", Range::positive ());
      }
      law.choice.rolling = parse_choice<RollingResistanceModel> (
        c.path ("Rolling resistance"), c.get ("Rolling resistance"));
      law.rolling_resistance_length =
        c.get_double ("Rolling resistance length", Range::non_negative ());
      law.twisting_resistance_length =
        c.get_double ("Twisting resistance length", Range::non_negative ());
      law.rolling_stiffness_factor =
        c.get_double ("Rolling stiffness factor", Range::non_negative ());
      law.twisting_stiffness_factor =
        c.get_double ("Twisting stiffness factor", Range::non_negative ());
      law.hardening_exponent =
        c.get_double ("Hardening exponent", Range{0., 1., true, false});
      law.hollomon_constant =
        c.get_double ("Hollomon constant", Range::non_negative ());
      law.walton_braun_eq87 =
        c.get ("Walton-Braun loading stiffness") == "storakers";
      law.walton_braun_unloading = parse_choice<WaltonBraunUnloading> (
        c.path ("Walton-Braun unloading"), c.get ("Walton-Braun unloading"));
      law.walton_braun_s =
        c.get_double ("Walton-Braun S", Range::non_negative ());
      law.walton_braun_b =
        c.get_double ("Walton-Braun B", Range::non_negative ());
      law.walton_braun_unloading_stiffness = c.get_double (
        "Walton-Braun unloading stiffness", Range::non_negative ());
      if (law.choice.normal == NormalForceModel::walton_braun &&
          law.walton_braun_unloading == WaltonBraunUnloading::constant)
        AssertThrow (
          law.walton_braun_unloading_stiffness > 0.,
          dealii::ExcMessage (
            "parameter '" + c.path ("Walton-Braun unloading stiffness") +
            "' = " +
            core::format_number (law.walton_braun_unloading_stiffness) +
            " is out of range for constant unloading; allowed range: "
            "(0, inf), at least k_L of every contact"));
    }
    {
      PrmScope ms (prm, "Materials");
      for (unsigned int m = 0; m < counts.n_materials; ++m)
      {
        PrmScope ps (ms, numbered ("Material", m));
        Material mat;
        mat.density = ps.get_double ("Density", Range::positive ());
        mat.youngs_modulus =
          ps.get_double ("Young modulus", Range::positive ());
        mat.poisson_ratio =
          ps.get_double ("Poisson ratio", Range::open (-1., 0.5));
        mat.stiffness_area_fraction =
          ps.get_double ("Stiffness area fraction", Range::left_open (0., 1.));
        mat.specific_heat = ps.get_double ("Specific heat", Range::positive ());
        mat.thermal_conductivity =
          ps.get_double ("Thermal conductivity", Range::positive ());
        mat.thermal_expansion = ps.get_double ("Thermal expansion coefficient",
                                               Range::non_negative ());
        mat.heat_generation =
          ps.get_double ("Heat generation", Range{-1e300, 1e300, true, true});
        s.materials.push_back (mat);
      }
    }
    const auto check_material =
      [&] (const PrmScope &scope, const std::string &key = "Material")
    {
      const long int m = scope.get_integer (key);
      AssertThrow (m < static_cast<long int> (counts.n_materials),
                   dealii::ExcMessage ("parameter '" + scope.path (key) +
                                       "' = " + std::to_string (m) +
                                       " is out of range; allowed range: [0, " +
                                       std::to_string (counts.n_materials - 1) +
                                       "]"));
      return static_cast<unsigned int> (m);
    };
    {
      PrmScope ps (prm, "Particles");
      for (unsigned int i = 0; i < counts.n_particles; ++i)
      {
        PrmScope           p (ps, numbered ("Particle", i));
        ParticleInput<dim> in;
        in.position = dealii::Point<dim> (p.get_tensor<dim> ("Position"));
        in.radius   = p.get_double ("Radius", Range::positive ());
        in.velocity = p.get_tensor<dim> ("Velocity");
        in.angular_velocity =
          p.get_tensor<rotation_dim<dim>> ("Angular velocity");
        in.material              = check_material (p);
        in.force                 = p.get ("Force");
        in.moment                = p.get ("Moment");
        const std::string motion = p.get ("Motion");
        in.motion                = motion == "free" ? PrescribedMotion::free
                                   : motion == "velocity" ? PrescribedMotion::velocity
                                                          : PrescribedMotion::displacement;
        in.prescribed            = p.get ("Prescribed motion");
        in.fixed_rotation        = p.get ("Rotation") == "fixed";
        in.temperature = p.get_double ("Temperature", Range::positive ());
        in.heat_source = p.get ("Heat source");
        core::TimeFunction (p.path ("Heat source"), in.heat_source, 1);
        // Parse the expressions now so that errors stop the run before it
        // starts.
        core::TimeFunction (p.path ("Force"), in.force, dim);
        core::TimeFunction (p.path ("Moment"), in.moment, rotation_dim<dim>);
        core::TimeFunction (p.path ("Prescribed motion"), in.prescribed, dim);
        s.particles.push_back (in);
      }
      const std::string file = ps.get ("Particle file");
      if (!file.empty ())
      {
        std::filesystem::path path (file);
        if (path.is_relative ())
          path = std::filesystem::path (prm_file).parent_path () / path;
        // Moved, not copied: a file may hold millions of particles.
        std::vector<ParticleInput<dim>> from_file =
          read_particle_file<dim> (path.string (),
                                   ps.path ("Particle file"),
                                   counts.n_materials,
                                   293.15);
        // Without particles in the prm the list is taken over: inserting
        // would hold the file's list twice.
        if (s.particles.empty ())
          s.particles = std::move (from_file);
        else
          s.particles.insert (s.particles.end (),
                              std::make_move_iterator (from_file.begin ()),
                              std::make_move_iterator (from_file.end ()));
      }
    }
    std::size_t first_box_wall = 0;
    {
      PrmScope ws (prm, "Walls");
      for (unsigned int w = 0; w < counts.n_walls; ++w)
      {
        PrmScope  p (ws, numbered ("Wall", w));
        Wall<dim> wall;
        wall.point    = dealii::Point<dim> (p.get_tensor<dim> ("Point"));
        wall.normal   = read_direction<dim> (p, "Normal");
        wall.pivot    = p.get ("Pivot").empty ()
                          ? wall.point
                          : dealii::Point<dim> (p.get_tensor<dim> ("Pivot"));
        wall.material = check_material (p);
        s.walls.push_back (wall);
        s.wall_thermal.push_back (read_thermal_boundary (p));
        s.wall_motion.push_back (read_wall_motion (p, dim, rotation_dim<dim>));
      }
      for (unsigned int k = 0; k < counts.n_cylinders; ++k)
        add_cylinder (
          PrmScope (ws, numbered ("Cylinder", k)), check_material, s);
      s.periodic.axis = parse_periodic_axes<dim> (ws);
      first_box_wall  = s.walls.size ();
      if (!ws.get ("Box").empty ())
        add_box_walls (ws, check_material (ws, "Box material"), s);
      AssertThrow (
        !(s.contact_law.bonds && counts.n_surfaces > 0),
        dealii::ExcMessage (
          "parameter 'Contact law/Bonds' = true is not supported with "
          "'Walls/Number of surfaces' = " +
          std::to_string (counts.n_surfaces) +
          " (bonds to surface meshes are not implemented); allowed: Bonds = "
          "false, or Number of surfaces = 0"));
      for (unsigned int k = 0; k < counts.n_surfaces; ++k)
      {
        PrmScope          p (ws, numbered ("Surface", k));
        SurfaceInput<dim> in;
        in.mesh     = read_surface_mesh<dim> (p, prm_file, check_material (p));
        in.velocity = p.get ("Velocity");
        in.angular_velocity = p.get ("Angular velocity");
        in.centre           = dealii::Point<dim> (p.get_tensor<dim> ("Centre"));
        in.thermal          = read_thermal_boundary (p);
        core::TimeFunction (p.path ("Velocity"), in.velocity, dim);
        core::TimeFunction (
          p.path ("Angular velocity"), in.angular_velocity, rotation_dim<dim>);
        s.surfaces.push_back (in);
      }
    }
    s.insertion = parse_insertion_parameters<dim> (prm, counts.n_materials);
    {
      PrmScope r (prm, "Removal");
      s.removal = !r.get ("Box").empty ();
      if (s.removal)
        std::tie (s.removal_lower, s.removal_upper) = parse_box<dim> (r, "Box");
    }
    check_insertion_in_period (s);
    if (s.insertion.method != InsertionMethod::none && !s.insertion.pouring ())
      for (const ParticleInput<dim> &in :
           Insertion<dim> (s.insertion, s.periodic).fill (s.particles))
        s.particles.push_back (in);
    {
      // Any particle present at t = 0: the prm's, the file's and a fill's.
      PrmScope o (prm, "Output");
      s.probe_particles =
        parse_indices (o, "Probe particles", s.particles.size ());
      SceneCounts present = counts;
      present.n_particles = s.particles.size ();
      // The Box planes follow the Wall k and the Cylinder k.
      present.n_walls  = s.walls.size () - counts.n_cylinders;
      s.probe_contacts = parse_contact_probes (o, "Probe contacts", present);
      s.probe_walls = parse_indices (o, "Probe walls", s.walls.size (), "wall");
    }
    check_particles_against_cylinders (counts, s);
    check_periodic_extent (s);
    check_box_width (PrmScope (prm, "Walls"), s, first_box_wall);
    check_walton_braun_unloading (PrmScope (prm, "Contact law"), s);
    return s;
  }

  template <int dim>
  SceneParameters<dim>
  read_scene_parameters (
    const std::string                                      &prm_file,
    const std::vector<std::pair<std::string, std::string>> &overrides)
  {
    const SceneCounts counts = SceneCounts::read (prm_file);
    AssertThrow (
      counts.dimension == dim,
      dealii::ExcMessage (
        "parameter 'Dimension' = " + std::to_string (counts.dimension) +
        (counts.dimension_set ? std::string ()
                              : " (its default: the file does not set it)") +
        " but a " + std::to_string (dim) + "D scene was requested"));
    ParameterHandler prm;
    declare_scene_parameters (prm, counts);
    core::read_parameter_file (prm, prm_file);
    for (const auto &[path, value] : overrides)
      core::set_by_path (prm, path, value);
    return parse_scene_parameters<dim> (prm, counts, prm_file);
  }

  template SceneParameters<2>
  parse_scene_parameters<2> (ParameterHandler &,
                             const SceneCounts &,
                             const std::string &);
  template SceneParameters<3>
  parse_scene_parameters<3> (ParameterHandler &,
                             const SceneCounts &,
                             const std::string &);
  template SceneParameters<2>
  read_scene_parameters<2> (
    const std::string &,
    const std::vector<std::pair<std::string, std::string>> &);
  template SceneParameters<3>
  read_scene_parameters<3> (
    const std::string &,
    const std::vector<std::pair<std::string, std::string>> &);
} // namespace demfe::dem
