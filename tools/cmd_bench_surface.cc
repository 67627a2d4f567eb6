// `manitour bench surface`: closest-point and ray-cast throughput of planner/surface's BVH on a
// free-form closed mesh of ~100k triangles (a bumpy sphere), checked against brute force.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "planner/surface/bvh.h"
#include "planner/surface/primitives.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

// Rates use this thread's CPU time, so that a machine shared with other jobs does not distort
// them (wall time is reported too).
struct Stamp {
  std::chrono::steady_clock::time_point wall;
  double cpu_s;
};

Stamp Now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return {std::chrono::steady_clock::now(), ts.tv_sec + 1e-9 * ts.tv_nsec};
}

double CpuSeconds(const Stamp& a, const Stamp& b) { return b.cpu_s - a.cpu_s; }
double WallSeconds(const Stamp& a, const Stamp& b) {
  return std::chrono::duration<double>(b.wall - a.wall).count();
}

// A bumpy sphere of radius ~0.5 m with about `triangles` triangles.
surface::TriangleMesh BumpySphere(int triangles) {
  const int stacks = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 2.0 / 1.25))));
  const int slices = std::max(3, static_cast<int>(std::lround(triangles / 2.0 / (stacks - 1))));
  surface::TriangleMesh mesh = surface::MakeUvSphere(0.5, slices, stacks);
  for (auto& v : mesh.vertices) {
    const double theta = std::acos(std::clamp(v.z() / v.norm(), -1.0, 1.0));
    const double phi = std::atan2(v.y(), v.x());
    v *= 1.0 + 0.1 * std::sin(5.0 * theta) * std::cos(7.0 * phi);
  }
  return mesh;
}

int RunBenchSurface(int argc, char** argv) {
  CLI::App app{"Benchmarks BVH closest-point queries and ray casts on a ~100k-triangle mesh.",
               argv[0]};
  int triangles = 100000;
  int queries = 100000;
  int checked = 300;
  uint64_t seed = 1;
  bool json = false;
  app.add_option("--triangles", triangles, "approximate triangle count of the mesh")
      ->check(CLI::Range(100, 10000000));
  app.add_option("--queries", queries, "queries per measurement")->check(CLI::Range(1, 100000000));
  app.add_option("--check", checked, "queries compared against brute force")
      ->check(CLI::Range(0, 100000));
  app.add_option("--seed", seed, "seed of the query points");
  app.add_flag("--json", json, "print one JSON object on stdout");
  ParseArgs(app, argc, argv);

  const surface::TriangleMesh mesh = BumpySphere(triangles);
  const Stamp t0 = Now();
  const surface::Bvh bvh(mesh);
  const double build_s = CpuSeconds(t0, Now());

  std::mt19937_64 rng(seed);
  const Eigen::AlignedBox3d box = mesh.Bounds();
  const Eigen::Vector3d lo = box.min() - 0.2 * box.sizes(), hi = box.max() + 0.2 * box.sizes();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Vector3d> points(queries), near(queries), dirs(queries);
  for (int i = 0; i < queries; ++i) {
    points[i] = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    dirs[i] = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    // Near the surface (±5 cm), the fictitious-task case.
    const Eigen::Vector3d& v =
        mesh.vertices[static_cast<size_t>(u(rng) * (mesh.vertices.size() - 1))];
    near[i] = v + 0.05 * Eigen::Vector3d(n(rng), n(rng), n(rng));
  }

  double sink = 0.0;
  Stamp t1 = Now();
  for (const auto& p : points) sink += bvh.Closest(p).distance;
  Stamp t2 = Now();
  const double closest_s = CpuSeconds(t1, t2), closest_wall_s = WallSeconds(t1, t2);
  t1 = Now();
  for (const auto& p : near) sink += bvh.Closest(p).distance;
  t2 = Now();
  const double near_s = CpuSeconds(t1, t2);
  t1 = Now();
  int hits = 0;
  for (int i = 0; i < queries; ++i) hits += bvh.Raycast(points[i], dirs[i]).has_value();
  const double ray_s = CpuSeconds(t1, Now());

  // Exactness: the BVH's answer against every triangle.
  double max_error = 0.0;
  for (int i = 0; i < std::min(checked, queries); ++i) {
    const Eigen::Vector3d& p = i % 2 ? points[i] : near[i];
    double best = std::numeric_limits<double>::infinity();
    for (const auto& f : mesh.triangles) {
      best = std::min(best, (surface::ClosestPointOnTriangle(
                                 p, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]) -
                             p)
                                .norm());
    }
    max_error = std::max(max_error, std::abs(best - bvh.Closest(p).distance));
  }

  const double closest_rate = queries / closest_s, near_rate = queries / near_s,
               ray_rate = queries / ray_s;
  if (json) {
    nlohmann::json j = {{"triangles", mesh.size()},
                        {"vertices", mesh.vertices.size()},
                        {"bvh_nodes", bvh.node_count()},
                        {"build_s", build_s},
                        {"queries", queries},
                        {"closest_per_s", closest_rate},
                        {"closest_per_wall_s", queries / closest_wall_s},
                        {"closest_near_surface_per_s", near_rate},
                        {"ray_per_s", ray_rate},
                        {"ray_hit_fraction", static_cast<double>(hits) / queries},
                        {"brute_force_checked", std::min(checked, queries)},
                        {"max_error_m", max_error},
                        {"goal_per_s", 1e5},
                        {"ratio_to_goal", std::min(closest_rate, near_rate) / 1e5},
                        {"checksum", sink}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "mesh: " << mesh.size() << " triangles, BVH " << bvh.node_count()
              << " nodes built in " << build_s * 1e3 << " ms (CPU)\n"
              << "closest point (box around the part): " << closest_rate << " queries/CPU-s ("
              << queries / closest_wall_s << " per wall-clock s)\n"
              << "closest point (within 5 cm of the surface): " << near_rate << " queries/s\n"
              << "ray cast: " << ray_rate << " rays/s (" << hits << " hits)\n"
              << "brute-force check of " << std::min(checked, queries) << " queries: max error "
              << max_error << " m\n"
              << "goal 1e5 queries/s: ratio " << std::min(closest_rate, near_rate) / 1e5 << "\n";
  }
  return 0;
}

MANITOUR_COMMAND("bench surface",
                 "BVH closest-point and ray-cast throughput on a 100k-triangle mesh",
                 RunBenchSurface);

}  // namespace
}  // namespace manitour::tools
