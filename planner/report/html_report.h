#pragma once
/// @file
/// report.html (issues 7, 14): one self-contained page that works offline. First the numbers that
/// matter (tasks reached, base stops, execution time measured against predicted, collisions), then
/// the interactive 3D view (planner/report/viewer.h), the top view of the tour over the part's
/// footprint, the timeline of the execution, the unreached tasks with their reasons, the
/// comparison of methods, the key frames (the worked task marked) and the details. The video is a
/// file beside the report, linked.

#include <filesystem>
#include <string>

#include "planner/report/report_inputs.h"

namespace manitour::report {

/// The HTML text. @throws InputError when the inputs contradict each other (a tour naming a task
/// the plan does not have, a replay with another number of legs than the plan).
std::string RenderReportHtml(const ReportInputs& inputs);

/// Writes RenderReportHtml to `path` atomically.
void WriteReport(const std::filesystem::path& path, const ReportInputs& inputs);

/// Base64 of `bytes` (RFC 4648, with padding).
std::string Base64(const std::string& bytes);

}  // namespace manitour::report
