#pragma once
// Test support: a collision world for configurations [x, y, yaw, j1, j2] without a robot model.
#include <Eigen/Core>
#include <cmath>

#include "planner/common/collision_checker.h"

namespace manitour::testing {

// A test world defined by its check with a margin alone: IsFree is that check at margin 0.
class MarginWorld : public CollisionChecker {
 public:
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionPair* pair) const override {
    return IsFreeWithMargin(q, 0.0, pair);
  }
};

// The point (j1, j2) must stay out of the square |j1| < 0.5, |j2| < 0.5 (enlarged by the margin),
// so an arm move whose straight line crosses it needs a detour. The base coordinates are free
// everywhere except in the band 2 < x < 3, |y| < 1, which blocks straight base drives along y = 0.
class PlanarWorld : public MarginWorld {
 public:
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    const double h = 0.5 + margin;
    bool free = !(std::abs(q[3]) < h && std::abs(q[4]) < h);
    bool base_free = !(q[0] > 2 - margin && q[0] < 3 + margin && std::abs(q[1]) < 1 + margin);
    if ((!free || !base_free) && pair) *pair = {free ? "base" : "point", free ? "band" : "wall"};
    return free && base_free;
  }
};

}  // namespace manitour::testing
