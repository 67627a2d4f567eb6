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

namespace {

// Checks configurations 0..count-1 of a motion in order, `at(k)` giving configuration k and
// `s[k]` an upper bound on how far (m) any robot point moves from configuration 0 to k (non-
// decreasing; empty: no bound, every configuration is checked). Where the bound is known, a
// configuration ahead that is clear of everything by the motion to the configurations around it
// (CollisionChecker::IsClearWithin) passes over all of them, its reach doubled after each success
// and halved after each failure. Returns the first configuration found not free, or -1.
template <typename At>
long FirstBlocked(const CollisionChecker& checker, long count, const At& at,
                  const std::vector<double>& s, double margin_m, CollisionPair* pair, int* checks) {
  long reach = 8;  // configurations ahead of the first unchecked one
  for (long i = 0; i < count;) {
    if (!s.empty() && reach >= 2 && i + 2 < count) {
      const long c = std::min(i + reach, count - 1);
      const double extra = s[static_cast<size_t>(c)] - s[static_cast<size_t>(i)];
      long past = c;  // the last configuration within `extra` of c beyond it
      while (past + 1 < count &&
             s[static_cast<size_t>(past + 1)] - s[static_cast<size_t>(c)] <= extra)
        ++past;
      if (checks) ++*checks;
      if (checker.IsClearWithin(at(c), margin_m, extra)) {
        i = past + 1;
        reach *= 2;
        continue;
      }
      reach /= 2;
    }
    if (checks) ++*checks;
    if (!checker.IsFreeWithMargin(at(i), margin_m, pair)) return i;
    ++i;
  }
  return -1;
}

}  // namespace

bool SweptSegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& b, const SweepResolution& resolution,
                        double margin_m, CollisionPair* pair, double* where) {
  // Without `where`: the ends, then the midpoints coarse to fine (a blocked segment between two
  // free ends, as most are, fails after a few checks instead of half of them on average).
  if (!where) return SweptPathIsFree(checker, {a, b}, resolution, margin_m, pair);
  // The first failure along the segment: in order.
  const int steps = resolution.Steps(a, b);
  std::vector<double> s;
  if (resolution.lever_arm_m.size() == a.size()) {
    const double step = SweepLength(a, b, resolution.lever_arm_m) / steps;
    for (int i = 0; i <= steps; ++i) s.push_back(step * i);
  }
  Eigen::VectorXd q(a.size());
  const long k = FirstBlocked(
      checker, steps + 1,
      [&](long i) -> const Eigen::VectorXd& {
        q = a + (b - a) * (static_cast<double>(i) / steps);
        return q;
      },
      s, margin_m, pair, nullptr);
  if (k < 0) return true;
  *where = static_cast<double>(k) / steps;
  return false;
}

bool SweptPathIsFree(const CollisionChecker& checker, const std::vector<Eigen::VectorXd>& waypoints,
                     const SweepResolution& resolution, double margin_m, CollisionPair* pair,
                     bool ends_known_free) {
  for (size_t k = 0; k < waypoints.size(); ++k) {
    if (ends_known_free && (k == 0 || k + 1 == waypoints.size())) continue;
    if (!checker.IsFreeWithMargin(waypoints[k], margin_m, pair)) return false;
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
  // Every checked configuration: (sample, fraction toward the next), and the motion bound up to it.
  std::vector<std::pair<size_t, double>> where{{0, 0.0}};
  std::vector<double> s{0.0};
  const bool bounded = resolution.lever_arm_m.size() == points.front().q.size();
  for (size_t k = 1; k < points.size(); ++k) {
    const int steps = resolution.Steps(points[k - 1].q, points[k].q);
    const double step =
        bounded ? SweepLength(points[k - 1].q, points[k].q, resolution.lever_arm_m) / steps : 0.0;
    for (int i = 1; i <= steps; ++i) {
      where.emplace_back(k - 1, static_cast<double>(i) / steps);
      s.push_back(s.back() + step);
    }
  }
  if (!bounded) s.clear();
  Eigen::VectorXd q(points.front().q.size());
  const long first = FirstBlocked(
      checker, static_cast<long>(where.size()),
      [&](long i) -> const Eigen::VectorXd& {
        const auto [k, f] = where[static_cast<size_t>(i)];
        q = f == 0.0 ? points[k].q : points[k].q + (points[k + 1].q - points[k].q) * f;
        return q;
      },
      s, margin_m, &out.pair, &out.checks);
  if (first >= 0) {
    const auto [k, f] = where[static_cast<size_t>(first)];
    out.clean = false;
    out.t_s = f == 0.0 ? points[k].t_s : points[k].t_s + f * (points[k + 1].t_s - points[k].t_s);
  }
  return out;
}

}  // namespace manitour::motion
