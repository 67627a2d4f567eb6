#include "planner/robot/tool.h"

#include <algorithm>
#include <cmath>

#include "planner/common/error.h"
#include "planner/robot/kinematics.h"

namespace manitour::robot {
namespace {

// Index of the nearest link at or above `link` that a chain joint moves (-1: none, the root).
int MovingAncestor(const RobotModel& model, int link) {
  const auto& links = model.links();
  for (int i = link; i >= 0; i = links[static_cast<size_t>(i)].parent) {
    if (links[static_cast<size_t>(i)].q_index >= 0) return i;
  }
  return -1;
}

}  // namespace

double WorkingPointOffset(const RobotModel& model, const ModelInfo* info) {
  if (info == nullptr || !info->tool.given) return 0.0;
  const ToolInfo& tool = info->tool;
  // The working point in the metadata's tool frame (or the working link's origin), at neutral q.
  const std::string& frame = tool.working_link.empty() ? info->tool_frame : tool.working_link;
  const int frame_link = model.LinkIndex(frame);
  if (frame_link < 0) {
    throw InputError("robot metadata: tool.working_point: link '" + frame + "' is not in " +
                     model.source());
  }
  if (tool.working_link.empty() && frame == model.tool_frame()) return tool.working_offset_m;
  KinematicsData data(model);
  ForwardKinematics(model, model.Neutral(), &data);
  const Eigen::Isometry3d& X_WF = data.X_WL[static_cast<size_t>(frame_link)];
  const Eigen::Vector3d p_WP =
      X_WF * Eigen::Vector3d(tool.working_link.empty() ? tool.working_offset_m : 0.0, 0, 0);
  const Eigen::Vector3d p_TP = data.X_WT.inverse() * p_WP;
  if (std::hypot(p_TP.y(), p_TP.z()) > 1e-3 || p_TP.x() < -1e-9 ||
      (MovingAncestor(model, frame_link) != MovingAncestor(model, model.tool_link()))) {
    throw InputError("robot metadata: the tool's working point (" + frame +
                     ") is not on the X axis of "
                     "the tool frame '" +
                     model.tool_frame() + "' in front of it, rigidly attached");
  }
  return std::max(0.0, p_TP.x());
}

double ToolFrameStandoff(double standoff_from_working_point_m, const RobotModel& model,
                         const ModelInfo* info) {
  const double sum = standoff_from_working_point_m + WorkingPointOffset(model, info);
  return std::round(sum * 1e9) / 1e9;
}

bool IsToolLink(const RobotModel& model, const std::string& link) {
  const int i = model.LinkIndex(link);
  return i >= 0 && MovingAncestor(model, i) == MovingAncestor(model, model.tool_link());
}

}  // namespace manitour::robot
