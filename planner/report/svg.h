#pragma once
/// @file
/// Small self-contained SVG charts for reports: scatter plots (predicted against measured times,
/// metric validation) and the top view of a tour over the part.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace manitour::report {

struct ScatterSeries {
  std::string label;
  std::string color = "#1f77b4";
  std::vector<double> x, y;
};

struct ScatterOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 640;
  int height = 480;
  bool diagonal = true;  ///< draw y = x (perfect prediction)
  /// Optional fitted line y = slope·x + intercept (drawn when slope is finite and fit_line is set).
  bool fit_line = false;
  double slope = 1.0, intercept = 0.0;
  /// The id of the plot's clip path: unique within a page that holds several plots.
  std::string clip_id = "plot";
};

/// An SVG document with one or more point series, axes with ticks, and a legend.
std::string ScatterSvg(const std::vector<ScatterSeries>& series, const ScatterOptions& options);

/// What a tour top view shows: the part's outline points (projected to the floor), the tasks, the
/// base stops (position and heading) and the visiting order.
struct TopView {
  std::vector<Eigen::Vector2d> part_points;  ///< e.g. mesh vertices (x, y), drawn as a light cloud
  /// Footprints (closed polygons, x, y) of the part and of the obstacles, with a name each.
  std::vector<std::vector<Eigen::Vector2d>> part_outlines, obstacle_outlines;
  std::vector<std::string> obstacle_names;
  /// The base's path: the start pose, the stops in visiting order, the start again (x, y).
  std::vector<Eigen::Vector2d> base_path;
  std::vector<Eigen::Vector2d> tasks;  ///< task origins (x, y)
  std::vector<int> task_stop;          ///< base stop of each task (colour), -1 if unreached
  std::vector<Eigen::Vector3d> stops;  ///< base stops (x, y, yaw)
  std::vector<int> order;              ///< task indices in visiting order
  std::string title;
};

/// A top-view SVG (world x to the right, y up) with equal axis scales.
std::string TopViewSvg(const TopView& view, int width = 640, int height = 480);

/// The colour of a base stop (by its index in visiting order) in every drawing; red (-1) marks
/// unreached tasks, a colour no stop has.
const char* StopColor(int stop);

/// Escapes &, <, >, " for XML text and attributes.
std::string XmlEscape(const std::string& text);

}  // namespace manitour::report
