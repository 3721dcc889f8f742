#ifndef demfe_dem_stl_reader_h
#define demfe_dem_stl_reader_h

#include <deal.II/base/tensor.h>

#include <demfe/dem/surface_mesh.h>

#include <string>

namespace demfe::dem
{
  /**
   * @brief The triangles of an STL file (ASCII or binary, read by Assimp) as
   * a surface mesh, each vertex x placed at scale x + offset. Vertices with
   * the same coordinates in the file are merged, so that facets sharing them
   * are adjacent; triangles of zero area are dropped. Errors name the prm
   * entry @p key and the file.
   */
  SurfaceMesh<3>
  read_stl (const std::string          &file,
            const std::string          &key,
            const double                scale,
            const dealii::Tensor<1, 3> &offset,
            const unsigned int          material);
} // namespace demfe::dem

#endif
