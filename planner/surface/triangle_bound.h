#pragma once
/// @file
/// A cheap, rigorous lower bound of the distance from a point to a triangle, in float, used by
/// Bvh to skip most exact (double) point–triangle tests.
///
/// Each triangle is kept as four planes relative to a common origin: plane 0 through the triangle
/// (unit normal n), planes 1–3 through its edges, perpendicular to it (unit normals pointing
/// away from the triangle). With A the distance to plane 0 and s the largest signed distance
/// outside an edge plane, ‖p − x‖² ≥ A² + max(s, 0)² for every point x of the triangle (exact in
/// the face and edge regions, smaller in the vertex regions). The float evaluation is made
/// conservative: the planes are shifted to contain the triangle's vertices after rounding, the
/// query's rounding and the dot products' rounding are subtracted (ε, a few ulp of the
/// coordinates), and the residual non-orthogonality σ of the rounded normals is accounted for
/// (s − σ·A). A triangle whose rounded planes cannot be trusted (degenerate, or too thin for
/// float) gets the trivial bound 0.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace manitour::surface::internal {

/// A triangle's four planes: w[axis][plane]·q − o[plane] is the signed distance of q (relative to
/// the origin) from the plane. 64 bytes, one cache line.
struct alignas(64) TrianglePlanes {
  float w[3][4];
  float o[4];
};

class TriangleBounds {
 public:
  /// Largest accepted non-orthogonality |n·m| of a rounded edge normal m; beyond it the triangle's
  /// edge planes are dropped.
  static constexpr float kSigma = 1.0f / 65536.0f;

  /// The query point in the bounds' frame, with the error terms of the float evaluation.
  struct Query {
    float q[3];       ///< p − origin, rounded to float
    float eps_plane;  ///< subtracted from |distance to plane 0| (m)
    float eps_edge;   ///< subtracted from the edge planes' signed distances (m)
    double round_m;   ///< ≥ ‖(p − origin) − q‖: the float rounding of the query (m)
  };

  /// `origin` is the frame of the float planes (the mesh's centre keeps their rounding small).
  explicit TriangleBounds(Eigen::Vector3d origin = Eigen::Vector3d::Zero())
      : origin_(std::move(origin)) {}

  /// Appends triangle (a, b, c) as entry size() − 1.
  void Add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
  size_t size() const { return planes_.size(); }
  const Eigen::Vector3d& origin() const { return origin_; }
  const TrianglePlanes& planes(size_t i) const { return planes_[i]; }

  /// The frame and error terms for point p (valid for every triangle added so far).
  Query MakeQuery(const Eigen::Vector3d& p) const;

  /// A lower bound of the squared distance from the query point to triangle i, up to a factor
  /// (1 − 1e-6): callers compare it against (1 + 1e-6) times their squared threshold.
  float LowerBound2(size_t i, const Query& query) const {
    const TrianglePlanes& t = planes_[i];
    float v[4];
    for (int k = 0; k < 4; ++k) {
      v[k] = t.w[0][k] * query.q[0] + t.w[1][k] * query.q[1] + t.w[2][k] * query.q[2] - t.o[k];
    }
    const float a = std::max(std::abs(v[0]) - query.eps_plane, 0.0f);
    const float s = std::max(std::max(v[1], v[2]), v[3]) - query.eps_edge - kSigma * a;
    const float e = std::max(s, 0.0f);
    return a * a + e * e;
  }

 private:
  Eigen::Vector3d origin_;
  std::vector<TrianglePlanes> planes_;
  double offset_max_ = 0.0;  ///< max |o| over all planes (m)
  double slab_max_ = 0.0;    ///< max distance of a vertex from its rounded plane 0 (m)
};

}  // namespace manitour::surface::internal
