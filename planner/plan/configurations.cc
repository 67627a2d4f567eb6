#include "planner/plan/configurations.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "planner/common/demand.h"
#include "planner/common/progress.h"
#include "planner/common/random.h"
#include "planner/ik/solver.h"
#include "planner/plan/diagnosis.h"
#include "planner/robot/kinematics.h"

namespace manitour::plan {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Acceptance of IK solutions with the motion planner's clearance: a configuration is only useful if
// a motion can start and end there.
class ClearanceChecker : public CollisionChecker {
 public:
  ClearanceChecker(const CollisionChecker& inner, double margin) : inner_(inner), margin_(margin) {}
  bool IsFree(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionPair* pair) const override {
    return inner_.IsFreeWithMargin(q, margin_, pair);
  }
  bool IsFreeWithMargin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                        CollisionPair* pair) const override {
    return inner_.IsFreeWithMargin(q, std::max(margin, margin_), pair);
  }
  bool IsClearWithin(const Eigen::Ref<const Eigen::VectorXd>& q, double margin,
                     double extra) const override {
    return inner_.IsClearWithin(q, std::max(margin, margin_), extra);
  }

 private:
  const CollisionChecker& inner_;
  double margin_;
};

struct Generator {
  const robot::RobotModel& model;
  const CollisionChecker& checker;
  const std::vector<tasks::Task>& tasks;
  const surface::Bvh* part;
  const ConfigGenOptions& opt;
  ConfigGenResult result;
  std::vector<bool> reached;
  std::vector<TaskEvidence> evidence;  // what each task's IK ran into (diagnosis.h)
  double reach_bound = 0;
  Eigen::Vector3d p_B_first = Eigen::Vector3d::Zero();  // first arm joint origin in the base frame

  // Distance from the first arm joint of a robot whose base is at `base` (x, y, yaw) to the goal.
  double FirstJointDistance(const Eigen::Vector3d& base, const ik::Target& target) const {
    const Eigen::Vector3d p_first = robot::BasePose(base.x(), base.y(), base.z()) * p_B_first;
    return (target.Goal().translation() - p_first).norm();
  }

  ik::Target TargetOf(const tasks::Task& t) const {
    return opt.target_kind == ik::TargetKind::kAxis ? ik::Target::Axis(t.Pose(), opt.standoff_m)
                                                    : ik::Target::Pose(t.Pose(), opt.standoff_m);
  }

  // Whole-body IK on each target: up to `count` base candidates each, grouped by target.
  std::vector<std::vector<int>> MakeBases(const std::vector<tasks::Task>& targets, int round,
                                          const std::vector<int>& fictitious,
                                          const std::vector<int>& real, int count) {
    const auto t0 = Clock::now();
    std::vector<ik::IkQuery> queries;
    for (const auto& t : targets) {
      ik::IkQuery q;
      q.target = TargetOf(t);
      q.whole_body = true;
      q.region = ik::BaseRegion::InFrontOf(q.target, opt.base_r_min_m, opt.base_r_max_m,
                                           opt.base_sector_rad);
      q.num_solutions = count;
      queries.push_back(q);
    }
    ClearanceChecker clearance(checker, opt.clearance_m);
    ik::IkOptions ik_opt = opt.whole_body_ik;
    ik_opt.collision_checker = &clearance;
    const auto solutions = ik::SolveBatch(
        model, ik_opt, queries, DeriveSeed(opt.seed, "bases" + std::to_string(round)), opt.threads);
    result.ik_solves += static_cast<int>(queries.size());
    std::vector<std::vector<int>> made(solutions.size());
    for (size_t i = 0; i < solutions.size(); ++i) {
      for (const auto& s : solutions[i]) {
        if (!s.ok()) {
          // Whole-body IK around a real task (naive rounds) failed: evidence for that task.
          if (!real.empty() && s.q.size() == model.num_q()) {
            evidence[static_cast<size_t>(real[i])].AddFailure(
                s, FirstJointDistance(s.q.head<3>(), queries[i].target));
          }
          continue;
        }
        if (opt.fold.size() == s.q.size()) {
          Eigen::VectorXd folded = opt.fold;
          folded.head<3>() = s.q.head<3>();
          CollisionPair pair;
          if (!clearance.IsFree(folded, &pair)) {
            ++result.unfoldable_bases;
            if (!real.empty()) {
              ik::IkResult r = s;
              r.status = ik::IkStatus::kInCollision;
              r.collision = pair;
              evidence[static_cast<size_t>(real[i])].AddFailure(
                  r, FirstJointDistance(s.q.head<3>(), queries[i].target));
            }
            continue;
          }
        }
        BaseCandidate b;
        b.pose = s.q.head<3>();
        b.round = round;
        b.fictitious = fictitious.empty() ? -1 : fictitious[i];
        b.task = real.empty() ? -1 : real[i];
        b.q = s.q;
        made[i].push_back(static_cast<int>(result.bases.size()));
        result.bases.push_back(b);
      }
    }
    result.time_s["bases"] += Since(t0);
    return made;
  }

  // Fixed-base IK of every task from every base in `bases`.
  void Reach(const std::vector<int>& bases, int round) {
    const auto t0 = Clock::now();
    std::vector<ik::IkQuery> queries;
    std::vector<std::pair<int, int>> pairs;  // (base, task)
    std::vector<double> distances;           // first arm joint → goal, per query
    for (int b : bases) {
      const Eigen::Vector3d& pose = result.bases[static_cast<size_t>(b)].pose;
      const Eigen::Isometry3d X_WB = robot::BasePose(pose.x(), pose.y(), pose.z());
      const Eigen::Vector3d p_first = X_WB * p_B_first;
      for (size_t t = 0; t < tasks.size(); ++t) {
        ik::IkQuery q;
        q.target = TargetOf(tasks[t]);
        const double distance = (q.target.Goal().translation() - p_first).norm();
        if (distance > reach_bound + opt.reach_slack_m) {
          evidence[t].AddSkipped(distance);
          continue;  // out of reach whatever the joints do
        }
        distances.push_back(distance);
        q.base = pose;
        q.num_solutions = opt.ik_branches;
        queries.push_back(q);
        pairs.emplace_back(b, static_cast<int>(t));
      }
    }
    ClearanceChecker clearance(checker, opt.clearance_m);
    ik::IkOptions ik_opt = opt.fixed_base_ik;
    ik_opt.collision_checker = &clearance;
    const auto solutions = ik::SolveBatch(
        model, ik_opt, queries, DeriveSeed(opt.seed, "reach" + std::to_string(round)), opt.threads);
    result.ik_solves += static_cast<int>(queries.size());
    for (size_t i = 0; i < solutions.size(); ++i) {
      const auto [b, t] = pairs[i];
      for (const auto& s : solutions[i]) {
        if (s.ok()) {
          result.configurations.push_back({s.q, t, b});
          reached[static_cast<size_t>(t)] = true;
        } else {
          evidence[static_cast<size_t>(t)].AddFailure(s, distances[i]);
        }
      }
    }
    result.time_s["reachability"] += Since(t0);
  }

  // Keeps, in every group, the n_config bases that reach the most tasks (ties: the first found),
  // and drops the others with their configurations.
  void Prune(const std::vector<std::vector<int>>& groups) {
    std::vector<int> reach_count(result.bases.size(), 0);
    std::vector<std::vector<bool>> seen(result.bases.size());
    for (const auto& c : result.configurations) {
      auto& s = seen[static_cast<size_t>(c.base)];
      if (s.empty()) s.assign(tasks.size(), false);
      if (!s[static_cast<size_t>(c.task)]) {
        s[static_cast<size_t>(c.task)] = true;
        ++reach_count[static_cast<size_t>(c.base)];
      }
    }
    std::vector<bool> keep(result.bases.size(), true);
    for (const auto& g : groups) {
      std::vector<int> order = g;
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return reach_count[a] > reach_count[b]; });
      for (size_t k = static_cast<size_t>(opt.n_config); k < order.size(); ++k)
        keep[order[k]] = false;
    }
    std::vector<int> new_index(result.bases.size(), -1);
    std::vector<BaseCandidate> bases;
    for (size_t b = 0; b < result.bases.size(); ++b) {
      if (!keep[b]) continue;
      new_index[b] = static_cast<int>(bases.size());
      bases.push_back(result.bases[b]);
    }
    result.bases = std::move(bases);
    std::vector<Configuration> configs;
    for (auto c : result.configurations) {
      if (new_index[static_cast<size_t>(c.base)] < 0) continue;
      c.base = new_index[static_cast<size_t>(c.base)];
      configs.push_back(c);
    }
    result.configurations = std::move(configs);
    reached.assign(tasks.size(), false);
    for (const auto& c : result.configurations) reached[static_cast<size_t>(c.task)] = true;
  }

  static std::vector<int> Flatten(const std::vector<std::vector<int>>& groups) {
    std::vector<int> all;
    for (const auto& g : groups) all.insert(all.end(), g.begin(), g.end());
    return all;
  }

  std::vector<int> Remaining() const {
    std::vector<int> r;
    for (size_t t = 0; t < tasks.size(); ++t) {
      if (!reached[t]) r.push_back(static_cast<int>(t));
    }
    return r;
  }

  void ClusteredRound(int round, const std::vector<int>& subset) {
    auto t0 = Clock::now();
    std::vector<tasks::Task> points;
    points.reserve(subset.size());
    for (int t : subset) points.push_back(tasks[static_cast<size_t>(t)]);
    tasks::IsodataOptions iso = opt.isodata;
    iso.seed = DeriveSeed(opt.seed, "isodata" + std::to_string(round));
    const tasks::Clustering clustering = tasks::Isodata(points, iso);
    result.time_s["clustering"] += Since(t0);
    t0 = Clock::now();
    std::vector<tasks::Task> fict;
    std::vector<int> fict_index;
    for (const auto& c : clustering.clusters) {
      tasks::Task f = c.centroid;
      if (part) f = surface::ProjectTask(*part, c.centroid, opt.projection).task;
      f.name = "fictitious_" + std::to_string(result.fictitious.size());
      fict_index.push_back(static_cast<int>(result.fictitious.size()));
      result.fictitious.push_back(f);
      fict.push_back(f);
    }
    result.time_s["fictitious"] += Since(t0);
    const auto groups =
        MakeBases(fict, round, fict_index, {}, opt.n_config * std::max(1, opt.oversample));
    Reach(Flatten(groups), round);
    Prune(groups);
  }

  // The dominant cause of every task still unreached (diagnosis.h); for a collision with the world,
  // the standoff at which the last rejected solution, backed off along the approach, is free.
  void Diagnose() {
    const auto t0 = Clock::now();
    ClearanceChecker clearance(checker, opt.clearance_m);
    for (int t : Remaining()) {
      const TaskEvidence& e = evidence[static_cast<size_t>(t)];
      UnreachedTask u = plan::Diagnose(t, e, model, reach_bound, opt.clearance_m);
      if (u.cause == UnreachedCause::kPartCollision ||
          u.cause == UnreachedCause::kObstacleCollision) {
        const auto it = e.collisions.find(std::minmax(u.link, u.other));
        if (it != e.collisions.end()) {
          u.standoff_needed_m =
              ProbeStandoff(model, clearance, opt.fixed_base_ik,
                            TargetOf(tasks[static_cast<size_t>(t)]), it->second.q_last);
        }
        if (std::isfinite(u.standoff_needed_m)) {
          char buf[96];
          std::snprintf(buf, sizeof buf,
                        "; backed off, free with the tool frame %.2f m from the task",
                        u.standoff_needed_m);
          u.reason += buf;
        }
      }
      result.unreached.push_back(std::move(u));
    }
    if (!result.unreached.empty()) result.time_s["diagnosis"] += Since(t0);
  }

  void NaiveRound(int round, const std::vector<int>& subset) {
    std::vector<tasks::Task> targets;
    targets.reserve(subset.size());
    for (int t : subset) targets.push_back(tasks[static_cast<size_t>(t)]);
    Reach(Flatten(MakeBases(targets, round, {}, subset, opt.n_config)), round);
  }
};

}  // namespace

double ReachBound(const robot::RobotModel& model) {
  double bound = model.p_last_tool().norm();
  const auto& joints = model.joints();
  for (size_t i = static_cast<size_t>(model.num_base_joints()); i < joints.size(); ++i) {
    if (i > static_cast<size_t>(model.num_base_joints())) bound += joints[i].p_prev.norm();
    if (joints[i].type == robot::JointType::kPrismatic) {
      bound += std::max(std::abs(joints[i].lower), std::abs(joints[i].upper));
    }
  }
  return bound;
}

ConfigGenResult GenerateConfigurations(const robot::RobotModel& model,
                                       const CollisionChecker& checker,
                                       const std::vector<tasks::Task>& tasks,
                                       const surface::Bvh* part, const ConfigGenOptions& options) {
  MANITOUR_DEMAND(options.n_config >= 1 && options.ik_branches >= 1);
  Generator g{model, checker, tasks, part, options, {}, {}, {}, 0, Eigen::Vector3d::Zero()};
  g.reached.assign(tasks.size(), false);
  g.evidence.assign(tasks.size(), {});
  g.reach_bound = ReachBound(model);
  // Origin of the first arm joint in the base frame (at q = 0 of the base joints).
  const auto& joints = model.joints();
  const size_t first = static_cast<size_t>(model.num_base_joints());
  if (first < joints.size()) g.p_B_first = joints[first].p_prev;
  if (tasks.empty()) return g.result;

  Progress progress("configurations", 3);
  if (options.method != Method::kNaive) {
    std::vector<int> all(tasks.size());
    for (size_t t = 0; t < tasks.size(); ++t) all[t] = static_cast<int>(t);
    g.ClusteredRound(1, all);
    g.result.rounds = 1;
    progress.Update(1);
    if (!g.Remaining().empty()) {
      g.ClusteredRound(2, g.Remaining());
      g.result.rounds = 2;
    }
    progress.Update(2);
  }
  if (!g.Remaining().empty()) {
    g.NaiveRound(3, g.Remaining());
    g.result.rounds = 3;
  }
  progress.Update(3);
  g.Diagnose();
  return std::move(g.result);
}

}  // namespace manitour::plan
