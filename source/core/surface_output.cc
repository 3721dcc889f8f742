#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>

#include <demfe/core/surface_output.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace demfe::core
{
  namespace
  {
    /// One DataArray; vectors of 2 components are padded to 3 for ParaView.
    void
    write_array (std::ostream              &out,
                 const std::string         &name,
                 const unsigned int         n,
                 const std::vector<double> &values)
    {
      const unsigned int padded = n == 2 ? 3 : n;
      out << "<DataArray type=\"Float64\" Name=\"" << name
          << "\" NumberOfComponents=\"" << padded << "\" format=\"ascii\">\n";
      for (std::size_t v = 0; v < values.size () / n; ++v)
      {
        for (unsigned int c = 0; c < n; ++c)
          out << values[v * n + c] << ' ';
        if (padded != n)
          out << "0 ";
      }
      out << "\n</DataArray>\n";
    }
  } // namespace

  template <int spacedim>
  SurfaceOutput<spacedim>::SurfaceOutput (const std::string &directory,
                                          const std::string &basename,
                                          const unsigned int points_per_cell)
      : directory (directory)
      , basename (basename)
      , points_per_cell (points_per_cell == 0 ? spacedim : points_per_cell)
  {
    Assert (this->points_per_cell == 2 || this->points_per_cell == 3,
            dealii::ExcInternalError ());
  }

  template <int spacedim>
  void
  SurfaceOutput<spacedim>::write (
    const double                                time,
    const unsigned int                          index,
    const std::vector<dealii::Point<spacedim>> &points,
    const std::vector<unsigned int>            &cells,
    const std::vector<Field>                   &point_data,
    const std::vector<Field>                   &cell_data)
  {
    std::ostringstream file;
    file << basename << '_' << std::setw (5) << std::setfill ('0') << index
         << ".vtu";
    std::ofstream out (directory + "/" + file.str ());
    AssertThrow (
      out,
      dealii::ExcMessage ("cannot write " + directory + "/" + file.str ()));
    out << std::setprecision (16);
    const std::size_t n_cells = cells.size () / points_per_cell;
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
           "version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << points.size () << "\" NumberOfCells=\""
        << n_cells << "\">\n<PointData>\n";
    for (const Field &f : point_data)
      write_array (out, f.name, f.n_components, f.values);
    out << "</PointData>\n<CellData>\n";
    for (const Field &f : cell_data)
      write_array (out, f.name, f.n_components, f.values);
    out << "</CellData>\n<Points>\n";
    std::vector<double> xyz;
    for (const dealii::Point<spacedim> &x : points)
      for (unsigned int d = 0; d < spacedim; ++d)
        xyz.push_back (x[d]);
    write_array (out, "points", spacedim, xyz);
    out << "</Points>\n<Cells>\n<DataArray type=\"Int64\" "
           "Name=\"connectivity\" format=\"ascii\">\n";
    for (const unsigned int c : cells)
      out << c << ' ';
    out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
           "format=\"ascii\">\n";
    for (std::size_t c = 1; c <= n_cells; ++c)
      out << c * points_per_cell << ' ';
    // VTK_LINE = 3, VTK_TRIANGLE = 5.
    out << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
           "format=\"ascii\">\n";
    for (std::size_t c = 0; c < n_cells; ++c)
      out << (points_per_cell == 2 ? 3 : 5) << ' ';
    out << "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n"
           "</VTKFile>\n";
    records.emplace_back (time, file.str ());
    std::ofstream pvd (directory + "/" + basename + ".pvd");
    dealii::DataOutBase::write_pvd_record (pvd, records);
  }

  template class SurfaceOutput<2>;
  template class SurfaceOutput<3>;
} // namespace demfe::core
