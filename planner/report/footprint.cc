#include "planner/report/footprint.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace manitour::report {

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(p.begin(), p.end(), less);
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (const auto& point : p) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], point) <= 0) --k;
    h[k++] = point;
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

std::vector<Eigen::Vector3d> WorldPoints(const Shape& s, const std::vector<Mesh>& meshes) {
  std::vector<Eigen::Vector3d> local;
  const Eigen::Vector3d& z = s.size;
  switch (s.type) {
    case Shape::Type::kMesh:
      if (s.mesh >= 0 && s.mesh < static_cast<int>(meshes.size())) {
        for (const auto& v : meshes[static_cast<size_t>(s.mesh)].vertices)
          local.emplace_back(v.cast<double>());
      }
      break;
    case Shape::Type::kBox:
      for (int i = 0; i < 8; ++i) {
        local.emplace_back(i & 1 ? z.x() : -z.x(), i & 2 ? z.y() : -z.y(), i & 4 ? z.z() : -z.z());
      }
      break;
    case Shape::Type::kSphere:
    case Shape::Type::kCylinder:
    case Shape::Type::kCapsule: {
      const double r = z.x();
      const double half = s.type == Shape::Type::kSphere ? 0.0 : z.y();
      const double cap = s.type == Shape::Type::kCylinder ? 0.0 : r;
      for (int i = 0; i < 24; ++i) {
        const double a = 2 * M_PI * i / 24;
        for (double h : {-half, half}) local.emplace_back(r * std::cos(a), r * std::sin(a), h);
      }
      if (cap > 0) local.emplace_back(0, 0, half + cap), local.emplace_back(0, 0, -half - cap);
      break;
    }
  }
  for (auto& p : local) p = s.pose * p;
  return local;
}

std::vector<Eigen::Vector2d> Footprint(const Shape& shape, const std::vector<Mesh>& meshes) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : WorldPoints(shape, meshes)) xy.emplace_back(p.head<2>());
  return ConvexHull(std::move(xy));
}

Mesh SimplifyMesh(const Mesh& mesh, size_t max_triangles) {
  if (mesh.triangles.size() <= max_triangles || mesh.vertices.empty()) return mesh;
  Eigen::Vector3f lo = mesh.vertices[0], hi = lo;
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const float extent = std::max((hi - lo).maxCoeff(), 1e-6f);
  Mesh out = mesh;
  for (int cells = 512; cells >= 4; cells = cells * 3 / 4) {
    const float cell = extent / static_cast<float>(cells);
    std::map<std::tuple<int, int, int>, int> index;
    std::vector<Eigen::Vector3f> sum;
    std::vector<int> count, remap(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3f c = (mesh.vertices[i] - lo) / cell;
      const auto key = std::make_tuple(static_cast<int>(c.x()), static_cast<int>(c.y()),
                                       static_cast<int>(c.z()));
      auto it = index.find(key);
      if (it == index.end()) {
        it = index.emplace(key, static_cast<int>(sum.size())).first;
        sum.emplace_back(Eigen::Vector3f::Zero());
        count.push_back(0);
      }
      sum[static_cast<size_t>(it->second)] += mesh.vertices[i];
      ++count[static_cast<size_t>(it->second)];
      remap[i] = it->second;
    }
    Mesh m;
    for (size_t i = 0; i < sum.size(); ++i)
      m.vertices.emplace_back(sum[i] / static_cast<float>(count[i]));
    std::set<std::array<int, 3>> seen;
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3i r(remap[static_cast<size_t>(t[0])], remap[static_cast<size_t>(t[1])],
                              remap[static_cast<size_t>(t[2])]);
      if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
      std::array<int, 3> key{r[0], r[1], r[2]};
      std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
      if (!seen.insert(key).second) continue;
      m.triangles.push_back(r);
    }
    out = std::move(m);
    if (out.triangles.size() <= max_triangles) break;
  }
  return out;
}

}  // namespace manitour::report
