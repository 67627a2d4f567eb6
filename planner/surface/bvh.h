#pragma once
/// @file
/// A bounding-volume hierarchy (axis-aligned boxes, 4 children per node, binned SAH build; see
/// bvh_build.h) over the triangles of a mesh, for exact closest-point queries and ray / segment
/// casts.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/surface/bvh_build.h"
#include "planner/surface/mesh.h"
#include "planner/surface/triangle_bound.h"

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
  double distance = 0.0;  ///< from the ray origin (m)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int triangle = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< face normal of the hit triangle
};

class Bvh {
 public:
  /// Builds the hierarchy over a copy of `mesh`. @pre the mesh has triangles (MANITOUR_DEMAND).
  explicit Bvh(TriangleMesh mesh);

  const TriangleMesh& mesh() const { return mesh_; }
  /// Number of (4-wide) nodes, for statistics.
  size_t node_count() const { return nodes_.size(); }

  /// The closest point of the surface to `p` (exact: the point and distance are those of
  /// ClosestPointOnTriangle on the nearest triangle; ties go to the first triangle found).
  /// @pre p is finite (MANITOUR_DEMAND).
  SurfacePoint Closest(const Eigen::Vector3d& p) const;

  /// The first triangle hit by the ray origin + s·direction/‖direction‖, 0 ≤ s ≤ max_distance (m),
  /// if any. Both faces of a triangle count. @pre direction nonzero.
  std::optional<RayHit> Raycast(
      const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
      double max_distance = std::numeric_limits<double>::infinity()) const;
  /// The hit closest to `a` on the segment [a, b], if any.
  std::optional<RayHit> IntersectSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /// Number of triangles the whole ray crosses (distance ≥ 0); an odd count from a point means
  /// it is inside a closed mesh (use a direction that avoids edges, e.g. an irrational one).
  int CountCrossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  /// Inside test for a closed mesh by the parity of crossings along a fixed skew direction.
  bool Contains(const Eigen::Vector3d& p) const;

 private:
  /// ClosestPointOnTriangle on entry i of the leaf order.
  Eigen::Vector3d ClosestOnEntry(int i, const Eigen::Vector3d& p) const {
    const Eigen::Vector3i& c = corners_[i];
    return ClosestPointOnTriangle(p, verts_[c[0]], verts_[c[1]], verts_[c[2]]);
  }

  TriangleMesh mesh_;
  std::vector<internal::WideNode> nodes_;  ///< boxes relative to bounds_.origin()
  std::vector<int> order_;                 ///< mesh triangle of every leaf entry
  // The exact geometry in leaf order, compact so that it stays in cache: the corners of every
  // leaf entry, indices into the vertices, which are renumbered by first use.
  std::vector<Eigen::Vector3i> corners_;
  std::vector<Eigen::Vector3d> verts_;
  internal::TriangleBounds bounds_;  ///< float lower bounds of the leaf entries
};

}  // namespace manitour::surface
