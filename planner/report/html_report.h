#pragma once
/// @file
/// report.html (issue 7): one self-contained page (inline CSS and SVG, key frames embedded as PNG
/// data) with the scene summary, counts and time per stage, the tour drawn over the part (top view),
/// predicted against measured time per leg, collisions, the method comparison, key frames and the
/// video (a file beside the report).

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace manitour::report {

struct ReportInputs {
  std::string title = "manitour report";
  nlohmann::json plan;     ///< plan.json (required)
  nlohmann::json replay;   ///< replay.json, or null when the plan was not replayed
  nlohmann::json compare;  ///< {"compare": [...]} of `plan --compare`, or null
  std::vector<Eigen::Vector2d> part_points;  ///< part mesh vertices (x, y) for the top view
  /// Key frames: (caption, PNG file); embedded in the page.
  std::vector<std::pair<std::string, std::filesystem::path>> key_frames;
  std::string video;  ///< video file name relative to the report ("" if none)
  int max_embedded_frames = 24;
};

/// The HTML text.
std::string RenderReportHtml(const ReportInputs& inputs);

/// Writes RenderReportHtml to `path` atomically.
void WriteReport(const std::filesystem::path& path, const ReportInputs& inputs);

/// Base64 of `bytes` (RFC 4648, with padding).
std::string Base64(const std::string& bytes);

}  // namespace manitour::report
