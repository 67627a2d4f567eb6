#pragma once
/// @file
/// The one urdfdom entry point of manitour (the planner's RobotModel and the simulator's URDF →
/// MJCF converter both parse through it). urdfdom reports why it rejects a file only through
/// console_bridge, whose output handler is process-wide: the parse runs under one lock with a
/// handler that keeps the first error (or else the first warning), so the InputError quotes it.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace manitour::robot {

/// Parses URDF text. `source` names it in the message (usually the file path).
/// @throws InputError "SOURCE: not a valid URDF (expected a <robot> with links and joints): REASON"
///   when urdfdom rejects it (REASON is urdfdom's own), or when it has no root link.
urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& urdf_xml, const std::string& source);

}  // namespace manitour::robot
