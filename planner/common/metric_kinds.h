#pragma once
/// @file
/// The kinds of C-space metric terms (thesis §6.1; planner/plan/cspace_metric.h), shared by the
/// scene file, the planner and the calibration file, with their names in files and on the command
/// line.

#include <string>

namespace manitour {

/// Arm term: the largest velocity-scaled joint difference (`kMax`, eq. 10, joints move together) or
/// their Euclidean norm (`kL2`, eq. 11). Names "max", "l2".
enum class ArmMetric { kMax, kL2 };
/// Base term: eq. 9's Manhattan distance over the speed limits, or the time of a differential
/// drive's rotate–drive–rotate move. Names "manhattan", "rotate-drive-rotate".
enum class BaseMetric { kManhattan, kRotateDriveRotate };
/// Per-joint times: velocity only (eq. 10–11) or rest to rest with the acceleration limits the
/// motions are timed with. Names "velocity", "trapezoid".
enum class TimeProfile { kVelocity, kTrapezoid };

const char* ToString(ArmMetric m);
const char* ToString(BaseMetric m);
const char* ToString(TimeProfile p);
/// From-string versions throw InputError naming `field` and the value found.
ArmMetric ArmMetricFromString(const std::string& name, const std::string& field = "metric.arm");
BaseMetric BaseMetricFromString(const std::string& name, const std::string& field = "metric.base");
TimeProfile TimeProfileFromString(const std::string& name,
                                  const std::string& field = "metric.profile");

}  // namespace manitour
