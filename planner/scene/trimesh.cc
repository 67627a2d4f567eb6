#include "planner/scene/trimesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/surface/stl_io.h"

namespace manitour::scene {

namespace {

// STL is little-endian; so is every platform manitour builds on (x86-64, aarch64).
float GetFloat(const char* p) {
  float f;
  std::memcpy(&f, p, 4);
  return f;
}

}  // namespace

int TriMesh::AddVertex(const Eigen::Vector3d& p) {
  vertices.push_back(p);
  return static_cast<int>(vertices.size()) - 1;
}

std::string FormatBinaryStl(const TriMesh& mesh, const std::string& header) {
  return surface::FormatStlBinary(surface::TriangleMesh{mesh.vertices, mesh.triangles}, header);
}

void WriteBinaryStl(const std::filesystem::path& path, const TriMesh& mesh,
                    const std::string& header) {
  WriteFileAtomic(path, FormatBinaryStl(mesh, header));
}

TriMesh ReadBinaryStl(const std::filesystem::path& path) {
  const std::string bytes = ReadFile(path);
  if (bytes.size() < 84) {
    throw InputError(path.string() + ": not a binary STL: " + std::to_string(bytes.size()) +
                     " bytes, expected at least 84");
  }
  uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  const size_t expected = 84 + 50 * static_cast<size_t>(count);
  if (bytes.size() != expected) {
    throw InputError(path.string() + ": not a binary STL: " + std::to_string(bytes.size()) +
                     " bytes, expected 84 + 50 * " + std::to_string(count) + " = " +
                     std::to_string(expected));
  }
  TriMesh mesh;
  std::map<std::array<float, 3>, int> index;
  for (uint32_t t = 0; t < count; ++t) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<size_t>(t);
    int ids[3];
    for (int k = 0; k < 3; ++k) {
      const std::array<float, 3> key = {GetFloat(rec + 12 + 12 * k), GetFloat(rec + 16 + 12 * k),
                                        GetFloat(rec + 20 + 12 * k)};
      auto [it, inserted] = index.emplace(key, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(key[0], key[1], key[2]);
      ids[k] = it->second;
    }
    mesh.Add(ids[0], ids[1], ids[2]);
  }
  return mesh;
}

bool IsClosed(const TriMesh& mesh, std::string* why) {
  if (mesh.triangles.empty()) {
    if (why) *why = "no triangles";
    return false;
  }
  // Count every directed edge; a closed oriented manifold has each exactly once, with its reverse.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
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

double SignedVolume(const TriMesh& mesh) {
  double six_v = 0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_v / 6.0;
}

void OrientOutward(TriMesh* mesh) {
  if (SignedVolume(*mesh) >= 0) return;
  for (Eigen::Vector3i& t : mesh->triangles) std::swap(t[1], t[2]);
}

double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Closest point by Voronoi regions of the triangle (vertices, edges, face).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

double DistanceToMesh(const Eigen::Vector3d& p, const TriMesh& mesh) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    best = std::min(best, PointTriangleDistance(p, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                mesh.vertices[t[2]]));
  }
  return best;
}

bool IsInside(const Eigen::Vector3d& p, const TriMesh& mesh) {
  // Generic directions make hits on edges and vertices practically impossible; the vote absorbs
  // one.
  static const std::array<Eigen::Vector3d, 3> kDirections = {
      Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
      Eigen::Vector3d(-0.3127, 0.8119, -0.4931).normalized(),
      Eigen::Vector3d(0.7071, -0.1234, -0.6959).normalized()};
  int inside_votes = 0;
  for (const Eigen::Vector3d& dir : kDirections) {
    int crossings = 0;
    for (const Eigen::Vector3i& t : mesh.triangles) {
      // Möller–Trumbore ray/triangle intersection, hits with t > 0 only.
      const Eigen::Vector3d& a = mesh.vertices[t[0]];
      const Eigen::Vector3d e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
      const Eigen::Vector3d h = dir.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-18) continue;
      const Eigen::Vector3d s = p - a;
      const double u = s.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Eigen::Vector3d q = s.cross(e1);
      const double v = dir.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      if (e2.dot(q) / det > 0) ++crossings;
    }
    if (crossings % 2 == 1) ++inside_votes;
  }
  return inside_votes >= 2;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds(const TriMesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

}  // namespace manitour::scene
