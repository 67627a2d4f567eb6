// The scale part (issue 16): a long horizontal tank with N holes on its front.
#include "planner/scene/generate_scale.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/scene/generate_zoo.h"
#include "planner/scene/generate_zoo_internal.h"
#include "planner/surface/stl_io.h"
#include "planner/tasks/task_io.h"

namespace manitour::scene {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kSegments = 180;      // facets around the tank (2° each)
constexpr double kEndMargin = 0.1;  // m of tank beyond the first and last column

std::string TaskName(int index, int total) {
  std::ostringstream name;
  name << "h" << std::setw(static_cast<int>(std::to_string(total).size())) << std::setfill('0')
       << index;
  return name.str();
}

}  // namespace

GeneratedScene GenerateScale(const ScaleOptions& o) {
  if (o.tasks < 1 || o.tasks > 100000)
    throw InputError("--tasks: expected an integer in [1, 100000], found " +
                     std::to_string(o.tasks));
  if (!(o.spacing_m >= 0.02 && o.spacing_m <= 0.5))
    throw InputError("scale spacing: expected a number in [0.02, 0.5] m");
  if (o.rows < 1 || !(o.radius_m > 0) || !(o.saddle_every_m > 0))
    throw InputError("scale part: rows, radius and saddle distance must be positive");
  GeneratedScene s;
  const int cols = (o.tasks + o.rows - 1) / o.rows;
  const double holes_length = (cols - 1) * o.spacing_m;
  const double half = holes_length / 2 + kEndMargin;
  const double R = o.radius_m, zc = o.axis_height_m;
  s.part_P = zoo::HorizontalCylinder(R, zc, -half, half, kSegments);
  // Elevation θ from the front (−x, θ = 0) toward the top: the angle in the x–z plane α = π − θ.
  const double theta_lo = -15 * kDeg, theta_hi = 45 * kDeg;
  int index = 0;
  for (int c = 0; c < cols && index < o.tasks; ++c) {
    const double y = -holes_length / 2 + c * o.spacing_m;
    for (int r = 0; r < o.rows && index < o.tasks; ++r) {
      const double t = o.rows == 1 ? 0.5 : static_cast<double>(r) / (o.rows - 1);
      const double alpha = M_PI - zoo::Lerp(theta_lo, theta_hi, t);
      const double re = zoo::FacetRadius(R, 0.0, 2 * M_PI / kSegments, kSegments, alpha, true);
      const Eigen::Vector3d radial(std::cos(alpha), 0.0, std::sin(alpha));
      tasks::Task task =
          zoo::MakeTask("h", ++index, Eigen::Vector3d(0, y, zc) + re * radial, -radial);
      task.name = TaskName(index, o.tasks);
      s.tasks_P.push_back(task);
    }
  }
  // Saddles under the axis, within the tank's footprint, from the floor to its lowest line.
  const int saddles = std::max(2, static_cast<int>(std::ceil(2 * half / o.saddle_every_m)) + 1);
  for (int k = 0; k < saddles; ++k) {
    const double y = -half + 0.15 + (2 * half - 0.3) * k / (saddles - 1);
    s.obstacles.push_back(zoo::BoxObstacle("saddle_" + std::to_string(k + 1),
                                           Eigen::Vector3d(0.3, 0.1, zc - R),
                                           Eigen::Vector3d(0, y, (zc - R) / 2)));
  }
  s.part_xyz = Eigen::Vector3d(o.front_x_m + R, 0.0, 0.0);
  zoo::ObstaclesToWorld(&s);
  s.kind = "scale-n" + std::to_string(o.tasks);
  char text[256];
  std::snprintf(text, sizeof(text),
                "Horizontal tank, radius %.3f m, %.3f m long, axis at %.3f m, on %d saddles; %d "
                "holes on its front, %d rows x %d columns %.3f m apart.",
                R, 2 * half, zc, saddles, o.tasks, o.rows, cols, o.spacing_m);
  s.description = text;
  return s;
}

std::string FormatScaleSceneYaml(const GeneratedScene& scene, const std::string& urdf,
                                 uint64_t seed) {
  // The zoo's keys, under this generator's header line and with the given seed.
  std::string text = FormatZooSceneYaml(scene, urdf);
  text = "# manitour scale scene '" + scene.kind +
         "' (`manitour scene generate scale --tasks N`)." + text.substr(text.find('\n'));
  const std::string::size_type at = text.rfind("seed: 1\n");
  if (at != std::string::npos) text.replace(at, 8, "seed: " + std::to_string(seed) + "\n");
  return text;
}

void WriteScaleScene(const GeneratedScene& scene, const std::filesystem::path& out_dir,
                     const std::filesystem::path& urdf, uint64_t seed) {
  WriteSceneFolder(scene, out_dir, urdf, "binary STL, manitour " + scene.kind,
                   [&](const std::string& u) { return FormatScaleSceneYaml(scene, u, seed); });
}

}  // namespace manitour::scene
