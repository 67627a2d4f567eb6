#include "planner/robot/model_info.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/yaml_fields.h"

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

[[noreturn]] void Fail(const std::filesystem::path& path, const YAML::Node& node,
                       const std::string& msg) {
  throw InputError(AtLine(path.string(), node.Mark().line + 1, msg));
}

std::string Scalar(const std::filesystem::path& path, const YAML::Node& node,
                   const std::string& what) {
  if (!node.IsScalar())
    Fail(path, node, what + ": expected a string, found " + yaml::Describe(node));
  return node.Scalar();
}

// A map key: a name, not a list or a map (`[a, b]: x` is valid YAML). `in` names the map ("" for
// the top level).
std::string Key(const std::filesystem::path& path, const YAML::Node& key, const std::string& in) {
  if (!key.IsScalar()) {
    Fail(path, key,
         (in.empty() ? "" : in + ": ") + "expected a key name, found " + yaml::Describe(key));
  }
  return key.Scalar();
}

double Number(const std::filesystem::path& path, const YAML::Node& node, const std::string& what) {
  try {
    if (node.IsScalar()) return node.as<double>();
  } catch (const YAML::Exception&) {
  }
  Fail(path, node, what + ": expected a number, found " + yaml::Describe(node));
}

// ---- Tool (issue 11)
// -------------------------------------------------------------------------------- `tool:
// {working_point: {offset: m} | {link: NAME}, length: m}`.
ToolInfo ReadTool(const std::filesystem::path& path, const YAML::Node& node) {
  if (!node.IsMap()) Fail(path, node, "tool: expected a mapping {working_point, length}");
  ToolInfo tool;
  tool.given = true;
  for (const auto& kv : node) {
    const std::string key = Key(path, kv.first, "tool");
    const YAML::Node& value = kv.second;
    if (key == "working_point") {
      if (!value.IsMap() || value.size() != 1) {
        Fail(path, value, "tool.working_point: expected {offset: m} or {link: NAME}");
      }
      const std::string kind = Key(path, value.begin()->first, "tool.working_point");
      const YAML::Node v = value.begin()->second;  // a copy: the iterator's value is a temporary
      if (kind == "offset") {
        tool.working_offset_m = Number(path, v, "tool.working_point.offset");
        if (!(tool.working_offset_m >= 0) || !std::isfinite(tool.working_offset_m)) {
          Fail(path, v, "tool.working_point.offset: expected a number >= 0 (m)");
        }
      } else if (kind == "link") {
        tool.working_link = Scalar(path, v, "tool.working_point.link");
      } else {
        Fail(path, value.begin()->first,
             "tool.working_point: unknown key '" + kind + "' (expected offset or link)");
      }
    } else if (key == "length") {
      tool.length_m = Number(path, value, "tool.length");
      if (!(tool.length_m >= 0) || !std::isfinite(tool.length_m)) {
        Fail(path, value, "tool.length: expected a number >= 0 (m)");
      }
    } else {
      Fail(path, kv.first, "unknown key 'tool." + key + "' (expected working_point, length)");
    }
  }
  return tool;
}
// ---- end of the tool block ----------------------------------------------------------------------

}  // namespace

std::vector<DisabledCollision> ParseDisabledCollisions(const std::string& text,
                                                       const std::string& source) {
  // A map {robot, disabled_collisions: [...]} (disabled_pairs is accepted for the list too), or the
  // list alone. Each entry: [link_a, link_b], [link_a, link_b, reason] or {link1, link2, reason}.
  static const std::vector<std::string> kReasons = {"rigid", "adjacent", "never", "default",
                                                    "menagerie"};
  const YAML::Node doc = yaml::Load(text, source);
  if (!doc.IsDefined() || doc.IsNull()) {
    throw InputError(source +
                     ": empty file: expected a key 'disabled_collisions' with a list of pairs");
  }
  yaml::Where where{source, "disabled_collisions"};
  if (doc.IsMap()) {
    yaml::MapFields top(doc, yaml::Where{source, ""},
                        {"robot", "disabled_collisions", "disabled_pairs"});
    if (YAML::Node robot = top.Optional("robot")) yaml::ReadString(robot, top.Child("robot"));
    YAML::Node list = top.Optional("disabled_collisions");
    YAML::Node alias = top.Optional("disabled_pairs");
    if (list && alias) {
      yaml::Fail(top.Child("disabled_pairs"), alias,
                 "expected either 'disabled_collisions' or 'disabled_pairs', found both");
    }
    if (alias) where = top.Child("disabled_pairs");
    if (!list && !alias) top.Required("disabled_collisions");
  }
  const YAML::Node items = !doc.IsMap()                 ? doc
                           : doc["disabled_collisions"] ? doc["disabled_collisions"]
                                                        : doc["disabled_pairs"];
  if (items.IsNull()) return {};
  if (!items.IsSequence())
    yaml::Fail(where, items, "expected a list of pairs, found " + yaml::Describe(items));
  std::vector<DisabledCollision> out;
  for (size_t i = 0; i < items.size(); ++i) {
    const YAML::Node entry = items[i];
    const yaml::Where item{source, where.key + "[" + std::to_string(i) + "]"};
    DisabledCollision pair;
    // (A YAML::Node is not assigned to: Node::operator= writes through to the node it refers to.)
    auto reason = [&](const YAML::Node& node) {
      return kReasons[static_cast<size_t>(
          yaml::ReadChoice(node, {source, item.key + ".reason"}, kReasons))];
    };
    if (entry.IsMap()) {
      yaml::MapFields f(entry, item, {"link1", "link2", "reason"});
      pair.link_a = yaml::ReadString(f.Required("link1"), f.Child("link1"));
      pair.link_b = yaml::ReadString(f.Required("link2"), f.Child("link2"));
      if (const YAML::Node r = f.Optional("reason")) pair.reason = reason(r);
    } else if (entry.IsSequence() && (entry.size() == 2 || entry.size() == 3)) {
      pair.link_a = yaml::ReadString(entry[0], {source, item.key + "[0]"});
      pair.link_b = yaml::ReadString(entry[1], {source, item.key + "[1]"});
      if (entry.size() == 3) pair.reason = reason(entry[2]);
    } else {
      yaml::Fail(item, entry,
                 "expected a disabled pair [link_a, link_b] or [link_a, link_b, reason], found " +
                     yaml::Describe(entry));
    }
    if (pair.link_a == pair.link_b) {
      yaml::Fail(item, entry, "expected two different links, found '" + pair.link_a + "' twice");
    }
    out.push_back(pair);
  }
  return out;
}

std::vector<DisabledCollision> LoadDisabledCollisions(const std::filesystem::path& path) {
  return ParseDisabledCollisions(ReadFile(path), path.string());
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
    const std::string key = Key(path, kv.first, "");
    const YAML::Node& value = kv.second;
    if (key == "urdf") {
      info.urdf = dir / Scalar(path, value, "urdf");
      has_urdf = true;
    } else if (key == "tool_frame") {
      info.tool_frame = Scalar(path, value, "tool_frame");
    } else if (key == "collision") {
      info.collision = dir / Scalar(path, value, "collision");
    } else if (key == "base_joints") {
      if (!value.IsSequence() || value.size() != 3)
        Fail(path, value, "base_joints: expected 3 names");
      for (const YAML::Node& n : value) info.base_joints.push_back(Scalar(path, n, "base_joints"));
    } else if (key == "named_poses") {
      if (!value.IsMap())
        Fail(path, value, "named_poses: expected a mapping name -> {joint: value}");
      for (const auto& pose : value) {
        const std::string name = Key(path, pose.first, "named_poses");
        if (!pose.second.IsMap())
          Fail(path, pose.second, "named_poses." + name + ": expected a mapping");
        auto& joints = info.named_poses[name];
        for (const auto& jv : pose.second) {
          const std::string joint = Key(path, jv.first, "named_poses." + name);
          joints[joint] = Number(path, jv.second, "named_poses." + name + "." + joint);
        }
      }
    } else if (key == "tool") {
      info.tool = ReadTool(path, value);
    } else if (key == "package_path") {
      // One folder or a list of folders, relative to this file.
      if (value.IsScalar()) {
        info.package_path.push_back(dir / Scalar(path, value, "package_path"));
      } else if (value.IsSequence()) {
        for (const YAML::Node& n : value)
          info.package_path.push_back(dir / Scalar(path, n, "package_path"));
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
               "' (expected urdf, tool_frame, tool, collision, base_joints, named_poses, "
               "package_path, inertia)");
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
      throw InputError("named pose '" + name + "': joint '" + joint +
                       "' is not in the chain of robot '" + model.name() + "'");
    }
    q[i] = value;
  }
  return q;
}

}  // namespace manitour::robot
