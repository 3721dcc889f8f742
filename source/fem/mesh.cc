#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>

#include <demfe/fem/mesh.h>

#include <fstream>

namespace demfe::fem
{
  template <int dim>
  void
  make_mesh (const MeshParameters                              &mesh,
             dealii::parallel::distributed::Triangulation<dim> &triangulation)
  {
    if (mesh.shape == "box" || mesh.shape == "beam" || mesh.shape == "plate")
    {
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
      dealii::GridIn<dim> grid_in;
      grid_in.attach_triangulation (triangulation);
      std::ifstream in (mesh.file);
      grid_in.read_msh (in);
    }
    triangulation.refine_global (mesh.global_refinements);
  }

  template void
  make_mesh<2> (const MeshParameters &,
                dealii::parallel::distributed::Triangulation<2> &);
  template void
  make_mesh<3> (const MeshParameters &,
                dealii::parallel::distributed::Triangulation<3> &);
} // namespace demfe::fem
