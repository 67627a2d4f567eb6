#include "planner/robot/model_info.h"

#include <yaml-cpp/yaml.h>

#include <set>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"

namespace manitour::robot {
namespace {

YAML::Node LoadYaml(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(AtLine(path.string(), e.mark.line + 1, "not valid YAML: " + e.msg));
  }
}

[[noreturn]] void Fail(const std::filesystem::path& path, const YAML::Node& node, const std::string& msg) {
  throw InputError(AtLine(path.string(), node.Mark().line + 1, msg));
}

std::string Scalar(const std::filesystem::path& path, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) Fail(path, node, what + ": expected a string");
  return node.as<std::string>();
}

double Number(const std::filesystem::path& path, const YAML::Node& node, const std::string& what) {
  try {
    if (node.IsScalar()) return node.as<double>();
  } catch (const YAML::Exception&) {
  }
  Fail(path, node, what + ": expected a number, found '" + (node.IsScalar() ? node.Scalar() : "?") + "'");
}

}  // namespace

std::vector<DisabledCollision> LoadDisabledCollisions(const std::filesystem::path& path) {
  const YAML::Node root = LoadYaml(path);
  if (!root.IsMap()) Fail(path, root, "expected a mapping with 'disabled_collisions'");
  std::vector<DisabledCollision> out;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "robot") continue;
    if (key != "disabled_collisions") {
      Fail(path, kv.first, "unknown key '" + key + "' (expected robot, disabled_collisions)");
    }
    if (!kv.second.IsSequence()) Fail(path, kv.second, "disabled_collisions: expected a list");
    for (const YAML::Node& entry : kv.second) {
      if (!entry.IsSequence() || entry.size() < 2 || entry.size() > 3) {
        Fail(path, entry, "disabled_collisions: expected [link_a, link_b, reason]");
      }
      DisabledCollision pair;
      pair.link_a = Scalar(path, entry[0], "link_a");
      pair.link_b = Scalar(path, entry[1], "link_b");
      if (entry.size() == 3) pair.reason = Scalar(path, entry[2], "reason");
      out.push_back(pair);
    }
  }
  return out;
}

bool IsDisabled(const std::vector<DisabledCollision>& pairs, const std::string& a,
                const std::string& b) {
  for (const DisabledCollision& p : pairs) {
    if ((p.link_a == a && p.link_b == b) || (p.link_a == b && p.link_b == a)) return true;
  }
  return false;
}

ModelInfo LoadModelInfo(const std::filesystem::path& path) {
  const YAML::Node root = LoadYaml(path);
  if (!root.IsMap()) Fail(path, root, "expected a mapping with 'urdf'");
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  ModelInfo info;
  bool has_urdf = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& value = kv.second;
    if (key == "urdf") {
      info.urdf = dir / Scalar(path, value, "urdf");
      has_urdf = true;
    } else if (key == "tool_frame") {
      info.tool_frame = Scalar(path, value, "tool_frame");
    } else if (key == "collision") {
      info.collision = dir / Scalar(path, value, "collision");
    } else if (key == "base_joints") {
      if (!value.IsSequence() || value.size() != 3) Fail(path, value, "base_joints: expected 3 names");
      for (const YAML::Node& n : value) info.base_joints.push_back(Scalar(path, n, "base_joints"));
    } else if (key == "named_poses") {
      if (!value.IsMap()) Fail(path, value, "named_poses: expected a mapping name -> {joint: value}");
      for (const auto& pose : value) {
        const std::string name = pose.first.as<std::string>();
        if (!pose.second.IsMap()) Fail(path, pose.second, "named_poses." + name + ": expected a mapping");
        auto& joints = info.named_poses[name];
        for (const auto& jv : pose.second) {
          const std::string joint = jv.first.as<std::string>();
          joints[joint] = Number(path, jv.second, "named_poses." + name + "." + joint);
        }
      }
    } else if (key == "package_path") {
      // One folder or a list of folders, relative to this file.
      if (value.IsScalar()) {
        info.package_path.push_back(dir / Scalar(path, value, "package_path"));
      } else if (value.IsSequence()) {
        for (const YAML::Node& n : value) info.package_path.push_back(dir / Scalar(path, n, "package_path"));
      } else {
        Fail(path, value, "package_path: expected a folder or a list of folders");
      }
    } else if (key == "inertia") {
      const std::string policy = Scalar(path, value, "inertia");
      if (policy != "repair" && policy != "error") {
        Fail(path, value, "inertia: expected repair or error, found '" + policy + "'");
      }
      info.inertia = policy == "error" ? InertiaPolicy::kError : InertiaPolicy::kRepair;
    } else {
      Fail(path, kv.first,
           "unknown key '" + key +
               "' (expected urdf, tool_frame, collision, base_joints, named_poses, package_path, "
               "inertia)");
    }
  }
  if (!has_urdf) Fail(path, root, "missing key 'urdf'");
  return info;
}

Eigen::VectorXd NamedPose(const RobotModel& model, const ModelInfo& info, const std::string& name) {
  const auto it = info.named_poses.find(name);
  if (it == info.named_poses.end()) {
    std::string known;
    for (const auto& kv : info.named_poses) known += (known.empty() ? "" : ", ") + kv.first;
    throw InputError("unknown named pose '" + name + "' (known: " + known + ")");
  }
  Eigen::VectorXd q = model.Neutral();
  for (const auto& [joint, value] : it->second) {
    const int i = model.JointIndex(joint);
    if (i < 0) {
      throw InputError("named pose '" + name + "': joint '" + joint + "' is not in the chain of robot '" +
                       model.name() + "'");
    }
    q[i] = value;
  }
  return q;
}

}  // namespace manitour::robot
