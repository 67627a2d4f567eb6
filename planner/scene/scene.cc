#include "planner/scene/scene.h"

#include <cmath>
#include <limits>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/scene/yaml_fields.h"

namespace manitour::scene {

namespace {

using internal::MapFields;
using internal::Where;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxCount = 1000000;
constexpr int kMaxTaskCount = 100000000;  // tasks.max_count: beyond this the 1 GiB input cap binds
constexpr double kMaxWorkspaceM = 1000;   // |x|, |y|, |z| of a pose in the world (m)

Eigen::Vector3d ToVector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// pose: {xyz: [x, y, z], rpy: [r, p, y]} or {xyz, quat: [w, x, y, z]}; every key optional.
Eigen::Isometry3d ReadPose(const YAML::Node& node, const Where& where) {
  MapFields fields(node, where, {"xyz", "rpy", "quat"});
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (YAML::Node n = fields.Optional("xyz")) {
    xyz = ToVector3(ReadNumberList(n, fields.Child("xyz"), 3));
    // The robot drives to the part: a pose beyond the workspace would plan a drive of days.
    for (size_t i = 0; i < 3; ++i) {
      if (std::abs(xyz[static_cast<Eigen::Index>(i)]) > kMaxWorkspaceM) {
        const Where item{where.file, fields.Child("xyz").key + "[" + std::to_string(i) + "]"};
        ReadDouble(n[i], item, -kMaxWorkspaceM, kMaxWorkspaceM);
      }
    }
  }
  YAML::Node rpy_node = fields.Optional("rpy");
  YAML::Node quat_node = fields.Optional("quat");
  if (rpy_node && quat_node) {
    internal::Fail(fields.Child("quat"), quat_node, "expected either 'rpy' or 'quat', found both");
  }
  if (quat_node) {
    const std::vector<double> q = ReadNumberList(quat_node, fields.Child("quat"), 4);
    Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    if (!(quat.norm() > 1e-12)) {
      internal::Fail(fields.Child("quat"), quat_node,
                     "expected a non-zero quaternion [w, x, y, z]");
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = quat.normalized().toRotationMatrix();
    X.translation() = xyz;
    return X;
  }
  if (rpy_node) rpy = ToVector3(ReadNumberList(rpy_node, fields.Child("rpy"), 3));
  return tasks::PoseFromXyzRpy(xyz, rpy);  // URDF convention, R = Rz·Ry·Rx
}

void ReadRobot(const YAML::Node& node, const Where& where, const std::filesystem::path& base,
               RobotSpec* robot) {
  MapFields f(node, where, {"urdf", "tool_frame", "start", "fold", "package_path"});
  robot->urdf = internal::ReadPath(f.Required("urdf"), f.Child("urdf"), base);
  if (YAML::Node n = f.Optional("tool_frame"))
    robot->tool_frame = ReadString(n, f.Child("tool_frame"));
  if (YAML::Node n = f.Optional("start")) robot->start = ReadNumberList(n, f.Child("start"));
  if (YAML::Node n = f.Optional("fold")) robot->fold = ReadNumberList(n, f.Child("fold"));
  if (YAML::Node n = f.Optional("package_path")) {
    const Where w = f.Child("package_path");
    if (n.IsSequence()) {
      for (const YAML::Node& item : n)
        robot->package_path.push_back(internal::ReadPath(item, w, base));
    } else {
      robot->package_path.push_back(internal::ReadPath(n, w, base));
    }
  }
}

void ReadPart(const YAML::Node& node, const Where& where, const std::filesystem::path& base,
              PartSpec* part) {
  MapFields f(node, where, {"mesh", "pose", "scale"});
  part->mesh = internal::ReadPath(f.Required("mesh"), f.Child("mesh"), base);
  if (YAML::Node n = f.Optional("pose")) part->X_WP = ReadPose(n, f.Child("pose"));
  if (YAML::Node n = f.Optional("scale"))
    part->scale = ReadDouble(n, f.Child("scale"), 0, kInf, true);
}

void ReadTasks(const YAML::Node& node, const Where& where, const std::filesystem::path& base,
               TasksSpec* tasks) {
  MapFields f(node, where, {"file", "kind", "max_count"});
  tasks->file = internal::ReadPath(f.Required("file"), f.Child("file"), base);
  if (YAML::Node n = f.Optional("kind")) {
    tasks->kind =
        ReadChoice(n, f.Child("kind"), {"axis", "pose"}) == 0 ? TaskKind::kAxis : TaskKind::kPose;
  }
  if (YAML::Node n = f.Optional("max_count")) {
    tasks->max_count = static_cast<size_t>(ReadInt32(n, f.Child("max_count"), 1, kMaxTaskCount));
  }
}

Obstacle ReadObstacle(const YAML::Node& node, const Where& where, const std::filesystem::path& base,
                      size_t index) {
  MapFields f(node, where, {"box", "mesh", "name", "pose", "scale"});
  Obstacle obstacle;
  obstacle.name = "obstacle_" + std::to_string(index);
  YAML::Node box = f.Optional("box");
  YAML::Node mesh = f.Optional("mesh");
  if (box && mesh)
    internal::Fail(f.Child("mesh"), mesh, "expected either 'box' or 'mesh', found both");
  if (!box && !mesh) internal::Fail(where, node, "expected a 'box' or a 'mesh' key, found neither");
  if (box) {
    obstacle.shape = Obstacle::Shape::kBox;
    const std::vector<double> size = ReadNumberList(box, f.Child("box"), 3);
    for (int i = 0; i < 3; ++i) {
      if (!(size[i] > 0)) {
        internal::Fail(f.Child("box"), box,
                       "expected 3 positive side lengths (m), found " + internal::Describe(box[i]) +
                           " at index " + std::to_string(i));
      }
    }
    obstacle.size_m = ToVector3(size);
  } else {
    obstacle.shape = Obstacle::Shape::kMesh;
    obstacle.mesh = internal::ReadPath(mesh, f.Child("mesh"), base);
  }
  if (YAML::Node n = f.Optional("name")) obstacle.name = ReadString(n, f.Child("name"));
  if (YAML::Node n = f.Optional("pose")) obstacle.X_WO = ReadPose(n, f.Child("pose"));
  if (YAML::Node n = f.Optional("scale")) {
    if (box) internal::Fail(f.Child("scale"), n, "expected no scale on a box (give its sizes)");
    obstacle.scale = ReadDouble(n, f.Child("scale"), 0, kInf, true);
  }
  return obstacle;
}

void ReadMetric(const YAML::Node& node, const Where& where, const std::filesystem::path& base,
                MetricSpec* metric, bool* rotation_given) {
  MapFields f(node, where,
              {"k_tasks", "k_config", "k_base", "arm", "profile", "rotation", "calibration"});
  if (YAML::Node n = f.Optional("k_tasks"))
    metric->k_tasks = ReadDouble(n, f.Child("k_tasks"), 0, kInf);
  if (YAML::Node n = f.Optional("k_config"))
    metric->k_config = ReadDouble(n, f.Child("k_config"), 0, kInf);
  if (YAML::Node n = f.Optional("k_base"))
    metric->k_base = ReadDouble(n, f.Child("k_base"), 0, kInf);
  if (YAML::Node n = f.Optional("arm")) {
    metric->arm =
        ReadChoice(n, f.Child("arm"), {"max", "l2"}) == 0 ? ArmMetric::kMax : ArmMetric::kL2;
  }
  if (YAML::Node n = f.Optional("profile")) {
    metric->profile = ReadChoice(n, f.Child("profile"), {"velocity", "trapezoid"}) == 0
                          ? TimeProfile::kVelocity
                          : TimeProfile::kTrapezoid;
  }
  if (YAML::Node n = f.Optional("rotation")) {
    metric->rotation = ReadChoice(n, f.Child("rotation"), {"axis", "full"}) == 0
                           ? RotationDistance::kAxis
                           : RotationDistance::kFull;
    *rotation_given = true;
  }
  if (YAML::Node n = f.Optional("calibration")) {
    metric->calibration = internal::ReadPath(n, f.Child("calibration"), base);
  }
}

void ReadIsodata(const YAML::Node& node, const Where& where, IsodataSpec* iso) {
  MapFields f(node, where, {"k_init", "n_min", "i_max", "sigma_max", "l_min", "p_max", "alpha"});
  if (YAML::Node n = f.Optional("k_init"))
    iso->k_init = ReadInt32(n, f.Child("k_init"), 1, kMaxCount);
  if (YAML::Node n = f.Optional("n_min")) iso->n_min = ReadInt32(n, f.Child("n_min"), 1, kMaxCount);
  if (YAML::Node n = f.Optional("i_max")) iso->i_max = ReadInt32(n, f.Child("i_max"), 1, kMaxCount);
  if (YAML::Node n = f.Optional("sigma_max"))
    iso->sigma_max_m = ReadDouble(n, f.Child("sigma_max"), 0, kInf, true);
  if (YAML::Node n = f.Optional("l_min")) iso->l_min_m = ReadDouble(n, f.Child("l_min"), 0, kInf);
  if (YAML::Node n = f.Optional("p_max")) iso->p_max = ReadInt32(n, f.Child("p_max"), 0, kMaxCount);
  if (YAML::Node n = f.Optional("alpha")) {
    iso->alpha = ReadDouble(n, f.Child("alpha"), 0, 1, true);
    if (iso->alpha >= 1)
      internal::Fail(f.Child("alpha"), n, "expected a number in (0, 1), found 1");
  }
}

void ReadPlanner(const YAML::Node& node, const Where& where, PlannerSpec* planner) {
  MapFields f(node, where, {"ik_branches", "time_limit_s", "threads", "motion_feedback"});
  if (YAML::Node n = f.Optional("ik_branches"))
    planner->ik_branches = ReadInt32(n, f.Child("ik_branches"), 1, 64);
  if (YAML::Node n = f.Optional("time_limit_s"))
    planner->time_limit_s = ReadDouble(n, f.Child("time_limit_s"), 0, kInf, true);
  if (YAML::Node n = f.Optional("threads"))
    planner->threads = ReadInt32(n, f.Child("threads"), 0, 1024);
  if (YAML::Node n = f.Optional("motion_feedback")) {
    planner->motion_feedback = ReadInt32(n, f.Child("motion_feedback"), 0, 100);
  }
}

}  // namespace

Scene ParseScene(const std::string& yaml_text, const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(
        AtLine(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "invalid YAML: " + e.msg));
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError(file + ": empty scene file");
  if (!root.IsMap()) {
    throw InputError(file + ": expected a map of scene keys at the top level, found " +
                     internal::Describe(root));
  }

  Scene scene;
  scene.file = path;
  scene.dir = path.parent_path();
  const std::filesystem::path& base = scene.dir;
  MapFields f(root, Where{file, ""},
              {"robot", "part", "tasks", "obstacles", "tool", "metric", "isodata", "n_config",
               "seed", "planner"});
  ReadRobot(f.Required("robot"), f.Child("robot"), base, &scene.robot);
  ReadPart(f.Required("part"), f.Child("part"), base, &scene.part);
  ReadTasks(f.Required("tasks"), f.Child("tasks"), base, &scene.tasks);
  if (YAML::Node n = f.Optional("obstacles")) {
    const Where where = f.Child("obstacles");
    if (n.IsNull()) {
      // `obstacles:` with nothing after it: no obstacles.
    } else if (!n.IsSequence()) {
      internal::Fail(where, n, "expected a list of obstacles, found " + internal::Describe(n));
    } else {
      for (size_t i = 0; i < n.size(); ++i) {
        const Where item{file, where.key + "[" + std::to_string(i) + "]"};
        scene.obstacles.push_back(ReadObstacle(n[i], item, base, i));
      }
    }
  }
  if (YAML::Node n = f.Optional("tool")) {
    MapFields tool(n, f.Child("tool"), {"standoff"});
    if (YAML::Node s = tool.Optional("standoff")) {
      scene.tool.standoff_m = ReadDouble(s, tool.Child("standoff"), 0, kInf);
    }
  }
  bool rotation_given = false;
  if (YAML::Node n = f.Optional("metric"))
    ReadMetric(n, f.Child("metric"), base, &scene.metric, &rotation_given);
  if (!rotation_given) {
    scene.metric.rotation =
        scene.tasks.kind == TaskKind::kAxis ? RotationDistance::kAxis : RotationDistance::kFull;
  }
  if (YAML::Node n = f.Optional("isodata")) ReadIsodata(n, f.Child("isodata"), &scene.isodata);
  if (YAML::Node n = f.Optional("n_config"))
    scene.n_config = ReadInt32(n, f.Child("n_config"), 1, 10000);
  if (YAML::Node n = f.Optional("seed")) scene.seed = ReadUint64(n, f.Child("seed"));
  if (YAML::Node n = f.Optional("planner")) ReadPlanner(n, f.Child("planner"), &scene.planner);
  return scene;
}

Scene LoadScene(const std::filesystem::path& path) { return ParseScene(ReadFile(path), path); }

const char* ToString(RotationDistance rotation) {
  return rotation == RotationDistance::kAxis ? "axis" : "full";
}

}  // namespace manitour::scene
