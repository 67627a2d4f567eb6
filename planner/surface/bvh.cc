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
  nodes_.reserve(n / kLeafSize + 2);
  nodes_.emplace_back();  // the root
  const Ref root = Build(0, n, 0);
  if (root.count > 0) {
    // A single leaf: the root holds it as child 0 and has no child 1.
    Node& r = nodes_[0];
    for (int k = 0; k < 3; ++k) {
      r.lo[0][k] = std::nextafter(static_cast<float>(root.box.min()[k]), -INFINITY);
      r.hi[0][k] = std::nextafter(static_cast<float>(root.box.max()[k]), INFINITY);
      r.lo[1][k] = r.hi[1][k] = 0.0f;
    }
    r.child[0] = root.child;
    r.count[0] = root.count;
    r.child[1] = -1;
    r.count[1] = -1;
  }
  tris_.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& f = mesh_.triangles[order_[i]];
    tris_[i] = {mesh_.vertices[f[0]], mesh_.vertices[f[1]], mesh_.vertices[f[2]], mesh_.FaceNormal(order_[i])};
  }
  centroids_.clear();
  centroids_.shrink_to_fit();
}

Bvh::Ref Bvh::Build(int first, int count, int depth) {
  Eigen::AlignedBox3d box, centre_box;
  for (int i = first; i < first + count; ++i) {
    const auto& f = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) box.extend(mesh_.vertices[f[k]]);
    centre_box.extend(centroids_[order_[i]]);
  }
  const Eigen::Vector3d extent = centre_box.sizes();
  if (count <= kLeafSize || extent.maxCoeff() <= 0.0 || depth > 60) return {box, first, count};
  // The root was reserved by the constructor; every other internal node is appended here.
  const int index = depth == 0 ? 0 : static_cast<int>(nodes_.size());
  if (depth > 0) nodes_.emplace_back();
  int axis = 0;
  extent.maxCoeff(&axis);
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int x, int y) {
                     const double cx = centroids_[x][axis], cy = centroids_[y][axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  const Ref children[2] = {Build(first, mid - first, depth + 1), Build(mid, first + count - mid, depth + 1)};
  Node& node = nodes_[index];
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 3; ++k) {
      // Rounded outwards: the float box contains the double one.
      node.lo[c][k] = std::nextafter(static_cast<float>(children[c].box.min()[k]), -INFINITY);
      node.hi[c][k] = std::nextafter(static_cast<float>(children[c].box.max()[k]), INFINITY);
    }
    node.child[c] = children[c].child;
    node.count[c] = children[c].count;
  }
  return {box, index, 0};
}

double Bvh::BoxDistance2(const Node& node, int k, const Eigen::Vector3d& p) const {
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double lo = node.lo[k][a], hi = node.hi[k][a];
    const double d = std::max(std::max(lo - p[a], p[a] - hi), 0.0);
    d2 += d * d;
  }
  return d2;
}

double Bvh::RayEntry(const Node& node, int k, const Eigen::Vector3d& o, const Eigen::Vector3d& inv,
                     double max_t) const {
  Eigen::AlignedBox3d box(Eigen::Vector3d(node.lo[k][0], node.lo[k][1], node.lo[k][2]),
                          Eigen::Vector3d(node.hi[k][0], node.hi[k][1], node.hi[k][2]));
  return RayBox(box, o, inv, max_t);
}

SurfacePoint Bvh::Closest(const Eigen::Vector3d& p) const {
  double best2 = std::numeric_limits<double>::infinity();
  int best_i = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  // Entries are children (a node or a leaf) with their box's squared distance, so that they are
  // pruned without recomputation once a closer triangle is known.
  struct Entry {
    int child;
    int count;
    double d2;
  };
  Entry stack[192];
  int top = 0;
  stack[top++] = {0, 0, 0.0};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 >= best2) continue;
    if (e.count > 0) {
      for (int i = e.child; i < e.child + e.count; ++i) {
        const Tri& t = tris_[i];
        // The distance to the triangle's plane is a lower bound of the distance to the triangle.
        const double plane = t.n.dot(p - t.a);
        if (plane * plane >= best2) continue;
        const Eigen::Vector3d q = ClosestPointOnTriangle(p, t.a, t.b, t.c);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best2) {
          best2 = d2;
          best_i = i;
          best_point = q;
        }
      }
      continue;
    }
    const Node& node = nodes_[e.child];
    double d[2];
    for (int k = 0; k < 2; ++k) {
      d[k] = node.count[k] < 0 ? std::numeric_limits<double>::infinity() : BoxDistance2(node, k, p);
    }
    // Push the farther child first so that the nearer one is searched first.
    const int near = d[1] < d[0] ? 1 : 0;
    const int far = 1 - near;
    MANITOUR_DEMAND(top + 2 <= 192);
    if (d[far] < best2) stack[top++] = {node.child[far], node.count[far], d[far]};
    if (d[near] < best2) stack[top++] = {node.child[near], node.count[near], d[near]};
  }
  MANITOUR_DEMAND(best_i >= 0);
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
  double best = max_distance;
  int best_i = -1;
  struct Entry {
    int child;
    int count;
    double t;
  };
  Entry stack[192];
  int top = 0;
  stack[top++] = {0, 0, 0.0};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > best) continue;
    if (e.count > 0) {
      for (int i = e.child; i < e.child + e.count; ++i) {
        const double t = RayTriangle(origin, d, tris_[i].a, tris_[i].b, tris_[i].c);
        if (t >= 0.0 && (t < best || (t == best && best_i < 0))) {
          best = t;
          best_i = i;
        }
      }
      continue;
    }
    const Node& node = nodes_[e.child];
    double t[2];
    for (int k = 0; k < 2; ++k) {
      t[k] = node.count[k] < 0 ? std::numeric_limits<double>::infinity() : RayEntry(node, k, origin, inv, best);
    }
    const int near = t[1] < t[0] ? 1 : 0;
    const int far = 1 - near;
    MANITOUR_DEMAND(top + 2 <= 192);
    if (std::isfinite(t[far])) stack[top++] = {node.child[far], node.count[far], t[far]};
    if (std::isfinite(t[near])) stack[top++] = {node.child[near], node.count[near], t[near]};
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
  const Eigen::Vector3d inv = d.cwiseInverse();
  const double inf = std::numeric_limits<double>::infinity();
  int crossings = 0;
  int stack[192];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    for (int k = 0; k < 2; ++k) {
      if (node.count[k] < 0 || !std::isfinite(RayEntry(node, k, origin, inv, inf))) continue;
      if (node.count[k] == 0) {
        MANITOUR_DEMAND(top < 192);
        stack[top++] = node.child[k];
        continue;
      }
      for (int i = node.child[k]; i < node.child[k] + node.count[k]; ++i) {
        if (RayTriangle(origin, d, tris_[i].a, tris_[i].b, tris_[i].c) >= 0.0) ++crossings;
      }
    }
  }
  return crossings;
}

bool Bvh::Contains(const Eigen::Vector3d& p) const {
  // A skew direction makes hitting an edge or a vertex exactly very unlikely.
  return CountCrossings(p, Eigen::Vector3d(0.5773502691896258, 0.6123724356957945, 0.5400617248673217)) % 2 == 1;
}

}  // namespace manitour::surface
