// FarthestInSight: a path pulled tight by shortcuts.
#include "planner/motion/shortcut.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>
#include <vector>

namespace manitour::motion {
namespace {

// Points 0..9 on a line; a wall between 4 and 5 is seen past only from 3 to 6.
bool Sees(int a, int b) {
  if (a > b) std::swap(a, b);
  return b <= 4 || a >= 5 || (a == 3 && b == 6);
}

TEST(ShortcutTest, KeepsTheEndsAndJumpsToTheFarthestPointInSight) {
  const std::vector<int> points{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(FarthestInSight(points, Sees), (std::vector<int>{0, 4, 5, 9}));
  // Nothing in sight beyond the next point: every point kept.
  const auto blind = [](int a, int b) { return std::abs(a - b) <= 1; };
  EXPECT_EQ(FarthestInSight(points, blind), points);
  EXPECT_EQ(FarthestInSight(std::vector<int>{7}, Sees), (std::vector<int>{7}));
}

}  // namespace
}  // namespace manitour::motion
