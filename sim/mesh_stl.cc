#include "sim/mesh_stl.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "planner/common/error.h"
#include "planner/surface/mesh.h"
#include "planner/surface/mesh_header.h"
#include "planner/surface/stl_io.h"
#include "sim/mesh_simplify.h"

namespace manitour::sim {

std::string MeshFileToBinaryStl(const std::string& path, const Eigen::Vector3d& scale) {
  surface::CheckMeshFile(path);
  Assimp::Importer importer;
  // COLLADA's <up_axis>: coordinates as authored. Assimp would turn Z_UP files onto Y up; robot
  // descriptions (ROS frames are Z up) mean the file's own axes.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    throw InputError(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  unsigned long long faces = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) faces += scene->mMeshes[i]->mNumFaces;
  surface::CheckTriangleCount(faces, path);  // the formats whose header does not count them
  // Every triangle with its own three vertices, as binary STL stores them.
  surface::TriangleMesh soup;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      Eigen::Vector3d v[3];
      for (int k = 0; k < 3; ++k) {
        const aiVector3D& p = mesh->mVertices[face.mIndices[k]];
        v[k] = Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale);
        if (!v[k].allFinite()) throw InputError(path + ": mesh has a non-finite vertex");
      }
      // A degenerate triangle: MuJoCo would complain.
      if (!((v[1] - v[0]).cross(v[2] - v[0]).norm() > 0.0)) continue;
      const int first = static_cast<int>(soup.vertices.size());
      soup.vertices.insert(soup.vertices.end(), v, v + 3);
      soup.triangles.emplace_back(first, first + 1, first + 2);
    }
  }
  if (soup.triangles.empty()) {
    throw InputError(path + ": mesh has no triangles (expected a surface mesh)");
  }
  std::string stl = surface::FormatStlBinary(soup, "manitour binary STL");
  if (soup.triangles.size() <= kMujocoMaxStlTriangles) return stl;
  double cell_m = 0.0;
  std::string fitted = SimplifyBinaryStl(stl, kMujocoMaxStlTriangles, &cell_m);
  std::fprintf(
      stderr,
      "manitour: warning: %s: %zu triangles, more than the %u MuJoCo reads from one mesh: "
      "simulated as a %u-triangle copy (vertex clustering, vertices moved up to %.1f mm)\n",
      path.c_str(), soup.triangles.size(), kMujocoMaxStlTriangles,
      surface::StlBinaryTriangleCount(fitted), 1e3 * std::sqrt(3.0) * cell_m);
  return fitted;
}

void BinaryStlBounds(const std::string& stl, Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  lo->setConstant(std::numeric_limits<double>::infinity());
  hi->setConstant(-std::numeric_limits<double>::infinity());
  for (const surface::StlTriangle& triangle : surface::StlBinaryTriangles(stl)) {
    for (const Eigen::Vector3f& p : triangle) {
      const Eigen::Vector3d v = p.cast<double>();
      *lo = lo->cwiseMin(v);
      *hi = hi->cwiseMax(v);
    }
  }
}

}  // namespace manitour::sim
