#pragma once
// Scene-file text shared by the scene generators (generate.cc, generate_zoo.cc): numbers that read
// back to the same double, vectors as YAML lists, rotations as URDF rpy, the obstacles key.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "planner/scene/scene.h"

namespace manitour::scene::internal {

/// Shortest decimal that reads back to the same double.
inline std::string Num(double v) {
  if (v == 0) return "0";
  for (int precision = 6; precision <= 17; ++precision) {
    std::ostringstream out;
    out << std::setprecision(precision) << v;
    if (std::stod(out.str()) == v) return out.str();
  }
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

/// `[x, y, z]` with Num.
inline std::string List(const Eigen::Vector3d& v) {
  return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
}

/// rpy of a rotation in the URDF convention R = Rz(y)·Ry(p)·Rx(r).
inline Eigen::Vector3d RpyOf(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

/// The `obstacles:` key of a scene file: `[]`, or one flow map per box (world frame, full side
/// lengths; rpy only when turned).
inline std::string ObstaclesYaml(const std::vector<Obstacle>& obstacles) {
  if (obstacles.empty()) return "obstacles: []\n";
  std::ostringstream out;
  out << "obstacles:   # world frame, boxes by full side lengths (m)\n";
  for (const Obstacle& o : obstacles) {
    out << "  - {name: " << o.name << ", box: " << List(o.size_m)
        << ", pose: {xyz: " << List(o.X_WO.translation());
    const Eigen::Vector3d rpy = RpyOf(o.X_WO.linear());
    if (!rpy.isZero(0)) out << ", rpy: " << List(rpy);
    out << "}}\n";
  }
  return out.str();
}

}  // namespace manitour::scene::internal
