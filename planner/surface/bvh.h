#pragma once
/// @file
/// A bounding-volume hierarchy (axis-aligned boxes, binary, median split on the longest axis) over
/// the triangles of a mesh, for exact closest-point queries and ray / segment casts.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/surface/mesh.h"

namespace manitour::surface {

/// The point of triangle (a, b, c) closest to p, by Voronoi regions (vertex, edge, face; Ericson,
/// Real-Time Collision Detection §5.1.5). Degenerate triangles are handled (closest point of their
/// edges).
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< closest point on the surface (m)
  int triangle = -1;                                 ///< index into the mesh's triangles
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< that triangle's unit face normal
                                                     ///< (outward for a closed, oriented mesh)
  double distance = 0.0;                             ///< ‖query − point‖ (m)
};

struct RayHit {
  double distance = 0.0;                             ///< from the ray origin (m)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int triangle = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< face normal of the hit triangle
};

class Bvh {
 public:
  /// Builds the hierarchy over a copy of `mesh`. @pre the mesh has triangles (MANITOUR_DEMAND).
  explicit Bvh(TriangleMesh mesh);

  const TriangleMesh& mesh() const { return mesh_; }
  /// Number of nodes (for statistics).
  size_t node_count() const { return nodes_.size(); }

  /// The closest point of the surface to `p` (exact; ties go to the first triangle found).
  SurfacePoint Closest(const Eigen::Vector3d& p) const;

  /// The first triangle hit by the ray origin + s·direction/‖direction‖, 0 ≤ s ≤ max_distance (m),
  /// if any. Both faces of a triangle count. @pre direction nonzero.
  std::optional<RayHit> Raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double max_distance = std::numeric_limits<double>::infinity()) const;
  /// The hit closest to `a` on the segment [a, b], if any.
  std::optional<RayHit> IntersectSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /// Number of triangles the whole ray crosses (distance ≥ 0); an odd count from a point means
  /// it is inside a closed mesh (use a direction that avoids edges, e.g. an irrational one).
  int CountCrossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  /// Inside test for a closed mesh by the parity of crossings along a fixed skew direction.
  bool Contains(const Eigen::Vector3d& p) const;

 private:
  /// An internal node holds the boxes of its two children (float, rounded outwards, so one
  /// 64-byte node answers both box tests). count[k] > 0: child k is a leaf of count[k] triangles
  /// from tris_[child[k]]; count[k] == 0: child k is node child[k]; count[k] < 0: no child.
  struct Node {
    float lo[2][3];
    float hi[2][3];
    int child[2];
    int count[2];
  };
  struct Tri {
    Eigen::Vector3d a, b, c;
    Eigen::Vector3d n;  ///< unit normal, zero for a degenerate triangle
  };
  struct Ref {
    Eigen::AlignedBox3d box;
    int child;
    int count;
  };
  Ref Build(int first, int count, int depth);
  double BoxDistance2(const Node& node, int k, const Eigen::Vector3d& p) const;
  double RayEntry(const Node& node, int k, const Eigen::Vector3d& o, const Eigen::Vector3d& inv,
                  double max_t) const;

  TriangleMesh mesh_;
  std::vector<Node> nodes_;
  std::vector<int> order_;  ///< triangle index of every entry of tris_
  std::vector<Tri> tris_;   ///< triangles in leaf order
  std::vector<Eigen::Vector3d> centroids_;  ///< build only
};

}  // namespace manitour::surface
