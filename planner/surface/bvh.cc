#include "planner/surface/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planner/common/demand.h"

namespace manitour::surface {
namespace {

constexpr int kLeafSize = 4;

Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double BoxDistance2(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0);
  return d.squaredNorm();
}

// Slab test: entry distance of the ray into the box, or +inf if it misses within [0, max_t].
double RayBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& inv, double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (int k = 0; k < 3; ++k) {
    double near = (box.min()[k] - o[k]) * inv[k];
    double far = (box.max()[k] - o[k]) * inv[k];
    if (std::isnan(near) || std::isnan(far)) {  // 0 · inf: the ray lies in the slab's plane
      if (o[k] < box.min()[k] || o[k] > box.max()[k]) return std::numeric_limits<double>::infinity();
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
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  centroids_.resize(n);
  for (int t = 0; t < n; ++t) {
    const auto& f = mesh_.triangles[t];
    centroids_[t] = (mesh_.vertices[f[0]] + mesh_.vertices[f[1]] + mesh_.vertices[f[2]]) / 3.0;
  }
  nodes_.reserve(2 * (n / kLeafSize + 1));
  Build(0, n, 0);
  a_.resize(n);
  b_.resize(n);
  c_.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& f = mesh_.triangles[order_[i]];
    a_[i] = mesh_.vertices[f[0]];
    b_[i] = mesh_.vertices[f[1]];
    c_[i] = mesh_.vertices[f[2]];
  }
  centroids_.clear();
  centroids_.shrink_to_fit();
}

int Bvh::Build(int first, int count, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centre_box;
  for (int i = first; i < first + count; ++i) {
    const auto& f = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) box.extend(mesh_.vertices[f[k]]);
    centre_box.extend(centroids_[order_[i]]);
  }
  nodes_[index].box = box;
  const Eigen::Vector3d extent = centre_box.sizes();
  if (count <= kLeafSize || extent.maxCoeff() <= 0.0 || depth > 64) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  extent.maxCoeff(&axis);
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int x, int y) {
                     const double cx = centroids_[x][axis], cy = centroids_[y][axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  const int left = Build(first, mid - first, depth + 1);
  const int right = Build(mid, first + count - mid, depth + 1);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

SurfacePoint Bvh::Closest(const Eigen::Vector3d& p) const {
  double best2 = std::numeric_limits<double>::infinity();
  int best_i = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (BoxDistance2(node.box, p) >= best2) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Eigen::Vector3d q = ClosestPointOnTriangle(p, a_[i], b_[i], c_[i]);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best2) {
          best2 = d2;
          best_i = i;
          best_point = q;
        }
      }
      continue;
    }
    // Push the farther child first so the nearer one is searched first.
    const double dl = BoxDistance2(nodes_[node.left].box, p);
    const double dr = BoxDistance2(nodes_[node.right].box, p);
    MANITOUR_DEMAND(top + 2 <= 128);
    if (dl <= dr) {
      if (dr < best2) stack[top++] = node.right;
      if (dl < best2) stack[top++] = node.left;
    } else {
      if (dl < best2) stack[top++] = node.left;
      if (dr < best2) stack[top++] = node.right;
    }
  }
  SurfacePoint out;
  out.point = best_point;
  out.triangle = order_[best_i];
  out.normal = mesh_.FaceNormal(out.triangle);
  out.distance = std::sqrt(best2);
  return out;
}

template <typename Visit>
void Bvh::ForEachRayCandidate(const Eigen::Vector3d& origin, const Eigen::Vector3d& inv_dir, double max_t,
                              Visit&& visit) const {
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!std::isfinite(RayBox(node.box, origin, inv_dir, max_t))) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) visit(i);
      continue;
    }
    MANITOUR_DEMAND(top + 2 <= 128);
    stack[top++] = node.right;
    stack[top++] = node.left;
  }
}

std::optional<RayHit> Bvh::Raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                   double max_distance) const {
  const double len = direction.norm();
  MANITOUR_DEMAND_MSG(len > 0.0 && std::isfinite(len), "Raycast needs a nonzero direction");
  const Eigen::Vector3d d = direction / len;
  const Eigen::Vector3d inv = d.cwiseInverse();
  double best = max_distance;
  int best_i = -1;
  // The search range shrinks as hits are found: max_t is re-read through `best`.
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const double entry = RayBox(node.box, origin, inv, best);
    if (!std::isfinite(entry) || entry > best) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const double t = RayTriangle(origin, d, a_[i], b_[i], c_[i]);
        if (t >= 0.0 && t <= best) {
          if (t < best || best_i < 0) best_i = i;
          best = t;
        }
      }
      continue;
    }
    const double tl = RayBox(nodes_[node.left].box, origin, inv, best);
    const double tr = RayBox(nodes_[node.right].box, origin, inv, best);
    MANITOUR_DEMAND(top + 2 <= 128);
    if (tl <= tr) {
      if (std::isfinite(tr)) stack[top++] = node.right;
      if (std::isfinite(tl)) stack[top++] = node.left;
    } else {
      if (std::isfinite(tl)) stack[top++] = node.left;
      if (std::isfinite(tr)) stack[top++] = node.right;
    }
  }
  if (best_i < 0) return std::nullopt;
  RayHit hit;
  hit.distance = best;
  hit.point = origin + best * d;
  hit.triangle = order_[best_i];
  hit.normal = mesh_.FaceNormal(hit.triangle);
  return hit;
}

std::optional<RayHit> Bvh::IntersectSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const double len = (b - a).norm();
  if (len <= 0.0) return std::nullopt;
  return Raycast(a, b - a, len);
}

int Bvh::CountCrossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  const double len = direction.norm();
  MANITOUR_DEMAND_MSG(len > 0.0 && std::isfinite(len), "CountCrossings needs a nonzero direction");
  const Eigen::Vector3d d = direction / len;
  int count = 0;
  ForEachRayCandidate(origin, d.cwiseInverse(), std::numeric_limits<double>::infinity(), [&](int i) {
    if (RayTriangle(origin, d, a_[i], b_[i], c_[i]) >= 0.0) ++count;
  });
  return count;
}

bool Bvh::Contains(const Eigen::Vector3d& p) const {
  // A skew direction makes hitting an edge or a vertex exactly very unlikely.
  return CountCrossings(p, Eigen::Vector3d(0.5773502691896258, 0.6123724356957945, 0.5400617248673217)) % 2 == 1;
}

}  // namespace manitour::surface
