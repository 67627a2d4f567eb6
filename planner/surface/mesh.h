#pragma once
/// @file
/// The triangle mesh of manitour: the part's surface loaded through assimp (STL binary/ASCII, OBJ,
/// PLY, …), the scene generators' parts, obstacles. Closedness, volume and orientation live here.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace manitour::surface {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   ///< positions (m)
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices, counter-clockwise seen from outside

  size_t size() const { return triangles.size(); }
  /// Appends a vertex and returns its index.
  int AddVertex(const Eigen::Vector3d& p);
  /// Appends the triangle (a, b, c) of vertex indices.
  void Add(int a, int b, int c) { triangles.emplace_back(a, b, c); }
  /// Unit normal of triangle t by the right-hand rule on its winding (zero for a degenerate one).
  Eigen::Vector3d FaceNormal(size_t t) const;
  /// Area of triangle t (m²).
  double Area(size_t t) const;
  Eigen::AlignedBox3d Bounds() const;
  /// Signed volume (m³) by the divergence theorem: > 0 for a closed mesh with outward normals.
  double SignedVolume() const;
  /// True when every edge is shared by exactly two triangles (a closed 2-manifold surface).
  bool IsClosed() const;
  /// True when every edge is traversed exactly once in each direction by the triangles' windings
  /// (closed and consistently oriented). Otherwise `why` (if given) says which edge fails.
  bool IsClosedAndOriented(std::string* why = nullptr) const;
  /// Area-weighted mean of the normals of the triangles around each vertex (unit; zero if none).
  std::vector<Eigen::Vector3d> VertexNormals() const;
};

/// p ↦ X · (scale · p) for every vertex (scale first, then the pose). A negative-determinant
/// transform (negative scale) reverses the winding so normals stay outward.
TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X,
                           double scale = 1.0);

/// Merges vertices with exactly equal positions (files such as STL repeat them per face, and
/// assimp keeps vertices apart when their per-face normals differ), drops triangles that then
/// repeat a vertex, and unused vertices. Returns the number of vertices removed.
size_t WeldVertices(TriangleMesh& mesh);

/// Reverses every triangle's winding if the mesh is closed and its signed volume is negative, so
/// that FaceNormal points outward. Returns true if it flipped.
bool OrientOutward(TriangleMesh& mesh);

struct MeshLoadOptions {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_WM: mesh frame in the world
  double scale = 1.0;                                      ///< applied before the pose, > 0
  bool orient_outward = true;                              ///< OrientOutward after loading
};

/// Loads every mesh of the file (aiProcess_Triangulate | aiProcess_JoinIdenticalVertices), with
/// each node's transform applied, welds equal vertices (WeldVertices), then applies the scale and
/// the pose.
/// @throws InputError naming the file when it cannot be read, has no triangles, or has
///   non-finite vertices, or when the scale is not a finite number > 0.
TriangleMesh LoadMesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});

}  // namespace manitour::surface
