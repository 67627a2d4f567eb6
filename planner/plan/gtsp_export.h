#pragma once
/// @file
/// The plan's GTSP instance as a GTSP-LIB file (`manitour plan --export-gtsp`), for other solvers.

#include <string>

#include "planner/gtsp/instance.h"

namespace manitour::plan {

/// Writes `instance` in GTSP-LIB format with its costs in milliseconds, rounded (GTSP-LIB weights
/// are integers), as an explicit full matrix. @throws InputError when the file cannot be written.
void WriteGtspMilliseconds(const gtsp::Instance& instance, const std::string& path);

}  // namespace manitour::plan
