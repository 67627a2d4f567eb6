#include "planner/plan/scene_options.h"

#include <nlohmann/json.hpp>

#include "planner/plan/calibration.h"
#include "planner/robot/tool.h"

namespace manitour::plan {

PlannerOptions PlannerOptionsFromScene(const scene::Scene& s, const robot::RobotModel* model,
                                       const robot::ModelInfo* info) {
  PlannerOptions o;
  ConfigGenOptions& c = o.configs;
  c.seed = s.seed;
  c.threads = s.planner.threads;
  c.n_config = s.n_config;
  c.ik_branches = s.planner.ik_branches;
  c.standoff_m =
      model ? robot::ToolFrameStandoff(s.tool.standoff_m, *model, info) : s.tool.standoff_m;
  c.target_kind =
      s.tasks.kind == scene::TaskKind::kAxis ? ik::TargetKind::kAxis : ik::TargetKind::kPose;
  o.task_metric.kind = s.metric.rotation == scene::RotationDistance::kAxis ? tasks::TaskKind::kAxis
                                                                           : tasks::TaskKind::kPose;
  o.task_metric.k_tasks = s.metric.k_tasks;
  c.isodata.metric = o.task_metric;
  c.isodata.k_init = s.isodata.k_init;
  c.isodata.n_min = s.isodata.n_min;
  c.isodata.i_max = s.isodata.i_max;
  c.isodata.sigma_max = s.isodata.sigma_max_m;
  c.isodata.l_min = s.isodata.l_min_m;
  c.isodata.p_max = s.isodata.p_max;
  c.isodata.alpha = s.isodata.alpha;
  o.metric.k_config = s.metric.k_config;
  o.metric.k_base = s.metric.k_base;
  o.metric.arm = s.metric.arm;
  o.metric.profile = s.metric.profile;
  if (!s.metric.calibration.empty()) ApplyCalibration(s.metric.calibration.string(), &o.metric);
  o.gtsp.time_limit_s = s.planner.time_limit_s;
  o.motion_feedback_rounds = s.planner.motion_feedback;
  return o;
}

std::string OptionsJson(const PlannerOptions& o, const std::string& robot) {
  const auto& c = o.configs;
  nlohmann::json j = {{"method", ToString(c.method)},
                      {"seed", c.seed},
                      {"threads", c.threads},
                      {"n_config", c.n_config},
                      {"ik_branches", c.ik_branches},
                      {"standoff_m", c.standoff_m},
                      {"task_kind", c.target_kind == ik::TargetKind::kAxis ? "axis" : "pose"},
                      {"isodata",
                       {{"k_init", c.isodata.k_init},
                        {"n_min", c.isodata.n_min},
                        {"i_max", c.isodata.i_max},
                        {"sigma_max", c.isodata.sigma_max},
                        {"l_min", c.isodata.l_min},
                        {"p_max", c.isodata.p_max},
                        {"alpha", c.isodata.alpha},
                        {"k_tasks", c.isodata.metric.k_tasks}}},
                      {"metric",
                       {{"k_config", o.metric.k_config},
                        {"k_base", o.metric.k_base},
                        {"arm", ToString(o.metric.arm)},
                        {"base", ToString(o.metric.base)},
                        {"profile", ToString(o.metric.profile)}}},
                      {"gtsp",
                       {{"time_limit_s", o.gtsp.time_limit_s},
                        {"time_limit_cpu", o.gtsp.cpu_time},
                        {"min_time_per_cluster_s", o.gtsp.min_time_per_cluster_s},
                        {"max_iterations", o.gtsp.max_iterations},
                        {"iterations_per_cluster", o.gtsp.iterations_per_cluster},
                        {"min_iterations", o.gtsp.min_iterations},
                        {"stagnation_iterations", o.gtsp.stagnation_iterations},
                        {"stagnation_per_cluster", o.gtsp.stagnation_per_cluster},
                        {"motion_feedback", o.motion_feedback_rounds}}},
                      {"motion",
                       {{"margin_m", o.motion.path.margin_m},
                        {"arm_accel", o.arm_accel},
                        {"prismatic_accel", o.prismatic_accel}}},
                      {"robot", robot}};
  return j.dump();
}

}  // namespace manitour::plan
