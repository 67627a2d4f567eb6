#pragma once
/// @file
/// Swept-motion collision checks whose resolution is tied to how fast the robot's points move
/// (issue 11, part 3): a joint step of 0.02 rad moves a point 1 m from the axis by 20 mm, twice a
/// 10 mm planning margin, so a segment checked every 0.02 rad can pass through a thin part between
/// two checks. With the robot's lever arms, a segment is checked so that no point of the robot
/// moves more than a given sweep step (m) between two checked configurations: a segment whose
/// checked configurations all keep `margin` clearance keeps margin − sweep_step / 2 everywhere.

#include <Eigen/Core>
#include <vector>

#include "planner/common/collision_checker.h"
#include "planner/common/trajectory.h"
#include "planner/robot/robot_model.h"

namespace manitour::motion {

/// Per coordinate of q, an upper bound on how far (m) any point of the robot moves when that
/// coordinate changes by one unit (rad or m), whatever the other coordinates: 1 for prismatic
/// joints (and the base's x, y), and for a revolute joint the length of the chain after it (the
/// distances between the following joint origins and to the tool frame) plus `link_extent_m`, the
/// extent of the link geometry beyond that chain (fingers, the base's footprint), ≥ 0, default 0.3.
Eigen::VectorXd LeverArms(const robot::RobotModel& model, double link_extent_m = 0.3);

/// Upper bound (m) on the distance any point of the robot moves on the straight segment a→b:
/// Σ_i lever_i · |b_i − a_i|.
double SweepLength(const Eigen::Ref<const Eigen::VectorXd>& a,
                   const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& lever_arm_m);

/// How to check a straight segment: at most `check_step` (rad or m) per coordinate between two
/// checked configurations and, when lever arms are given, at most `sweep_step_m` of motion of any
/// point of the robot.
struct SweepResolution {
  double check_step = 0.02;     ///< > 0
  Eigen::VectorXd lever_arm_m;  ///< empty: the joint step alone
  double sweep_step_m = 0.005;  ///< > 0 when lever_arm_m is set
  /// Number of sub-segments of a→b (≥ 1).
  int Steps(const Eigen::Ref<const Eigen::VectorXd>& a,
            const Eigen::Ref<const Eigen::VectorXd>& b) const;
};

/// True if every checked configuration of the straight segment a→b (both ends included) is free
/// with `margin_m`. On failure `pair` (if not null) receives a colliding pair and `where` (if not
/// null) the fraction of the segment at the first failure. Without `where` the points are checked
/// ends first, then coarse to fine (a blocked segment fails sooner), with it in order along a→b
/// (passing over the configurations a clear one covers, as CheckTrajectory does).
bool SweptSegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& b, const SweepResolution& resolution,
                        double margin_m, CollisionPair* pair = nullptr, double* where = nullptr);

/// True if every straight segment of the path through `waypoints` passes SweptSegmentIsFree (the
/// same points), checked all together: the waypoints first, then every segment's midpoints coarse
/// to fine, level by level across the segments (a blocked path fails after a few checks, whichever
/// segment is blocked). On failure `pair` (if not null) receives a colliding pair. With
/// `ends_known_free` the first and last waypoints are taken as free (the caller checked them):
/// the same verdict when they are, two checks fewer.
bool SweptPathIsFree(const CollisionChecker& checker, const std::vector<Eigen::VectorXd>& waypoints,
                     const SweepResolution& resolution, double margin_m,
                     CollisionPair* pair = nullptr, bool ends_known_free = false);

/// The verdict on one time-parametrised leg.
struct TrajectoryCheck {
  bool clean = true;
  double t_s = 0.0;    ///< time of the first configuration that is not free (when !clean)
  CollisionPair pair;  ///< its colliding pair
  int checks = 0;      ///< configurations checked
};

/// Checks the time-parametrised reference `points` densely: every sample and, between consecutive
/// samples, the straight segment at `resolution` (the reference is piecewise straight between
/// samples up to the profile's curvature, which the sweep step bounds), with `margin_m`. In order
/// along the leg; with lever arms, a configuration clear of everything by the motion to the
/// configurations around it (CollisionChecker::IsClearWithin) passes over them: the same verdict,
/// fewer checks where the leg keeps its distance.
TrajectoryCheck CheckTrajectory(const CollisionChecker& checker,
                                const std::vector<TrajectoryPoint>& points,
                                const SweepResolution& resolution, double margin_m);

}  // namespace manitour::motion
