#pragma once
// Test support for tests/sim: a tiny URDF robot written to a temporary folder.
#include <filesystem>
#include <string>

#include "planner/common/atomic_file.h"

namespace manitour::sim::testing {

/// A planar-base robot: base_footprint → (fixed) body, a 0.1 m sphere at z = 0.5, with a wheel
/// sphere touching the floor; body → (revolute z at z 0.5, ±2) upper → (revolute z at x 0.2, ±2)
/// fore → (fixed) tip, whose 0.1 m box sits at x = 0.05 when both joints are 0 (overlapping the
/// body's sphere; free with fore = 2), and a tool_tip frame 0.3 m along fore.
inline const char* kInlineUrdf = R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base_footprint"/>
  <link name="body">
    <inertial><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.5"/><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <link name="wheel">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.1 0 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></visual>
  </link>
  <link name="fore">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tip">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="-0.4 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="tool_tip"/>
  <joint name="body_joint" type="fixed"><parent link="base_footprint"/><child link="body"/></joint>
  <joint name="wheel_joint" type="fixed"><origin xyz="0 0 0.05"/><parent link="body"/><child link="wheel"/></joint>
  <joint name="upper_joint" type="revolute"><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
    <parent link="body"/><child link="upper"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="fore_joint" type="revolute"><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/>
    <parent link="upper"/><child link="fore"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="tip_joint" type="fixed"><origin xyz="0.25 0 0"/><parent link="fore"/><child link="tip"/></joint>
  <joint name="tool_joint" type="fixed"><origin xyz="0.05 0 0"/><parent link="tip"/><child link="tool_tip"/></joint>
</robot>
)";

/// Writes `urdf` (default kInlineUrdf) as `<tmp>/<name>/robot.urdf` and returns its path.
inline std::string WriteInlineUrdf(const std::string& name, const std::string& urdf = kInlineUrdf) {
  const auto dir = std::filesystem::temp_directory_path() / ("manitour_" + name);
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "robot.urdf", urdf);
  return (dir / "robot.urdf").string();
}

}  // namespace manitour::sim::testing
