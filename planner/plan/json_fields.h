#pragma once
/// @file
/// Checked reading of JSON fields for plan.json: every error is an InputError
/// "FILE: field 'PATH': expected …, found …" naming the field by its path (`legs[3].waypoints[0]`),
/// in the user's terms (no library exception text). The JSON counterpart of scene/yaml_fields.h.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace manitour::plan::internal {

/// "a number", "a string", "a list of 3", "an object", "null", "true" …, for "found …".
std::string DescribeJson(const nlohmann::json& value);

/// The text of a JSON parse error in plain words: "line L, column C: <what the parser expected>",
/// without nlohmann's `[json.exception…]` prefix. `text` is the parsed document.
std::string JsonSyntaxError(const nlohmann::json::parse_error& error, const std::string& text);

/// Any other exception of the JSON parser (a number beyond a double: out_of_range 406) in plain
/// words: its message without the `[json.exception…]` prefix.
std::string JsonParserError(const nlohmann::json::exception& error);

/// The JSON document `text` read from `source`. @throws InputError "SOURCE: not valid JSON: …" (in
/// the words of JsonSyntaxError or JsonParserError) when it is not.
nlohmann::json ParseJson(const std::string& text, const std::string& source);

/// A JSON value with the file it came from and its path in it.
class Field {
 public:
  Field(const nlohmann::json& value, std::string source, std::string path)
      : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

  /// Throws InputError "SOURCE: field 'PATH': MESSAGE" ("SOURCE: MESSAGE" at the root).
  [[noreturn]] void Fail(const std::string& message) const;

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }
  bool Has(const std::string& key) const;
  /// A member of an object. @throws InputError when this is not an object or `key` is missing.
  Field At(const std::string& key) const;
  /// The number of items of a list of at most `max_size`. @throws InputError for anything else.
  size_t ListSize(size_t max_size = 100000000) const;
  /// Item `i` of a list (after ListSize).
  Field Item(size_t i) const;

  /// A finite number in [lo, hi].
  double Number(double lo = -1e300, double hi = 1e300) const;
  /// An integer in [lo, hi].
  int64_t Int(int64_t lo, int64_t hi) const;
  uint64_t Uint64() const;
  std::string String() const;
  bool Bool() const;
  /// A list of numbers (of `size` unless 0); values at or beyond ±1e300 read as ±infinity.
  Eigen::VectorXd Vector(size_t size = 0) const;
  /// Vector() whose values must all be finite.
  Eigen::VectorXd FiniteVector(size_t size = 0) const;

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

}  // namespace manitour::plan::internal
