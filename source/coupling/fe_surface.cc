#include <deal.II/base/exceptions.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>

#include <demfe/core/parameter_checks.h>
#include <demfe/core/vector_text.h>
#include <demfe/coupling/fe_surface.h>
#include <demfe/fem/mesh.h>

#include <algorithm>

namespace demfe::coupling
{
  namespace
  {
    template <int dim>
    bool
    lexicographic_less (const dealii::Point<dim> &a,
                        const dealii::Point<dim> &b)
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (a[d] != b[d])
          return a[d] < b[d];
      return false;
    }

    /// The face's vertices as the facets' corners: the segment (2D), or
    /// the quad's lexicographic vertices 0 1 2 3 split along 0-3 (3D).
    template <int dim>
    std::vector<std::array<unsigned int, dim>>
    face_facets ();

    template <>
    std::vector<std::array<unsigned int, 2>>
    face_facets<2> ()
    {
      return {{{0, 1}}};
    }

    template <>
    std::vector<std::array<unsigned int, 3>>
    face_facets<3> ()
    {
      return {{{0, 1, 3}}, {{0, 3, 2}}};
    }
  } // namespace

  template <int dim>
  typename dealii::DoFHandler<dim>::active_cell_iterator
  dof_cell (
    const dealii::DoFHandler<dim>                                   &dofs,
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
  {
    // Through the cell id: the field may live on another Triangulation
    // object of the same mesh (the heat and the elasticity problem).
    const auto same =
      dofs.get_triangulation ().create_cell_iterator (cell->id ());
    return typename dealii::DoFHandler<dim>::active_cell_iterator (
      &dofs.get_triangulation (), same->level (), same->index (), &dofs);
  }

  template <int dim>
  FeSurface<dim>::FeSurface (const dealii::Triangulation<dim> &triangulation,
                             const std::set<unsigned int>     &boundary_ids,
                             const unsigned int                material,
                             const MPI_Comm                    comm)
      : comm (comm)
      , rank (dealii::Utilities::MPI::this_mpi_process (comm))
  {
    surface.material = material;
    // Per owned facet: owner, local cell, boundary id, dim cell vertices,
    // dim points.
    constexpr unsigned int record = 3 + dim + dim * dim;
    std::vector<double>    mine;
    for (const auto &cell : triangulation.active_cell_iterators ())
      if (cell->is_locally_owned ())
        for (const unsigned int f : cell->face_indices ())
          if (cell->face (f)->at_boundary () &&
              boundary_ids.count (cell->face (f)->boundary_id ()) > 0)
          {
            const auto face = cell->face (f);
            std::array<unsigned int,
                       dealii::GeometryInfo<dim>::vertices_per_face>
              cell_vertex;
            for (unsigned int v = 0; v < face->n_vertices (); ++v)
              for (const unsigned int c : cell->vertex_indices ())
                if (cell->vertex_index (c) == face->vertex_index (v))
                  cell_vertex[v] = c;
            for (const auto &corners : face_facets<dim> ())
            {
              mine.push_back (rank);
              mine.push_back (owned_cells.size ());
              mine.push_back (face->boundary_id ());
              for (const unsigned int k : corners)
                mine.push_back (cell_vertex[k]);
              for (const unsigned int k : corners)
                for (unsigned int d = 0; d < dim; ++d)
                  mine.push_back (cell->vertex (cell_vertex[k])[d]);
            }
            owned_cells.push_back (cell);
          }

    struct Entry
    {
      Facet                               facet;
      std::array<dealii::Point<dim>, dim> corner;
      dealii::Point<dim>                  centre;
    };
    std::vector<Entry> entries;
    for (const std::vector<double> &from :
         dealii::Utilities::MPI::all_gather (comm, mine))
      for (std::size_t r = 0; r < from.size (); r += record)
      {
        Entry e;
        e.facet.owner       = static_cast<unsigned int> (from[r]);
        e.facet.local       = static_cast<unsigned int> (from[r + 1]);
        e.facet.boundary_id = static_cast<unsigned int> (from[r + 2]);
        for (unsigned int k = 0; k < dim; ++k)
        {
          e.facet.cell_vertex[k] = static_cast<unsigned int> (from[r + 3 + k]);
          for (unsigned int d = 0; d < dim; ++d)
            e.corner[k][d] = from[r + 3 + dim + k * dim + d];
          e.centre += e.corner[k] / double (dim);
        }
        entries.push_back (e);
      }
    if (entries.empty ())
    {
      std::string given;
      for (const unsigned int id : boundary_ids)
        given += (given.empty () ? "" : ", ") + std::to_string (id);
      AssertThrow (false,
                   dealii::ExcMessage (
                     "parameter 'Coupling/Boundary ids' = '" + given +
                     "': no boundary face of the FE mesh has one of these "
                     "ids, so the particles have nothing to touch; allowed: "
                     "ids among " +
                     fem::boundary_id_list (triangulation, comm)));
    }
    // An order that does not depend on the partition: every rank runs the
    // same DEM on the same surface.
    std::sort (entries.begin (),
               entries.end (),
               [] (const Entry &a, const Entry &b)
               {
                 if (a.centre != b.centre)
                   return lexicographic_less (a.centre, b.centre);
                 for (unsigned int k = 0; k < dim; ++k)
                   if (a.corner[k] != b.corner[k])
                     return lexicographic_less (a.corner[k], b.corner[k]);
                 return false;
               });

    for (const Entry &e : entries)
      for (const auto &x : e.corner)
        reference.push_back (x);
    std::sort (reference.begin (), reference.end (), lexicographic_less<dim>);
    reference.erase (std::unique (reference.begin (), reference.end ()),
                     reference.end ());
    for (const Entry &e : entries)
    {
      facets.push_back (e.facet);
      std::array<unsigned int, dim> v;
      for (unsigned int k = 0; k < dim; ++k)
        v[k] = std::lower_bound (reference.begin (),
                                 reference.end (),
                                 e.corner[k],
                                 lexicographic_less<dim>) -
               reference.begin ();
      surface.facets.push_back (v);
    }
    surface.vertices = reference;
    displacement.assign (reference.size (), dealii::Tensor<1, dim> ());
    surface.velocities.assign (reference.size (), dealii::Tensor<1, dim> ());
  }

  template <int dim>
  dem::SurfaceMesh<dim> &
  FeSurface<dim>::mesh ()
  {
    return surface;
  }

  template <int dim>
  const dem::SurfaceMesh<dim> &
  FeSurface<dim>::mesh () const
  {
    return surface;
  }

  template <int dim>
  std::size_t
  FeSurface<dim>::n_facets () const
  {
    return facets.size ();
  }

  template <int dim>
  unsigned int
  FeSurface<dim>::boundary_id (const unsigned int facet) const
  {
    return facets[facet].boundary_id;
  }

  template <int dim>
  std::vector<double>
  FeSurface<dim>::gather_vertex_values (const dealii::DoFHandler<dim> &dofs,
                                        const VectorType              &field,
                                        const unsigned int components) const
  {
    AssertThrow (dofs.get_fe ().n_components () == components,
                 dealii::ExcMessage (
                   "internal: the coupling field has " +
                   std::to_string (dofs.get_fe ().n_components ()) +
                   " components, expected " + std::to_string (components)));
    // (facet, corner, values) of the owned facets.
    std::vector<double> mine;
    for (unsigned int f = 0; f < facets.size (); ++f)
      if (facets[f].owner == rank)
      {
        const auto cell = dof_cell (dofs, owned_cells[facets[f].local]);
        for (unsigned int k = 0; k < dim; ++k)
        {
          mine.push_back (f);
          mine.push_back (k);
          for (unsigned int c = 0; c < components; ++c)
            mine.push_back (
              field[cell->vertex_dof_index (facets[f].cell_vertex[k], c)]);
        }
      }
    std::vector<double> values (reference.size () * components, 0.);
    for (const std::vector<double> &from :
         dealii::Utilities::MPI::all_gather (comm, mine))
      for (std::size_t r = 0; r < from.size (); r += 2 + components)
      {
        const unsigned int vertex =
          surface.facets[static_cast<unsigned int> (from[r])]
                        [static_cast<unsigned int> (from[r + 1])];
        for (unsigned int c = 0; c < components; ++c)
          values[vertex * components + c] = from[r + 2 + c];
      }
    return values;
  }

  template <int dim>
  void
  FeSurface<dim>::set_motion (const dealii::DoFHandler<dim> &dofs,
                              const VectorType              &u,
                              const VectorType              &v)
  {
    const std::vector<double> gu = gather_vertex_values (dofs, u, dim);
    const std::vector<double> gv = gather_vertex_values (dofs, v, dim);
    for (unsigned int i = 0; i < reference.size (); ++i)
      for (unsigned int d = 0; d < dim; ++d)
      {
        displacement[i][d]       = gu[i * dim + d];
        surface.velocities[i][d] = gv[i * dim + d];
      }
    interpolate (0.);
  }

  template <int dim>
  void
  FeSurface<dim>::interpolate (const double s)
  {
    for (unsigned int i = 0; i < reference.size (); ++i)
      surface.vertices[i] =
        reference[i] + displacement[i] + s * surface.velocities[i];
  }

  template <int dim>
  void
  FeSurface<dim>::set_temperatures (const dealii::DoFHandler<dim> &dofs,
                                    const VectorType              &temperature,
                                    const double                   time)
  {
    surface.temperatures = gather_vertex_values (dofs, temperature, 1);
    // Every rank holds every vertex, so all stop alike.
    for (std::size_t a = 0; a < surface.temperatures.size (); ++a)
      AssertThrow (surface.temperatures[a] > 0.,
                   dealii::ExcMessage (
                     "at t = " + core::format_number (time) +
                     " s the FE temperature at the coupling surface vertex " +
                     core::vector_text (reference[a]) + " is " +
                     core::format_number (surface.temperatures[a]) +
                     " K; the particles' contact heat needs absolute "
                     "temperatures, allowed: above 0 K (the heat problem's "
                     "'Initial conditions/Temperature' and boundary "
                     "conditions)"));
  }

  template <int dim>
  typename FeSurface<dim>::Location
  FeSurface<dim>::locate (const unsigned int facet, const double *weights) const
  {
    Location l;
    l.owned = facets[facet].owner == rank;
    if (!l.owned)
      return l;
    l.cell = owned_cells[facets[facet].local];
    for (unsigned int k = 0; k < dim; ++k)
      l.unit_point += weights[k] * dealii::GeometryInfo<dim>::unit_cell_vertex (
                                     facets[facet].cell_vertex[k]);
    return l;
  }

  template <int dim>
  dealii::Point<dim>
  FeSurface<dim>::reference_point (const unsigned int facet,
                                   const double      *weights) const
  {
    dealii::Point<dim> x;
    for (unsigned int k = 0; k < dim; ++k)
      x += weights[k] * reference[surface.facets[facet][k]];
    return x;
  }

  template class FeSurface<2>;
  template class FeSurface<3>;
  template dealii::DoFHandler<2>::active_cell_iterator
  dof_cell (const dealii::DoFHandler<2> &,
            const dealii::Triangulation<2>::active_cell_iterator &);
  template dealii::DoFHandler<3>::active_cell_iterator
  dof_cell (const dealii::DoFHandler<3> &,
            const dealii::Triangulation<3>::active_cell_iterator &);
} // namespace demfe::coupling
