#include "planner/surface/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <utility>

#include "planner/common/error.h"
#include "planner/surface/mesh_header.h"

namespace manitour::surface {

Eigen::Vector3d TriangleMesh::FaceNormal(size_t t) const {
  const Eigen::Vector3i& f = triangles[t];
  const Eigen::Vector3d n =
      (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double TriangleMesh::Area(size_t t) const {
  const Eigen::Vector3i& f = triangles[t];
  return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

Eigen::AlignedBox3d TriangleMesh::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::SignedVolume() const {
  double six_v = 0.0;
  for (const auto& f : triangles) {
    six_v += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]]));
  }
  return six_v / 6.0;
}

namespace {

using EdgeCounts = std::map<std::pair<int, int>, int>;

// How many triangles traverse each directed edge (a, b) in their winding.
EdgeCounts DirectedEdgeCounts(const TriangleMesh& mesh) {
  EdgeCounts directed;
  for (const auto& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  }
  return directed;
}

int CountOf(const EdgeCounts& directed, int a, int b) {
  const auto it = directed.find({a, b});
  return it == directed.end() ? 0 : it->second;
}

}  // namespace

int TriangleMesh::AddVertex(const Eigen::Vector3d& p) {
  vertices.push_back(p);
  return static_cast<int>(vertices.size()) - 1;
}

bool TriangleMesh::IsClosed() const {
  if (triangles.empty()) return false;
  const EdgeCounts directed = DirectedEdgeCounts(*this);
  for (const auto& [edge, count] : directed) {
    const auto [a, b] = edge;
    if ((a == b ? count : count + CountOf(directed, b, a)) != 2) return false;
  }
  return true;
}

bool TriangleMesh::IsClosedAndOriented(std::string* why) const {
  if (triangles.empty()) {
    if (why) *why = "no triangles";
    return false;
  }
  // A closed oriented manifold has each directed edge exactly once, with its reverse.
  const EdgeCounts directed = DirectedEdgeCounts(*this);
  for (const auto& [edge, count] : directed) {
    const int back = CountOf(directed, edge.second, edge.first);
    if (count != 1 || back != 1) {
      if (why) {
        *why = "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " used " +
               std::to_string(count) + " time(s) and reversed " + std::to_string(back) +
               " time(s); expected once each";
      }
      return false;
    }
  }
  return true;
}

std::vector<Eigen::Vector3d> TriangleMesh::VertexNormals() const {
  std::vector<Eigen::Vector3d> n(vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& f : triangles) {
    // Cross product = 2·area·normal: area weighting for free.
    const Eigen::Vector3d w =
        (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
    for (int k = 0; k < 3; ++k) n[f[k]] += w;
  }
  for (auto& v : n) {
    const double len = v.norm();
    if (len > 0.0) v /= len;
  }
  return n;
}

TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X, double scale) {
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v = X * (scale * v);
  if (scale * X.linear().determinant() < 0.0) {
    for (auto& f : out.triangles) std::swap(f[1], f[2]);
  }
  return out;
}

size_t WeldVertices(TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, int> index_of;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3d& p = mesh.vertices[v];
    const auto [it, inserted] =
        index_of.emplace(std::make_tuple(p.x(), p.y(), p.z()), static_cast<int>(kept.size()));
    if (inserted) kept.push_back(p);
    remap[v] = it->second;
  }
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(mesh.triangles.size());
  std::vector<bool> used(kept.size(), false);
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    triangles.push_back(g);
    used[g[0]] = used[g[1]] = used[g[2]] = true;
  }
  // Drop unused vertices, keeping the order.
  std::vector<int> compact(kept.size(), -1);
  std::vector<Eigen::Vector3d> vertices;
  for (size_t v = 0; v < kept.size(); ++v) {
    if (!used[v]) continue;
    compact[v] = static_cast<int>(vertices.size());
    vertices.push_back(kept[v]);
  }
  for (auto& f : triangles) f = Eigen::Vector3i(compact[f[0]], compact[f[1]], compact[f[2]]);
  const size_t removed = mesh.vertices.size() - vertices.size();
  mesh.vertices = std::move(vertices);
  mesh.triangles = std::move(triangles);
  return removed;
}

bool OrientOutward(TriangleMesh& mesh) {
  if (!mesh.IsClosed() || mesh.SignedVolume() >= 0.0) return false;
  for (auto& f : mesh.triangles) std::swap(f[1], f[2]);
  return true;
}

namespace {

void AddNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             TriangleMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                 offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) AddNode(scene, node->mChildren[c], X, out);
}

}  // namespace

TriangleMesh LoadMesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string name = path.string();
  if (!std::isfinite(options.scale) || options.scale <= 0.0) {
    throw InputError(name + ": mesh scale: expected a number > 0, found " +
                     std::to_string(options.scale));
  }
  CheckMeshFile(path);  // a regular file whose header counts its size can hold
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                  aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    throw InputError(name + ": cannot read mesh: " + importer.GetErrorString());
  }
  unsigned long long faces = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) faces += scene->mMeshes[i]->mNumFaces;
  CheckTriangleCount(faces, name);  // the formats whose header does not count them
  TriangleMesh mesh;
  AddNode(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw InputError(name + ": mesh has a non-finite vertex");
  }
  WeldVertices(mesh);
  if (mesh.triangles.empty()) throw InputError(name + ": mesh has no triangles");
  mesh = TransformMesh(mesh, options.pose, options.scale);
  if (options.orient_outward) OrientOutward(mesh);
  return mesh;
}

}  // namespace manitour::surface
