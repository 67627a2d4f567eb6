#pragma once
/// @file
/// Motions for a whole tour (DESIGN.md step 9): between consecutive configurations either one arm
/// move at a fixed base stop, or a base change as three legs: fold the arm to the tuck pose, move
/// the base (rotate–drive–rotate, as a differential drive does; a planned detour when the straight
/// drive is blocked), unfold to the next configuration. Arm and base never move at the same time
/// (§2.5).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planner/common/motion_time.h"
#include "planner/common/trajectory.h"
#include "planner/motion/floor_paths.h"
#include "planner/motion/path_planner.h"
#include "planner/motion/time_parametrization.h"

namespace manitour::motion {

/// Limits of the robot's full configuration vector [base (num_base_dofs), joints…].
struct RobotLimits {
  int num_base_dofs = 3;  ///< 3 (x, y, yaw) for a mobile base, 0 for a fixed one
  Eigen::VectorXd lower;  ///< position limits (base entries: the workspace bounds, m and rad)
  Eigen::VectorXd upper;
  Eigen::VectorXd v_max;  ///< joint speed limits (rad/s or m/s); base entries ignored
  Eigen::VectorXd a_max;  ///< joint acceleration limits (rad/s² or m/s²); base entries ignored
};

/// Default arm acceleration limit (rad/s², m/s² for prismatic joints): no TIAGo source publishes
/// one (tiago_facts.md §4); 2 rad/s² is what the MuJoCo position servos track within a few mm.
inline constexpr double kDefaultArmAccel = 2.0;
inline constexpr double kDefaultPrismaticAccel = 0.2;

/// The paths the GTSP's costs assumed (planner/plan/part_aware_cost.h): for a vertex whose
/// straight fold move is blocked, the path from its configuration to its folded configuration;
/// for a blocked arm move between two vertices of one stop, the configurations it goes through.
class FoldPathSource {
 public:
  virtual ~FoldPathSource() = default;
  /// Null when the vertex has none (its straight fold move is free, or no path was found).
  virtual const std::vector<Eigen::VectorXd>* FoldPath(int vertex) const = 0;
  /// The configurations the arm move from vertex u to vertex v goes through as costed, in order
  /// (a via, or a route through the stop's other configurations and its fold pose): the move
  /// u → … → v was found free where u → v is blocked. Empty when there are none.
  virtual std::vector<Eigen::VectorXd> ArmVia(int /*u*/, int /*v*/) const { return {}; }
};

struct MotionOptions {
  PathPlannerOptions path;
  TimingOptions timing;
  /// The base's limits (planner/common/motion_time.h; default PMB2's).
  DiffDriveLimits base;
  /// Two configurations share a base stop when their base positions differ by less than this (m)
  /// and their yaws by less than base_tol_rad.
  double base_tol_m = 1e-4;
  double base_tol_rad = 1e-4;
  /// Every leg's time-parametrised reference is checked densely (at path.resolution() with the
  /// sweep step verify_margin_m / 2) with this clearance (m), ≥ 0, before the tour is returned:
  /// what the replay executes is the reference plus the servo's tracking error, which this
  /// clearance covers (the replay's tracking error stays below 2 mm at the tool on the bundled
  /// scenes). Default 0.005. A negative value skips the check.
  double verify_margin_m = 0.005;
  /// A leg that fails the check is planned again with the planning margin doubled, at most this
  /// many times (≥ 0), then reported in TourMotion::failures with status kNotClean. Default 2.
  int replan_attempts = 2;
  /// When set (not owned), a base move whose straight drive is blocked first tries the floor
  /// path around the blocking geometry (the one the GTSP's costs assumed), then OMPL.
  const FloorPaths* floor = nullptr;
  /// When set (not owned), a fold or unfold move whose straight move is blocked drives the fold
  /// path of its vertex (the one the GTSP's costs assumed, reversed to unfold, at the leg's own
  /// base) without planning its own, so that it takes what it was costed; OMPL plans it only when
  /// the vertex has none or the dense check fails. A blocked arm move drives the route the costs
  /// assumed (ArmVia) when it is faster than the path OMPL plans.
  const FoldPathSource* fold_paths = nullptr;
};

/// One configuration of the tour: the first is the start, the last normally the start again.
struct TourStop {
  Eigen::VectorXd q;
  int vertex = -1;   ///< GTSP vertex, -1 for the start configuration
  std::string task;  ///< the task performed at this configuration ("" for the start)
};

struct LegFailure {
  int leg = -1;  ///< index into TourMotion::legs
  LegKind kind = LegKind::kArm;
  Eigen::VectorXd from, to;
  PathStatus status = PathStatus::kNoPath;
  CollisionPair blocking;
};

struct TourMotion {
  std::vector<Leg> legs;
  /// Legs with no collision-free path (kept as straight moves), whose reference failed the dense
  /// check after every re-plan (kNotClean), or base legs only a holonomic base can drive
  /// (kNotDrivable: no diff-drive way along a planned segment, DiffDriveWaypoints).
  std::vector<LegFailure> failures;
  double predicted_s = 0.0;  ///< sum of the legs' durations
  int replanned_legs = 0;    ///< legs planned again with a larger margin after the check
};

/// True if a and b share a base stop (see MotionOptions).
bool SameBase(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int num_base_dofs,
              const MotionOptions& options);

/// Plans and time-parametrises every leg of the tour. `fold` is a full configuration whose joint
/// part is the tuck pose (its base part is ignored). Base yaws are unwrapped along the tour, so a
/// configuration's yaw may come out shifted by a multiple of 2π.
TourMotion PlanTourMotion(const CollisionChecker& checker, const RobotLimits& limits,
                          const Eigen::VectorXd& fold, const std::vector<TourStop>& stops,
                          const MotionOptions& options = {});

/// The time-parametrised rotate–drive–rotate reference of a base move from `a` to `b` (full
/// configurations with equal joint parts), and its waypoints.
std::vector<TrajectoryPoint> BaseReference(const std::vector<Eigen::VectorXd>& waypoints,
                                           const DiffDriveLimits& limits, double dt_s);

/// Rotate–drive–rotate waypoints between two full configurations (yaw of b unwrapped near a's):
/// turn, drive (forwards, or backwards when `limits.reverse` and faster), turn.
std::vector<Eigen::VectorXd> RotateDriveRotate(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                               const DiffDriveLimits& limits);

/// A diff-drive way along the base segment a → b (full configurations; a segment of a planned
/// detour, which may turn while it drives or drive sideways): rotate–drive–rotate moves, forward or
/// backward, every part passing the planning checks; where the direct one is blocked, through
/// points of the segment (down to 16 pieces), else through one intermediate pose drawn (seeded by
/// the planner's seed and the segment) in the box of the ends grown by 0.5 m, the fastest of 64
/// draws. Empty when none is found (the tour motion then drives the segment as planned and
/// reports the leg: PathStatus::kNotDrivable).
std::vector<Eigen::VectorXd> DiffDriveWaypoints(const CollisionChecker& checker,
                                                const RobotLimits& limits, const Eigen::VectorXd& a,
                                                const Eigen::VectorXd& b,
                                                const MotionOptions& options);

/// True if the rotate–drive–rotate move from `from` to `to` (full configurations) passes the
/// planning checks segment by segment (`blocking`, if not null, receives the first blocking pair):
/// then the tour motion drives it as it is.
bool StraightBaseMoveIsFree(const CollisionChecker& checker, const Eigen::VectorXd& from,
                            const Eigen::VectorXd& to, const MotionOptions& options,
                            CollisionPair* blocking = nullptr);

/// The duration (s) of the base leg the tour motion drives from `from` to `to` (full
/// configurations, arm folded) before its dense check: rotate–drive–rotate when free, else the
/// floor path (options.floor) or the planned detour, as PlanTourMotion finds them. `limits`
/// bound the planned detour.
double BaseLegDuration(const CollisionChecker& checker, const RobotLimits& limits,
                       const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                       const MotionOptions& options);

/// The dense check of one leg's reference (see MotionOptions::verify_margin_m).
TrajectoryCheck VerifyLeg(const CollisionChecker& checker, const Leg& leg,
                          const MotionOptions& options);

/// The time-parametrised reference of a leg from its waypoints (what PlanTourMotion computed; used
/// when a plan is read back from plan.json).
std::vector<TrajectoryPoint> LegReference(const Leg& leg, const RobotLimits& limits,
                                          const MotionOptions& options = {});

/// Predicted duration (s) of the rotate–drive–rotate move a→b under `limits`.
double BaseMoveTime(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                    const DiffDriveLimits& limits);

}  // namespace manitour::motion
