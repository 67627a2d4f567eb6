#pragma once
/// @file
/// The robot's disabled collision pairs (adjacent links and pairs that never collide, MoveIt's
/// SRDF `disable_collisions`), read from the small file kept next to the URDF. The converter turns
/// them into MJCF `<exclude>` elements, so self-collision checks skip them.

#include <string>
#include <utility>
#include <vector>

namespace manitour::sim {

using LinkPair = std::pair<std::string, std::string>;

/// Reads disabled pairs from `path`. Two formats are accepted:
/// - SRDF-like XML: `<disable_collisions link1="a" link2="b" reason="Adjacent"/>` elements;
/// - YAML: a list of pairs, either `[a, b]`, `[a, b, reason]` or `{link1: a, link2: b}`, at the
///   top level or under the key `disabled_collisions` (or `disabled_pairs`, or the only list).
/// @throws InputError naming the file (and line for YAML) for anything else.
std::vector<LinkPair> ReadDisabledPairs(const std::string& path);

/// Same, from text; `source` names it in errors.
std::vector<LinkPair> ParseDisabledPairs(const std::string& text, const std::string& source);

}  // namespace manitour::sim
