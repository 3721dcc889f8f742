#ifndef demfe_core_surface_output_h
#define demfe_core_surface_output_h

#include <deal.II/base/point.h>

#include <string>
#include <utility>
#include <vector>

namespace demfe::core
{
  /**
   * @brief Snapshots of a surface of line segments (2D) or triangles (3D)
   * (or of line segments in 3D: the force chains) with point and cell fields,
   * written as ASCII VTU files and collected over time in a PVD record that
   * ParaView opens as one time series.
   */
  template <int spacedim> class SurfaceOutput
  {
  public:
    /// A field with @p n_components values per point or cell.
    struct Field
    {
      std::string         name;
      unsigned int        n_components;
      std::vector<double> values;
    };

    /// @p directory holds the VTU files and @p basename.pvd; cells of
    /// @p points_per_cell points: 2 (lines) or 3 (triangles), spacedim if 0.
    SurfaceOutput (const std::string &directory,
                   const std::string &basename,
                   const unsigned int points_per_cell = 0);

    /// Write file number @p index at time @p time: @p cells lists
    /// points_per_cell point indices per cell.
    void
    write (const double                                time,
           const unsigned int                          index,
           const std::vector<dealii::Point<spacedim>> &points,
           const std::vector<unsigned int>            &cells,
           const std::vector<Field>                   &point_data,
           const std::vector<Field>                   &cell_data);

  private:
    std::string                                 directory;
    std::string                                 basename;
    unsigned int                                points_per_cell;
    std::vector<std::pair<double, std::string>> records;
  };
} // namespace demfe::core

#endif
