#pragma once
// Shared pieces of the zoo generators (generate_zoo*.cc): the seeded draws, mesh builders whose
// output is closed by construction, hole grids and task frames. Not a public header.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "planner/common/random.h"
#include "planner/scene/generate.h"
#include "planner/scene/scene.h"
#include "planner/surface/mesh.h"
#include "planner/tasks/task.h"

namespace manitour::scene::zoo {

/// The seeded draws of one scene. Doubles from the top 53 bits of mt19937_64 (whose sequence the
/// standard fixes), so a seed gives the same scene with every standard library.
class Draw {
 public:
  Draw(const std::string& family, uint64_t seed) : rng_(DeriveSeed(seed, "zoo/" + family)) {}
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  }
  /// Uniform, rounded to the millimetre (lengths written to files stay short).
  double Mm(double lo, double hi) { return std::round(Uniform(lo, hi) * 1000.0) / 1000.0; }
  /// Uniform angle in whole degrees in [lo_deg, hi_deg], returned in radians.
  double Deg(int lo_deg, int hi_deg) { return Int(lo_deg, hi_deg) * M_PI / 180.0; }
  /// Uniform integer in [lo, hi].
  int Int(int lo, int hi) {
    return lo + static_cast<int>(rng_() % static_cast<uint64_t>(hi - lo + 1));
  }
  bool Coin(double p_true) { return Uniform(0.0, 1.0) < p_true; }

 private:
  std::mt19937_64 rng_;
};

/// A closed "thick grid": vertices at(i, j, k) for i in [0, nu], j in [0, nv], k in {0, 1} are the
/// corners of a topological box subdivided nu × nv on its k faces (a shell section: i around, j
/// along, k inner/outer). Closed and consistently oriented by construction; oriented outward.
surface::TriangleMesh ThickGrid(int nu, int nv,
                                const std::function<Eigen::Vector3d(int i, int j, int k)>& at);

/// Axis-aligned box [lo, hi] (m).
surface::TriangleMesh BoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// Closed cylinder of `radius` along the world z (vertical, z in [z0, z1]) or y (horizontal, y in
/// [z0, z1], axis through (0, y, centre_z)), `segments` facets; vertex k at angle 2πk/segments
/// (from +x toward +y for the vertical one, from +x toward +z for the horizontal one).
surface::TriangleMesh VerticalCylinder(double radius, double z0, double z1, int segments);
surface::TriangleMesh HorizontalCylinder(double radius, double centre_z, double y0, double y1,
                                         int segments);

/// The radius at angle `a` of the polygon with vertices at angles a0 + k·step, k = 0…n (radius r):
/// the point at that angle and radius lies exactly on the polygon's facet. `a` is taken modulo 2π
/// into [a0, a0 + 2π) when `closed`, otherwise clamped to the polygon's range.
double FacetRadius(double r, double a0, double step, int n, double a, bool closed);

/// Parameters (s, t) in [0, 1]² of a rows × cols hole grid; `staggered` shifts every other row by
/// half a column (that row has one hole fewer). Single rows or columns sit at 0.5.
std::vector<Eigen::Vector2d> HoleGrid(int rows, int cols, bool staggered);

/// A task at p (part frame) whose X axis is `into` (the approach, into the surface).
tasks::Task MakeTask(const std::string& prefix, int index, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& into);

/// A box obstacle of full sides `size` centred at `centre_P` in the part frame, yawed by `yaw`
/// about z in the part frame; its pose is filled in the part frame (ToWorld moves it).
Obstacle BoxObstacle(const std::string& name, const Eigen::Vector3d& size,
                     const Eigen::Vector3d& centre_P, double yaw = 0.0);

/// Turns the part-frame poses of scene->obstacles into world poses with scene->X_WP().
void ObstaclesToWorld(GeneratedScene* scene);

/// Linear interpolation lo + s (hi − lo).
inline double Lerp(double lo, double hi, double s) { return lo + s * (hi - lo); }

// The families (generate_zoo_curved.cc, generate_zoo_boxes.cc).
GeneratedScene Cylinder(Draw& draw);
GeneratedScene BarrelOut(Draw& draw);
GeneratedScene BarrelIn(Draw& draw);
GeneratedScene PanelConvex(Draw& draw);
GeneratedScene PanelConcave(Draw& draw);
GeneratedScene Stand(Draw& draw);
GeneratedScene BoxFaces(Draw& draw);
GeneratedScene BoxTop(Draw& draw);
GeneratedScene Obstacles(Draw& draw);
GeneratedScene Wall(Draw& draw);

}  // namespace manitour::scene::zoo
