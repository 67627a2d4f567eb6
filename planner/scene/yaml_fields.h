#pragma once
/// @file
/// The scene reader's names for the shared YAML field reader (planner/common/yaml_fields.h).

#include "planner/common/yaml_fields.h"

namespace manitour::scene::internal {

using yaml::Describe;
using yaml::Fail;
using yaml::MapFields;
using yaml::ReadChoice;
using yaml::ReadDouble;
using yaml::ReadInt;
using yaml::ReadNumberList;
using yaml::ReadPath;
using yaml::ReadString;
using yaml::ReadUint64;
using yaml::Where;

}  // namespace manitour::scene::internal
