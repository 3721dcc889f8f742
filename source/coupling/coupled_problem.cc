#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>

#include <demfe/core/csv_writer.h>
#include <demfe/core/error_handling.h>
#include <demfe/core/json_output.h>
#include <demfe/core/output_directory.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/core/run_requests.h>
#include <demfe/coupling/coupled_problem.h>
#include <demfe/coupling/fe_surface.h>
#include <demfe/coupling/nodal_transfer.h>
#include <demfe/dem/simulation.h>
#include <demfe/fem/elasticity.h>
#include <demfe/fem/explicit_dynamics.h>
#include <demfe/fem/fem_parameters.h>
#include <demfe/fem/heat_conduction.h>
#include <demfe/fem/point_evaluation.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

namespace demfe::coupling
{
  namespace
  {
    /// One of the coupled run's files read by @p read; an error in it
    /// names the file (and @p note, when given), since the DEM and FE
    /// files share parameter names.
    template <typename Read>
    auto
    read_named (const std::string &key,
                const std::string &file,
                Read             &&read,
                const std::string &note = "")
    {
      try
      {
        return read ();
      }
      catch (const std::exception &e)
      {
        throw dealii::ExcMessage ("in 'Coupling/" + key + "' = '" + file + "'" +
                                  (note.empty () ? "" : " (" + note + ")") +
                                  ": " + core::message_of (e));
      }
    }

    enum class Scheme
    {
      /// Explicit FE dynamics, DEM sub-steps.
      dynamic,
      /// Damped explicit FE and DEM to equilibrium.
      relaxation,
      /// DEM relaxation against static FE solves.
      static_iteration,
      /// A rigid body (heat only).
      rigid
    };

    const char *
    name_of (const Scheme s)
    {
      switch (s)
      {
      case Scheme::dynamic:
        return "dynamic";
      case Scheme::relaxation:
        return "dynamic_relaxation";
      case Scheme::static_iteration:
        return "static_iteration";
      default:
        return "rigid";
      }
    }

    /// One ParaView time series of datasets that share time steps.
    void
    write_pvd (
      const std::string                                              &file,
      const std::vector<std::pair<double, std::vector<std::string>>> &records)
    {
      std::ofstream out (file);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" "
             "version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
      for (const auto &[time, files] : records)
        for (unsigned int part = 0; part < files.size (); ++part)
          out << "  <DataSet timestep=\"" << std::setprecision (16) << time
              << "\" group=\"\" part=\"" << part << "\" file=\"" << files[part]
              << "\"/>\n";
      out << "</Collection>\n</VTKFile>\n";
    }

    template <int dim> class Problem
    {
    public:
      Problem (const CoupledParameters &p, const MPI_Comm comm);

      nlohmann::json
      run ();

    private:
      void
      before_forces (const unsigned long step, const double t);

      bool
      after_forces (const unsigned long step, const double t);

      /// Whether a stop was asked for on any rank (core/run_requests.h);
      /// a checkpoint request is answered with a notice.
      bool
      stop_agreed (const unsigned long step, const double t);

      /// The FE side at t^n = @p t, the end of a coupling step.
      void
      fe_step (const unsigned long n, const double t);

      void
      copy_surface ();

      /// Load factor k/N of increment @p k on both sides.
      void
      start_increment (const unsigned int k);

      VectorType
      ghosted (const VectorType &v, const dealii::IndexSet &relevant) const;

      void
      record (const unsigned long n, const double t);

      /// Coupling/Output/Probe point (not empty).
      dealii::Point<dim>
      probe_point () const;

      void
      snapshot (const double t);

      /// The energy account of both sides and of the interface (doc/
      /// coupling.md, "Energy account").
      nlohmann::json
      energy_summary (const nlohmann::json &dem_summary) const;

      const CoupledParameters &cp;
      MPI_Comm                 comm;
      bool                     root;
      dealii::Timer            timer;

      std::unique_ptr<fem::Elasticity<dim>>       elasticity;
      std::unique_ptr<fem::HeatConduction<dim>>   heat;
      std::unique_ptr<fem::ExplicitDynamics<dim>> dynamics;
      std::unique_ptr<FeSurface<dim>>             surface;
      std::unique_ptr<NodalTransfer<dim>>         forces;
      std::unique_ptr<NodalTransfer<dim>>         heat_input;
      std::unique_ptr<dem::Simulation<dim>>       dem;
      dealii::IndexSet                            mechanics_relevant;
      dealii::IndexSet                            heat_relevant;
      Scheme                                      scheme;
      unsigned int                                surface_index = 0;
      /// DEM steps x surface contacts on each of 'Coupling/Boundary ids':
      /// an id no particle touched is named at the end (a wrong id ran
      /// silently before).
      std::map<unsigned int, unsigned long> contact_steps;
      unsigned int                          sub_steps  = 1;
      double                                dt         = 0.;
      double                                mass_scale = 1.;
      double                                weight     = 0.;
      double                                gravity    = 0.;

      /// Contact load of the last coupling step and its nodal heat [W].
      VectorType contact_load;
      VectorType contact_heat;
      double     surface_time = 0.;

      /// Balance of this coupling step: the contacts' force (impulse
      /// average) and heat [J], and their worst mismatch so far.
      dealii::Tensor<1, dim> contact_force_sum;
      dealii::Tensor<1, dim> nodal_force_sum;
      double                 contact_heat_sum   = 0.;
      double                 nodal_heat_sum     = 0.;
      double                 max_force_mismatch = 0.;
      double                 max_heat_mismatch  = 0.;
      double                 heat_to_body       = 0.;

      /// Power of the FE surface on the particles at the last DEM step [W]
      /// and its work so far, trapezoidal like the DEM's energy balance.
      double surface_power = 0.;
      double surface_work  = 0.;

      /// The signal that stopped the run (core::signal_name), or empty.
      std::string stopped_by;

      /// Each FE file with its own Time/End time and Time step, which the
      /// coupling replaces.
      std::vector<std::tuple<std::string, double, double>> fe_file_times;

      // Quasi-static convergence, per load increment.
      double         fe_residual     = 1.;
      double         dem_residual    = 1.;
      double         previous_norm   = 0.;
      bool           converged       = false;
      unsigned long  fe_steps        = 0;
      unsigned int   increment       = 1;
      double         load_factor     = 1.;
      unsigned long  increment_start = 0;
      nlohmann::json increments      = nlohmann::json::array ();

      std::unique_ptr<core::CsvWriter>                         history;
      std::vector<std::pair<double, std::vector<std::string>>> snapshots;
      unsigned int                                             n_snapshots = 0;
    };

    template <int dim>
    Problem<dim>::Problem (const CoupledParameters &p, const MPI_Comm comm)
        : cp (p)
        , comm (comm)
        , root (dealii::Utilities::MPI::this_mpi_process (comm) == 0)
    {
      const std::string &dir = cp.output_directory;
      if (!cp.mechanics_file.empty ())
      {
        Overrides o = cp.mechanics_overrides;
        o.emplace_back ("Output/Directory", dir + "/fem");
        const fem::FemParameters fp = read_named (
          "Mechanics parameter file",
          cp.mechanics_file,
          [&] { return fem::read_fem_parameters (cp.mechanics_file, o); });
        // A static or relaxation problem has no time of its own.
        if (fp.problem == fem::Problem::elastodynamics)
          fe_file_times.push_back (
            {cp.mechanics_file, fp.end_time, fp.time_step});
        AssertThrow (fp.dimension == dim && fp.problem != fem::Problem::heat,
                     dealii::ExcMessage (
                       "parameter 'Coupling/Mechanics parameter file' = '" +
                       cp.mechanics_file + "' must be a " +
                       std::to_string (dim) +
                       "D elasticity, elastodynamics or dynamic_relaxation "
                       "problem"));
        AssertThrow (
          fp.rayleigh_stiffness == 0.,
          dealii::ExcMessage (
            "parameter 'Material/Rayleigh stiffness coefficient' of '" +
            cp.mechanics_file +
            "' must be 0 in a coupled run (mass-proportional "
            "damping only); allowed range: [0, 0]"));
        scheme = fp.problem == fem::Problem::elastodynamics ? Scheme::dynamic
                 : fp.problem == fem::Problem::dynamic_relaxation
                   ? Scheme::relaxation
                   : Scheme::static_iteration;
        elasticity = std::make_unique<fem::Elasticity<dim>> (fp, comm);
        elasticity->setup ();
        dealii::DoFTools::extract_locally_relevant_dofs (
          elasticity->dof_handler (), mechanics_relevant);
      }
      else
        scheme = Scheme::rigid;
      if (!cp.heat_file.empty ())
      {
        Overrides o = cp.heat_overrides;
        o.emplace_back ("Output/Directory", dir + "/heat");
        const fem::FemParameters hp = read_named (
          "Heat parameter file",
          cp.heat_file,
          [&] { return fem::read_fem_parameters (cp.heat_file, o); });
        fe_file_times.push_back ({cp.heat_file, hp.end_time, hp.time_step});
        AssertThrow (
          hp.dimension == dim && hp.problem == fem::Problem::heat,
          dealii::ExcMessage ("parameter 'Coupling/Heat parameter file' = '" +
                              cp.heat_file + "' must be a " +
                              std::to_string (dim) + "D heat problem"));
        AssertThrow (hp.heat_scheme == fem::HeatScheme::theta && hp.theta == 1.,
                     dealii::ExcMessage (
                       "the heat problem '" + cp.heat_file +
                       "' must use Scheme = theta with Theta = 1 (implicit "
                       "Euler) in a coupled run, so that each FE step "
                       "receives exactly the heat of its DEM sub-steps"));
        heat = std::make_unique<fem::HeatConduction<dim>> (hp, comm);
        heat->setup ();
        dealii::DoFTools::extract_locally_relevant_dofs (heat->dof_handler (),
                                                         heat_relevant);
      }
      const dealii::Triangulation<dim> &mesh =
        elasticity ? elasticity->dof_handler ().get_triangulation ()
                   : heat->dof_handler ().get_triangulation ();
      if (elasticity && heat)
      {
        // The same cells in the same places: the boundary nodes of one are
        // those of the other. The same description gives the same cells
        // in the same order on every rank.
        const dealii::Triangulation<dim> &other =
          heat->dof_handler ().get_triangulation ();
        bool same =
          other.n_global_active_cells () == mesh.n_global_active_cells ();
        if (same)
        {
          auto c = other.begin_active ();
          for (auto m = mesh.begin_active (); m != mesh.end () && same;
               ++m, ++c)
            same =
              c != other.end () &&
              m->is_locally_owned () == c->is_locally_owned () &&
              (!m->is_locally_owned () ||
               m->center ().distance (c->center ()) <= 1e-12 * m->diameter ());
        }
        same = dealii::Utilities::MPI::min (same ? 1u : 0u, comm) == 1u;
        AssertThrow (same,
                     dealii::ExcMessage (
                       "the meshes of 'Coupling/Mechanics parameter file' "
                       "and 'Coupling/Heat parameter file' differ (their "
                       "cells do not coincide); allowed: the same Mesh "
                       "subsection in both"));
      }
      surface = std::make_unique<FeSurface<dim>> (
        mesh, cp.boundary_ids, cp.surface_material, comm);
      for (const unsigned int id : cp.boundary_ids)
        contact_steps[id] = 0;

      // A probe outside the body is refused before anything is written.
      if (!cp.probe_point.empty ())
        try
        {
          if (elasticity)
            fem::evaluate_at_point (elasticity->dof_handler (),
                                    elasticity->solution (),
                                    probe_point ());
          else
            fem::evaluate_at_point (
              heat->dof_handler (), heat->solution (), probe_point ());
        }
        catch (const std::exception &)
        {
          std::string value;
          for (const double x : cp.probe_point)
            value += (value.empty () ? "" : ", ") + core::format_number (x);
          AssertThrow (false,
                       dealii::ExcMessage (
                         "parameter 'Coupling/Output/Probe point' = '" + value +
                         "' lies outside the FE mesh; allowed: a point of "
                         "the body"));
        }

      // The DEM, identical on every rank; only rank 0 keeps its output.
      Overrides o = cp.dem_overrides;
      o.emplace_back (
        "Output/Directory",
        root
          ? dir + "/dem"
          : dir + "/.rank" +
              std::to_string (dealii::Utilities::MPI::this_mpi_process (comm)));
      if (cp.end_time > 0.)
        o.emplace_back ("Time/End time", core::format_number (cp.end_time));
      dem::SceneParameters<dim> scene = read_named (
        "DEM parameter file",
        cp.dem_file,
        [&] { return dem::read_scene_parameters<dim> (cp.dem_file, o); });
      core::check_parameter (
        "Coupling/Surface material",
        cp.surface_material,
        core::Range::closed (0, scene.materials.size () - 1),
        "a material of the DEM scene");
      const dem::Material &material = scene.materials[cp.surface_material];
      if (elasticity)
      {
        const fem::FemParameters &fp = elasticity->parameters ();
        AssertThrow (
          std::abs (material.youngs_modulus - fp.youngs_modulus) <=
              1e-12 * fp.youngs_modulus &&
            material.poisson_ratio == fp.poisson_ratio,
          dealii::ExcMessage (
            "DEM material " + std::to_string (cp.surface_material) +
            " (Coupling/Surface material) has E = " +
            core::format_number (material.youngs_modulus) +
            ", nu = " + core::format_number (material.poisson_ratio) +
            " but the FE body has E = " +
            core::format_number (fp.youngs_modulus) +
            ", nu = " + core::format_number (fp.poisson_ratio) +
            "; the contact must see the body's material"));
      }
      AssertThrow (dim == 3 || scene.cylinder_length == 1.,
                   dealii::ExcMessage (
                     "parameter 'Physics/Cylinder length' = " +
                     core::format_number (scene.cylinder_length) +
                     " of the DEM scene; a 2D coupled run needs 1 (the FE "
                     "body is per unit thickness); allowed range: [1, 1]"));
      // A DEM checkpoint holds the particles but not the FE body, so it can
      // neither save nor resume a coupled run (a restarted DEM met a fresh
      // FE body at step 0 and crashed in its first FE step).
      AssertThrow (scene.restart_file.empty (),
                   dealii::ExcMessage (
                     "parameter 'Restart/File' = '" + scene.restart_file +
                     "' of the DEM scene '" + cp.dem_file +
                     "': a coupled run cannot restart, since a DEM "
                     "checkpoint does not hold the FE state; allowed: empty"));
      AssertThrow (!scene.adaptive_time_step,
                   dealii::ExcMessage (
                     "parameter 'Time/Adaptive time step' = true of the DEM "
                     "scene '" +
                     cp.dem_file +
                     "': a coupled run needs a fixed DEM step, since its FE "
                     "step is a whole number of them (Coupling/Sub-steps); "
                     "allowed: false"));
      AssertThrow (!scene.contact_law.bonds,
                   dealii::ExcMessage (
                     "parameter 'Contact law/Bonds' = true of the DEM scene '" +
                     cp.dem_file +
                     "' is not supported in a coupled run (bonds to the FE "
                     "surface, a surface mesh, are not implemented); "
                     "allowed: false"));
      AssertThrow (scene.checkpoint_interval == 0,
                   dealii::ExcMessage (
                     "parameter 'Output/Checkpoint interval' = " +
                     std::to_string (scene.checkpoint_interval) +
                     " of the DEM scene '" + cp.dem_file +
                     "': a coupled run writes no checkpoint, since a DEM "
                     "checkpoint does not hold the FE state; allowed range: "
                     "[0, 0]"));
      if (heat)
        AssertThrow (
          scene.thermal.enabled,
          dealii::ExcMessage (
            "the coupled run has a heat problem but the DEM scene '" +
            cp.dem_file +
            "' does not enable thermal physics (Thermal/Enabled)"));

      // Sub-steps and the FE step: the DEM step is the scene's (automatic
      // or given), the FE step a whole number of them.
      gravity = scene.gravity.norm ();
      // The DEM's own checks at the coupling's end time (a message names
      // the scene's Time/End time, which Coupling/End time sets).
      const auto make_dem = [&] ()
      {
        return read_named (
          "DEM parameter file",
          cp.dem_file,
          [&]
          {
            return std::make_unique<dem::Simulation<dim>> (
              scene, std::vector<dem::SurfaceMesh<dim>>{surface->mesh ()});
          },
          cp.end_time > 0. ? "its 'Time/End time' is 'Coupling/End time' = " +
                               core::format_number (cp.end_time) + " s"
                           : "");
      };
      double dem_dt = make_dem ()->time_step ();
      if (scheme == Scheme::dynamic || scheme == Scheme::relaxation)
      {
        const double limit = elasticity->parameters ().courant_number *
                             elasticity->critical_time_step ();
        if (scheme == Scheme::relaxation && cp.mass_scaling)
        {
          sub_steps = std::max (1u, cp.sub_steps);
          // Critical step scales with sqrt(mass): make it the FE step.
          mass_scale = std::pow (sub_steps * dem_dt / limit, 2);
        }
        else
        {
          // The automatic step of the coupled system is the smaller of the
          // two: a soft particle on a stiff body gets the FE limit, one DEM
          // step per FE step (below its own critical step, so stable).
          if (scene.time_step == 0. && cp.sub_steps == 0 && dem_dt > limit)
          {
            scene.time_step = limit;
            dem_dt          = make_dem ()->time_step ();
          }
          sub_steps =
            cp.sub_steps > 0
              ? cp.sub_steps
              : static_cast<unsigned int> (std::floor (limit / dem_dt));
          AssertThrow (
            sub_steps >= 1 && sub_steps * dem_dt <= limit,
            dealii::ExcMessage (
              "the FE step " + std::to_string (sub_steps) + " x DEM step " +
              core::format_number (dem_dt) + " s exceeds the FE step limit " +
              core::format_number (limit) +
              " s (Courant number x critical step of the mesh); "
              "allowed range of 'Coupling/Sub-steps': [1, " +
              std::to_string (
                static_cast<unsigned long> (std::floor (limit / dem_dt))) +
              "], and if that is empty set the DEM 'Time/Time step' "
              "below the FE limit"));
        }
      }
      else
        sub_steps = cp.sub_steps > 0 ? cp.sub_steps : 100;
      dt     = sub_steps * dem_dt;
      weight = 1. / sub_steps;
      // The run ends with a whole FE step, the first at or after the end
      // time: DEM sub-steps after the last FE step would never hand their
      // contact impulse to the body. The count is at most the DEM's steps,
      // which its constructor bounded above.
      const double fe_steps_to_end =
        std::max (1., std::ceil (scene.end_time / dt - 1e-9));
      scene.end_time = fe_steps_to_end * dt;
      // An FE file can also run alone (demfe-fem); here its time settings
      // are the coupling's.
      for (const auto &[file, end_time, time_step] : fe_file_times)
        if (root)
        {
          if (std::abs (end_time - scene.end_time) >= dt)
            std::cerr << "demfe-coupled: note: 'Time/End time' = "
                      << core::format_number (end_time) << " s of '" << file
                      << "' is not used: the coupled run ends at "
                      << core::format_number (scene.end_time)
                      << " s (Coupling/End time or the DEM scene's, to a "
                         "whole FE step)"
                      << std::endl;
          if (time_step > 0. && std::abs (time_step - dt) > 1e-12 * dt)
            std::cerr << "demfe-coupled: note: 'Time/Time step' = "
                      << core::format_number (time_step) << " s of '" << file
                      << "' is not used: the FE step is Coupling/Sub-steps = "
                      << sub_steps
                      << " DEM steps = " << core::format_number (dt) << " s"
                      << std::endl;
        }
      // The DEM writes its snapshots at the coupled ones (first and last
      // only: every n_steps).
      const unsigned long dem_steps =
        static_cast<unsigned long> (std::ceil (scene.end_time / dem_dt - 1e-9));
      // An interval beyond the run's steps writes the first and the last
      // snapshot, as one of dem_steps does (the product can exceed 2^32).
      const unsigned long longest = std::clamp (
        dem_steps,
        1ul,
        static_cast<unsigned long> (std::numeric_limits<unsigned int>::max ()));
      const unsigned long every =
        cp.snapshot_interval > 0
          ? static_cast<unsigned long> (sub_steps) * cp.snapshot_interval
          : longest;
      scene.snapshot_interval =
        !root ? 0 : static_cast<unsigned int> (std::min (every, longest));
      // The particles must sample the FE temperature and hand over their
      // heat in step with the FE: whole thermal updates per FE step (one by
      // default; the DEM refuses it if that exceeds its thermal limit).
      if (heat)
      {
        if (scene.thermal.update_interval == 0)
        {
          scene.thermal.update_interval     = sub_steps;
          scene.thermal.update_interval_key = "Coupling/Sub-steps";
        }
        AssertThrow (sub_steps % scene.thermal.update_interval == 0,
                     dealii::ExcMessage (
                       "parameter 'Thermal/Update interval' = " +
                       std::to_string (scene.thermal.update_interval) +
                       " of the DEM scene must divide the " +
                       std::to_string (sub_steps) +
                       " DEM steps of an FE step (Coupling/Sub-steps) in a "
                       "coupled run with heat; allowed: a divisor of " +
                       std::to_string (sub_steps) + ", or 0"));
      }
      // The surface carries the FE temperatures before the DEM is made: its
      // start-up thermal limit then counts the contacts with the body
      // (without them a too long thermal step was found only at the first
      // update, after the output was written).
      if (heat)
      {
        heat_input =
          std::make_unique<NodalTransfer<dim>> (*surface, heat->dof_handler ());
        heat->start_transient (dt);
        contact_heat.reinit (heat->dof_handler ().locally_owned_dofs (), comm);
        heat->set_nodal_heat ([this] (const double, VectorType &q)
                              { q += contact_heat; });
        surface->set_temperatures (
          heat->dof_handler (), ghosted (heat->solution (), heat_relevant), 0.);
      }
      dem = make_dem ();

      surface_index = dem->surface_meshes ().size () - 1;
      AssertThrow (cp.load_increments == 1 || scheme == Scheme::relaxation ||
                     scheme == Scheme::static_iteration,
                   dealii::ExcMessage (
                     "parameter 'Coupling/Quasi-static/Load increments' = " +
                     std::to_string (cp.load_increments) +
                     ": increments apply to quasi-static runs only (FE "
                     "Problem = dynamic_relaxation or elasticity), this one "
                     "is " +
                     name_of (scheme) + "; allowed range: [1, 1]"));
      if (elasticity)
      {
        forces = std::make_unique<NodalTransfer<dim>> (
          *surface, elasticity->dof_handler ());
        contact_load = elasticity->make_vector ();
        // The static solves see the contact load through the nodal-load
        // hook; the explicit schemes add it themselves.
        if (scheme == Scheme::static_iteration)
          elasticity->set_nodal_load ([this] (const double, VectorType &load)
                                      { load += contact_load; });
        const fem::FemParameters &fp = elasticity->parameters ();
        surface->set_motion (
          elasticity->dof_handler (),
          ghosted (elasticity->interpolate ("Initial conditions/Displacement",
                                            fp.initial_displacement),
                   mechanics_relevant),
          ghosted (elasticity->interpolate ("Initial conditions/Velocity",
                                            fp.initial_velocity),
                   mechanics_relevant));
        if (scheme == Scheme::dynamic || scheme == Scheme::relaxation)
        {
          dynamics = std::make_unique<fem::ExplicitDynamics<dim>> (
            *elasticity, dt, mass_scale);
          dynamics->set_damping (fp.rayleigh_mass);
        }
      }
      copy_surface ();
      start_increment (1);
      dem->before_forces = [this] (const unsigned long step, const double t)
      { before_forces (step, t); };
      dem->after_forces = [this] (const unsigned long step, const double t)
      { return after_forces (step, t); };
      dem->answer_run_requests = false;
    }

    template <int dim>
    VectorType
    Problem<dim>::ghosted (const VectorType       &v,
                           const dealii::IndexSet &relevant) const
    {
      VectorType g (v.locally_owned_elements (), relevant, comm);
      g = v;
      return g;
    }

    template <int dim>
    void
    Problem<dim>::copy_surface ()
    {
      dem::SurfaceMesh<dim> &target = dem->surface_meshes ()[surface_index];
      target.vertices               = surface->mesh ().vertices;
      target.velocities             = surface->mesh ().velocities;
      target.temperatures           = surface->mesh ().temperatures;
    }

    template <int dim>
    void
    Problem<dim>::start_increment (const unsigned int k)
    {
      increment   = k;
      load_factor = double (k) / cp.load_increments;
      dem->set_load_factor (load_factor);
      if (elasticity)
        elasticity->set_load_factor (load_factor);
    }

    template <int dim>
    void
    Problem<dim>::before_forces (const unsigned long, const double t)
    {
      // The boundary between t^n and t^{n+1} at the half-step velocity.
      if (dynamics)
      {
        surface->interpolate (t - surface_time);
        copy_surface ();
      }
    }

    template <int dim>
    bool
    Problem<dim>::after_forces (const unsigned long step, const double t)
    {
      // Impulse average: the sub-steps (t^{n-1}, t^n] with weight 1/m, the
      // start with weight 1.
      const double w        = step == 0 ? 1. : weight;
      const auto  &contacts = dem->contact_model ().surface_contacts ();
      const dem::SurfaceMesh<dim> &mesh = dem->surface_meshes ()[surface_index];
      double                       power = 0.;
      for (const auto &c : contacts)
        if (c.surface == surface_index)
        {
          ++contact_steps[surface->boundary_id (c.facet)];
          contact_force_sum += w * c.force;
          dealii::Tensor<1, dim> v;
          for (unsigned int k = 0; k < dim; ++k)
            v += c.weights[k] * mesh.velocities[mesh.facets[c.facet][k]];
          power -= c.force * v;
        }
      if (step > 0)
        surface_work += 0.5 * (dt / sub_steps) * (surface_power + power);
      surface_power = power;
      if (forces)
        forces->add_forces (contacts, surface_index, w);
      if (step % sub_steps != 0)
        return true;
      fe_step (step / sub_steps, t);
      const bool quasi_static =
        scheme == Scheme::relaxation || scheme == Scheme::static_iteration;
      return !converged && (!quasi_static || fe_steps < cp.max_fe_steps) &&
             !stop_agreed (step, t);
    }

    template <int dim>
    bool
    Problem<dim>::stop_agreed (const unsigned long step, const double t)
    {
      // Every rank takes its own requests; the largest signal of any rank
      // decides, so all end at the same FE step.
      if (dealii::Utilities::MPI::max (
            static_cast<int> (core::take_checkpoint_request ()), comm) != 0 &&
          root)
        std::cerr << "demfe-coupled: a checkpoint was asked for (SIGUSR1) at "
                     "t = "
                  << core::format_number (t)
                  << " s, but a coupled run writes none (a DEM checkpoint "
                     "does not hold the FE state); the run goes on"
                  << std::endl;
      const int signal =
        dealii::Utilities::MPI::max (core::take_stop_request (), comm);
      if (signal == 0 || step >= dem->n_steps ())
        return false;
      stopped_by = core::signal_name (signal);
      return true;
    }

    template <int dim>
    void
    Problem<dim>::fe_step (const unsigned long n, const double t)
    {
      fe_steps = n;
      if (forces)
      {
        const std::vector<double> total = forces->total ();
        for (unsigned int d = 0; d < dim; ++d)
          nodal_force_sum[d] = total[d];
        const double scale = std::max (contact_force_sum.norm (), 1e-300);
        max_force_mismatch =
          std::max (max_force_mismatch,
                    (nodal_force_sum - contact_force_sum).norm () / scale);
        forces->take (contact_load);
      }
      if (heat)
      {
        // Heat the particles gave the body over [t^{n-1}, t^n).
        const std::vector<dem::SurfaceHeat> given =
          dem->thermal_model ()->take_surface_heat ();
        contact_heat_sum = 0.;
        for (const dem::SurfaceHeat &h : given)
          if (h.surface == surface_index)
            contact_heat_sum += h.energy;
        heat_input->add_heat (given, surface_index, 1. / dt);
        nodal_heat_sum = heat_input->total ()[0] * dt;
        if (contact_heat_sum != 0.)
          max_heat_mismatch =
            std::max (max_heat_mismatch,
                      std::abs (nodal_heat_sum - contact_heat_sum) /
                        std::abs (contact_heat_sum));
        heat_to_body += nodal_heat_sum;
        heat_input->take (contact_heat);
        if (n > 0)
          heat->advance (t - dt);
        surface->set_temperatures (
          heat->dof_handler (), ghosted (heat->solution (), heat_relevant), t);
      }

      if (dynamics)
      {
        if (n == 0)
          dynamics->start (contact_load);
        else
          dynamics->accelerate (contact_load);
        AssertThrow (std::isfinite (dynamics->energy ().kinetic),
                     dealii::ExcMessage (
                       "the FE body blew up at t = " + core::format_number (t) +
                       " s (non-finite kinetic energy): lower Time/Courant "
                       "number of the mechanics file or Coupling/Sub-steps"));
        if (scheme == Scheme::relaxation)
          // Underwood: critical damping of the lowest active mode.
          dynamics->set_damping (2. * dynamics->rayleigh_frequency ());
        surface->set_motion (
          elasticity->dof_handler (),
          ghosted (dynamics->displacement (), mechanics_relevant),
          ghosted (dynamics->half_step_velocity (), mechanics_relevant));
        surface_time            = t;
        const auto [r, applied] = dynamics->residual ();
        fe_residual             = applied > 0. ? r / applied : 0.;
      }
      else if (scheme == Scheme::static_iteration && n > 0)
      {
        elasticity->solve_static (t);
        const VectorType &u = elasticity->solution ();
        surface->set_motion (
          elasticity->dof_handler (),
          ghosted (u, mechanics_relevant),
          ghosted (elasticity->make_vector (), mechanics_relevant));
        const double norm = u.l2_norm ();
        fe_residual   = norm > 0. ? std::abs (norm - previous_norm) / norm : 0.;
        previous_norm = norm;
      }
      copy_surface ();

      // Unbalanced force of the particles against their weight.
      if (scheme == Scheme::relaxation || scheme == Scheme::static_iteration)
      {
        const dem::Particles<dim> &p          = dem->particle_data ();
        double                     unbalanced = 0., weight_sum = 0.;
        for (unsigned int i = 0; i < p.size (); ++i)
        {
          unbalanced += p.force[i].norm ();
          weight_sum += p.mass[i];
        }
        // Relative to the weight of this increment.
        const double applied = load_factor * weight_sum * gravity;
        dem_residual         = applied > 0. ? unbalanced / applied : unbalanced;
      }
      const bool increment_converged =
        (scheme == Scheme::relaxation || scheme == Scheme::static_iteration) &&
        n > increment_start + 1 && fe_residual < cp.tolerance &&
        dem_residual < cp.tolerance;

      if (n % cp.history_interval == 0 || increment_converged)
        record (n, t);
      if (n == 0 ||
          (cp.snapshot_interval > 0 && n % cp.snapshot_interval == 0) ||
          increment_converged)
        snapshot (t);
      if (increment_converged)
      {
        increments.push_back ({{"increment", increment},
                               {"load_factor", load_factor},
                               {"fe_steps", n - increment_start},
                               {"time", t},
                               {"fe_residual", fe_residual},
                               {"dem_residual", dem_residual}});
        if (root)
          std::cout << "demfe-coupled: load increment " << increment << "/"
                    << cp.load_increments << " (factor " << load_factor
                    << ") converged in " << n - increment_start
                    << " FE steps: residuals FE " << fe_residual << ", DEM "
                    << dem_residual << std::endl;
        if (increment < cp.load_increments)
        {
          start_increment (increment + 1);
          increment_start = n;
        }
        else
          converged = true;
      }
      contact_force_sum = dealii::Tensor<1, dim> ();
      if (dynamics)
        dynamics->move ();
    }

    template <int dim>
    void
    Problem<dim>::record (const unsigned long n, const double t)
    {
      const dem::Particles<dim> &p       = dem->particle_data ();
      const double               dem_dt  = dt / sub_steps;
      double                     kinetic = 0.;
      dealii::Tensor<1, dim>     momentum;
      for (unsigned int i = 0; i < p.size (); ++i)
      {
        // Synchronized velocities u'^n (eq. 9): the run is at a step > 0.
        const double           half = n > 0 ? 0.5 * dem_dt : 0.;
        dealii::Tensor<1, dim> v =
          p.velocity[i] + half * p.inverse_mass[i] * p.force[i];
        const auto omega =
          p.angular_velocity[i] + half * p.inverse_inertia[i] * p.torque[i];
        kinetic += 0.5 * p.mass[i] * v.norm_square ();
        if (p.inverse_inertia[i] > 0.)
          kinetic += 0.5 * omega.norm_square () / p.inverse_inertia[i];
        momentum += p.mass[i] * v;
      }
      std::vector<std::optional<double>> row = {t, double (n)};
      for (unsigned int d = 0; d < dim; ++d)
        row.push_back (contact_force_sum[d]);
      for (unsigned int d = 0; d < dim; ++d)
        row.push_back (nodal_force_sum[d]);
      row.push_back (kinetic);
      row.push_back (dem->contact_model ().stored_energy ().total ());
      for (unsigned int d = 0; d < dim; ++d)
        row.push_back (momentum[d]);
      if (elasticity)
      {
        const VectorType &u =
          dynamics ? dynamics->displacement () : elasticity->solution ();
        if (dynamics)
        {
          row.push_back (dynamics->kinetic_energy () / mass_scale);
          row.push_back (dynamics->strain_energy ());
          const auto fe_momentum = dynamics->momentum ();
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (fe_momentum[d] / mass_scale);
          row.push_back (surface_work);
          row.push_back (dynamics->energy ().contact_work);
          row.push_back (dynamics->energy ().balance_error ());
        }
        if (!cp.probe_point.empty ())
        {
          const dealii::Vector<double> value =
            elasticity->point_value (u, probe_point ());
          for (unsigned int d = 0; d < dim; ++d)
            row.push_back (value[d]);
        }
        const auto reactions = dynamics ? dynamics->reactions ()
                                        : elasticity->boundary_forces (u, t);
        for (const auto &r : reactions)
          for (const double c : r)
            row.push_back (c);
      }
      if (heat)
      {
        row.push_back (contact_heat_sum);
        row.push_back (nodal_heat_sum);
        row.push_back (heat_to_body);
        row.push_back (heat->heat_content ());
        for (const double q : heat->dirichlet_heat_flows ())
          row.push_back (q);
        if (!cp.probe_point.empty ())
          row.push_back (fem::evaluate_at_point (
            heat->dof_handler (), heat->solution (), probe_point ())[0]);
        // The particle with global id 0, an empty cell once removed.
        const std::optional<unsigned int> first = p.index_of (0);
        row.push_back (first ? std::optional<double> (
                                 dem->thermal_model ()->temperature (*first))
                             : std::nullopt);
      }
      if (scheme == Scheme::relaxation || scheme == Scheme::static_iteration)
      {
        row.push_back (increment);
        row.push_back (load_factor);
        row.push_back (fe_residual);
        row.push_back (dem_residual);
      }
      if (history)
        history->write_row_with_gaps (row);
    }

    template <int dim>
    dealii::Point<dim>
    Problem<dim>::probe_point () const
    {
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = cp.probe_point[d];
      return x;
    }

    template <int dim>
    std::vector<std::string>
    history_columns (const bool         mechanics,
                     const bool         dynamic,
                     const bool         probe,
                     const unsigned int n_conditions,
                     const bool         heat,
                     const unsigned int n_heat_conditions,
                     const bool         quasi_static)
    {
      const char *const        axis[3] = {"x", "y", "z"};
      std::vector<std::string> c       = {"time", "fe_step"};
      for (const std::string q : {"contact_force_", "nodal_force_"})
        for (unsigned int d = 0; d < dim; ++d)
          c.push_back (q + axis[d]);
      c.push_back ("dem_kinetic_energy");
      c.push_back ("dem_contact_energy");
      for (unsigned int d = 0; d < dim; ++d)
        c.push_back (std::string ("dem_momentum_") + axis[d]);
      if (mechanics)
      {
        if (dynamic)
        {
          c.push_back ("fe_kinetic_energy");
          c.push_back ("fe_strain_energy");
          for (unsigned int d = 0; d < dim; ++d)
            c.push_back (std::string ("fe_momentum_") + axis[d]);
          c.push_back ("surface_work_on_particles");
          c.push_back ("fe_contact_work");
          c.push_back ("fe_energy_balance_error");
        }
        if (probe)
          for (unsigned int d = 0; d < dim; ++d)
            c.push_back (std::string ("probe_u") + axis[d]);
        for (unsigned int b = 0; b < n_conditions; ++b)
          for (unsigned int d = 0; d < dim; ++d)
            c.push_back ("reaction_" + std::to_string (b) + "_" + axis[d]);
      }
      if (heat)
      {
        for (const std::string q :
             {"contact_heat", "nodal_heat", "heat_to_body", "fe_heat_content"})
          c.push_back (q);
        for (unsigned int b = 0; b < n_heat_conditions; ++b)
          c.push_back ("fe_heat_flow_" + std::to_string (b));
        if (probe)
          c.push_back ("probe_T");
        c.push_back ("particle_0_temperature");
      }
      if (quasi_static)
      {
        c.push_back ("increment");
        c.push_back ("load_factor");
        c.push_back ("fe_residual");
        c.push_back ("dem_residual");
      }
      return c;
    }

    template <int dim>
    void
    Problem<dim>::snapshot (const double t)
    {
      std::vector<std::string> files = {
        "dem/particles_" + dealii::Utilities::int_to_string (n_snapshots, 6) +
        ".vtu"};
      if (elasticity)
        files.push_back (
          "fem/" + elasticity->write_vtu (dynamics ? dynamics->displacement ()
                                                   : elasticity->solution (),
                                          cp.output_directory + "/fem",
                                          n_snapshots));
      if (heat)
        files.push_back ("heat/" +
                         heat->write_vtu (heat->solution (),
                                          cp.output_directory + "/heat",
                                          n_snapshots));
      snapshots.emplace_back (t, files);
      ++n_snapshots;
    }

    template <int dim>
    nlohmann::json
    Problem<dim>::energy_summary (const nlohmann::json &dem_summary) const
    {
      nlohmann::json e;
      e["work_of_fe_surface_on_particles"] = surface_work;
      if (!dem_summary.contains ("energy"))
        return e;
      const nlohmann::json &d              = dem_summary["energy"];
      double                dem_dissipated = 0.;
      for (const char *mechanism : {"dissipated_damping",
                                    "dissipated_friction",
                                    "dissipated_plastic",
                                    "dissipated_rolling",
                                    "dissipated_bond_breakage",
                                    "dissipated_background"})
        dem_dissipated += d[mechanism].get<double> ();
      const double dem_now = d["energy_kinetic"].get<double> () +
                             d["energy_stored"].get<double> () + dem_dissipated;
      const double dem_initial = d["energy_kinetic_initial"].get<double> () +
                                 d["energy_stored_initial"].get<double> () +
                                 d["energy_inserted"].get<double> ();
      // The DEM's external work less what the FE surface did.
      const double dem_external =
        d["work_external"].get<double> () - surface_work;
      e["dem_kinetic"]       = d["energy_kinetic"];
      e["dem_stored"]        = d["energy_stored"];
      e["dem_dissipated"]    = dem_dissipated;
      e["dem_initial"]       = dem_initial;
      e["dem_external_work"] = dem_external;
      e["dem_balance_error"] = d["energy_balance_error"];
      if (!dynamics)
        return e;
      const fem::ExplicitDynamics<dim> &fe = *dynamics;
      const auto                       &a  = fe.energy ();
      e["fe_kinetic"]                      = a.kinetic;
      e["fe_strain"]                       = a.strain;
      e["fe_initial"]                      = a.initial;
      e["fe_external_work"]                = a.external_work;
      e["fe_support_work"]                 = a.support_work;
      e["fe_damping_dissipated"]           = a.damping;
      e["fe_contact_work"]                 = a.contact_work;
      e["fe_balance_error"]                = a.balance_error ();
      e["interface_work_error"]            = surface_work + a.contact_work;
      const double now      = dem_now + a.kinetic + a.strain + a.damping;
      const double initial  = dem_initial + a.initial;
      const double supplied = dem_external + a.external_work + a.support_work;
      const double error    = now - initial - supplied;
      const double scale =
        std::max ({std::abs (initial),
                   std::abs (now),
                   std::abs (dem_external) + std::abs (a.external_work) +
                     std::abs (a.support_work)});
      e["balance_error"]          = error;
      e["relative_balance_error"] = scale > 0. ? std::abs (error) / scale : 0.;
      return e;
    }

    template <int dim>
    nlohmann::json
    Problem<dim>::run ()
    {
      const std::string &dir = cp.output_directory;
      // Collective (a sum over ranks): on every rank, not in the root's
      // block below, where it made the other ranks of a heat run wait.
      const std::size_t heat_flows =
        heat ? heat->dirichlet_heat_flows ().size () : 0;
      core::prepare_output_on_root (
        comm,
        [&] ()
        {
          const std::string key = "Coupling/Output/Directory";
          core::create_output_directory (dir, key);
          if (elasticity)
            core::create_output_directory (dir + "/fem", key);
          if (heat)
            core::create_output_directory (dir + "/heat", key);
          history = std::make_unique<core::CsvWriter> (
            dir + "/history.csv",
            history_columns<dim> (
              static_cast<bool> (elasticity),
              static_cast<bool> (dynamics),
              !cp.probe_point.empty (),
              elasticity ? elasticity->parameters ().boundary_conditions.size ()
                         : 0,
              static_cast<bool> (heat),
              heat_flows,
              scheme == Scheme::relaxation ||
                scheme == Scheme::static_iteration));
        });
      const nlohmann::json dem_summary = dem->run ();
      const double         end         = dem_summary.value ("end_time", 0.);
      if (snapshots.back ().first < end * (1. - 1e-12))
        snapshot (end);
      if (!root)
        std::filesystem::remove_all (
          dir + "/.rank" +
          std::to_string (dealii::Utilities::MPI::this_mpi_process (comm)));

      nlohmann::json summary;
      summary["application"]   = "coupled";
      summary["prm_file"]      = cp.prm_file;
      summary["scheme"]        = name_of (scheme);
      summary["dimension"]     = dim;
      summary["ranks"]         = dealii::Utilities::MPI::n_mpi_processes (comm);
      summary["dem_time_step"] = dt / sub_steps;
      summary["dem_critical_time_step"] = dem->critical_time_step ();
      summary["fe_time_step"]           = dt;
      summary["sub_steps"]              = sub_steps;
      summary["fe_steps"]               = fe_steps;
      summary["surface_facets"]         = surface->n_facets ();
      summary["end_time"]               = end;
      summary["dem_status"]             = dem_summary.value ("status", "");
      summary["status"] = stopped_by.empty () ? "completed" : "interrupted";
      if (!stopped_by.empty ())
        summary["stopped_by"] = stopped_by;
      summary["max_force_balance_error"] = max_force_mismatch;
      nlohmann::json &touched = summary["contact_steps_per_boundary_id"];
      touched                 = nlohmann::json::object ();
      for (const auto &[id, n] : contact_steps)
      {
        touched[std::to_string (id)] = n;
        if (n == 0 && root)
          std::cerr << "demfe-coupled: note: boundary id " << id
                    << " of 'Coupling/Boundary ids' had no particle contact "
                       "during the run (summary.json: "
                       "contact_steps_per_boundary_id)\n";
      }
      if (elasticity)
      {
        summary["fe_dofs"]               = elasticity->dof_handler ().n_dofs ();
        summary["fe_critical_time_step"] = elasticity->critical_time_step ();
        summary["fe_step_limit"] = elasticity->parameters ().courant_number *
                                   elasticity->critical_time_step ();
        summary["mass_scale"] = mass_scale;
      }
      if (heat)
      {
        summary["max_heat_balance_error"] = max_heat_mismatch;
        summary["heat_to_body"]           = heat_to_body;
      }
      if (scheme == Scheme::relaxation || scheme == Scheme::static_iteration)
        summary["quasi_static"] = {{"converged", converged},
                                   {"fe_residual", fe_residual},
                                   {"dem_residual", dem_residual},
                                   {"tolerance", cp.tolerance},
                                   {"load_increments", cp.load_increments},
                                   {"increments", increments}};
      summary["energy"]    = energy_summary (dem_summary);
      summary["wall_time"] = timer.wall_time ();
      if (root)
      {
        std::vector<std::pair<double, std::vector<std::string>>> existing;
        for (const auto &[time, files] : snapshots)
        {
          std::vector<std::string> present;
          for (const std::string &f : files)
            if (std::filesystem::exists (dir + "/" + f))
              present.push_back (f);
          existing.emplace_back (time, present);
        }
        write_pvd (dir + "/coupled.pvd", existing);
        core::write_json (dir + "/summary.json", summary);
      }
      return summary;
    }
  } // namespace

  nlohmann::json
  run_coupled (const CoupledParameters &parameters, const MPI_Comm comm)
  {
    if (parameters.dimension == 2)
      return Problem<2> (parameters, comm).run ();
    return Problem<3> (parameters, comm).run ();
  }
} // namespace demfe::coupling
