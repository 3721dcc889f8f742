#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>

#include <deal.II/base/mpi.h>

#include <demfe/core/error_handling.h>
#include <demfe/core/parameter_checks.h>
#include <demfe/fem/mesh.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace demfe::fem
{
  namespace
  {
    /// More cells than this machine's memory holds with any degree.
    constexpr double max_cells = 1e7;

    /// Checked before the mesh is built or refined, which would take the
    /// time and the memory.
    template <int dim>
    void
    check_cell_count (const double coarse, const unsigned int refinements)
    {
      const double cells =
        coarse * std::pow (2., static_cast<double> (dim * refinements));
      AssertThrow (cells <= max_cells,
                   dealii::ExcMessage (
                     "the mesh would have " + core::format_number (cells) +
                     " cells (" + core::format_number (coarse) +
                     " coarse cells ('Mesh/Subdivisions' or the file) "
                     "refined " +
                     std::to_string (refinements) +
                     " times ('Mesh/Global refinements')); allowed: at most " +
                     core::format_number (max_cells)));
    }
  } // namespace

  template <int dim>
  void
  make_mesh (const MeshParameters                              &mesh,
             dealii::parallel::distributed::Triangulation<dim> &triangulation)
  {
    if (mesh.shape == "box" || mesh.shape == "beam" || mesh.shape == "plate")
    {
      double coarse = 1.;
      for (const unsigned int n : mesh.subdivisions)
        coarse *= n;
      check_cell_count<dim> (coarse, mesh.global_refinements);
      dealii::Point<dim> lower, upper;
      for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = mesh.lower_corner[d];
        upper[d] = mesh.upper_corner[d];
      }
      dealii::GridGenerator::subdivided_hyper_rectangle (
        triangulation, mesh.subdivisions, lower, upper, true);
    }
    else if (mesh.shape == "cylinder")
    {
      if constexpr (dim == 3)
        dealii::GridGenerator::cylinder (
          triangulation, mesh.radius, mesh.length / 2);
    }
    else if (mesh.shape == "disc")
      dealii::GridGenerator::hyper_ball (
        triangulation, dealii::Point<dim> (), mesh.radius);
    else
    {
      // Read once into a serial mesh: it names the file in a read error and
      // lets triangles and tetrahedra, which the distributed mesh and FE_Q
      // cannot take (a crash), be refused first.
      const auto read = [&] (dealii::Triangulation<dim> &into)
      {
        dealii::GridIn<dim> grid_in;
        grid_in.attach_triangulation (into);
        std::ifstream in (mesh.file);
        try
        {
          grid_in.read_msh (in);
        }
        catch (const std::exception &e)
        {
          throw dealii::ExcMessage (
            "parameter 'Mesh/File' = '" + mesh.file +
            "' is not a Gmsh mesh this code reads: " + core::message_of (e));
        }
      };
      dealii::Triangulation<dim> serial;
      read (serial);
      AssertThrow (
        serial.all_reference_cells_are_hyper_cube (),
        dealii::ExcMessage ("parameter 'Mesh/File' = '" + mesh.file +
                            "' has triangles or tetrahedra; allowed: " +
                            (dim == 2 ? "quadrilaterals" : "hexahedra") +
                            " only (Gmsh: Mesh.RecombineAll = 1, or "
                            "Mesh.SubdivisionAlgorithm)"));
      read (triangulation);
    }
    check_cell_count<dim> (triangulation.n_global_active_cells (),
                           mesh.global_refinements);
    triangulation.refine_global (mesh.global_refinements);
  }

  namespace
  {
    template <int dim>
    std::vector<unsigned int>
    boundary_ids_of (const dealii::Triangulation<dim> &triangulation,
                     const MPI_Comm                    comm)
    {
      std::vector<unsigned int> present;
      for (const auto &cell : triangulation.active_cell_iterators ())
        if (cell->is_locally_owned ())
          for (const auto &face : cell->face_iterators ())
            if (face->at_boundary ())
              present.push_back (face->boundary_id ());
      std::sort (present.begin (), present.end ());
      present.erase (std::unique (present.begin (), present.end ()),
                     present.end ());
      return dealii::Utilities::MPI::compute_set_union (present, comm);
    }

    std::string
    joined (const std::vector<unsigned int> &ids)
    {
      std::string s;
      for (const unsigned int id : ids)
        s += (s.empty () ? "" : ", ") + std::to_string (id);
      return s;
    }
  } // namespace

  template <int dim>
  std::string
  boundary_id_list (const dealii::Triangulation<dim> &triangulation,
                    const MPI_Comm                    comm)
  {
    return joined (boundary_ids_of (triangulation, comm));
  }

  template <int dim>
  void
  check_boundary_ids (const dealii::Triangulation<dim>     &triangulation,
                      const std::vector<BoundaryCondition> &conditions,
                      const MPI_Comm                        comm)
  {
    const std::vector<unsigned int> present =
      boundary_ids_of (triangulation, comm);
    const std::string ids = joined (present);
    for (unsigned int b = 0; b < conditions.size (); ++b)
      AssertThrow (
        std::find (present.begin (),
                   present.end (),
                   conditions[b].boundary_id) != present.end (),
        dealii::ExcMessage (
          "parameter 'Boundary condition " + std::to_string (b) +
          "/Boundary id' = " + std::to_string (conditions[b].boundary_id) +
          " names no boundary of the mesh; allowed: " + ids));
  }

  template void
  make_mesh<2> (const MeshParameters &,
                dealii::parallel::distributed::Triangulation<2> &);
  template void
  make_mesh<3> (const MeshParameters &,
                dealii::parallel::distributed::Triangulation<3> &);
  template std::string
  boundary_id_list<2> (const dealii::Triangulation<2> &, MPI_Comm);
  template std::string
  boundary_id_list<3> (const dealii::Triangulation<3> &, MPI_Comm);
  template void
  check_boundary_ids<2> (const dealii::Triangulation<2> &,
                         const std::vector<BoundaryCondition> &,
                         MPI_Comm);
  template void
  check_boundary_ids<3> (const dealii::Triangulation<3> &,
                         const std::vector<BoundaryCondition> &,
                         MPI_Comm);
} // namespace demfe::fem
