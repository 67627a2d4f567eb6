#include "planner/common/metric_kinds.h"

#include "planner/common/error.h"

namespace manitour {

const char* ToString(ArmMetric m) { return m == ArmMetric::kMax ? "max" : "l2"; }
const char* ToString(BaseMetric m) {
  return m == BaseMetric::kManhattan ? "manhattan" : "rotate-drive-rotate";
}
const char* ToString(TimeProfile p) {
  return p == TimeProfile::kVelocity ? "velocity" : "trapezoid";
}

TimeProfile TimeProfileFromString(const std::string& name, const std::string& field) {
  if (name == "velocity") return TimeProfile::kVelocity;
  if (name == "trapezoid") return TimeProfile::kTrapezoid;
  throw InputError(field + ": expected 'velocity' or 'trapezoid', found '" + name + "'");
}

ArmMetric ArmMetricFromString(const std::string& name, const std::string& field) {
  if (name == "max") return ArmMetric::kMax;
  if (name == "l2") return ArmMetric::kL2;
  throw InputError(field + ": expected 'max' or 'l2', found '" + name + "'");
}

BaseMetric BaseMetricFromString(const std::string& name, const std::string& field) {
  if (name == "manhattan") return BaseMetric::kManhattan;
  if (name == "rotate-drive-rotate") return BaseMetric::kRotateDriveRotate;
  throw InputError(field + ": expected 'manhattan' or 'rotate-drive-rotate', found '" + name + "'");
}

}  // namespace manitour
