#pragma once
/// @file
/// Pulling a path tight by shortcuts, for any kind of point (floor cells, configurations).

#include <cstddef>
#include <vector>

#include "planner/common/demand.h"

namespace manitour::motion {

/// The path through `points` (not empty) with waypoints skipped: from each kept point, straight on
/// to the farthest later point that `free(a, b)` allows (the next point when none farther is). The
/// first and last points are kept.
template <typename Point, typename Free>
std::vector<Point> FarthestInSight(const std::vector<Point>& points, const Free& free) {
  MANITOUR_DEMAND(!points.empty());
  std::vector<Point> kept{points.front()};
  for (size_t i = 0; i + 1 < points.size();) {
    size_t j = points.size() - 1;
    while (j > i + 1 && !free(points[i], points[j])) --j;
    kept.push_back(points[j]);
    i = j;
  }
  return kept;
}

}  // namespace manitour::motion
