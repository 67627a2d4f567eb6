#include "sim/replay_bench.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <random>

#include "planner/common/error.h"
#include "planner/common/random.h"
#include "planner/robot/kinematics.h"
#include "planner/robot/model_info.h"
#include "sim/collision_checker.h"
#include "sim/renderer.h"
#include "sim/replay.h"
#include "sim/video.h"

namespace manitour::sim {

namespace fs = std::filesystem;

namespace {

std::string Beside(const std::string& urdf, const std::string& suffix) {
  const fs::path p(urdf);
  const fs::path candidate = p.parent_path() / (p.stem().string() + suffix);
  return fs::exists(candidate) ? candidate.string() : "";
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// CPU seconds of waited-for child processes (ffmpeg after pclose).
double ChildCpuSeconds() {
  rusage u;
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

RenderTimings PerFrame(RenderTimings t, int frames) {
  t.scene_ms /= frames;
  t.draw_ms /= frames;
  t.read_ms /= frames;
  t.frames = frames;
  return t;
}

}  // namespace

std::vector<Leg> SyntheticTour(const robot::RobotModel& model, const std::string& urdf_path,
                               Eigen::VectorXd* q_start) {
  Eigen::VectorXd home = model.Neutral();
  Eigen::VectorXd unfolded = home;
  const std::string info_path = Beside(urdf_path, ".yaml");
  robot::ModelInfo info;
  if (!info_path.empty()) info = robot::LoadModelInfo(info_path);
  if (info.named_poses.count("home")) home = robot::NamedPose(model, info, "home");
  if (info.named_poses.count("unfold_arm")) {
    unfolded = robot::NamedPose(model, info, "unfold_arm");
  } else {
    for (int i = model.num_base_joints(); i < model.num_q(); ++i) {
      unfolded[i] = std::clamp(home[i] + 0.5, model.lower_limits()[i], model.upper_limits()[i]);
    }
  }
  const Eigen::VectorXd v = model.velocity_limits() * 0.8;
  Eigen::VectorXd driven = home;
  if (model.num_base_joints() == 3) driven.head<3>() += Eigen::Vector3d(1.0, 0.5, 0.8);
  Eigen::VectorXd driven_unfolded = unfolded;
  driven_unfolded.head(model.num_base_joints()) = driven.head(model.num_base_joints());
  std::vector<Leg> legs = {SmoothLeg(LegKind::kUnfold, home, unfolded, v),
                           SmoothLeg(LegKind::kFold, unfolded, home, v),
                           SmoothLeg(LegKind::kBase, home, driven, v),
                           SmoothLeg(LegKind::kUnfold, driven, driven_unfolded, v),
                           SmoothLeg(LegKind::kFold, driven_unfolded, driven, v),
                           SmoothLeg(LegKind::kBase, driven, home, v)};
  legs[0].to_task = "a";
  legs[3].to_task = "b";
  *q_start = home;
  return legs;
}

ReplayBenchResult BenchReplay(const ReplayBenchOptions& options) {
  if (options.frames < 1) throw InputError("--frames must be >= 1");
  if (options.repeats < 1) throw InputError("--repeats must be >= 1");
  if (!fs::exists(options.urdf_path)) {
    throw InputError("--urdf: file not found: '" + options.urdf_path + "'");
  }
  robot::RobotModelOptions model_options;
  const std::string info_path = Beside(options.urdf_path, ".yaml");
  SceneSpec spec;
  spec.robot.fast_visual_min_triangles = options.fast_visual_min_triangles;
  if (!info_path.empty()) {
    const robot::ModelInfo info = robot::LoadModelInfo(info_path);
    model_options.tool_frame = info.tool_frame;
    ApplyModelInfo(info, &spec.robot);
  }
  const robot::RobotModel model = robot::RobotModel::FromUrdfFile(options.urdf_path, model_options);
  spec.urdf_path = options.urdf_path;
  spec.tool_frame = model_options.tool_frame;
  spec.disabled_pairs_path = options.pairs_path.empty()
                                 ? Beside(options.urdf_path, ".collision.yaml")
                                 : options.pairs_path;
  const auto scene = Scene::Build(spec);

  Eigen::VectorXd q_start;
  const std::vector<Leg> legs = SyntheticTour(model, options.urdf_path, &q_start);
  std::map<std::string, Eigen::Isometry3d> targets;
  robot::KinematicsData kin(model);
  for (const Leg& leg : legs) {
    if (!leg.to_task.empty())
      targets[leg.to_task] = robot::ToolPose(model, leg.points.back().q, &kin);
  }

  ReplayBenchResult out;
  const Replayer replayer(scene, model.joint_names());
  std::vector<double> walls, cpus;
  ReplayResult r;
  for (int k = 0; k < options.repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = CpuSeconds();
    r = replayer.Run(q_start, legs, targets);
    walls.push_back(Seconds(t0));
    cpus.push_back(CpuSeconds() - c0);
  }
  std::sort(walls.begin(), walls.end());
  std::sort(cpus.begin(), cpus.end());
  out.cpu_realtime_factor = r.simulated_s / cpus[cpus.size() / 2];
  out.legs = static_cast<int>(r.legs.size());
  out.collisions = r.collisions;
  out.tasks = r.tasks;
  out.tasks_reached = r.tasks_reached;
  out.max_pose_error_m = r.max_pose_error_m;
  out.max_pose_error_rad = r.max_pose_error_rad;
  out.predicted_s = r.predicted_time_s;
  out.simulated_s = r.simulated_s;
  out.wall_s = walls[walls.size() / 2];
  out.realtime_factor = out.simulated_s / out.wall_s;

  // Collision checks at random configurations of the joints after the base.
  {
    const MujocoCollisionChecker checker(scene, model.joint_names());
    std::mt19937_64 rng(DeriveSeed(1, "bench-collision"));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Eigen::VectorXd> qs(2000, q_start);
    for (auto& q : qs) {
      for (int i = model.num_base_joints(); i < model.num_q(); ++i) {
        q[i] = model.lower_limits()[i] +
               unit(rng) * (model.upper_limits()[i] - model.lower_limits()[i]);
      }
    }
    int free = 0;
    const int rounds = 10;
    const double c0 = CpuSeconds();
    for (int k = 0; k < rounds; ++k) {
      for (const auto& q : qs) free += checker.IsFree(q);
    }
    out.collision_check_us = 1e6 * (CpuSeconds() - c0) / (rounds * qs.size());
    out.collision_free_fraction = static_cast<double>(free) / (rounds * qs.size());
  }

  // Frames of the robot at its unfolded pose, from the overview camera.
  DataPtr d = MakeData(scene->model());
  const std::vector<int> adr = scene->QposAddresses(model.joint_names());
  const Eigen::VectorXd& q = legs[0].points.back().q;
  for (size_t i = 0; i < adr.size(); ++i) d->qpos[adr[i]] = q[i];
  mj_forward(&scene->model(), d.get());
  for (const bool fast : {true, false}) {
    OffscreenRenderer renderer(scene->model(), {options.width, options.height, fast});
    const CameraView view = OverviewCamera(*scene);
    for (int k = 0; k < 3; ++k) renderer.Render(d.get(), view);
    const RenderTimings warm = renderer.timings();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = CpuSeconds();
    for (int k = 0; k < options.frames; ++k) renderer.Render(d.get(), view);
    (fast ? out.ms_per_frame_fast : out.ms_per_frame_quality) =
        1000.0 * Seconds(t0) / options.frames;
    (fast ? out.cpu_ms_per_frame_fast : out.cpu_ms_per_frame_quality) =
        1000.0 * (CpuSeconds() - c0) / options.frames;
    RenderTimings split = renderer.timings();
    split.scene_ms -= warm.scene_ms;
    split.draw_ms -= warm.draw_ms;
    split.read_ms -= warm.read_ms;
    (fast ? out.split_fast : out.split_quality) = PerFrame(split, options.frames);
    out.gl_renderer = renderer.gl_renderer();
  }

  // A fast video of the unfold and fold legs: frames spread over their reference points, so the
  // encoder sees motion.
  if (options.width % 2 == 0 && options.height % 2 == 0) {
    std::vector<Eigen::VectorXd> poses;
    for (int l = 0; l < 2; ++l) {
      for (const auto& p : legs[l].points) poses.push_back(p.q);
    }
    const auto dir =
        fs::temp_directory_path() / ("manitour_bench_video_" + std::to_string(::getpid()));
    VideoOptions vo;
    vo.mp4_path = (dir / "bench.mp4").string();
    vo.fps = 30.0;
    vo.render = {options.width, options.height, true};
    const mjModel& m = scene->model();
    double c0 = 0.0, children0 = 0.0, wait0 = 0.0;
    std::chrono::steady_clock::time_point t0;
    {
      VideoRecorder recorder(*scene, vo);
      const int warmup = 3, total = warmup + options.frames;
      for (int k = 0; k < total; ++k) {
        if (k == warmup) {
          children0 = ChildCpuSeconds();
          wait0 = recorder.encoder_wait_ms_total();
          t0 = std::chrono::steady_clock::now();
          c0 = CpuSeconds();
        }
        const Eigen::VectorXd& qk = poses[k * (poses.size() - 1) / (total - 1)];
        for (size_t i = 0; i < adr.size(); ++i) d->qpos[adr[i]] = qk[i];
        mj_kinematics(&m, d.get());
        recorder.OnStep(m, *d, 0, k / vo.fps, "");
      }
      recorder.Finish();
      out.encoder_wait_ms_per_frame = (recorder.encoder_wait_ms_total() - wait0) / options.frames;
    }
    out.ms_per_video_frame_fast = 1000.0 * Seconds(t0) / options.frames;
    out.cpu_ms_per_video_frame_fast =
        1000.0 * (CpuSeconds() - c0 + ChildCpuSeconds() - children0) / options.frames;
    out.video_measured = true;
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return out;
}

}  // namespace manitour::sim
