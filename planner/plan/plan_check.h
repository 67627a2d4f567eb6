#pragma once
/// @file
/// What a plan read from plan.json may ask of the replay: the motions' references are sampled every
/// motion.dt_s, so their total duration bounds the memory and time the replay needs. A plan beyond
/// these bounds (a tiny speed limit, a waypoint 10⁶ m away, dt 1e-9 s) is refused when it is read.

#include <cstddef>
#include <string>
#include <vector>

#include "planner/common/trajectory.h"
#include "planner/motion/tour_motion.h"

namespace manitour::plan {

/// Bounds on the motions of a plan read from a file.
struct MotionBudget {
  /// Total duration of all legs (s), (0, inf); 10⁵ s is 400× the 336-hole airfoil.
  double max_duration_s = 1e5;
  /// Total reference samples (duration / dt_s, summed over segments), ≥ 1; about 250 bytes each.
  double max_samples = 2e6;
};

/// The duration (s) LegReference gives `leg` (up to its speed-limit refinement), without sampling
/// it: rest-to-rest time of every segment. Infinite when a waypoint moves a coordinate that has no
/// speed limit.
double EstimateLegDuration(const Leg& leg, const motion::RobotLimits& limits,
                           const motion::MotionOptions& options);

/// @throws InputError naming `source` and the limit when the legs exceed `budget`.
void CheckMotionBudget(const std::vector<Leg>& legs, const motion::RobotLimits& limits,
                       const motion::MotionOptions& options, const std::string& source,
                       const MotionBudget& budget = {});

}  // namespace manitour::plan
