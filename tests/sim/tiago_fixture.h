#pragma once
// Test support for tests/sim: the TIAGo scene of models/tiago and its home pose.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "planner/robot/robot_model.h"
#include "sim/scene.h"
#include "tests/support/mujoco_warnings.h"

namespace manitour::sim::testing {

inline std::string ModelPath(const std::string& file) {
  return std::string(MANITOUR_SOURCE_DIR) + "/models/tiago/" + file;
}

inline SceneSpec TiagoSpec() {
  SceneSpec spec;
  spec.urdf_path = ModelPath("tiago.urdf");
  spec.disabled_pairs_path = ModelPath("tiago.collision.yaml");
  return spec;
}

/// One TIAGo scene and planner model per test binary (building one takes two MuJoCo compiles).
inline const std::shared_ptr<const Scene>& TiagoScene() {
  static const std::shared_ptr<const Scene> scene = Scene::Build(TiagoSpec());
  return scene;
}

inline const robot::RobotModel& TiagoModel() {
  static const robot::RobotModel model = robot::RobotModel::FromUrdfFile(ModelPath("tiago.urdf"));
  return model;
}

/// Menagerie's home: base at the origin, torso 0.15, arm 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.
inline Eigen::VectorXd TiagoHome() {
  Eigen::VectorXd q(11);
  q << 0, 0, 0, 0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0;
  return q;
}

}  // namespace manitour::sim::testing
