#include "sim/mesh_simplify.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <unordered_map>
#include <vector>

#include "planner/common/demand.h"
#include "planner/surface/stl_io.h"

namespace manitour::sim {
namespace {

using Triangle = surface::StlTriangle;

std::string WriteTriangles(const std::vector<Triangle>& triangles) {
  std::string out =
      surface::StlBinaryHeader("manitour simplified STL", static_cast<uint32_t>(triangles.size()));
  out.reserve(84 + 50 * triangles.size());
  for (const Triangle& t : triangles) {
    // The normal in float, as the clustered vertices are.
    surface::AppendStlTriangle(&out, (t[1] - t[0]).cross(t[2] - t[0]).normalized(), t[0], t[1],
                               t[2]);
  }
  return out;
}

// One clustering pass with `cells` cells along the longest side of the box [lo, hi].
std::vector<Triangle> Cluster(const std::vector<Triangle>& in, const Eigen::Vector3f& lo,
                              const Eigen::Vector3f& hi, int cells) {
  const float size = std::max((hi - lo).maxCoeff(), 1e-9f) / static_cast<float>(cells);
  const auto key = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f c = ((p - lo) / size).array().floor();
    const auto ix = static_cast<int64_t>(c.x()), iy = static_cast<int64_t>(c.y()),
               iz = static_cast<int64_t>(c.z());
    return (ix * (cells + 2) + iy) * (cells + 2) + iz;
  };
  std::unordered_map<int64_t, int> cell_index;
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  std::vector<std::array<int, 3>> corners(in.size());
  for (size_t t = 0; t < in.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] = cell_index.emplace(key(in[t][k]), static_cast<int>(sum.size()));
      if (inserted) {
        sum.emplace_back(Eigen::Vector3d::Zero());
        count.push_back(0);
      }
      sum[it->second] += in[t][k].cast<double>();
      ++count[it->second];
      corners[t][k] = it->second;
    }
  }
  std::set<std::array<int, 3>> seen;
  std::vector<Triangle> out;
  for (const auto& c : corners) {
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    // The same triangle (either winding) once; rotate to the smallest index to keep the winding.
    const int first = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    const std::array<int, 3> rotated = {c[first], c[(first + 1) % 3], c[(first + 2) % 3]};
    std::array<int, 3> sorted = c;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) continue;
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = (sum[rotated[k]] / count[rotated[k]]).cast<float>();
    if (!((t[1] - t[0]).cross(t[2] - t[0]).norm() > 0)) continue;
    out.push_back(t);
  }
  return out;
}

}  // namespace

std::string SimplifyBinaryStl(const std::string& stl, uint32_t max_triangles, double* cell_m) {
  MANITOUR_DEMAND(max_triangles >= 4);
  if (cell_m) *cell_m = 0.0;
  if (surface::StlBinaryTriangleCount(stl) <= max_triangles) return stl;
  const std::vector<Triangle> in = surface::StlBinaryTriangles(stl);
  Eigen::Vector3f lo = in[0][0], hi = in[0][0];
  for (const Triangle& t : in) {
    for (const auto& p : t) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  // A closed surface in n cells per side keeps about 4 n² triangles: start above that, then
  // coarsen. A long or flat part fills fewer cells: refine while the copy stays within the count
  // (at most 8 steps), so that it keeps as much detail as the count allows.
  int cells = std::max(2, static_cast<int>(std::ceil(std::sqrt(max_triangles / 2.0))));
  std::vector<Triangle> out = Cluster(in, lo, hi, cells);
  for (int step = 0; step < 8 && out.size() < max_triangles; ++step) {
    const int finer = static_cast<int>(cells / 0.85) + 1;
    std::vector<Triangle> refined = Cluster(in, lo, hi, finer);
    if (refined.size() > max_triangles) break;
    cells = finer;
    out = std::move(refined);
  }
  while (out.size() > max_triangles && cells > 2) {
    cells = std::max(2, static_cast<int>(cells * 0.85));
    out = Cluster(in, lo, hi, cells);
  }
  if (out.size() < 4) return stl;  // nothing left worth drawing: keep the original
  if (cell_m) *cell_m = std::max((hi - lo).maxCoeff(), 1e-9f) / static_cast<float>(cells);
  return WriteTriangles(out);
}

}  // namespace manitour::sim
