#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <demfe/core/output_directory.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/core/prm_scope.h>
#include <demfe/fem/fem_parameters.h>
#include <demfe/fem/function_parsing.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

namespace demfe::fem
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {

    std::vector<double>
    get_list (const core::PrmScope &s,
              const std::string    &key,
              const unsigned int    n)
    {
      const std::vector<std::string> items =
        dealii::Utilities::split_string_list (s.get (key), ',');
      AssertThrow (items.size () == n,
                   dealii::ExcMessage ("parameter '" + s.path (key) + "' = '" +
                                       s.get (key) + "' must have exactly " +
                                       std::to_string (n) +
                                       " comma separated components"));
      std::vector<double> values;
      for (const std::string &item : items)
      {
        try
        {
          values.push_back (dealii::Utilities::string_to_double (item));
        }
        catch (...)
        {
          AssertThrow (false,
                       dealii::ExcMessage ("parameter '" + s.path (key) +
                                           "' = '" + s.get (key) +
                                           "' is not a list of numbers"));
        }
      }
      return values;
    }

    std::vector<bool>
    get_components (const core::PrmScope &s,
                    const std::string    &key,
                    const unsigned int    n)
    {
      const std::string text = s.get (key);
      if (text == "all")
        return std::vector<bool> (n, true);
      std::vector<bool> mask (n, false);
      for (const std::string &item :
           dealii::Utilities::split_string_list (text, ','))
      {
        const std::string names = "xyz";
        unsigned int      c     = n;
        if (item.size () == 1 && names.find (item[0]) != std::string::npos)
          c = names.find (item[0]);
        else if (item.size () == 1 && std::isdigit (item[0]))
          c = item[0] - '0';
        AssertThrow (c < n,
                     dealii::ExcMessage (
                       "parameter '" + s.path (key) + "' = '" + text +
                       "' must be 'all' or a list of components in [0, " +
                       std::to_string (n - 1) + "] (or x, y, z)"));
        mask[c] = true;
      }
      return mask;
    }

    template <int dim>
    void
    check_functions (const FemParameters &p)
    {
      const unsigned int n = p.n_components ();
      parse_function<dim> ("Loads/Body force", p.body_force, dim);
      parse_function<dim> ("Loads/Heat source", p.heat_source, 1);
      parse_function<dim> (
        "Initial conditions/Displacement", p.initial_displacement, dim);
      parse_function<dim> (
        "Initial conditions/Velocity", p.initial_velocity, dim);
      parse_function<dim> (
        "Initial conditions/Temperature", p.initial_temperature, 1);
      if (!p.exact_solution.empty ())
        parse_function<dim> (
          "Verification/Exact solution", p.exact_solution, n);
      for (unsigned int i = 0; i < p.boundary_conditions.size (); ++i)
        parse_function<dim> ("Boundary condition " + std::to_string (i) +
                               "/Function",
                             p.boundary_conditions[i].expression,
                             n);
    }

    std::string
    zeros (const unsigned int n)
    {
      std::string s = "0";
      for (unsigned int i = 1; i < n; ++i)
        s += "; 0";
      return s;
    }
  } // namespace

  unsigned int
  FemParameters::n_components () const
  {
    return problem == Problem::heat ? 1 : dimension;
  }

  void
  declare_fem_parameters (ParameterHandler &prm)
  {
    prm.declare_entry ("Application",
                       "fem",
                       Anything (),
                       "Dispatch key of ./demfe run (fem here).");
    prm.declare_entry (
      "Problem",
      "elasticity",
      Selection ("elasticity|elastodynamics|dynamic_relaxation|heat"),
      "elasticity: quasi-static solve (CG + AMG); "
      "elastodynamics: explicit central difference; "
      "dynamic_relaxation: damped explicit run to the "
      "static solution; heat: conduction.");
    prm.declare_entry ("Dimension", "2", Integer (), "2 or 3.");
    prm.enter_subsection ("Finite element");
    prm.declare_entry ("Degree", "1", Integer (), "Q<degree> Lagrange.");
    prm.leave_subsection ();

    prm.enter_subsection ("Mesh");
    prm.declare_entry ("Shape",
                       "box",
                       Selection ("box|beam|plate|cylinder|gmsh"),
                       "box (beam and plate are aliases): subdivided "
                       "hyper-rectangle, boundary ids 0/1 at x min/max, 2/3 "
                       "at y min/max, 4/5 at z min/max. cylinder (3D, axis "
                       "x, centred at 0): 0 hull, 1 x = -Length/2, 2 x = "
                       "+Length/2; in 2D a disc of Radius, id 0. gmsh: "
                       "physical ids of File.");
    prm.declare_entry ("Lower corner", "0, 0", Anything (), "dim numbers.");
    prm.declare_entry ("Upper corner", "1, 1", Anything (), "dim numbers.");
    prm.declare_entry ("Subdivisions",
                       "1, 1",
                       Anything (),
                       "Cells per direction before refinement.");
    prm.declare_entry (
      "Radius", "0.5", Double (), "cylinder or disc, in [1e-100, 1e100].");
    prm.declare_entry (
      "Length", "1", Double (), "cylinder, in [1e-100, 1e100].");
    prm.declare_entry (
      "File", "", Anything (), "Gmsh .msh file, relative to the prm file.");
    prm.declare_entry ("Global refinements", "0", Integer ());
    prm.leave_subsection ();

    for (unsigned int i = 0; i < max_boundary_conditions; ++i)
    {
      prm.enter_subsection ("Boundary condition " + std::to_string (i));
      prm.declare_entry ("Boundary id", "-1", Integer (), "-1: unused.");
      prm.declare_entry ("Type", "dirichlet", Selection ("dirichlet|neumann"));
      prm.declare_entry ("Components",
                         "all",
                         Anything (),
                         "Dirichlet components: all or a list (x, y, z).");
      prm.declare_entry ("Function",
                         "0",
                         Anything (),
                         "Displacement, traction (elasticity), temperature "
                         "or inward heat flux (heat) of x, y, z, t; one "
                         "expression per component separated by ';'.");
      prm.leave_subsection ();
    }

    prm.enter_subsection ("Material");
    prm.declare_entry ("Young's modulus", "1", Double ());
    prm.declare_entry ("Poisson ratio", "0.3", Double ());
    prm.declare_entry ("Density", "1", Double ());
    prm.declare_entry ("Conductivity", "1", Double ());
    prm.declare_entry ("Heat capacity", "1", Double (), "Per unit mass.");
    prm.declare_entry ("Rayleigh mass coefficient",
                       "0",
                       Double (),
                       "alpha in C = alpha M + beta K.");
    prm.declare_entry ("Rayleigh stiffness coefficient", "0", Double ());
    prm.leave_subsection ();

    prm.enter_subsection ("Loads");
    prm.declare_entry ("Body force",
                       "",
                       Anything (),
                       "Force per volume, dim expressions; empty: zero.");
    prm.declare_entry ("Heat source", "0", Anything (), "Power per volume.");
    prm.leave_subsection ();

    prm.enter_subsection ("Initial conditions");
    prm.declare_entry ("Displacement", "", Anything (), "empty: zero.");
    prm.declare_entry ("Velocity", "", Anything (), "empty: zero.");
    prm.declare_entry ("Temperature", "0", Anything ());
    prm.leave_subsection ();

    prm.enter_subsection ("Heat");
    prm.declare_entry ("Scheme",
                       "theta",
                       Selection ("steady|theta|explicit"),
                       "explicit: forward Euler with lumped capacity.");
    prm.declare_entry ("Theta", "1", Double (), "1 implicit Euler, 0.5 CN.");
    prm.leave_subsection ();

    prm.enter_subsection ("Time");
    prm.declare_entry ("End time", "1", Double ());
    prm.declare_entry ("Time step",
                       "0",
                       Double (),
                       "0: Courant number times the critical step "
                       "(explicit schemes).");
    prm.declare_entry ("Courant number", "0.9", Double ());
    prm.leave_subsection ();

    prm.enter_subsection ("Dynamic relaxation");
    prm.declare_entry ("Damping", "viscous", Selection ("kinetic|viscous"));
    prm.declare_entry ("Tolerance",
                       "1e-8",
                       Double (),
                       "Stop when |unbalanced force| < Tolerance |load|.");
    prm.declare_entry (
      "Max iterations", "1000000", Integer (), "Per load increment.");
    prm.declare_entry ("Load increments",
                       "1",
                       Integer (),
                       "Apply the loads (body force, tractions, prescribed "
                       "displacements) in this many equal increments, each "
                       "relaxed to the tolerance.");
    prm.leave_subsection ();

    prm.enter_subsection ("Solver");
    prm.declare_entry ("Tolerance", "1e-12", Double (), "Relative residual.");
    prm.declare_entry ("Max iterations", "10000", Integer ());
    prm.leave_subsection ();

    prm.enter_subsection ("Verification");
    prm.declare_entry ("Exact solution",
                       "",
                       Anything (),
                       "Expressions for L2 and H1 errors; empty: none.");
    prm.leave_subsection ();

    prm.enter_subsection ("Output");
    prm.declare_entry ("Directory", "", Anything (), "empty: output/<stem>.");
    prm.declare_entry ("VTU", "true", Bool ());
    prm.declare_entry ("Output interval",
                       "0",
                       Integer (),
                       "Steps between VTU files; 0: last only.");
    prm.declare_entry ("History interval", "1", Integer ());
    prm.declare_entry ("Probe point",
                       "",
                       Anything (),
                       "dim numbers: the node nearest to it is recorded in "
                       "history.csv of explicit runs; empty: the box's "
                       "upper corner.");
    prm.leave_subsection ();
  }

  FemParameters
  read_fem_parameters (
    const std::string                                      &prm_file,
    const std::vector<std::pair<std::string, std::string>> &overrides)
  {
    using core::Range;
    ParameterHandler prm;
    declare_fem_parameters (prm);
    core::read_parameter_file (prm, prm_file);
    for (const auto &[path, value] : overrides)
      core::set_by_path (prm, path, value);

    FemParameters p;
    p.prm_file                = prm_file;
    const std::string problem = prm.get ("Problem");
    p.problem                 = problem == "elasticity" ? Problem::elasticity
                                : problem == "elastodynamics" ? Problem::elastodynamics
                                : problem == "heat"           ? Problem::heat
                                                    : Problem::dynamic_relaxation;
    const long dimension      = prm.get_integer ("Dimension");
    AssertThrow (dimension == 2 || dimension == 3,
                 dealii::ExcMessage (
                   "parameter 'Dimension' = " + std::to_string (dimension) +
                   " must be 2 or 3"));
    p.dimension            = dimension;
    const unsigned int dim = p.dimension;
    {
      core::PrmScope s (prm, "Finite element");
      const double   degree = s.get_integer ("Degree");
      core::check_parameter (s.path ("Degree"), degree, Range::closed (1, 4));
      p.degree = degree;
    }
    {
      core::PrmScope  s (prm, "Mesh");
      MeshParameters &m = p.mesh;
      m.shape           = s.get ("Shape");
      if (m.shape == "cylinder" && dim == 2)
        m.shape = "disc";
      if (m.shape == "box" || m.shape == "beam" || m.shape == "plate")
      {
        m.lower_corner = get_list (s, "Lower corner", dim);
        m.upper_corner = get_list (s, "Upper corner", dim);
        for (unsigned int d = 0; d < dim; ++d)
        {
          const std::string index = "[" + std::to_string (d) + "]";
          core::check_parameter (
            s.path ("Lower corner") + index,
            m.lower_corner[d],
            Range::open (-std::numeric_limits<double>::infinity (),
                         std::numeric_limits<double>::infinity ()));
          core::check_parameter (
            s.path ("Upper corner") + index,
            m.upper_corner[d],
            Range::open (m.lower_corner[d],
                         std::numeric_limits<double>::infinity ()),
            "above the lower corner");
          // The cell sizes and their inverses (the stiffness) must stay
          // finite: 1e-100 m to 1e100 m.
          const double width = m.upper_corner[d] - m.lower_corner[d];
          AssertThrow (width >= 1e-100 && width <= 1e100,
                       dealii::ExcMessage (
                         "the mesh width " + core::format_number (width) +
                         " m along axis " + std::to_string (d) + " ('" +
                         s.path ("Upper corner") + "' - '" +
                         s.path ("Lower corner") +
                         "') is out of range; allowed range: [1e-100, "
                         "1e100]"));
        }
        for (const double n : get_list (s, "Subdivisions", dim))
        {
          core::check_parameter (
            s.path ("Subdivisions"), n, Range::closed (1, 1e6));
          AssertThrow (n == std::floor (n),
                       dealii::ExcMessage (
                         "parameter '" + s.path ("Subdivisions") + "' = '" +
                         s.get ("Subdivisions") + "' must hold integers"));
          m.subdivisions.push_back (n);
        }
      }
      // The box's widths' range: beyond it element integrals leave a double.
      m.radius = s.get_double ("Radius", Range::closed (1e-100, 1e100));
      m.length = s.get_double ("Length", Range::closed (1e-100, 1e100));
      m.file   = s.get ("File");
      if (m.shape == "gmsh")
      {
        std::filesystem::path file (m.file);
        if (file.is_relative ())
          file = std::filesystem::path (prm_file).parent_path () / file;
        m.file = file.string ();
        AssertThrow (std::filesystem::is_regular_file (m.file),
                     dealii::ExcMessage ("parameter '" + s.path ("File") +
                                         "' = '" + s.get ("File") +
                                         "': no such mesh file"));
      }
      const double refinements = s.get_integer ("Global refinements");
      core::check_parameter (
        s.path ("Global refinements"), refinements, Range::closed (0, 12));
      m.global_refinements = refinements;
    }
    for (unsigned int i = 0; i < max_boundary_conditions; ++i)
    {
      core::PrmScope s (prm, "Boundary condition " + std::to_string (i));
      const double   id = s.get_integer ("Boundary id");
      core::check_parameter (
        s.path ("Boundary id"), id, Range::closed (-1, 255));
      if (id < 0)
        continue;
      BoundaryCondition bc;
      bc.boundary_id = id;
      bc.type        = s.get ("Type") == "dirichlet" ? BoundaryType::dirichlet
                                                     : BoundaryType::neumann;
      bc.components  = get_components (s, "Components", p.n_components ());
      bc.expression  = s.get ("Function");
      for (const BoundaryCondition &other : p.boundary_conditions)
        AssertThrow (other.boundary_id != bc.boundary_id,
                     dealii::ExcMessage (
                       "parameter '" + s.path ("Boundary id") +
                       "' = " + std::to_string (bc.boundary_id) +
                       " is already used by an earlier boundary condition"));
      p.boundary_conditions.push_back (bc);
    }
    {
      core::PrmScope s (prm, "Material");
      p.youngs_modulus = s.get_double ("Young's modulus", Range::positive ());
      p.poisson_ratio  = s.get_double ("Poisson ratio", Range::open (-1, 0.5));
      p.density        = s.get_double ("Density", Range::positive ());
      p.conductivity   = s.get_double ("Conductivity", Range::positive ());
      p.heat_capacity  = s.get_double ("Heat capacity", Range::positive ());
      p.rayleigh_mass =
        s.get_double ("Rayleigh mass coefficient", Range::non_negative ());
      p.rayleigh_stiffness =
        s.get_double ("Rayleigh stiffness coefficient", Range::non_negative ());
    }
    {
      core::PrmScope s (prm, "Loads");
      p.body_force  = s.get ("Body force");
      p.heat_source = s.get ("Heat source");
      if (p.body_force.empty ())
        p.body_force = zeros (dim);
    }
    {
      core::PrmScope s (prm, "Initial conditions");
      p.initial_displacement = s.get ("Displacement");
      p.initial_velocity     = s.get ("Velocity");
      p.initial_temperature  = s.get ("Temperature");
      if (p.initial_displacement.empty ())
        p.initial_displacement = zeros (dim);
      if (p.initial_velocity.empty ())
        p.initial_velocity = zeros (dim);
    }
    {
      core::PrmScope    s (prm, "Heat");
      const std::string scheme = s.get ("Scheme");
      p.heat_scheme            = scheme == "steady"  ? HeatScheme::steady
                                 : scheme == "theta" ? HeatScheme::theta
                                                     : HeatScheme::explicit_lumped;
      p.theta                  = s.get_double ("Theta", Range::closed (0.5, 1));
    }
    {
      core::PrmScope s (prm, "Time");
      p.end_time  = s.get_double ("End time", Range::positive ());
      p.time_step = s.get_double ("Time step", Range::non_negative ());
      p.courant_number =
        s.get_double ("Courant number", Range::left_open (0, 1));
      AssertThrow (p.time_step > 0 || p.problem != Problem::heat ||
                     p.heat_scheme != HeatScheme::theta,
                   dealii::ExcMessage (
                     "parameter 'Time/Time step' = 0: the theta scheme needs "
                     "a time step in (0, inf)"));
    }
    {
      core::PrmScope s (prm, "Dynamic relaxation");
      p.relaxation_damping   = s.get ("Damping") == "kinetic"
                                 ? RelaxationDamping::kinetic
                                 : RelaxationDamping::viscous;
      p.relaxation_tolerance = s.get_double ("Tolerance", Range::open (0, 1));
      const double n         = s.get_integer ("Max iterations");
      core::check_parameter (
        s.path ("Max iterations"), n, Range::closed (1, 1e9));
      p.relaxation_max_iterations = n;
      const double increments     = s.get_integer ("Load increments");
      core::check_parameter (
        s.path ("Load increments"), increments, Range::closed (1, 1e6));
      p.relaxation_increments = increments;
    }
    {
      core::PrmScope s (prm, "Solver");
      p.solver_tolerance = s.get_double ("Tolerance", Range::open (0, 1));
      const double n     = s.get_integer ("Max iterations");
      core::check_parameter (
        s.path ("Max iterations"), n, Range::closed (1, 1e9));
      p.solver_max_iterations = n;
    }
    {
      core::PrmScope s (prm, "Verification");
      p.exact_solution = s.get ("Exact solution");
    }
    {
      core::PrmScope s (prm, "Output");
      p.output_directory = s.get ("Directory");
      if (p.output_directory.empty ())
        p.output_directory = core::default_output_directory (prm_file);
      p.write_vtu                  = s.get_bool ("VTU");
      const double output_interval = s.get_integer ("Output interval");
      core::check_parameter (
        s.path ("Output interval"), output_interval, Range::closed (0, 1e9));
      p.output_interval             = output_interval;
      const double history_interval = s.get_integer ("History interval");
      core::check_parameter (
        s.path ("History interval"), history_interval, Range::closed (1, 1e9));
      p.history_interval = history_interval;
      if (!s.get ("Probe point").empty ())
        p.probe_point = get_list (s, "Probe point", dim);
      else if (!p.mesh.upper_corner.empty ())
        p.probe_point = p.mesh.upper_corner;
      else
        p.probe_point.assign (dim, 0.0);
    }
    if (dim == 2)
      check_functions<2> (p);
    else
      check_functions<3> (p);
    {
      // Without a Dirichlet id K is singular (rigid motions, constant T).
      bool dirichlet = false;
      for (const BoundaryCondition &bc : p.boundary_conditions)
        dirichlet = dirichlet || bc.type == BoundaryType::dirichlet;
      const bool static_problem =
        p.problem == Problem::elasticity ||
        p.problem == Problem::dynamic_relaxation ||
        (p.problem == Problem::heat && p.heat_scheme == HeatScheme::steady);
      AssertThrow (dirichlet || !static_problem,
                   dealii::ExcMessage (
                     "parameter 'Problem' = '" + problem +
                     "' needs at least one 'Boundary condition <i>' with 'Type "
                     "= dirichlet' (without one the static problem is "
                     "singular)"));
    }
    return p;
  }
} // namespace demfe::fem
