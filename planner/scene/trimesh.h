#pragma once
/// @file
/// A small indexed triangle mesh for the scene generators: binary STL writing and reading, and the
/// geometric checks that a generated part must pass (closed and consistently oriented, outward
/// normals, point-to-mesh distance, inside test by ray parity). Brute force over the triangles: the
/// generated parts have a few thousand triangles at most. The planner's fast queries live in
/// planner/surface.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace manitour::scene {

/// Triangles index `vertices`; each is counter-clockwise seen from outside (right-hand rule gives
/// the outward normal). Units: metres.
struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  /// Appends a triangle of vertex indices.
  void Add(int a, int b, int c) { triangles.emplace_back(a, b, c); }
  /// Appends a vertex and returns its index.
  int AddVertex(const Eigen::Vector3d& p);
};

/// The binary STL bytes of `mesh` (surface::FormatStlBinary).
std::string FormatBinaryStl(const TriMesh& mesh,
                            const std::string& header = "binary STL, manitour");

/// Writes FormatBinaryStl atomically. @throws InputError when the file cannot be written.
void WriteBinaryStl(const std::filesystem::path& path, const TriMesh& mesh,
                    const std::string& header = "binary STL, manitour");

/// Reads a binary STL; vertices with bit-identical coordinates are merged, so a closed mesh comes
/// back closed. @throws InputError naming the file when it is not a well-formed binary STL (size
/// must be 84 + 50·count bytes).
TriMesh ReadBinaryStl(const std::filesystem::path& path);

/// True when every edge is shared by exactly two triangles traversing it in opposite directions
/// (a closed, consistently oriented 2-manifold). Otherwise `why` (if given) says which edge fails.
bool IsClosed(const TriMesh& mesh, std::string* why = nullptr);

/// Signed volume (m³); positive for a closed mesh with outward normals.
double SignedVolume(const TriMesh& mesh);

/// Flips every triangle when the signed volume is negative, so the normals point outward.
void OrientOutward(TriMesh* mesh);

/// Distance (m) from `p` to the triangle (a, b, c), exact (closest point on the face, an edge or a
/// vertex).
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Distance (m) from `p` to the surface of `mesh` (minimum over triangles).
double DistanceToMesh(const Eigen::Vector3d& p, const TriMesh& mesh);

/// True when `p` is inside the closed mesh: majority vote of the crossing parity along three rays
/// in generic directions. Meaningless for points on the surface.
bool IsInside(const Eigen::Vector3d& p, const TriMesh& mesh);

/// Axis-aligned bounds of the vertices: (min, max).
std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds(const TriMesh& mesh);

}  // namespace manitour::scene
