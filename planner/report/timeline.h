#pragma once
/// @file
/// The execution timeline of the report: one bar per leg along the measured time, coloured by its
/// kind (base move, fold / unfold, arm move; a task mark where a leg ends at a task), the predicted
/// duration drawn as an outline over each bar, and the legs whose measured and predicted times
/// differ most marked.

#include <string>
#include <vector>

#include "planner/report/report_inputs.h"

namespace manitour::report {

struct TimelineOptions {
  int width = 1000;
  int height = 150;
  int most_different = 3;          ///< how many legs to mark at most …
  double min_difference_s = 0.01;  ///< … among those differing by at least this (5 physics steps)
  bool measured = true;            ///< false: the legs were not replayed; bars show predicted times
};

/// Colour of a leg kind ("base", "fold", "unfold", "arm") and of "task" marks.
const char* LegColor(const std::string& kind);

/// Indices of the `n` legs with the largest |measured − predicted|, largest first, among those
/// differing by at least `min_difference_s`.
std::vector<int> MostDifferentLegs(const std::vector<LegFacts>& legs, int n,
                                   double min_difference_s = 0.0);

/// The SVG (each bar a `<rect class="leg" data-leg="i">` with a tooltip).
std::string TimelineSvg(const std::vector<LegFacts>& legs, const TimelineOptions& options = {});

}  // namespace manitour::report
