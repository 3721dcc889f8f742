#include <deal.II/base/data_out_base.h>
#include <deal.II/base/exceptions.h>

#include <deal.II/numerics/data_component_interpretation.h>

#include <demfe/core/point_output.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace demfe::core
{
  template <int spacedim>
  PointCloudOutput<spacedim>::PointCloudOutput (const std::string &directory,
                                                const std::string &basename)
      : directory (directory)
      , basename (basename)
  {
  }

  template <int spacedim>
  void
  PointCloudOutput<spacedim>::start (
    const std::vector<dealii::Point<spacedim>> &new_points)
  {
    points = new_points;
    names.clear ();
    vector_ranges.clear ();
    columns.clear ();
  }

  template <int spacedim>
  void
  PointCloudOutput<spacedim>::add_scalar (const std::string         &name,
                                          const std::vector<double> &values)
  {
    AssertDimension (values.size (), points.size ());
    names.push_back (name);
    columns.push_back (values);
  }

  template <int spacedim>
  void
  PointCloudOutput<spacedim>::add_vector (const std::string &name,
                                          const unsigned int n_components,
                                          const std::vector<double> &values)
  {
    AssertDimension (values.size (), n_components * points.size ());
    // A vector of one component (2D angular velocity) is a scalar to ParaView.
    if (n_components > 1)
      vector_ranges.emplace_back (names.size (),
                                  names.size () + n_components - 1);
    for (unsigned int c = 0; c < n_components; ++c)
    {
      names.push_back (name);
      std::vector<double> column (points.size ());
      for (std::size_t p = 0; p < points.size (); ++p)
        column[p] = values[p * n_components + c];
      columns.push_back (std::move (column));
    }
  }

  template <int spacedim>
  void
  PointCloudOutput<spacedim>::write (const double       time,
                                     const unsigned int index)
  {
    std::vector<dealii::DataOutBase::Patch<0, spacedim>> patches (
      points.size ());
    for (std::size_t p = 0; p < points.size (); ++p)
    {
      patches[p].vertices[0] = points[p];
      patches[p].patch_index = p;
      patches[p].data.reinit (columns.size (), 1);
      for (std::size_t c = 0; c < columns.size (); ++c)
        patches[p].data (c, 0) = columns[c][p];
    }

    std::vector<std::tuple<
      unsigned int,
      unsigned int,
      std::string,
      dealii::DataComponentInterpretation::DataComponentInterpretation>>
      ranges;
    for (const auto &[first, last] : vector_ranges)
      ranges.emplace_back (
        first,
        last,
        names[first],
        dealii::DataComponentInterpretation::component_is_part_of_vector);

    std::ostringstream file;
    file << basename << '_' << std::setw (6) << std::setfill ('0') << index
         << ".vtu";
    {
      std::ofstream out (directory + "/" + file.str ());
      AssertThrow (out,
                   dealii::ExcMessage ("cannot write '" + directory + "/" +
                                       file.str () + "'"));
      dealii::DataOutBase::VtkFlags flags;
      flags.time = time;
      dealii::DataOutBase::write_vtu (patches, names, ranges, flags, out);
    }
    records.emplace_back (time, file.str ());
    std::ofstream pvd (directory + "/" + basename + ".pvd");
    dealii::DataOutBase::write_pvd_record (pvd, records);
  }

  template class PointCloudOutput<2>;
  template class PointCloudOutput<3>;
} // namespace demfe::core
