#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <demfe/core/output_directory.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/core/prm_scope.h>
#include <demfe/coupling/coupled_parameters.h>

#include <cmath>
#include <filesystem>

namespace demfe::coupling
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void
  declare_coupled_parameters (dealii::ParameterHandler &prm)
  {
    prm.declare_entry ("Application", "coupled", Anything ());
    prm.declare_entry ("Dimension", "2", Integer (2, 3), "2 or 3.");
    prm.enter_subsection ("Coupling");
    {
      prm.declare_entry ("DEM parameter file",
                         "",
                         Anything (),
                         "The DEM scene (a demfe-dem prm file), relative to "
                         "this file.");
      prm.declare_entry ("Mechanics parameter file",
                         "",
                         Anything (),
                         "The FE body (a demfe-fem prm file with Problem = "
                         "elastodynamics, dynamic_relaxation or elasticity); "
                         "empty: a rigid body.");
      prm.declare_entry ("Heat parameter file",
                         "",
                         Anything (),
                         "Heat conduction in the FE body (a demfe-fem prm "
                         "file with Problem = heat, same mesh); empty: no "
                         "heat exchange with the body.");
      prm.declare_entry ("Boundary ids",
                         "",
                         Anything (),
                         "FE boundary ids the particles can touch, "
                         "comma-separated.");
      prm.declare_entry ("Surface material",
                         "0",
                         Integer (0),
                         "DEM material index of the FE body (its E and nu "
                         "must equal the FE ones).");
      prm.declare_entry ("Sub-steps",
                         "0",
                         Integer (0),
                         "DEM steps per FE step; 0: as many as the FE step "
                         "limit allows.");
      prm.declare_entry ("End time",
                         "0",
                         Double (),
                         "Coupled run time [s]; 0: the DEM scene's.");
      prm.enter_subsection ("Quasi-static");
      {
        prm.declare_entry ("Tolerance",
                           "1e-6",
                           Double (),
                           "Converged when the unbalanced force of the FE "
                           "body and of the particles are both below this "
                           "fraction of the applied load.");
        prm.declare_entry ("Max FE steps",
                           "1000000",
                           Integer (1),
                           "Quasi-static runs: FE steps of the whole run "
                           "(all increments); a dynamic run ignores it.");
        prm.declare_entry ("Load increments",
                           "1",
                           Integer (),
                           "Apply the external loads (the particles' gravity "
                           "and prescribed forces, the FE body force and "
                           "tractions) in this many equal increments, each "
                           "relaxed until converged; quasi-static schemes "
                           "only.");
        prm.declare_entry ("Mass scaling",
                           "true",
                           Bool (),
                           "Scale the FE mass so that its critical step is "
                           "the DEM step (dynamic relaxation).");
      }
      prm.leave_subsection ();
      prm.enter_subsection ("Output");
      {
        prm.declare_entry ("Directory",
                           "",
                           Anything (),
                           "Empty: output/<name of this prm file>.");
        prm.declare_entry ("Snapshot interval",
                           "0",
                           Integer (0),
                           "FE steps between VTU snapshots of both sides; 0: "
                           "first and last only.");
        prm.declare_entry (
          "History interval", "1", Integer (1), "FE steps between rows.");
        prm.declare_entry ("Probe point",
                           "",
                           Anything (),
                           "FE point whose displacement and temperature "
                           "history.csv records; empty: none.");
      }
      prm.leave_subsection ();
    }
    prm.leave_subsection ();
  }

  CoupledParameters
  read_coupled_parameters (const std::string &prm_file,
                           const Overrides   &overrides)
  {
    using core::Range;
    dealii::ParameterHandler prm;
    declare_coupled_parameters (prm);
    core::read_parameter_file (prm, prm_file);

    CoupledParameters p;
    p.prm_file = prm_file;
    for (const auto &[path, value] : overrides)
    {
      const auto prefixed = [&] (const std::string &prefix, Overrides &to)
      {
        if (path.rfind (prefix, 0) != 0)
          return false;
        to.emplace_back (path.substr (prefix.size ()), value);
        return true;
      };
      if (!prefixed ("DEM/", p.dem_overrides) &&
          !prefixed ("Mechanics/", p.mechanics_overrides) &&
          !prefixed ("Heat/", p.heat_overrides))
        core::set_by_path (prm, path, value);
    }

    p.dimension = prm.get_integer ("Dimension");
    const std::filesystem::path directory =
      std::filesystem::path (prm_file).parent_path ();
    core::PrmScope c (prm, "Coupling");
    const auto     file = [&] (const std::string &key)
    {
      const std::string name = c.get (key);
      if (name.empty ())
        return name;
      const std::filesystem::path path =
        std::filesystem::path (name).is_relative ()
          ? directory / name
          : std::filesystem::path (name);
      std::error_code error;
      AssertThrow (
        std::filesystem::is_regular_file (path, error),
        dealii::ExcMessage ("parameter '" + c.path (key) + "' = '" + name +
                            "': file '" + path.string () + "' " +
                            (std::filesystem::exists (path, error)
                               ? "is not a regular file (a directory?)"
                               : "does not exist") +
                            "; allowed: a parameter file"));
      return path.string ();
    };
    p.dem_file       = file ("DEM parameter file");
    p.mechanics_file = file ("Mechanics parameter file");
    p.heat_file      = file ("Heat parameter file");
    AssertThrow (!p.dem_file.empty (),
                 dealii::ExcMessage ("parameter '" +
                                     c.path ("DEM parameter file") +
                                     "' is empty; it must name the DEM scene"));
    AssertThrow (!p.mechanics_file.empty () || !p.heat_file.empty (),
                 dealii::ExcMessage (
                   "parameters '" + c.path ("Mechanics parameter file") +
                   "' and '" + c.path ("Heat parameter file") +
                   "' are both empty; at least one must name an FE problem"));
    for (const std::string &id :
         dealii::Utilities::split_string_list (c.get ("Boundary ids")))
    {
      const double value = core::parse_number (c.path ("Boundary ids"), id);
      core::check_parameter (c.path ("Boundary ids"),
                             value,
                             Range::closed (0, 255),
                             "a boundary id");
      AssertThrow (value == std::floor (value),
                   dealii::ExcMessage (
                     "parameter '" + c.path ("Boundary ids") + "' lists " + id +
                     ", which is not a whole number; allowed: "
                     "boundary ids 0 to 255"));
      p.boundary_ids.insert (static_cast<unsigned int> (value));
    }
    AssertThrow (!p.boundary_ids.empty (),
                 dealii::ExcMessage (
                   "parameter '" + c.path ("Boundary ids") +
                   "' is empty; name the FE boundary ids the particles touch"));
    p.surface_material = c.get_integer ("Surface material");
    p.sub_steps        = c.get_integer ("Sub-steps");
    p.end_time         = c.get_double ("End time", Range::non_negative ());
    {
      core::PrmScope q (c, "Quasi-static");
      p.tolerance             = q.get_double ("Tolerance", Range::open (0, 1));
      p.max_fe_steps          = q.get_integer ("Max FE steps");
      p.mass_scaling          = q.get_bool ("Mass scaling");
      const double increments = q.get_integer ("Load increments");
      core::check_parameter (
        q.path ("Load increments"), increments, Range::closed (1, 1e6));
      p.load_increments = increments;
    }
    {
      core::PrmScope o (c, "Output");
      p.output_directory = o.get ("Directory");
      if (p.output_directory.empty ())
        p.output_directory = core::default_output_directory (prm_file);
      p.snapshot_interval = o.get_integer ("Snapshot interval");
      p.history_interval  = o.get_integer ("History interval");
      for (const std::string &x :
           dealii::Utilities::split_string_list (o.get ("Probe point")))
        p.probe_point.push_back (
          core::parse_number (o.path ("Probe point"), x));
      AssertThrow (
        p.probe_point.empty () || p.probe_point.size () == p.dimension,
        dealii::ExcMessage ("parameter '" + o.path ("Probe point") + "' has " +
                            std::to_string (p.probe_point.size ()) +
                            " components; it needs exactly " +
                            std::to_string (p.dimension)));
    }
    return p;
  }
} // namespace demfe::coupling
