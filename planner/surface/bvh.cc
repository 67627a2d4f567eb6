#include "planner/surface/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/common/demand.h"

namespace manitour::surface {
namespace {

Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

// Slab test: entry distance of the ray into the box, or +inf if it misses within [0, max_t].
double RayBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& inv,
              double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (int k = 0; k < 3; ++k) {
    double near = (box.min()[k] - o[k]) * inv[k];
    double far = (box.max()[k] - o[k]) * inv[k];
    if (std::isnan(near) || std::isnan(far)) {  // 0 · inf: the ray lies in the slab's plane
      if (o[k] < box.min()[k] || o[k] > box.max()[k])
        return std::numeric_limits<double>::infinity();
      continue;
    }
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Möller–Trumbore: distance along the unit ray, or a negative value on a miss.
double RayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return -1.0;
  const double inv = 1.0 / det;
  const Eigen::Vector3d tv = o - a;
  const double u = tv.dot(pv) * inv;
  if (u < 0.0 || u > 1.0) return -1.0;
  const Eigen::Vector3d qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0.0 || u + v > 1.0) return -1.0;
  return e2.dot(qv) * inv;
}

// max that maps to MAXPS, so that loops over the four children vectorise.
inline float Max(float a, float b) { return a > b ? a : b; }

// Entry distance of the ray into child k's box (see RayBox).
double RayEntry(const internal::WideNode& node, int k, const Eigen::Vector3d& o,
                const Eigen::Vector3d& inv, double max_t) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(node.lo[0][k], node.lo[1][k], node.lo[2][k]),
                                Eigen::Vector3d(node.hi[0][k], node.hi[1][k], node.hi[2][k]));
  return RayBox(box, o, inv, max_t);
}

}  // namespace

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;  // vertex region A
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;  // vertex region B
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;  // edge AB
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;  // vertex region C
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;  // edge AC
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);  // edge BC
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    // Degenerate (zero-area) triangle: the closest of its edges.
    const Eigen::Vector3d candidates[3] = {ClosestOnSegment(p, a, b), ClosestOnSegment(p, b, c),
                                           ClosestOnSegment(p, c, a)};
    int best = 0;
    for (int k = 1; k < 3; ++k) {
      if ((candidates[k] - p).squaredNorm() < (candidates[best] - p).squaredNorm()) best = k;
    }
    return candidates[best];
  }
  const double v = vb / sum, w = vc / sum;  // face region
  return a + v * ab + w * ac;
}

Bvh::Bvh(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  const int n = static_cast<int>(mesh_.triangles.size());
  MANITOUR_DEMAND_MSG(n > 0, "a BVH needs at least one triangle");
  // Float data is relative to the mesh's centre, where float resolves the finest detail.
  const Eigen::Vector3d origin = mesh_.Bounds().center();
  std::vector<Eigen::AlignedBox3d> boxes(n);
  for (int t = 0; t < n; ++t) {
    const auto& f = mesh_.triangles[t];
    for (int k = 0; k < 3; ++k) boxes[t].extend(Eigen::Vector3d(mesh_.vertices[f[k]] - origin));
  }
  internal::WideBvh tree = internal::BuildWideBvh(boxes);
  nodes_ = std::move(tree.nodes);
  order_ = std::move(tree.order);
  bounds_ = internal::TriangleBounds(origin);
  corners_.resize(n);
  std::vector<int> renumbered(mesh_.vertices.size(), -1);
  for (int i = 0; i < n; ++i) {
    const auto& f = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) {
      int& v = renumbered[f[k]];
      if (v < 0) {
        v = static_cast<int>(verts_.size());
        verts_.push_back(mesh_.vertices[f[k]]);
      }
      corners_[i][k] = v;
    }
    bounds_.Add(mesh_.vertices[f[0]], mesh_.vertices[f[1]], mesh_.vertices[f[2]]);
  }
}

SurfacePoint Bvh::Closest(const Eigen::Vector3d& p) const {
  MANITOUR_DEMAND_MSG(p.allFinite(), "Closest needs a finite query point");
  using internal::kBvhWidth;
  // Boxes and triangle bounds are tested in float against p rounded to float (relative to the
  // origin of the float data). A child or triangle is skipped when its float lower bound of the
  // squared distance exceeds `limit` ≥ (best + ‖p − p_f‖)² · (1 + 1e-6): the margin covers the
  // few relative ulp of float rounding, so nothing that may be closer than the best is skipped.
  const internal::TriangleBounds::Query query = bounds_.MakeQuery(p);
  const float px = query.q[0], py = query.q[1], pz = query.q[2];
  const double round_m = query.round_m;
  constexpr float kMaxFloat = std::numeric_limits<float>::max();
  double best2 = std::numeric_limits<double>::infinity();
  int best_i = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  float limit = kMaxFloat;
  // Children still to search, with their box's float distance².
  struct Entry {
    int child;
    int count;
    float d2;
  };
  constexpr int kStack = 256;  // ≥ (kBvhWidth − 1) · depth + 1 for the build's depth ≤ 64
  Entry stack[kStack];
  int top = 0;
  stack[top++] = {0, 0, 0.0f};
  while (top > 0) {
    const Entry e = stack[--top];
    if (!(e.d2 <= limit)) continue;
    if (e.count > 0) {
      for (int i = e.child; i < e.child + e.count; ++i) {
        if (!(bounds_.LowerBound2(i, query) <= limit)) continue;
        const Eigen::Vector3d q = ClosestOnEntry(i, p);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best2) {
          best2 = d2;
          best_i = i;
          best_point = q;
          const double r = std::sqrt(best2) + round_m;
          const double bound = r * r * (1.0 + 1e-6);
          limit =
              bound >= kMaxFloat ? kMaxFloat : std::nextafter(static_cast<float>(bound), kMaxFloat);
        }
      }
      continue;
    }
    const internal::WideNode& node = nodes_[e.child];
    // Four box distances at once (the compiler turns this loop into packed SSE).
    alignas(16) float d2[kBvhWidth];
    for (int k = 0; k < kBvhWidth; ++k) {
      const float dx = Max(Max(node.lo[0][k] - px, px - node.hi[0][k]), 0.0f);
      const float dy = Max(Max(node.lo[1][k] - py, py - node.hi[1][k]), 0.0f);
      const float dz = Max(Max(node.lo[2][k] - pz, pz - node.hi[2][k]), 0.0f);
      d2[k] = dx * dx + dy * dy + dz * dz;
    }
    // Push the kept children farthest first, so that the nearest is searched first.
    int kept[kBvhWidth];
    int m = 0;
    for (int k = 0; k < kBvhWidth; ++k) {
      if (node.count[k] < 0 || !(d2[k] <= limit)) continue;
      int j = m++;
      for (; j > 0 && d2[kept[j - 1]] < d2[k]; --j) kept[j] = kept[j - 1];
      kept[j] = k;
    }
    MANITOUR_DEMAND(top + m <= kStack);
    for (int j = 0; j < m; ++j) {
      const int child = node.child[kept[j]], count = node.count[kept[j]];
      // Start loading what the child will need while the nearer ones are searched.
      if (count == 0) {
        __builtin_prefetch(&nodes_[child]);
        __builtin_prefetch(reinterpret_cast<const char*>(&nodes_[child]) + 64);
      } else {
        for (int i = child; i < child + count; ++i) __builtin_prefetch(&bounds_.planes(i));
      }
      stack[top++] = {child, count, d2[kept[j]]};
    }
  }
  if (best_i < 0) {
    // Only when the float distances overflow (coordinates beyond ~1e19 m): every triangle.
    for (int i = 0; i < static_cast<int>(corners_.size()); ++i) {
      const Eigen::Vector3d q = ClosestOnEntry(i, p);
      const double d2 = (q - p).squaredNorm();
      if (best_i < 0 || d2 < best2) {
        best2 = d2;
        best_i = i;
        best_point = q;
      }
    }
  }
  SurfacePoint out;
  out.point = best_point;
  out.triangle = order_[best_i];
  out.normal = mesh_.FaceNormal(out.triangle);
  out.distance = std::sqrt(best2);
  return out;
}

std::optional<RayHit> Bvh::Raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                   double max_distance) const {
  const double len = direction.norm();
  MANITOUR_DEMAND_MSG(len > 0.0 && std::isfinite(len), "Raycast needs a nonzero direction");
  const Eigen::Vector3d d = direction / len;
  const Eigen::Vector3d inv = d.cwiseInverse();
  const Eigen::Vector3d box_origin = origin - bounds_.origin();  // the boxes' frame
  double best = max_distance;
  int best_i = -1;
  struct Entry {
    int child;
    int count;
    double t;
  };
  constexpr int kStack = 256;
  Entry stack[kStack];
  int top = 0;
  stack[top++] = {0, 0, 0.0};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > best) continue;
    if (e.count > 0) {
      for (int i = e.child; i < e.child + e.count; ++i) {
        const Eigen::Vector3i& c = corners_[i];
        const double t = RayTriangle(origin, d, verts_[c[0]], verts_[c[1]], verts_[c[2]]);
        if (t >= 0.0 && (t < best || (t == best && best_i < 0))) {
          best = t;
          best_i = i;
        }
      }
      continue;
    }
    const internal::WideNode& node = nodes_[e.child];
    double t[internal::kBvhWidth];
    int kept[internal::kBvhWidth];
    int m = 0;
    for (int k = 0; k < internal::kBvhWidth; ++k) {
      if (node.count[k] < 0) continue;
      t[k] = RayEntry(node, k, box_origin, inv, best);
      if (!std::isfinite(t[k])) continue;
      int j = m++;
      for (; j > 0 && t[kept[j - 1]] < t[k]; --j) kept[j] = kept[j - 1];
      kept[j] = k;
    }
    MANITOUR_DEMAND(top + m <= kStack);
    for (int j = 0; j < m; ++j)
      stack[top++] = {node.child[kept[j]], node.count[kept[j]], t[kept[j]]};
  }
  if (best_i < 0) return std::nullopt;
  RayHit hit;
  hit.distance = best;
  hit.point = origin + best * d;
  hit.triangle = order_[best_i];
  hit.normal = mesh_.FaceNormal(hit.triangle);
  return hit;
}

std::optional<RayHit> Bvh::IntersectSegment(const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b) const {
  const double len = (b - a).norm();
  if (len <= 0.0) return std::nullopt;
  return Raycast(a, b - a, len);
}

int Bvh::CountCrossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  const double len = direction.norm();
  MANITOUR_DEMAND_MSG(len > 0.0 && std::isfinite(len), "CountCrossings needs a nonzero direction");
  const Eigen::Vector3d d = direction / len;
  const Eigen::Vector3d inv = d.cwiseInverse();
  const Eigen::Vector3d box_origin = origin - bounds_.origin();  // the boxes' frame
  const double inf = std::numeric_limits<double>::infinity();
  int crossings = 0;
  constexpr int kStack = 256;
  int stack[kStack];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const internal::WideNode& node = nodes_[stack[--top]];
    for (int k = 0; k < internal::kBvhWidth; ++k) {
      if (node.count[k] < 0 || !std::isfinite(RayEntry(node, k, box_origin, inv, inf))) continue;
      if (node.count[k] == 0) {
        MANITOUR_DEMAND(top < kStack);
        stack[top++] = node.child[k];
        continue;
      }
      for (int i = node.child[k]; i < node.child[k] + node.count[k]; ++i) {
        const Eigen::Vector3i& c = corners_[i];
        if (RayTriangle(origin, d, verts_[c[0]], verts_[c[1]], verts_[c[2]]) >= 0.0) ++crossings;
      }
    }
  }
  return crossings;
}

bool Bvh::Contains(const Eigen::Vector3d& p) const {
  // A skew direction makes hitting an edge or a vertex exactly very unlikely.
  return CountCrossings(
             p, Eigen::Vector3d(0.5773502691896258, 0.6123724356957945, 0.5400617248673217)) %
             2 ==
         1;
}

}  // namespace manitour::surface
