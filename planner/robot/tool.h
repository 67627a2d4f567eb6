#pragma once
/// @file
/// The tool's working point (issue 11: the tool belongs to the robot). The robot's metadata
/// (model_info.h, `tool:`) says where the tool works — the closed fingertips of a gripper, the tip
/// of a drill — relative to the tool frame; a scene's `tool.standoff` is the clearance of that
/// point from the task, so that a scene written without a `tool:` key keeps the tool out of the
/// part on any robot that describes its tool.
///
/// The planner itself works in the tool frame: its standoff (ConfigGenOptions::standoff_m,
/// Plan::standoff_m) is the distance of the tool frame's origin from the task point, along −X of
/// the task. ToolFrameStandoff converts.

#include <string>

#include "planner/robot/model_info.h"
#include "planner/robot/robot_model.h"

namespace manitour::robot {

/// The scene's default clearance of the working point from the task point (m).
inline constexpr double kDefaultWorkingStandoff = 0.02;

/// Offset (m) of the tool's working point along the X axis of `model`'s tool frame: 0 without
/// metadata (`info` null) or without a `tool:` block. A working point given as an offset along the
/// metadata's tool frame, or as a link, is expressed in the model's tool frame (they may differ
/// when a scene names another tool frame), with the chain at its neutral configuration.
/// @throws InputError if the working link is not in the model, or the working point does not lie on
///         the tool frame's X axis (within 1 mm) or lies behind it.
double WorkingPointOffset(const RobotModel& model, const ModelInfo* info);

/// The planner's standoff of the tool frame (m) for a scene standoff measured from the working
/// point: `standoff_from_working_point_m` + WorkingPointOffset, rounded to the nanometre so that
/// decimal lengths add exactly (0.02 + 0.10 is the same double as 0.12). @throws as
/// WorkingPointOffset.
double ToolFrameStandoff(double standoff_from_working_point_m, const RobotModel& model,
                         const ModelInfo* info);

/// True if link `link` of `model` moves rigidly with the tool frame (its nearest ancestor moved by
/// a chain joint is the tool frame's): it belongs to the tool, like the TIAGo's gripper_link and
/// fingers (their own joints are not in the chain and held at 0). False for unknown names.
bool IsToolLink(const RobotModel& model, const std::string& link);

}  // namespace manitour::robot
