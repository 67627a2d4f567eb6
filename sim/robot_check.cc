#include "sim/robot_check.h"

#include <urdf_model/model.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/robot/model_info.h"
#include "planner/robot/robot_model.h"
#include "planner/robot/srdf.h"
#include "planner/robot/urdf_parse.h"
#include "sim/collision_checker.h"
#include "sim/scene.h"

namespace manitour::sim {
namespace {

namespace fs = std::filesystem;

std::string Beside(const std::string& urdf, const std::string& suffix) {
  const fs::path p(urdf);
  const fs::path candidate = p.parent_path() / (p.stem().string() + suffix);
  return fs::exists(candidate) ? candidate.string() : "";
}

bool IsMovable(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
         type == urdf::Joint::PRISMATIC;
}

CheckedJoint FromUrdf(const urdf::Joint& j) {
  CheckedJoint c;
  c.name = j.name;
  c.type = j.type == urdf::Joint::PRISMATIC    ? "prismatic"
           : j.type == urdf::Joint::CONTINUOUS ? "continuous"
                                               : "revolute";
  if (j.type == urdf::Joint::CONTINUOUS) {
    c.lower = -std::numeric_limits<double>::infinity();
    c.upper = std::numeric_limits<double>::infinity();
  } else if (j.limits) {
    c.lower = j.limits->lower;
    c.upper = j.limits->upper;
  }
  if (j.limits) {
    c.velocity = j.limits->velocity;
    c.effort = j.limits->effort;
  }
  return c;
}

// The end of the longest chain: the leaf with the most movable joints above it (then the most
// joints of any kind, then the first in depth-first URDF order).
std::string GuessToolFrame(const urdf::ModelInterface& model) {
  std::string best;
  int best_moving = -1, best_depth = -1;
  struct Item {
    urdf::LinkConstSharedPtr link;
    int moving, depth;
  };
  std::vector<Item> stack{{model.getRoot(), 0, 0}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    if (item.link->child_links.empty() &&
        (item.moving > best_moving || (item.moving == best_moving && item.depth > best_depth))) {
      best = item.link->name;
      best_moving = item.moving;
      best_depth = item.depth;
    }
    for (auto it = item.link->child_links.rbegin(); it != item.link->child_links.rend(); ++it) {
      const bool moving = (*it)->parent_joint && IsMovable((*it)->parent_joint->type);
      stack.push_back({*it, item.moving + (moving ? 1 : 0), item.depth + 1});
    }
  }
  return best;
}

// A camera on the robot's bodies at the pose in `d`.
CameraView RobotView(const Scene& scene, const mjData& d) {
  const mjModel& m = scene.model();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int b = 1; b < m.nbody; ++b) {
    if (scene.Kind(b) != BodyKind::kRobot) continue;
    const Eigen::Vector3d p(d.xpos[3 * b], d.xpos[3 * b + 1], d.xpos[3 * b + 2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  CameraView view;
  view.lookat = 0.5 * (lo + hi);
  view.distance_m = std::max(1.2, 2.2 * (0.5 * (hi - lo).norm() + 0.25));
  view.azimuth_deg = 150.0;
  view.elevation_deg = -14.0;
  return view;
}

}  // namespace

RobotCheckResult CheckRobot(const RobotCheckOptions& options) {
  RobotCheckResult r;
  r.urdf_path = options.urdf_path;
  if (options.urdf_path.empty() || !fs::exists(options.urdf_path)) {
    throw InputError("URDF: file not found: '" + options.urdf_path + "'");
  }
  const std::string urdf_text = ReadFile(options.urdf_path);
  const urdf::ModelInterfaceSharedPtr urdf = robot::ParseUrdf(urdf_text, options.urdf_path);
  r.robot_name = urdf->getName();
  r.root_link = urdf->getRoot()->name;

  r.model_info_path = options.model_info_path.empty() ? Beside(options.urdf_path, ".yaml")
                                                      : options.model_info_path;
  robot::ModelInfo info;
  const bool has_info = !r.model_info_path.empty();
  if (has_info) info = robot::LoadModelInfo(r.model_info_path);

  if (!options.tool_frame.empty()) {
    r.tool_frame = options.tool_frame;
    r.tool_frame_source = "option";
  } else if (has_info) {
    r.tool_frame = info.tool_frame;
    r.tool_frame_source = "metadata";
  } else if (urdf->getLink("tool_tip")) {
    r.tool_frame = "tool_tip";
    r.tool_frame_source = "default";
  } else {
    r.tool_frame = GuessToolFrame(*urdf);
    r.tool_frame_source = "guessed";
  }
  robot::RobotModelOptions mo;
  mo.tool_frame = r.tool_frame;
  const robot::RobotModel model =
      robot::RobotModel::FromUrdfString(urdf_text, mo, options.urdf_path);
  std::set<std::string> on_chain;
  for (const robot::Joint& j : model.joints()) {
    if (j.is_virtual_base) {
      r.base_joints.push_back(j.name);
      continue;
    }
    on_chain.insert(j.name);
    r.chain.push_back(FromUrdf(*urdf->getJoint(j.name)));
  }
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  r.links = static_cast<int>(links.size());
  for (const auto& l : links) r.links_with_collision += l->collision_array.empty() ? 0 : 1;
  // Off-chain joints in URDF (depth-first) order.
  std::vector<urdf::LinkConstSharedPtr> stack{urdf->getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (link->parent_joint && IsMovable(link->parent_joint->type) &&
        !on_chain.count(link->parent_joint->name)) {
      r.off_chain.push_back(FromUrdf(*link->parent_joint));
    }
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      stack.push_back(*it);
  }

  // The MuJoCo model the planner and the replay would use.
  SceneSpec spec;
  spec.urdf_path = options.urdf_path;
  spec.tool_frame = r.tool_frame;
  spec.robot.package_path = options.package_path;
  spec.robot.print_warnings = false;
  if (has_info) ApplyModelInfo(info, &spec.robot);
  r.pairs_path = options.pairs_path;
  if (r.pairs_path.empty() && has_info && !info.collision.empty())
    r.pairs_path = info.collision.string();
  if (r.pairs_path.empty()) r.pairs_path = Beside(options.urdf_path, ".collision.yaml");
  spec.disabled_pairs_path = r.pairs_path;
  if (!r.pairs_path.empty()) {
    r.disabled_pairs = static_cast<int>(robot::ReadDisabledCollisions(r.pairs_path).size());
  }
  const std::shared_ptr<const Scene> scene = Scene::Build(spec);
  r.warnings = scene->robot().warnings;
  r.repaired_inertia_links = scene->robot().repaired_inertia_links;

  // The pose: a named pose of the metadata, or the neutral pose for "home" without one.
  r.joint_names = model.joint_names();
  if (has_info && info.named_poses.count(options.pose)) {
    r.pose = options.pose;
    r.q = robot::NamedPose(model, info, options.pose);
  } else if (options.pose == "home" || options.pose == "neutral") {
    r.pose = "neutral";
    r.q = model.Neutral();
  } else {
    throw InputError("--pose: '" + options.pose + "' is no named pose of " +
                     (has_info ? r.model_info_path : std::string("the robot (no metadata)")));
  }

  const MujocoCollisionChecker checker(scene, r.joint_names);
  std::map<std::pair<std::string, std::string>, double> deepest;
  for (const SceneContact& c : checker.Contacts(r.q, 0.0)) {
    if (c.kind_a != BodyKind::kRobot || c.kind_b != BodyKind::kRobot) continue;
    const auto key = std::minmax(c.body_a, c.body_b);
    double& depth = deepest[{key.first, key.second}];
    depth = std::max(depth, std::max(0.0, -c.distance_m));
  }
  for (const auto& [pair, depth] : deepest) r.contacts.push_back({pair.first, pair.second, depth});
  std::stable_sort(
      r.contacts.begin(), r.contacts.end(),
      [](const LinkContact& a, const LinkContact& b) { return a.depth_m > b.depth_m; });

  if (!options.render_png.empty()) {
    const mjModel& m = scene->model();
    DataPtr d = MakeData(m);
    const std::vector<int> address = scene->QposAddresses(r.joint_names);
    for (size_t i = 0; i < address.size(); ++i)
      d->qpos[address[i]] = r.q[static_cast<Eigen::Index>(i)];
    mj_forward(&m, d.get());
    OffscreenRenderer renderer(m, options.render);
    const CameraView view = RobotView(*scene, *d);
    const auto t0 = std::chrono::steady_clock::now();
    renderer.Render(d.get(), view);
    r.render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    renderer.RenderPng(d.get(), view, options.render_png);
  }
  return r;
}

std::string ContactsAsDisabledPairsYaml(const RobotCheckResult& r) {
  std::string s = "disabled_collisions:\n";
  if (r.contacts.empty()) return s + "  []  # no pair in contact at " + r.pose + "\n";
  for (const LinkContact& c : r.contacts) {
    char depth[64];
    std::snprintf(depth, sizeof(depth), "%.1f mm deep", 1000 * c.depth_m);
    s += "  - [" + c.link_a + ", " + c.link_b + ", default]  # in contact at " + r.pose + ", " +
         depth + "\n";
  }
  return s;
}

}  // namespace manitour::sim
