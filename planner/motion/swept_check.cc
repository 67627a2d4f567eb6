#include "planner/motion/swept_check.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>

#include "planner/common/demand.h"

namespace manitour::motion {

Eigen::VectorXd LeverArms(const robot::RobotModel& model, double link_extent_m) {
  MANITOUR_DEMAND(link_extent_m >= 0);
  const auto& joints = model.joints();
  const int n = model.num_q();
  Eigen::VectorXd lever(n);
  // Chain length after joint i: Σ_{j > i} |p_prev_j| + |p_last_tool|, accumulated from the end.
  double after = model.p_last_tool().norm();
  for (int i = n - 1; i >= 0; --i) {
    const robot::Joint& j = joints[static_cast<size_t>(i)];
    lever[i] = j.type == robot::JointType::kPrismatic ? 1.0 : after + link_extent_m;
    after += j.p_prev.norm();
  }
  return lever;
}

double SweepLength(const Eigen::Ref<const Eigen::VectorXd>& a,
                   const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& lever_arm_m) {
  MANITOUR_DEMAND(a.size() == b.size() && lever_arm_m.size() == a.size());
  return (b - a).cwiseAbs().dot(lever_arm_m);
}

int SweepResolution::Steps(const Eigen::Ref<const Eigen::VectorXd>& a,
                           const Eigen::Ref<const Eigen::VectorXd>& b) const {
  MANITOUR_DEMAND(check_step > 0 && a.size() == b.size());
  double steps = std::ceil((b - a).cwiseAbs().maxCoeff() / check_step);
  if (lever_arm_m.size() > 0) {
    MANITOUR_DEMAND(sweep_step_m > 0);
    steps = std::max(steps, std::ceil(SweepLength(a, b, lever_arm_m) / sweep_step_m));
  }
  return std::max(1, static_cast<int>(std::min(steps, 1e7)));
}

bool SweptSegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& b, const SweepResolution& resolution,
                        double margin_m, CollisionPair* pair, double* where) {
  // Without `where`: the ends, then the midpoints coarse to fine (a blocked segment between two
  // free ends, as most are, fails after a few checks instead of half of them on average).
  if (!where) return SweptPathIsFree(checker, {a, b}, resolution, margin_m, pair);
  // The first failure along the segment: in order.
  const int steps = resolution.Steps(a, b);
  Eigen::VectorXd q(a.size());
  for (int i = 0; i <= steps; ++i) {
    q = a + (b - a) * (static_cast<double>(i) / steps);
    if (!checker.IsFreeWithMargin(q, margin_m, pair)) {
      *where = static_cast<double>(i) / steps;
      return false;
    }
  }
  return true;
}

bool SweptPathIsFree(const CollisionChecker& checker, const std::vector<Eigen::VectorXd>& waypoints,
                     const SweepResolution& resolution, double margin_m, CollisionPair* pair) {
  for (const Eigen::VectorXd& w : waypoints) {
    if (!checker.IsFreeWithMargin(w, margin_m, pair)) return false;
  }
  struct Span {
    size_t segment;
    int lo, hi;
  };
  std::deque<Span> open;
  std::vector<int> steps;
  for (size_t k = 1; k < waypoints.size(); ++k) {
    steps.push_back(resolution.Steps(waypoints[k - 1], waypoints[k]));
    open.push_back({k - 1, 0, steps.back()});
  }
  Eigen::VectorXd q;
  while (!open.empty()) {
    const Span s = open.front();
    open.pop_front();
    if (s.hi - s.lo < 2) continue;
    const int mid = s.lo + (s.hi - s.lo) / 2;
    const Eigen::VectorXd& a = waypoints[s.segment];
    const Eigen::VectorXd& b = waypoints[s.segment + 1];
    q = a + (b - a) * (static_cast<double>(mid) / steps[s.segment]);
    if (!checker.IsFreeWithMargin(q, margin_m, pair)) return false;
    open.push_back({s.segment, s.lo, mid});
    open.push_back({s.segment, mid, s.hi});
  }
  return true;
}

TrajectoryCheck CheckTrajectory(const CollisionChecker& checker,
                                const std::vector<TrajectoryPoint>& points,
                                const SweepResolution& resolution, double margin_m) {
  TrajectoryCheck out;
  if (points.empty()) return out;
  Eigen::VectorXd q(points.front().q.size());
  auto check = [&](const Eigen::VectorXd& c, double t) {
    ++out.checks;
    if (checker.IsFreeWithMargin(c, margin_m, &out.pair)) return true;
    out.clean = false;
    out.t_s = t;
    return false;
  };
  if (!check(points.front().q, points.front().t_s)) return out;
  for (size_t k = 1; k < points.size(); ++k) {
    const TrajectoryPoint& p0 = points[k - 1];
    const TrajectoryPoint& p1 = points[k];
    const int steps = resolution.Steps(p0.q, p1.q);
    for (int i = 1; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      q = p0.q + (p1.q - p0.q) * s;
      if (!check(q, p0.t_s + s * (p1.t_s - p0.t_s))) return out;
    }
  }
  return out;
}

}  // namespace manitour::motion
