// Conservation of the DEM-FE transfer (DESIGN.md section 6): random
// contacts (point, force, moment, heat) on the coupling faces of box meshes,
// Q1 and Q2, 2D and 3D, on however many ranks the test runs. The nodal loads
// must sum to the contact forces, their moment about the origin must equal
// the contacts' (x_c x F + M), the nodal heat must sum to the heat, and the
// shape-function-weighted nodes must give back each contact point. All to
// round-off (1e-12 relative).
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>

#include <demfe/coupling/fe_surface.h>
#include <demfe/coupling/nodal_transfer.h>

#include <checker.h>

#include <random>

using namespace demfe;

namespace
{
  template <int dim>
  void
  check (testing::Checker &checker, const unsigned int degree)
  {
    const MPI_Comm                                    comm = MPI_COMM_WORLD;
    dealii::parallel::distributed::Triangulation<dim> tria (comm);
    dealii::Point<dim>                                lower, upper;
    std::vector<unsigned int>                         cells (dim, 3);
    for (unsigned int d = 0; d < dim; ++d)
      upper[d] = 1. + 0.5 * d;
    cells[0] = 8;
    // Colorized: id 2 d + 1 is the face x_d = upper; id 3 is y = upper.
    dealii::GridGenerator::subdivided_hyper_rectangle (
      tria, cells, lower, upper, true);
    tria.refine_global (1);

    coupling::FeSurface<dim> surface (tria, {3, 1}, 0, comm);
    const unsigned int       n_faces_top  = dim == 2 ? 16 : 16 * 6;
    const unsigned int       n_faces_side = dim == 2 ? 6 : 6 * 6;
    checker.is_true (
      std::to_string (dim) + "D: " + std::to_string (surface.n_facets ()) +
        " facets for the faces of ids 1 and 3",
      surface.n_facets () == (dim == 2 ? 1 : 2) * (n_faces_top + n_faces_side));

    dealii::FESystem<dim>   vector_fe (dealii::FE_Q<dim> (degree), dim);
    dealii::FE_Q<dim>       scalar_fe (degree);
    dealii::DoFHandler<dim> vector_dofs (tria), scalar_dofs (tria);
    vector_dofs.distribute_dofs (vector_fe);
    scalar_dofs.distribute_dofs (scalar_fe);
    coupling::NodalTransfer<dim> forces (surface, vector_dofs);
    coupling::NodalTransfer<dim> heat (surface, scalar_dofs);

    // The same random contacts on every rank, as the DEM would give.
    std::mt19937_64                        random (7 + degree);
    std::uniform_real_distribution<double> unit (0., 1.), signed_unit (-1., 1.);
    std::vector<dem::SurfaceContact<dim>>  contacts;
    std::vector<dem::SurfaceHeat>          heats;
    dealii::Tensor<1, dim>                 force_sum;
    dem::AngularVector<dim>                moment_sum;
    double                                 heat_sum = 0.;
    std::vector<dealii::Point<dim>>        reference_points;
    for (unsigned int k = 0; k < 200; ++k)
    {
      dem::SurfaceContact<dim> c;
      c.particle   = k;
      c.surface    = k % 3 == 0 ? 1 : 0; // some on another surface: skipped
      c.facet      = random () % surface.n_facets ();
      double total = 0.;
      for (unsigned int v = 0; v < dim; ++v)
        total += (c.weights[v] = unit (random));
      for (unsigned int v = 0; v < dim; ++v)
        c.weights[v] /= total;
      for (unsigned int d = 0; d < dim; ++d)
        c.force[d] = signed_unit (random);
      for (unsigned int d = 0; d < dem::rotation_dim<dim>; ++d)
        c.moment[d] = signed_unit (random);
      const dealii::Point<dim> x =
        surface.reference_point (c.facet, c.weights.data ());
      dem::SurfaceHeat h{c.surface, c.facet, {{0., 0., 0.}}, unit (random)};
      for (unsigned int v = 0; v < dim; ++v)
        h.weights[v] = c.weights[v];
      if (c.surface == 0)
      {
        force_sum += c.force;
        moment_sum +=
          dem::moment_of (dealii::Tensor<1, dim> (x), c.force) + c.moment;
        heat_sum += h.energy;
        reference_points.push_back (x);
      }
      contacts.push_back (c);
      heats.push_back (h);
    }
    forces.add_forces (contacts, 0, 1.);
    heat.add_heat (heats, 0, 1.);
    coupling::VectorType load, nodal_heat;
    forces.take (load);
    heat.take (nodal_heat);

    std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
    dealii::DoFTools::map_dofs_to_support_points (
      dealii::StaticMappingQ1<dim>::mapping, vector_dofs, support);
    std::vector<unsigned int> component (vector_dofs.n_dofs (), 0);
    std::vector<dealii::types::global_dof_index> local (
      vector_fe.n_dofs_per_cell ());
    for (const auto &cell : vector_dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
      {
        cell->get_dof_indices (local);
        for (unsigned int i = 0; i < local.size (); ++i)
          component[local[i]] = vector_fe.system_to_component_index (i).first;
      }
    std::vector<double> sums (dim + dem::rotation_dim<dim>, 0.);
    for (const auto i : load.locally_owned_elements ())
    {
      dealii::Tensor<1, dim> f;
      f[component[i]] = load[i];
      sums[component[i]] += load[i];
      const auto m = dem::moment_of (dealii::Tensor<1, dim> (support[i]), f);
      for (unsigned int d = 0; d < dem::rotation_dim<dim>; ++d)
        sums[dim + d] += m[d];
    }
    dealii::Utilities::MPI::sum (sums, comm, sums);
    const std::string what =
      std::to_string (dim) + "D Q" + std::to_string (degree) + ", " +
      std::to_string (reference_points.size ()) + " contacts: ";
    for (unsigned int d = 0; d < dim; ++d)
      checker.relative (what + "sum of nodal forces, component " +
                          std::to_string (d),
                        sums[d],
                        force_sum[d],
                        1e-12);
    for (unsigned int d = 0; d < dem::rotation_dim<dim>; ++d)
      checker.relative (what + "moment of the nodal forces about 0, " +
                          "component " + std::to_string (d),
                        sums[dim + d],
                        moment_sum[d],
                        1e-12);
    checker.relative (what + "sum of nodal heat",
                      nodal_heat.mean_value () * nodal_heat.size (),
                      heat_sum,
                      1e-12);

    // Each point of a contact is sum_a N_a x_a: the unit-cell point is right.
    double worst = 0.;
    for (const auto &c : contacts)
      if (c.surface == 0)
      {
        const auto location = surface.locate (c.facet, c.weights.data ());
        if (!location.owned)
          continue;
        dealii::Point<dim> x;
        for (const unsigned int v : location.cell->vertex_indices ())
          x += dealii::GeometryInfo<dim>::d_linear_shape_function (
                 location.unit_point, v) *
               location.cell->vertex (v);
        worst = std::max (
          worst,
          x.distance (surface.reference_point (c.facet, c.weights.data ())));
      }
    checker.at_most (what + "largest distance of the mapped unit point from "
                            "the contact point",
                     dealii::Utilities::MPI::max (worst, comm),
                     1e-14);
  }
} // namespace

int
main (int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi (argc, argv, 1);
  return testing::guarded_main (
    [] ()
    {
      testing::Checker checker;
      for (const unsigned int degree : {1u, 2u})
      {
        check<2> (checker, degree);
        check<3> (checker, degree);
      }
      return checker.exit_code ();
    });
}
