#include <deal.II/base/exceptions.h>

#include <demfe/dem/stl_reader.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <array>
#include <filesystem>
#include <map>

namespace demfe::dem
{
  SurfaceMesh<3>
  read_stl (const std::string          &file,
            const std::string          &key,
            const double                scale,
            const dealii::Tensor<1, 3> &offset,
            const unsigned int          material)
  {
    const std::string where = "parameter '" + key + "' = '" + file + "'";
    AssertThrow (std::filesystem::is_regular_file (file),
                 dealii::ExcMessage (where + ": the file does not exist"));
    Assimp::Importer importer;
    const aiScene   *scene = importer.ReadFile (file, 0);
    AssertThrow (scene != nullptr && scene->mNumMeshes > 0,
                 dealii::ExcMessage (where +
                                     " is not a readable STL file (Assimp: " +
                                     importer.GetErrorString () + ")"));
    SurfaceMesh<3>                                mesh;
    std::map<std::array<double, 3>, unsigned int> index;
    mesh.material = material;
    for (unsigned int m = 0; m < scene->mNumMeshes; ++m)
    {
      const aiMesh *in = scene->mMeshes[m];
      for (unsigned int f = 0; f < in->mNumFaces; ++f)
      {
        const aiFace &face = in->mFaces[f];
        if (face.mNumIndices != 3)
          continue; // points and lines of other formats
        std::array<unsigned int, 3> facet;
        for (unsigned int a = 0; a < 3; ++a)
        {
          const aiVector3D           &v = in->mVertices[face.mIndices[a]];
          const std::array<double, 3> x{{v.x, v.y, v.z}};
          const auto [it, added] = index.emplace (x, mesh.vertices.size ());
          if (added)
            mesh.vertices.emplace_back (scale * x[0] + offset[0],
                                        scale * x[1] + offset[1],
                                        scale * x[2] + offset[2]);
          facet[a] = it->second;
        }
        const dealii::Tensor<1, 3> normal =
          cross_product_3d (mesh.vertices[facet[1]] - mesh.vertices[facet[0]],
                            mesh.vertices[facet[2]] - mesh.vertices[facet[0]]);
        if (normal.norm () > 0.)
          mesh.facets.push_back (facet);
      }
    }
    AssertThrow (!mesh.facets.empty (),
                 dealii::ExcMessage (where + " holds no triangle"));
    return mesh;
  }
} // namespace demfe::dem
