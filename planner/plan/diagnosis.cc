#include "planner/plan/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/ik/solver.h"

namespace manitour::plan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}
std::string M(double meters) { return Fmt("%.2f m", meters); }

// "into the part", "into obstacle 'stand_left'", "into the floor".
std::string World(const std::string& body) {
  if (body == "part") return "the part";
  if (body == "floor") return "the floor";
  return "obstacle '" + body + "'";
}

// Rounds a suggested standoff up to the centimetre (the probe's resolution).
double UpToCm(double m) { return std::ceil(m * 100 - 1e-6) / 100; }

}  // namespace

void TaskEvidence::AddFailure(const ik::IkResult& r, double distance_m) {
  ++solves;
  nearest_m = std::min(nearest_m, distance_m);
  for (const auto& [pair, n] : r.rejected) {
    auto key = std::minmax(pair.body_a, pair.body_b);
    Pair& p = collisions[{key.first, key.second}];
    p.count += n;
    const auto last = std::minmax(r.collision.body_a, r.collision.body_b);
    if (last == key && r.q_rejected.size() > 0) p.q_last = r.q_rejected;
  }
  if (!r.rejected.empty()) return;
  if (r.status == ik::IkStatus::kAtLimits && r.pinned_joint >= 0) {
    ++pinned[r.pinned_joint];
  } else {
    ++not_converged;
  }
}

void TaskEvidence::AddSkipped(double distance_m) {
  ++skipped;
  nearest_m = std::min(nearest_m, distance_m);
}

UnreachedTask Diagnose(int task, const TaskEvidence& e, const robot::RobotModel& model,
                       double reach_m, double clearance_m) {
  UnreachedTask u;
  u.task = task;
  // Collisions: the most frequent pair (ties: alphabetical, the map's order).
  int rejected = 0;
  const std::pair<const std::pair<std::string, std::string>, TaskEvidence::Pair>* top = nullptr;
  for (const auto& kv : e.collisions) {
    rejected += kv.second.count;
    if (top == nullptr || kv.second.count > top->second.count) top = &kv;
  }
  if (top != nullptr) {
    const auto& [a, b] = top->first;
    const bool robot_a = model.LinkIndex(a) >= 0, robot_b = model.LinkIndex(b) >= 0;
    u.link = robot_b && !robot_a ? b : a;
    u.other = robot_b && !robot_a ? a : b;
    u.count = top->second.count;
    u.total = rejected;
    const std::string share = std::to_string(u.count) + " of " + std::to_string(u.total) +
                              " IK solutions that reached it";
    if (robot_a && robot_b) {
      u.cause = UnreachedCause::kSelfCollision;
      u.reason = share + " collide " + u.link + " with " + u.other;
    } else {
      u.cause =
          u.other == "part" ? UnreachedCause::kPartCollision : UnreachedCause::kObstacleCollision;
      u.reason = share + " put " + u.link + " into " + World(u.other) +
                 (clearance_m > 0 ? " (closer than the " + M(clearance_m) + " clearance)" : "");
    }
    return u;
  }
  // Joint limits: the joint pinned most often in near misses, if near misses are the majority.
  int pinned = 0;
  const std::pair<const int, int>* joint = nullptr;
  for (const auto& kv : e.pinned) {
    pinned += kv.second;
    if (joint == nullptr || kv.second > joint->second) joint = &kv;
  }
  if (joint != nullptr && pinned >= e.not_converged) {
    u.cause = UnreachedCause::kJointLimits;
    u.link = model.joint_names()[static_cast<size_t>(joint->first)];
    u.count = joint->second;
    u.total = e.solves;
    u.reason = "no IK solution: the best attempts stop with " + u.link + " at its limit (" +
               std::to_string(u.count) + " of " + std::to_string(u.total) + " solves)";
    return u;
  }
  u.cause = UnreachedCause::kOutOfReach;
  u.total = e.solves + e.skipped;
  u.count = e.not_converged + e.skipped;
  u.reach_m = reach_m;
  if (!std::isfinite(e.nearest_m)) {
    u.reason = "out of reach: no base candidate was tried for it";
    return u;
  }
  u.distance_m = e.nearest_m;
  if (e.nearest_m > reach_m) {
    u.reason = "out of reach: the nearest base tried puts the arm's first joint " + M(e.nearest_m) +
               " from the tool goal; the arm reaches " + M(reach_m);
  } else {
    u.reason = "no IK solution, although the nearest base tried is within reach (" +
               M(e.nearest_m) + " of the arm's " + M(reach_m) +
               "): the approach direction cannot be reached";
  }
  return u;
}

double ProbeStandoff(const robot::RobotModel& model, const CollisionChecker& checker,
                     const ik::IkOptions& ik_options, const ik::Target& target,
                     const Eigen::VectorXd& q_rejected, double step_m, double max_extra_m) {
  if (q_rejected.size() != model.num_q() || !(step_m > 0)) return kNaN;
  ik::IkOptions o = ik_options;
  o.collision_checker = nullptr;
  o.max_attempts = 1;
  o.time_budget_s = 0;
  ik::Solver solver(model, o);
  std::mt19937_64 rng(1);  // unused: one attempt starts from the given configuration
  Eigen::VectorXd q = q_rejected;
  const int steps = static_cast<int>(std::floor(max_extra_m / step_m + 1e-9));
  for (int k = 1; k <= steps; ++k) {
    ik::Target t = target;
    t.standoff_m = target.standoff_m + k * step_m;
    const ik::IkResult r = solver.SolveFixedBase(t, q, rng);
    if (!r.ok()) continue;
    q = r.q;
    if (checker.IsFree(q)) return t.standoff_m;
  }
  return kNaN;
}

std::vector<std::string> UnreachedSummary(const Plan& plan, double scene_standoff_m,
                                          int min_tasks) {
  // Groups of tasks sharing a cause (and its links), in order of first appearance.
  std::vector<std::string> keys;
  std::map<std::string, std::vector<const UnreachedTask*>> groups;
  for (const UnreachedTask& u : plan.unreached) {
    // Collisions with the world group by the body hit (the two fingers are one fix); self
    // collisions by the pair; limits by the joint.
    std::string key = ToString(u.cause);
    if (u.cause == UnreachedCause::kPartCollision ||
        u.cause == UnreachedCause::kObstacleCollision) {
      key += "|" + u.other;
    } else if (u.cause != UnreachedCause::kOutOfReach) {
      key += "|" + u.link + "|" + u.other;
    }
    if (!groups.count(key)) keys.push_back(key);
    groups[key].push_back(&u);
  }
  std::vector<std::string> lines;
  const size_t n_tasks = plan.tasks.size();
  for (const std::string& key : keys) {
    const auto& g = groups[key];
    if (static_cast<int>(g.size()) < std::max(1, min_tasks)) continue;
    const UnreachedTask& u = *g.front();
    // The link most tasks of the group name (ties: the first seen), and how many others there are.
    std::vector<std::pair<std::string, int>> links;
    for (const UnreachedTask* t : g) {
      auto it = std::find_if(links.begin(), links.end(),
                             [&](const auto& l) { return l.first == t->link; });
      if (it == links.end()) {
        links.emplace_back(t->link, 1);
      } else {
        ++it->second;
      }
    }
    const auto top = std::max_element(links.begin(), links.end(), [](const auto& a, const auto& b) {
      return a.second < b.second;
    });
    std::string link = top->first;
    if (links.size() > 1)
      link += " (or " + std::to_string(links.size() - 1) + " other link" +
              (links.size() > 2 ? "s" : "") + ")";
    bool every = true;
    double needed = -1, nearest = std::numeric_limits<double>::infinity();
    bool within_reach = true;
    for (const UnreachedTask* t : g) {
      every = every && t->count == t->total;
      if (std::isfinite(t->standoff_needed_m)) needed = std::max(needed, t->standoff_needed_m);
      if (std::isfinite(t->distance_m)) {
        nearest = std::min(nearest, t->distance_m);
        within_reach = within_reach && t->distance_m <= t->reach_m;
      }
    }
    std::string line =
        std::to_string(g.size()) + " of " + std::to_string(n_tasks) + " tasks unreached: ";
    const std::string solutions = every ? "every IK solution " : "most IK solutions ";
    switch (u.cause) {
      case UnreachedCause::kPartCollision:
      case UnreachedCause::kObstacleCollision: {
        line += solutions + (every ? "puts " : "put ") + link + " into " + World(u.other);
        if (needed > 0) {
          line += ": raise tool.standoff to >= " +
                  Fmt("%.2f m", UpToCm(scene_standoff_m + needed - plan.standoff_m));
        } else if (u.other == "part") {
          line +=
              ": backing the tool off does not free it; check that the tasks' X axes point into "
              "the surface, or that the part leaves the arm room";
        } else if (u.other == "floor") {
          line += ": the tasks are too low for the arm";
        } else {
          line += ": move the obstacle away from the part";
        }
        break;
      }
      case UnreachedCause::kSelfCollision:
        line += solutions + "collides " + u.link + " with " + u.other +
                ": if the two cannot touch on the real robot, disable the pair in the robot's "
                "*.collision.yaml";
        break;
      case UnreachedCause::kJointLimits:
        line +=
            "the best IK attempts stop with " + u.link +
            " at its limit: the tasks' orientation is beyond the arm's range (tilt the tasks, or "
            "use tasks.kind: axis to free the roll)";
        break;
      case UnreachedCause::kOutOfReach:
        if (!std::isfinite(nearest)) {
          line += "out of reach, no base candidate was tried";
        } else if (!within_reach) {
          line += "out of reach: the nearest base tried is >= " + M(nearest) +
                  " from them and the arm reaches " + M(u.reach_m) +
                  "; move the part (or the tasks) within reach of the floor around it";
        } else {
          line +=
              "no IK solution from bases within reach: the approach directions cannot be reached "
              "(check the tasks' X axes, which point into the surface)";
        }
        break;
    }
    lines.push_back(line);
  }
  return lines;
}

void PrintUnreachedSummary(const Plan& plan, double scene_standoff_m, std::FILE* out) {
  for (const std::string& line : UnreachedSummary(plan, scene_standoff_m)) {
    std::fprintf(out, "manitour: %s\n", line.c_str());
  }
}

}  // namespace manitour::plan
