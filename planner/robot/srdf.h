#pragma once
/// @file
/// Disabled collision pairs from a MoveIt SRDF (`<disable_collisions link1="a" link2="b"
/// reason="Adjacent"/>`), as robot makers ship them in their `*_moveit_config` packages, and the
/// one reader of a disabled-pairs file that the planner and the simulator share.

#include <filesystem>
#include <string>
#include <vector>

#include "planner/robot/model_info.h"

namespace manitour::robot {

/// The disable_collisions elements of SRDF text (other elements are ignored); `source` names it in
/// errors. Reasons are lower-cased ("Adjacent" → "adjacent"). @throws InputError naming the source
/// and line of an element without link1 or link2, or an unterminated one.
std::vector<DisabledCollision> ParseSrdfDisabledCollisions(const std::string& text,
                                                           const std::string& source);

/// Reads a disabled-pairs file: an SRDF (XML, the file's first character is '<') or manitour's
/// YAML format (LoadDisabledCollisions, documented in models/tiago/tiago.collision.yaml).
/// @throws InputError naming the file (and line) when it cannot be read or is malformed.
std::vector<DisabledCollision> ReadDisabledCollisions(const std::filesystem::path& path);

}  // namespace manitour::robot
