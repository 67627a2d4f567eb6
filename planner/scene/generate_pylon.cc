// The engine-pylon-like scene (thesis §5.5: 18 tasks on one face, all with the same orientation).
#include <cstdio>

#include "planner/scene/generate.h"

namespace manitour::scene {

namespace {

// Beam in the part frame (on the floor under the beam centre, axes as the world).
constexpr double kHalfLength = 0.75;  // beam from y = -0.75 to +0.75
constexpr double kFrontX = -0.10;     // front face (toward the robot), vertical
constexpr double kBackX = 0.10;
constexpr double kBottomZ = 0.80;
constexpr double kTopZ = 1.05;
constexpr double kTaperStartY = 0.30;  // from here to +0.75 the top and the back close in
constexpr double kTipTopZ = 0.91;
constexpr double kTipBackX = 0.0;

// Holes: 2 rows × 9 columns on the front face.
constexpr double kRowZ[2] = {0.88, 0.98};
constexpr int kColumns = 9;
constexpr double kColumnY0 = -0.30;
constexpr double kColumnStep = 0.075;

// The section at a station: front-bottom, back-bottom, back-top, front-top (the front edge stays
// on the plane x = kFrontX so the hole face is one plane).
std::vector<Eigen::Vector2d> Section(double back_x, double top_z) {
  return {{kFrontX, kBottomZ}, {back_x, kBottomZ}, {back_x, top_z}, {kFrontX, top_z}};
}

}  // namespace

GeneratedScene GeneratePylon() {
  GeneratedScene scene;
  scene.kind = "pylon";
  scene.description =
      "Engine-pylon-like beam, 1.5 m long, tapered at one end, on two legs; 18 holes (2 x 9) on "
      "the vertical face toward the robot, all with the same orientation.";
  scene.part_P =
      LoftAlongY({Section(kBackX, kTopZ), Section(kBackX, kTopZ), Section(kTipBackX, kTipTopZ)},
                 {-kHalfLength, kTaperStartY, kHalfLength});

  // X = +x (into the front face), Y = +y, Z = +z: the identity for every hole.
  int index = 0;
  for (double row : kRowZ) {
    for (int col = 0; col < kColumns; ++col) {
      tasks::Task task;
      char name[16];
      std::snprintf(name, sizeof(name), "h%02d", ++index);
      task.name = name;
      task.p = Eigen::Vector3d(kFrontX, kColumnY0 + kColumnStep * col, row);
      task.q = Eigen::Quaterniond::Identity();
      scene.tasks_P.push_back(task);
    }
  }

  scene.part_xyz = Eigen::Vector3d(1.2, 0, 0);
  scene.part_rpy = Eigen::Vector3d::Zero();

  // Two legs under the beam, touching its bottom face, set back from the front face.
  for (double y : {-0.45, 0.45}) {
    Obstacle leg;
    leg.shape = Obstacle::Shape::kBox;
    leg.name = y < 0 ? "stand_left" : "stand_right";
    leg.size_m = Eigen::Vector3d(0.10, 0.08, kBottomZ);
    leg.X_WO = Eigen::Isometry3d::Identity();
    leg.X_WO.translation() = scene.part_xyz + Eigen::Vector3d(0.0, y, kBottomZ / 2);
    scene.obstacles.push_back(leg);
  }

  // One cluster is expected on this face (thesis §5.5): start from one and never force a split.
  scene.n_config = 2;
  scene.isodata.k_init = 1;
  scene.isodata.sigma_max_m = 0.4;
  scene.isodata.l_min_m = 0.3;
  return scene;
}

}  // namespace manitour::scene
