#include "sim/replay_io.h"

#include <chrono>
#include <cmath>
#include <map>

#include "planner/common/progress.h"
#include "planner/ik/ik_types.h"

namespace manitour::sim {

PlanReplay ReplayPlan(const SceneSetup& setup, const plan::Plan& plan,
                      const PlanReplayOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<std::string, Eigen::Isometry3d> poses;
  for (const auto& t : plan.tasks)
    poses[t.name] = ik::Target::Axis(t.Pose(), plan.standoff_m).Goal();
  Replayer replayer(setup.sim_scene, plan.joint_names, options.replay);
  PlanReplay out;
  const Eigen::VectorXd q_start = plan.configurations.at(0).q;
  // Progress on a terminal, in simulated seconds.
  double total_s = 0;
  for (const auto& leg : plan.legs) total_s += leg.predicted_s;
  Progress progress("replay (simulated s)", static_cast<size_t>(std::ceil(total_s)));
  std::unique_ptr<PoseSampler> sampler;
  if (options.pose_sample_hz > 0) {
    out.geometry = ExportSceneGeometry(*setup.sim_scene);
    sampler = std::make_unique<PoseSampler>(*setup.sim_scene, out.geometry, options.pose_sample_hz);
  }
  auto sample = [&sampler](const mjData& d, int leg, double t) {
    if (sampler) sampler->OnStep(d, leg, t);
  };
  if (options.video_path.empty() && options.frames_dir.empty()) {
    out.result = replayer.Run(q_start, plan.legs, poses,
                              [&progress, &sample](const mjModel&, const mjData& d, int leg,
                                                   double t, const std::string&) {
                                sample(d, leg, t);
                                progress.Update(static_cast<size_t>(t));
                              });
  } else {
    VideoOptions vo;
    vo.mp4_path = options.video_path;
    vo.keyframe_dir = options.frames_dir;
    vo.fps = options.fps;
    vo.render = options.render;
    vo.follow_robot = options.follow_robot;
    vo.keep_going_without_video = true;
    VideoRecorder recorder(*setup.sim_scene, vo);
    out.result =
        replayer.Run(q_start, plan.legs, poses,
                     [&recorder, &progress, &sample](const mjModel& m, const mjData& d, int leg,
                                                     double t, const std::string& task) {
                       sample(d, leg, t);
                       recorder.OnStep(m, d, leg, t, task);
                       progress.Update(static_cast<size_t>(t));
                     });
    recorder.Finish();
    out.keyframes = recorder.keyframes();
    out.video_frames = recorder.frames();
    out.video_error = recorder.video_error();
  }
  progress.Finish();
  if (sampler) out.poses = sampler->samples();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::json ReplayJson(const PlanReplay& replay, const PlanReplayOptions& options) {
  using nlohmann::json;
  const ReplayResult& r = replay.result;
  json legs = json::array(), contacts = json::array();
  for (size_t i = 0; i < r.legs.size(); ++i) {
    const LegReplay& l = r.legs[i];
    json lc = json::array();
    for (const auto& c : l.contacts) {
      json cj = {{"leg", i},           {"kind", ToString(l.kind)}, {"time_s", c.t_s},
                 {"body_a", c.body_a}, {"body_b", c.body_b},       {"depth_m", c.depth_m}};
      lc.push_back(cj);
      contacts.push_back(cj);
    }
    legs.push_back({{"kind", ToString(l.kind)},
                    {"task", l.to_task},
                    {"predicted_s", l.predicted_s},
                    {"measured_s", l.measured_s},
                    {"settled", l.settled},
                    {"max_tracking_error", l.max_tracking_error},
                    {"pose_error_m", l.pose_error_m},
                    {"pose_error_rad", l.pose_error_rad},
                    {"reached", l.reached},
                    {"contacts", lc}});
  }
  json j = {{"collisions", r.collisions},
            {"tasks_reached", r.tasks_reached},
            {"tasks", r.tasks},
            {"max_pose_error_m", r.max_pose_error_m},
            {"max_pose_error_rad", r.max_pose_error_rad},
            {"predicted_time_s", r.predicted_time_s},
            {"measured_time_s", r.measured_time_s},
            {"simulated_s", r.simulated_s},
            {"wall_s", replay.wall_s},
            {"mujoco_warnings", r.mujoco_warnings},
            {"contacts", contacts},
            {"legs", legs},
            {"video", replay.video_error.empty() ? json(options.video_path) : json(nullptr)},
            {"video_frames", replay.video_frames},
            {"frames", replay.keyframes}};
  if (!replay.video_error.empty()) j["video_error"] = replay.video_error;
  return j;
}

}  // namespace manitour::sim
