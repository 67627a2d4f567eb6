#include "planner/plan/plan_check.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "planner/common/error.h"
#include "planner/common/motion_time.h"

namespace manitour::plan {

namespace {

double Time(double distance, double v_max, double a_max) {
  if (distance == 0) return 0;
  if (!(v_max > 0) || !(a_max > 0) || !std::isfinite(distance)) {
    return std::numeric_limits<double>::infinity();
  }
  return RestToRestTime(distance, v_max, a_max);
}

std::string Format(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

}  // namespace

double EstimateLegDuration(const Leg& leg, const motion::RobotLimits& limits,
                           const motion::MotionOptions& options) {
  double total = 0;
  const int nb = limits.num_base_dofs;
  for (size_t k = 1; k < leg.waypoints.size(); ++k) {
    const Eigen::VectorXd& a = leg.waypoints[k - 1];
    const Eigen::VectorXd& b = leg.waypoints[k];
    double segment = 0;
    if (leg.kind == LegKind::kBase) {
      const DiffDriveLimits& base = options.base;
      segment =
          std::max(Time(std::hypot(b[0] - a[0], b[1] - a[1]), base.v_lin_mps, base.a_lin_mps2),
                   Time(std::abs(b[2] - a[2]), base.w_radps, base.alpha_radps2));
    } else {
      for (Eigen::Index i = nb; i < a.size(); ++i) {
        segment = std::max(segment, Time(std::abs(b[i] - a[i]), limits.v_max[i], limits.a_max[i]));
      }
    }
    total += segment;
  }
  return total;
}

void CheckMotionBudget(const std::vector<Leg>& legs, const motion::RobotLimits& limits,
                       const motion::MotionOptions& options, const std::string& source,
                       const MotionBudget& budget) {
  double duration = 0, samples = 0;
  for (size_t i = 0; i < legs.size(); ++i) {
    const double leg_s = EstimateLegDuration(legs[i], limits, options);
    if (!std::isfinite(leg_s)) {
      throw InputError(source + ": field 'legs[" + std::to_string(i) +
                       "].waypoints': the move takes forever at limits.v_max and motion.base");
    }
    duration += leg_s;
    samples += leg_s / options.timing.dt_s + static_cast<double>(legs[i].waypoints.size());
  }
  if (duration > budget.max_duration_s) {
    throw InputError(source + ": the legs' motions last " + Format(duration) +
                     " s at limits.v_max and motion.base, more than the " +
                     Format(budget.max_duration_s) + " s a replay allows");
  }
  if (samples > budget.max_samples) {
    throw InputError(source + ": the legs' motions (" + Format(duration) +
                     " s) at motion.dt_s = " + Format(options.timing.dt_s) + " s need " +
                     Format(samples) + " reference samples, more than the " +
                     Format(budget.max_samples) + " a replay allows (raise motion.dt_s)");
  }
}

}  // namespace manitour::plan
