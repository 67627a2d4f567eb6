// manitour robot check URDF: the chain, limits, tool frame, base joints, repaired inertias and the
// self-collision pairs in contact at the home pose (candidates to disable), and a rendered still.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "sim/robot_check.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

nlohmann::json Limit(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json JointsJson(const std::vector<sim::CheckedJoint>& joints) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& j : joints) {
    out.push_back({{"name", j.name},
                   {"type", j.type},
                   {"lower", Limit(j.lower)},
                   {"upper", Limit(j.upper)},
                   {"velocity", j.velocity},
                   {"effort", j.effort}});
  }
  return out;
}

void PrintJoints(const std::vector<sim::CheckedJoint>& joints) {
  for (const auto& j : joints) {
    const bool prismatic = j.type == "prismatic";
    const char* unit = prismatic ? "m" : "rad";
    std::string range = "unbounded";
    if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.4g .. %.4g %s", j.lower, j.upper, unit);
      range = buf;
    }
    std::printf("    %-24s %-10s %-24s %7.3g %s/s  %7.3g %s\n", j.name.c_str(), j.type.c_str(),
                range.c_str(), j.velocity, unit, j.effort, prismatic ? "N" : "N m");
  }
}

int RunRobotCheck(int argc, char** argv) {
  CLI::App app(
      "Checks a robot description before planning with it: prints the kinematic chain to "
      "the tool frame (joint types, position and velocity limits), the tool frame, the base "
      "joints, the links whose inertia is repaired, and the self-collision pairs in contact "
      "at the home pose that are not disabled, as disabled-pairs entries to paste into the "
      "robot's collision file. Optionally renders the robot at that pose.",
      argv[0]);
  sim::RobotCheckOptions options;
  bool json = false;
  app.add_option("URDF", options.urdf_path, "the robot's URDF")->required();
  app.add_option("--tool-frame", options.tool_frame,
                 "tool frame link (default: the metadata's, else tool_tip, else the end of the "
                 "longest chain)");
  app.add_option("--metadata", options.model_info_path,
                 "robot metadata YAML (default <urdf stem>.yaml beside the URDF)");
  app.add_option("--pairs", options.pairs_path,
                 "disabled collision pairs, SRDF or YAML (default: the metadata's collision file)");
  app.add_option(
         "--package-path", options.package_path,
         "folders holding the packages of package:// URIs (searched before ROS_PACKAGE_PATH "
         "and AMENT_PREFIX_PATH)")
      ->expected(1, 64);
  app.add_option("--pose", options.pose, "named pose to check and render")->capture_default_str();
  app.add_option("--render", options.render_png, "render the robot at the pose into this PNG");
  app.add_option("--width", options.render.width, "render width (pixels)")->capture_default_str();
  app.add_option("--height", options.render.height, "render height (pixels)")
      ->capture_default_str();
  app.add_flag("--fast", options.render.fast, "render without MSAA, shadows or reflections");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);

  const sim::RobotCheckResult r = sim::CheckRobot(options);
  const std::string yaml = sim::ContactsAsDisabledPairsYaml(r);
  if (!json) {
    for (const auto& w : r.warnings) std::fprintf(stderr, "manitour: warning: %s\n", w.c_str());
  }
  if (json) {
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& c : r.contacts) {
      contacts.push_back({{"link_a", c.link_a}, {"link_b", c.link_b}, {"depth_m", c.depth_m}});
    }
    nlohmann::json out = {{"robot", r.robot_name},
                          {"urdf", r.urdf_path},
                          {"metadata", r.model_info_path},
                          {"pairs", r.pairs_path},
                          {"root_link", r.root_link},
                          {"base_joints", r.base_joints},
                          {"tool_frame", r.tool_frame},
                          {"tool_frame_source", r.tool_frame_source},
                          {"chain", JointsJson(r.chain)},
                          {"off_chain", JointsJson(r.off_chain)},
                          {"links", r.links},
                          {"links_with_collision", r.links_with_collision},
                          {"disabled_pairs", r.disabled_pairs},
                          {"repaired_inertia_links", r.repaired_inertia_links},
                          {"warnings", r.warnings},
                          {"pose", r.pose},
                          {"joint_names", r.joint_names},
                          {"q", std::vector<double>(r.q.data(), r.q.data() + r.q.size())},
                          {"contacts", contacts},
                          {"candidates_yaml", yaml}};
    if (!options.render_png.empty())
      out["render"] = {{"out", options.render_png}, {"render_ms", r.render_ms}};
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("robot %s (%s)\n", r.robot_name.c_str(), r.urdf_path.c_str());
  std::printf("  metadata     %s\n",
              r.model_info_path.empty() ? "none" : r.model_info_path.c_str());
  std::printf("  links        %d (%d with collision geometry); root %s\n", r.links,
              r.links_with_collision, r.root_link.c_str());
  if (r.base_joints.empty()) {
    std::printf("  base         fixed\n");
  } else {
    std::string names;
    for (const auto& b : r.base_joints) names += (names.empty() ? "" : ", ") + b;
    std::printf("  base         planar joints %s (added by manitour at %s)\n", names.c_str(),
                r.root_link.c_str());
  }
  std::printf("  tool frame   %s (%s)\n", r.tool_frame.c_str(), r.tool_frame_source.c_str());
  std::printf("  chain        %zu joints, root to %s:\n", r.chain.size(), r.tool_frame.c_str());
  PrintJoints(r.chain);
  if (r.off_chain.empty()) {
    std::printf("  off chain    none\n");
  } else {
    std::printf("  off chain    %zu joints (held at 0 by the planner):\n", r.off_chain.size());
    PrintJoints(r.off_chain);
  }
  std::string repaired;
  for (const auto& l : r.repaired_inertia_links) repaired += (repaired.empty() ? "" : ", ") + l;
  std::printf("  inertia      %s\n",
              repaired.empty() ? "every link valid" : ("repaired on " + repaired).c_str());
  std::printf("  disabled     %d pairs (%s)\n", r.disabled_pairs,
              r.pairs_path.empty() ? "no disabled-pairs file" : r.pairs_path.c_str());
  std::printf("  pose         %s\n", r.pose.c_str());
  if (r.contacts.empty()) {
    std::printf("  contacts     no self-collision at %s\n", r.pose.c_str());
  } else {
    std::printf(
        "  contacts     %zu pairs in contact at %s and not disabled; candidates to "
        "disable:\n\n%s\n",
        r.contacts.size(), r.pose.c_str(), yaml.c_str());
  }
  if (!options.render_png.empty()) {
    std::printf("  wrote %s (%dx%d, frame %.1f ms)\n", options.render_png.c_str(),
                options.render.width, options.render.height, r.render_ms);
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND("robot check",
                 "check a robot description: chain, limits, tool frame, contacts at home, render",
                 RunRobotCheck);

}  // namespace manitour::tools
