#pragma once
/// @file
/// Checked reading of YAML fields, shared by every YAML reader (scene, tasks, robot metadata,
/// disabled collision pairs): every error is an InputError that names the file, the line and the
/// key path (`part.pose.xyz`), says what was expected and what was found.
/// Maps are read through MapFields, which remembers the keys consumed so that any other key is
/// reported as unknown.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace manitour::yaml {

/// Where a node came from, for messages.
struct Where {
  std::string file;  ///< the file name as the user gave it
  std::string key;   ///< dotted key path, e.g. "isodata.k_init" or "obstacles[1].box"
};

/// Parses YAML text. @throws InputError "FILE:LINE: invalid YAML: …" on a syntax error.
YAML::Node Load(const std::string& text, const std::string& file);

/// The 1-based line of a node, 0 when it has none.
int LineOf(const YAML::Node& node);

/// A map key as text: its scalar, or "?" for a key that is a list or a map.
std::string KeyText(const YAML::Node& key);

/// Throws InputError "FILE:LINE: field 'KEY': MESSAGE" (line of `node` when it has one).
[[noreturn]] void Fail(const Where& where, const YAML::Node& node, const std::string& message);

/// A short description of what a node is, for "found …" in messages.
std::string Describe(const YAML::Node& node);

/// Reads a map node whose keys must be among `known`: the constructor rejects any other key and
/// duplicate keys, before any value is read.
class MapFields {
 public:
  /// @throws InputError when `node` is not a map, has an unknown key or a duplicate key.
  MapFields(const YAML::Node& node, Where where, std::set<std::string> known);

  /// The value of `key`, or an undefined node when absent (test with `IsDefined()`).
  YAML::Node Optional(const std::string& key);
  /// The value of `key`. @throws InputError "missing required key" when absent.
  YAML::Node Required(const std::string& key);
  /// Key path of a child, for nested readers.
  Where Child(const std::string& key) const;

 private:
  YAML::Node node_;
  Where where_;
  std::set<std::string> known_;
};

/// A finite number in [lo, hi] (inclusive unless `lo_open`).
double ReadDouble(const YAML::Node& node, const Where& where, double lo, double hi,
                  bool lo_open = false);
/// An integer in [lo, hi].
int64_t ReadInt(const YAML::Node& node, const Where& where, int64_t lo, int64_t hi);
/// ReadInt for an int field: [lo, hi] within int, so the value fits.
inline int ReadInt32(const YAML::Node& node, const Where& where, int lo, int hi) {
  return static_cast<int>(ReadInt(node, where, lo, hi));
}
/// A non-negative integer that fits 64 bits.
uint64_t ReadUint64(const YAML::Node& node, const Where& where);
/// A non-empty string scalar.
std::string ReadString(const YAML::Node& node, const Where& where);
/// One of `choices` (a string scalar); returns its index.
int ReadChoice(const YAML::Node& node, const Where& where, const std::vector<std::string>& choices);
/// A list of finite numbers; `size` 0 means any non-empty length.
std::vector<double> ReadNumberList(const YAML::Node& node, const Where& where, size_t size = 0);
/// A path string, resolved against `base` when relative.
std::filesystem::path ReadPath(const YAML::Node& node, const Where& where,
                               const std::filesystem::path& base);

}  // namespace manitour::yaml
