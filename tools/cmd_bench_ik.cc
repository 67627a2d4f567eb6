// `manitour bench ik [--samples N] [--seed S] [--urdf FILE] [--json]`: success rate and time per
// solve of manitour's IK against KDL's ChainIkSolverPos_LMA on the same targets (issue 4). Targets
// are FK of random collision-free configurations (MuJoCo checker on the robot alone), so they are
// reachable; for whole_5dof the generating base also lies in the target's BaseRegion.
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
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
using Clock = std::chrono::steady_clock;

// The KDL chain of model joints [first, n): a fixed segment for each folded origin, then the joint.
KDL::Chain KdlChain(const robot::RobotModel& model, int first) {
  const auto frame = [](const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                    R(2, 1), R(2, 2)),
                      KDL::Vector(p.x(), p.y(), p.z()));
  };
  KDL::Chain chain;
  for (int i = first; i < model.num_q(); ++i) {
    const robot::Joint& j = model.joints()[i];
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), frame(j.R_prev, j.p_prev)));
    const KDL::Joint::JointType type =
        j.type == robot::JointType::kRevolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    chain.addSegment(KDL::Segment(j.name,
                                  KDL::Joint(j.name, KDL::Vector::Zero(),
                                             KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z()), type),
                                  KDL::Frame::Identity()));
  }
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::None), frame(model.R_last_tool(), model.p_last_tool())));
  return chain;
}

KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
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

// Debian 12's libompl.so.16 exports an instantiation of Eigen::JacobiSVD<MatrixXd>::allocate built
// with another Eigen layout; being loaded before liborocos-kdl, it interposes KDL's own, and KDL's
// LMA then aborts in JacobiSVD::matrixU(). The bench re-executes itself once with liborocos-kdl
// preloaded, so that KDL binds to its own instantiation (the bench does not use OMPL).
void PreloadKdlOnce(int argc, char** argv) {
  if (std::getenv("MANITOUR_BENCH_IK_PRELOADED") != nullptr) return;
  std::string kdl_path;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        const std::string name = info->dlpi_name != nullptr ? info->dlpi_name : "";
        if (name.find("liborocos-kdl") == std::string::npos) return 0;
        *static_cast<std::string*>(out) = name;
        return 1;
      },
      &kdl_path);
  if (kdl_path.empty()) return;
  std::string preload = kdl_path;
  if (const char* old = std::getenv("LD_PRELOAD"); old != nullptr && *old != '\0')
    preload += std::string(":") + old;
  setenv("LD_PRELOAD", preload.c_str(), 1);
  setenv("MANITOUR_BENCH_IK_PRELOADED", "1", 1);
  // In a sanitizer build the preloaded library comes before the ASan runtime, which ASan refuses by
  // default; the order is harmless here (KDL is not instrumented).
  std::string asan = "verify_asan_link_order=0";
  if (const char* old = std::getenv("ASAN_OPTIONS"); old != nullptr && *old != '\0')
    asan = std::string(old) + ":" + asan;
  setenv("ASAN_OPTIONS", asan.c_str(), 1);
  std::vector<std::string> args = {"manitour", "bench", "ik"};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  std::fflush(stdout);
  execv("/proc/self/exe", cargs.data());  // returns only on failure: then run as is
}

int RunBenchIk(int argc, char** argv) {
  PreloadKdlOnce(argc, argv);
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
    const KDL::Chain chain = KdlChain(model, first);
    const int dof = static_cast<int>(chain.getNrOfJoints());
    Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Ones();
    KDL::ChainIkSolverPos_LMA kdl(chain, L);
    KDL::ChainFkSolverPos_recursive kdl_fk(chain);
    Eigen::VectorXd mid = model.Neutral();
    for (int i = nb; i < n; ++i) mid[i] = 0.5 * (model.joints()[i].lower + model.joints()[i].upper);
    std::vector<double> kdl_times;
    int kdl_ok = 0;
    std::mt19937_64 kdl_rng(DeriveSeed(seed, "bench ik kdl"));
    for (int k = 0; k < samples; ++k) {
      const Sample& s = targets[k];
      const Eigen::Isometry3d X_goal = s.target.Goal();
      Eigen::Isometry3d X_WT_full = robot::ToolPose(model, s.q, &data);
      (void)X_goal;
      const Eigen::Isometry3d X_ref =
          mode.whole ? X_WT_full : robot::BasePose(s.q[0], s.q[1], s.q[2]).inverse() * X_WT_full;
      const KDL::Frame goal = ToKdl(X_ref);
      KDL::JntArray q_init(dof), q_out(dof);
      const auto t0 = Clock::now();
      bool good = false;
      for (int a = 0; a < kdl_attempts && !good; ++a) {
        for (int i = 0; i < dof; ++i) {
          const robot::Joint& j = model.joints()[first + i];
          q_init(i) = a == 0 ? (j.is_virtual_base ? s.region.center_xy.x() * 0 : mid[first + i])
                             : std::uniform_real_distribution<double>(
                                   std::isfinite(j.lower) ? j.lower : -2.0,
                                   std::isfinite(j.upper) ? j.upper : 2.0)(kdl_rng);
        }
        if (kdl.CartToJnt(q_init, goal, q_out) < 0) continue;
        good = true;
        for (int i = 0; i < dof; ++i) {
          const robot::Joint& j = model.joints()[first + i];
          if (q_out(i) < j.lower || q_out(i) > j.upper) good = false;
        }
      }
      kdl_times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      kdl_ok += good;
      if (k == 0) {  // the KDL chain reproduces the planner's FK
        KDL::JntArray qk(dof);
        for (int i = 0; i < dof; ++i) qk(i) = s.q[first + i];
        KDL::Frame f;
        kdl_fk.JntToCart(qk, f);
        kdl_fk_error = std::max(kdl_fk_error, (f.p - goal.p).Norm());
      }
    }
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
