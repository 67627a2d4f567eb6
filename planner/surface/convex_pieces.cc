#include "planner/surface/convex_pieces.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

#include "planner/common/demand.h"

namespace manitour::surface {

namespace {

// At most this many vertices are tested against each triangle (a strided subset beyond), so that
// the test of a large convex piece of a heavy mesh stays bounded.
constexpr size_t kMaxTestedVertices = 4096;

std::vector<int> VerticesOf(const TriangleMesh& mesh, const std::vector<int>& triangles) {
  std::vector<int> v;
  v.reserve(triangles.size() * 3);
  for (int t : triangles) {
    for (int k = 0; k < 3; ++k) v.push_back(mesh.triangles[static_cast<size_t>(t)][k]);
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// A closed mesh is convex when it is connected and every edge is convex (the far vertex of each
// neighbouring triangle lies behind the other's plane, within the tolerance): a connected, closed,
// locally convex polyhedral surface bounds a convex body. O(triangles).
bool ClosedMeshIsConvex(const TriangleMesh& mesh, double tolerance_m) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (size_t t = 0; t < mesh.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      edges[std::minmax(a, b)].push_back(static_cast<int>(t));
    }
  }
  std::vector<int> parent(mesh.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  for (const auto& [edge, tris] : edges) {
    if (tris.size() != 2) return false;
    const int s = tris[0], u = tris[1];
    parent[static_cast<size_t>(find(s))] = find(u);
    for (const auto& [from, to] : {std::make_pair(s, u), std::make_pair(u, s)}) {
      const Eigen::Vector3i& tf = mesh.triangles[static_cast<size_t>(from)];
      const Eigen::Vector3i& tt = mesh.triangles[static_cast<size_t>(to)];
      int far = -1;
      for (int k = 0; k < 3; ++k) {
        if (tt[k] != edge.first && tt[k] != edge.second) far = tt[k];
      }
      const Eigen::Vector3d n = mesh.FaceNormal(static_cast<size_t>(from));
      const Eigen::Vector3d& p = mesh.vertices[static_cast<size_t>(tf[0])];
      if (far >= 0 && n.dot(mesh.vertices[static_cast<size_t>(far)] - p) > tolerance_m) {
        return false;
      }
    }
  }
  const int root = mesh.size() > 0 ? find(0) : 0;
  for (size_t t = 0; t < mesh.size(); ++t) {
    if (find(static_cast<int>(t)) != root) return false;
  }
  return true;
}

// The hull points of one piece: its vertices and each of them moved `thickness` into the solid
// along the mean normal of its triangles in the piece (both ways, halved, for an open mesh).
std::vector<Eigen::Vector3d> PiecePoints(const TriangleMesh& mesh, const std::vector<int>& tris,
                                         bool closed, double thickness) {
  std::map<int, Eigen::Vector3d> normal;
  for (int t : tris) {
    const Eigen::Vector3d n = mesh.FaceNormal(static_cast<size_t>(t)) *
                              std::max(mesh.Area(static_cast<size_t>(t)), 1e-12);
    for (int k = 0; k < 3; ++k) {
      auto [it, added] = normal.emplace(mesh.triangles[static_cast<size_t>(t)][k], n);
      if (!added) it->second += n;
    }
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(normal.size() * (closed ? 2 : 3));
  for (const auto& [v, n_sum] : normal) {
    const Eigen::Vector3d& p = mesh.vertices[static_cast<size_t>(v)];
    points.push_back(p);
    const double len = n_sum.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d n = n_sum / len;
    if (closed) {
      points.emplace_back(p - thickness * n);
    } else {
      points.emplace_back(p - 0.5 * thickness * n);
      points.emplace_back(p + 0.5 * thickness * n);
    }
  }
  return points;
}

struct Violation {
  double depth = 0.0;  // m
  int triangle = -1;   // the triangle whose plane is violated
  int vertex = -1;     // a vertex in front of it
};

// At most `count` of `items`, evenly strided.
std::vector<int> Strided(std::vector<int> items, size_t count) {
  if (items.size() <= count) return items;
  std::vector<int> strided;
  const double step = static_cast<double>(items.size()) / static_cast<double>(count);
  for (size_t i = 0; i < count; ++i) {
    strided.push_back(items[static_cast<size_t>(static_cast<double>(i) * step)]);
  }
  return strided;
}

// The deepest vertex in front of a triangle's plane (both sides for an open mesh), returned as
// soon as one is deeper than `stop_above_m`.
Violation WorstViolation(const TriangleMesh& mesh, const std::vector<int>& triangles,
                         bool two_sided, double stop_above_m,
                         size_t max_vertices = kMaxTestedVertices) {
  const std::vector<int> vertices = Strided(VerticesOf(mesh, triangles), max_vertices);
  Violation worst;
  for (int t : triangles) {
    const Eigen::Vector3d n = mesh.FaceNormal(static_cast<size_t>(t));
    if (n.isZero()) continue;
    const Eigen::Vector3d& p = mesh.vertices[static_cast<size_t>(mesh.triangles[t][0])];
    for (int v : vertices) {
      double d = n.dot(mesh.vertices[static_cast<size_t>(v)] - p);
      if (two_sided) d = std::abs(d);
      if (d > worst.depth) {
        worst = {d, t, v};
        if (d > stop_above_m) return worst;
      }
    }
  }
  return worst;
}

Eigen::Vector3d Centroid(const TriangleMesh& mesh, int t) {
  const Eigen::Vector3i& f = mesh.triangles[static_cast<size_t>(t)];
  return (mesh.vertices[static_cast<size_t>(f[0])] + mesh.vertices[static_cast<size_t>(f[1])] +
          mesh.vertices[static_cast<size_t>(f[2])]) /
         3.0;
}

// Splits `tris` at the median of its triangle centroids along `direction` (unit).
std::pair<std::vector<int>, std::vector<int>> Split(const TriangleMesh& mesh,
                                                    const std::vector<int>& tris,
                                                    const Eigen::Vector3d& direction) {
  std::vector<std::pair<double, int>> keyed;
  keyed.reserve(tris.size());
  for (int t : tris) keyed.emplace_back(Centroid(mesh, t).dot(direction), t);
  const auto mid = keyed.begin() + static_cast<std::ptrdiff_t>(keyed.size() / 2);
  std::nth_element(keyed.begin(), mid, keyed.end());
  std::pair<std::vector<int>, std::vector<int>> halves;
  for (auto it = keyed.begin(); it != keyed.end(); ++it) {
    (it < mid ? halves.first : halves.second).push_back(it->second);
  }
  return halves;
}

// The split of `tris` whose worse half is the least concave, over the cut directions that can
// separate the violation `w` (from its triangle to its vertex, and that direction along the
// triangle's plane) and the three axes. Each half's concavity is estimated on a subsample.
std::pair<std::vector<int>, std::vector<int>> BestSplit(const TriangleMesh& mesh,
                                                        const std::vector<int>& tris,
                                                        const Violation& w, bool two_sided) {
  std::vector<Eigen::Vector3d> directions;
  const Eigen::Vector3d d =
      mesh.vertices[static_cast<size_t>(w.vertex)] - Centroid(mesh, w.triangle);
  const Eigen::Vector3d n = mesh.FaceNormal(static_cast<size_t>(w.triangle));
  for (const Eigen::Vector3d& c : {d, Eigen::Vector3d(d - d.dot(n) * n)}) {
    if (c.norm() > 1e-12) directions.push_back(c.normalized());
  }
  for (int axis = 0; axis < 3; ++axis) directions.emplace_back(Eigen::Vector3d::Unit(axis));
  constexpr size_t kSampleTriangles = 256, kSampleVertices = 512;
  std::pair<std::vector<int>, std::vector<int>> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& direction : directions) {
    auto halves = Split(mesh, tris, direction);
    if (halves.first.empty() || halves.second.empty()) continue;
    double score = 0;
    for (const std::vector<int>* h : {&halves.first, &halves.second}) {
      score =
          std::max(score, WorstViolation(mesh, Strided(*h, kSampleTriangles), two_sided,
                                         std::numeric_limits<double>::infinity(), kSampleVertices)
                              .depth);
    }
    if (score < best_score) {
      best_score = score;
      best = std::move(halves);
    }
  }
  return best;
}

}  // namespace

double Concavity(const TriangleMesh& mesh, const std::vector<int>& triangles, bool two_sided,
                 double stop_above_m) {
  return WorstViolation(mesh, triangles, two_sided, stop_above_m).depth;
}

ConvexPieces DecomposeConvex(const TriangleMesh& mesh, const ConvexPiecesOptions& options) {
  MANITOUR_DEMAND(options.tolerance_m > 0 && options.max_pieces >= 1 && options.thickness_m > 0);
  ConvexPieces out;
  const bool closed = mesh.IsClosed();
  std::vector<int> all(mesh.size());
  std::iota(all.begin(), all.end(), 0);
  if (mesh.size() == 0) return out;
  // Locally convex edges (up to rounding) prove a closed mesh convex in O(triangles); otherwise
  // the pairwise test decides (many slightly concave edges can add up to a deep concavity).
  const double rounding = 1e-9 * std::max(1.0, mesh.Bounds().sizes().norm());
  if ((closed && ClosedMeshIsConvex(mesh, rounding)) ||
      Concavity(mesh, all, !closed, options.tolerance_m) <= options.tolerance_m) {
    out.convex = true;
    out.pieces.push_back(PiecePoints(mesh, all, closed, options.thickness_m));
    return out;
  }
  std::deque<std::vector<int>> open{std::move(all)};
  while (!open.empty()) {
    std::vector<int> tris = std::move(open.front());
    open.pop_front();
    const bool budget_left =
        out.pieces.size() + open.size() + 1 < static_cast<size_t>(options.max_pieces);
    const Violation w =
        WorstViolation(mesh, tris, !closed,
                       budget_left ? options.tolerance_m : std::numeric_limits<double>::infinity());
    const double c = w.depth;
    if (c > options.tolerance_m && tris.size() > 1 && budget_left) {
      auto [a, b] = BestSplit(mesh, tris, w, !closed);
      open.push_back(std::move(a));
      open.push_back(std::move(b));
      continue;
    }
    out.max_concavity_m = std::max(out.max_concavity_m, c);
    out.pieces.push_back(PiecePoints(mesh, tris, closed, options.thickness_m));
  }
  return out;
}

}  // namespace manitour::surface
