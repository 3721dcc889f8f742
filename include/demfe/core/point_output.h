#ifndef demfe_core_point_output_h
#define demfe_core_point_output_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <utility>
#include <vector>

namespace demfe::core
{
  /**
   * @brief Fields attached to a cloud of points (particles), written as a
   * VTU file through deal.II's DataOutBase with one zero-dimensional patch
   * per point, and collected over time in a PVD record that ParaView opens
   * as one time series.
   */
  template <int spacedim> class PointCloudOutput
  {
  public:
    /// @p directory holds the VTU files and @p basename.pvd.
    PointCloudOutput (const std::string &directory,
                      const std::string &basename);

    /// Start a new snapshot of @p points.
    void
    start (const std::vector<dealii::Point<spacedim>> &points);
    void
    add_scalar (const std::string &name, const std::vector<double> &values);
    /// A vector field with @p n_components per point (stored point by point).
    void
    add_vector (const std::string         &name,
                const unsigned int         n_components,
                const std::vector<double> &values);
    /// Write the snapshot as file number @p index at time @p time and
    /// rewrite the PVD record.
    void
    write (const double time, const unsigned int index);

  private:
    std::string                                        directory;
    std::string                                        basename;
    std::vector<dealii::Point<spacedim>>               points;
    std::vector<std::string>                           names;
    std::vector<std::pair<unsigned int, unsigned int>> vector_ranges;
    std::vector<std::vector<double>>                   columns;
    std::vector<std::pair<double, std::string>>        records;
  };
} // namespace demfe::core

#endif
