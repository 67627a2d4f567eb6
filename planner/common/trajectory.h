#pragma once
/// @file
/// The hand-over from the planner (planner/motion) to the replay (sim/replay): a plan is a sequence
/// of legs; each leg is a time-parametrised reference in the robot's full configuration space (e.g.
/// the TIAGo's [x, y, yaw, torso, arm_1 … arm_7]). Base and arm never move together (§2.5): a base
/// change is three legs, fold (arm), drive (base), unfold (arm).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace manitour {

enum class LegKind {
  kArm,     ///< torso + arm move at a fixed base stop
  kFold,    ///< arm to the fold (tuck) pose before a base move
  kBase,    ///< base move with the arm folded
  kUnfold,  ///< arm from the fold pose to the next configuration
};

const char* ToString(LegKind kind);
/// @throws InputError for an unknown name.
LegKind LegKindFromString(const std::string& name);

/// One sample of the reference: time from the leg's start (s), configuration, and velocity.
struct TrajectoryPoint {
  double t_s = 0.0;
  Eigen::VectorXd q;
  Eigen::VectorXd qd;  ///< may be empty (then the replay differentiates the positions)
};

struct Leg {
  LegKind kind = LegKind::kArm;
  int from_vertex = -1;  ///< GTSP vertex (configuration) the leg starts at, -1 for the start pose
  int to_vertex = -1;    ///< GTSP vertex the leg ends at, -1 for the start pose
  std::string to_task;   ///< name of the task performed at the end of the leg ("" if none)
  double predicted_s = 0.0;  ///< predicted duration (= points.back().t_s)
  /// The geometric path: full configurations, first = start, last = goal. The reference `points` is
  /// its time parametrisation (planner/motion), recomputed from it when a plan is read back.
  std::vector<Eigen::VectorXd> waypoints;
  std::vector<TrajectoryPoint> points;  ///< t_s strictly increasing, first t_s = 0
};

}  // namespace manitour
