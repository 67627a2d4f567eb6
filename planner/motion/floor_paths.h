#pragma once
/// @file
/// Shortest base paths on the floor around the part and the obstacles (issue 11, part 4): a grid
/// over the workspace whose cells are free when the robot, arm folded, stands there clear of
/// everything (checked in the CollisionChecker, so the "inflated footprints" are the robot's own
/// geometry against the scene's), A* over the 8-connected grid, then the path pulled tight
/// (string pulling with the checker's line-of-sight) and driven as rotate–drive–rotate segments.
/// The C-space metric's base term assumes the straight drive; where that crosses the part, the
/// floor path's time is what the base move takes, and the tour motion drives that same path.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/common/motion_time.h"

namespace manitour::motion {

struct FloorPathOptions {
  double cell_m = 0.1;          ///< grid cell (m), > 0
  double margin_m = 0.02;       ///< clearance of the folded robot on the floor path (m), ≥ 0
  double check_step_m = 0.05;   ///< step of line-of-sight checks along a segment (m), > 0
  double check_step_rad = 0.1;  ///< step of the checks of a turn on the spot (rad), > 0
  int max_cells = 400000;       ///< the grid is coarsened to at most this many cells, ≥ 1
};

/// One floor path: waypoints [x, y, yaw] from a to b (rotate–drive–rotate moves between them) and
/// its rest-to-rest duration.
struct FloorPath {
  bool found = false;
  bool straight = false;  ///< the straight rotate–drive–rotate move is free
  std::vector<Eigen::Vector3d> waypoints;
  double time_s = 0.0;
};

class FloorPaths {
 public:
  /// `fold`: a full configuration whose joint part is the tuck pose (the base part is replaced).
  /// The grid covers [lo, hi] (x, y in m). Cells are checked lazily, on first use.
  FloorPaths(const CollisionChecker& checker, Eigen::VectorXd fold, const Eigen::Vector2d& lo,
             const Eigen::Vector2d& hi, const DiffDriveLimits& limits,
             FloorPathOptions options = {});

  /// The fastest path found from base pose a to base pose b ([x, y, yaw]): the straight
  /// rotate–drive–rotate move when it is free, else the pulled-tight grid path; found = false
  /// when the grid has none (then waypoints is the straight move and time_s its duration).
  FloorPath Path(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  /// True if the folded robot is free at every checked pose of the rotate–drive–rotate move a→b.
  bool MoveIsFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  /// Duration of the rotate–drive–rotate moves through `waypoints` (s).
  double Duration(const std::vector<Eigen::Vector3d>& waypoints) const;

  int cells_checked() const { return cells_checked_.load(); }

 private:
  bool PoseFree(double x, double y, double yaw) const;
  bool SegmentFree(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const;
  bool TurnFree(const Eigen::Vector2d& p, double yaw1, double yaw2) const;
  bool CellFree(int cell) const;
  int CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d Center(int cell) const;

  const CollisionChecker* checker_;
  Eigen::VectorXd fold_;
  Eigen::Vector2d lo_;
  double cell_;
  int nx_, ny_;
  DiffDriveLimits limits_;
  FloorPathOptions options_;
  /// Per cell: −1 unknown, 0 blocked, 1 free. Atomic: paths are asked from several threads at once
  /// (motion feedback plans arcs in parallel); two threads may both check a cell, with one result.
  mutable std::unique_ptr<std::atomic<int8_t>[]> free_;
  size_t cells_ = 0;
  mutable std::atomic<int> cells_checked_{0};
};

}  // namespace manitour::motion
