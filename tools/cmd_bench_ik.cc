// `manitour bench ik [--samples N] [--seed S] [--urdf FILE] [--json]`: success rate and time per
// solve of manitour's IK against KDL's ChainIkSolverPos_LMA on the same targets (issue 4). Targets
// are FK of random collision-free configurations (MuJoCo checker on the robot alone), so they are
// reachable; for whole_5dof the generating base also lies in the target's BaseRegion. KDL runs in
// its own process, manitour-kdl-ik beside this binary (tools/kdl_ik/main.cc says why).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "planner/common/error.h"
#include "planner/common/random.h"
#include "planner/ik/solver.h"
#include "planner/robot/kinematics.h"
#include "planner/scene/generate.h"
#include "sim/collision_checker.h"
#include "sim/scene.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

json FrameJson(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  return {{"R", {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)}},
          {"p", {p.x(), p.y(), p.z()}}};
}

// The chain of model joints [first, n) for manitour-kdl-ik: each joint's origin in its parent,
// its axis and limits (null when unbounded), then the tool frame.
json KdlChainJson(const robot::RobotModel& model, int first) {
  json joints = json::array();
  const auto bound = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  for (int i = first; i < model.num_q(); ++i) {
    const robot::Joint& j = model.joints()[static_cast<size_t>(i)];
    json o = FrameJson(j.R_prev, j.p_prev);
    o["axis"] = {j.axis.x(), j.axis.y(), j.axis.z()};
    o["prismatic"] = j.type != robot::JointType::kRevolute;
    o["lower"] = bound(j.lower);
    o["upper"] = bound(j.upper);
    joints.push_back(o);
  }
  return {{"joints", joints}, {"tool", FrameJson(model.R_last_tool(), model.p_last_tool())}};
}

// Runs manitour-kdl-ik (beside this binary) on `request`; its JSON answer.
json RunKdl(const json& request) {
  std::error_code ec;
  const fs::path helper = fs::read_symlink("/proc/self/exe", ec).parent_path() / "manitour-kdl-ik";
  if (ec || !fs::is_regular_file(helper)) {
    throw std::runtime_error("bench ik: " + helper.string() +
                             " not found (it is built with manitour: make build)");
  }
  const fs::path dir = fs::temp_directory_path();
  const std::string tag = "manitour_kdl_" + std::to_string(::getpid());
  const fs::path in_file = dir / (tag + ".in.json"), out_file = dir / (tag + ".out.json");
  std::ofstream(in_file) << request.dump();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_file.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  std::string name = helper.string();
  char* argv[] = {name.data(), nullptr};
  pid_t pid = 0;
  const int err = ::posix_spawn(&pid, name.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (err == 0) ::waitpid(pid, &status, 0);
  json answer;
  std::ifstream out(out_file);
  const bool parsed = err == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                      (answer = json::parse(out, nullptr, false), !answer.is_discarded());
  fs::remove(in_file, ec);
  fs::remove(out_file, ec);
  if (!parsed) throw std::runtime_error("bench ik: " + name + " failed (its message is above)");
  return answer;
}

struct Sample {
  Eigen::VectorXd q;  // generating configuration
  ik::Target target;
  ik::BaseRegion region;
};

struct Stats {
  double success_rate = 0, median_us = 0, p95_us = 0;
};

Stats Summarise(std::vector<double> times_us, int successes) {
  Stats s;
  if (times_us.empty()) return s;
  std::sort(times_us.begin(), times_us.end());
  s.success_rate = static_cast<double>(successes) / times_us.size();
  s.median_us = times_us[times_us.size() / 2];
  s.p95_us = times_us[std::min(times_us.size() - 1, times_us.size() * 95 / 100)];
  return s;
}

int RunBenchIk(int argc, char** argv) {
  CLI::App app{"IK benchmark: manitour's solver against KDL's ChainIkSolverPos_LMA.", argv[0]};
  int samples = 1000;
  uint64_t seed = 1;
  std::string urdf;
  bool json = false;
  app.add_option("--samples", samples, "targets per mode (default 1000)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--seed", seed, "seed of the targets and of the solvers (default 1)");
  app.add_option(
      "--urdf", urdf,
      "robot URDF (default: models/tiago/tiago.urdf above the working directory or the binary)");
  app.add_flag("--json", json, "print one JSON object on stdout");
  ParseArgs(app, argc, argv);

  fs::path urdf_path = urdf;
  if (urdf.empty()) {
    urdf_path = scene::FindRobotUrdf(fs::current_path());
    std::error_code ec;
    if (urdf_path.empty())
      urdf_path = scene::FindRobotUrdf(fs::read_symlink("/proc/self/exe", ec).parent_path());
    if (urdf_path.empty())
      throw InputError("--urdf: models/tiago/tiago.urdf not found; give its path with --urdf");
  }
  const robot::RobotModel model = robot::RobotModel::FromUrdfFile(urdf_path);
  if (model.num_base_joints() != 3) throw InputError("--urdf: the bench needs a mobile-base model");
  sim::SceneSpec spec;
  spec.urdf_path = urdf_path.string();
  spec.tool_frame = model.tool_frame();
  fs::path pairs = urdf_path;
  pairs.replace_extension(".collision.yaml");
  if (fs::exists(pairs)) spec.disabled_pairs_path = pairs.string();
  const sim::MujocoCollisionChecker checker(sim::Scene::Build(spec), model.joint_names());

  const int n = model.num_q(), nb = model.num_base_joints();
  robot::KinematicsData data(model);
  std::mt19937_64 gen(DeriveSeed(seed, "bench ik targets"));
  // Random collision-free configuration; `whole`: random base, kept only if inside the region of
  // the target it generates.
  const auto sample = [&](ik::TargetKind kind, bool whole) {
    for (;;) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
      if (whole) {
        q[0] = std::uniform_real_distribution<double>(-2, 2)(gen);
        q[1] = std::uniform_real_distribution<double>(-2, 2)(gen);
        q[2] = std::uniform_real_distribution<double>(-M_PI, M_PI)(gen);
      }
      for (int i = nb; i < n; ++i) {
        q[i] = std::uniform_real_distribution<double>(model.joints()[i].lower,
                                                      model.joints()[i].upper)(gen);
      }
      if (!checker.IsFree(q)) continue;
      Eigen::Isometry3d X = robot::ToolPose(model, q, &data);
      const double standoff = 0.05;
      X.translation() += standoff * X.linear().col(0);
      Sample s{q,
               kind == ik::TargetKind::kAxis ? ik::Target::Axis(X, standoff)
                                             : ik::Target::Pose(X, standoff),
               {}};
      s.region = ik::BaseRegion::InFrontOf(s.target);
      if (whole && !s.region.Contains(q[0], q[1], q[2])) continue;
      return s;
    }
  };

  nlohmann::json modes = nlohmann::json::object();
  const ik::IkOptions options;
  const int kdl_attempts = options.max_attempts;
  const struct {
    const char* name;
    ik::TargetKind kind;
    bool whole;
  } kModes[] = {{"fixed_5dof", ik::TargetKind::kAxis, false},
                {"fixed_6dof", ik::TargetKind::kPose, false},
                {"whole_5dof", ik::TargetKind::kAxis, true}};
  double kdl_fk_error = 0;
  for (const auto& mode : kModes) {
    std::vector<Sample> targets;
    for (int k = 0; k < samples; ++k) targets.push_back(sample(mode.kind, mode.whole));

    // manitour
    ik::Solver solver(model, options);
    std::vector<double> times;
    int ok = 0;
    for (int k = 0; k < samples; ++k) {
      std::mt19937_64 rng(DeriveSeed(seed, static_cast<uint64_t>(k)));
      const Sample& s = targets[k];
      const auto t0 = Clock::now();
      const ik::IkResult r =
          mode.whole ? solver.SolveWholeBody(s.target, s.region, rng)
                     : solver.SolveFixedBase(Eigen::Vector3d(s.q.head<3>()), s.target, rng);
      times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      double pos = 0, rot = 0;
      ik::Residual(model, r.q, s.target, &data, &pos, &rot);
      const bool good = r.ok() && pos < 1e-6 && rot < 1e-5 && model.WithinLimits(r.q) &&
                        (!mode.whole || s.region.Contains(r.q[0], r.q[1], r.q[2]));
      ok += good;
    }
    const Stats ours = Summarise(times, ok);

    // KDL LMA on the same targets: the full pose of the generating configuration, from the middle
    // of the ranges first, then random restarts (same attempt budget); success = converged within
    // limits.
    const int first = mode.whole ? 0 : nb;
    nlohmann::json request = KdlChainJson(model, first);
    Eigen::VectorXd mid = model.Neutral();
    for (int i = nb; i < n; ++i) mid[i] = 0.5 * (model.joints()[i].lower + model.joints()[i].upper);
    nlohmann::json init = nlohmann::json::array(), fk_q = init, goals = init;
    for (int i = first; i < n; ++i) {
      init.push_back(model.joints()[static_cast<size_t>(i)].is_virtual_base ? 0.0 : mid[i]);
      fk_q.push_back(targets[0].q[i]);
    }
    Eigen::Vector3d fk_goal = Eigen::Vector3d::Zero();
    for (int k = 0; k < samples; ++k) {
      const Sample& s = targets[k];
      const Eigen::Isometry3d X_WT_full = robot::ToolPose(model, s.q, &data);
      const Eigen::Isometry3d X_ref =
          mode.whole ? X_WT_full : robot::BasePose(s.q[0], s.q[1], s.q[2]).inverse() * X_WT_full;
      goals.push_back(FrameJson(X_ref.linear(), X_ref.translation()));
      if (k == 0) fk_goal = X_ref.translation();
    }
    request["init"] = init;
    request["fk_q"] = fk_q;
    request["goals"] = goals;
    request["attempts"] = kdl_attempts;
    request["seed"] = DeriveSeed(seed, "bench ik kdl");
    const nlohmann::json answer = RunKdl(request);
    const std::vector<double> kdl_times = answer.at("times_us").get<std::vector<double>>();
    int kdl_ok = 0;
    for (const nlohmann::json& v : answer.at("ok")) kdl_ok += v.get<int>();
    // The KDL chain reproduces the planner's FK.
    const std::vector<double> fk_p = answer.at("fk_p").get<std::vector<double>>();
    kdl_fk_error =
        std::max(kdl_fk_error, (Eigen::Vector3d(fk_p[0], fk_p[1], fk_p[2]) - fk_goal).norm());
    const Stats theirs = Summarise(kdl_times, kdl_ok);
    modes[mode.name] = {
        {"success_rate", ours.success_rate},
        {"median_us", ours.median_us},
        {"p95_us", ours.p95_us},
        {"kdl_success_rate", theirs.success_rate},
        {"kdl_median_us", theirs.median_us},
        {"kdl_p95_us", theirs.p95_us},
        {"speedup_vs_kdl", ours.median_us > 0 ? theirs.median_us / ours.median_us : 0.0}};
  }

  nlohmann::json out = {{"modes", modes},
                        {"samples", samples},
                        {"seed", seed},
                        {"urdf", urdf_path.string()},
                        {"kdl_attempts", kdl_attempts},
                        {"kdl_chain_fk_error_m", kdl_fk_error}};
  if (json) {
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("IK benchmark, %d targets per mode (seed %llu), %s\n", samples,
              static_cast<unsigned long long>(seed), urdf_path.c_str());
  std::printf("%-11s %8s %10s %9s | %8s %10s %9s | %7s\n", "mode", "success", "median_us", "p95_us",
              "kdl_succ", "kdl_med_us", "kdl_p95", "speedup");
  for (const auto& [name, m] : modes.items()) {
    std::printf("%-11s %7.2f%% %10.1f %9.1f | %7.2f%% %10.1f %9.1f | %6.1fx\n", name.c_str(),
                100 * m["success_rate"].get<double>(), m["median_us"].get<double>(),
                m["p95_us"].get<double>(), 100 * m["kdl_success_rate"].get<double>(),
                m["kdl_median_us"].get<double>(), m["kdl_p95_us"].get<double>(),
                m["speedup_vs_kdl"].get<double>());
  }
  return 0;
}

MANITOUR_COMMAND("bench ik",
                 "IK success and speed against KDL's LMA (fixed 5/6-DOF, whole-body 5-DOF)",
                 RunBenchIk);

}  // namespace
}  // namespace manitour::tools
