// The names of plan.h's enums as plan.json spells them (no dependency on the IK or the diagnosis,
// so that plan.json's reader builds alone, e.g. in the fuzz targets).
#include "planner/plan/plan.h"

#include "planner/common/error.h"

namespace manitour::plan {

const char* ToString(UnreachedCause cause) {
  switch (cause) {
    case UnreachedCause::kOutOfReach:
      return "out_of_reach";
    case UnreachedCause::kJointLimits:
      return "joint_limits";
    case UnreachedCause::kSelfCollision:
      return "self_collision";
    case UnreachedCause::kPartCollision:
      return "part_collision";
    case UnreachedCause::kObstacleCollision:
      return "obstacle_collision";
  }
  return "out_of_reach";
}

UnreachedCause UnreachedCauseFromString(const std::string& name, const std::string& field) {
  for (UnreachedCause c :
       {UnreachedCause::kOutOfReach, UnreachedCause::kJointLimits, UnreachedCause::kSelfCollision,
        UnreachedCause::kPartCollision, UnreachedCause::kObstacleCollision}) {
    if (name == ToString(c)) return c;
  }
  throw InputError(field +
                   ": expected out_of_reach, joint_limits, self_collision, part_collision or "
                   "obstacle_collision, found '" +
                   name + "'");
}

}  // namespace manitour::plan
