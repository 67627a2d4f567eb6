#pragma once
/// @file
/// A C-space metric calibration file (written by `manitour validate-metric`, named by a scene's
/// `metric.calibration`): `metric: {k_config, k_base, arm, profile}`.

#include <string>

#include "planner/plan/cspace_metric.h"

namespace manitour::plan {

/// Reads the calibration file at `path` into `options` (only the keys it sets).
/// @throws InputError naming the file and key when it is unreadable or malformed.
void ApplyCalibration(const std::string& path, CspaceMetricOptions* options);

/// The same on the file's text; `source` names it in error messages.
void ParseCalibration(const std::string& text, const std::string& source,
                      CspaceMetricOptions* options);

}  // namespace manitour::plan
