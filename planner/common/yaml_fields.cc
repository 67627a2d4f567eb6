#include "planner/common/yaml_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::yaml {

namespace {

std::string FormatNumber(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// Parses a scalar as a double with the YAML 1.2 core schema spellings of infinity and NaN.
bool ParseDouble(const std::string& text, double* value) {
  if (text == ".inf" || text == ".Inf" || text == ".INF" || text == "+.inf") {
    *value = HUGE_VAL;
    return true;
  }
  if (text == "-.inf" || text == "-.Inf" || text == "-.INF") {
    *value = -HUGE_VAL;
    return true;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    *value = std::nan("");
    return true;
  }
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

}  // namespace

int LineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

YAML::Node Load(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(
        AtLine(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "invalid YAML: " + e.msg));
  }
}

std::string KeyText(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : "?"; }

void Fail(const Where& where, const YAML::Node& node, const std::string& message) {
  throw InputError(AtLine(where.file, LineOf(node), "field '" + where.key + "': " + message));
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "'" + node.Scalar() + "'";
}

MapFields::MapFields(const YAML::Node& node, Where where, std::set<std::string> known)
    : node_(node), where_(std::move(where)), known_(std::move(known)) {
  if (!node_.IsMap()) Fail(where_, node_, "expected a map, found " + Describe(node_));
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = KeyText(entry.first);
    if (!seen.insert(key).second) {
      throw InputError(
          AtLine(where_.file, LineOf(entry.first), "duplicate key '" + Child(key).key + "'"));
    }
    if (known_.count(key) == 0) {
      throw InputError(
          AtLine(where_.file, LineOf(entry.first), "unknown key '" + Child(key).key + "'"));
    }
  }
}

YAML::Node MapFields::Optional(const std::string& key) {
  MANITOUR_DEMAND_MSG(known_.count(key) == 1, key.c_str());
  const YAML::Node& self = node_;
  return self[key];
}

YAML::Node MapFields::Required(const std::string& key) {
  YAML::Node value = Optional(key);
  if (!value.IsDefined()) {
    throw InputError(
        AtLine(where_.file, LineOf(node_), "missing required key '" + Child(key).key + "'"));
  }
  return value;
}

Where MapFields::Child(const std::string& key) const {
  return {where_.file, where_.key.empty() ? key : where_.key + "." + key};
}

double ReadDouble(const YAML::Node& node, const Where& where, double lo, double hi, bool lo_open) {
  double value = 0;
  if (!node.IsScalar() || !ParseDouble(node.Scalar(), &value)) {
    Fail(where, node, "expected a number, found " + Describe(node));
  }
  if (!std::isfinite(value)) Fail(where, node, "expected a finite number, found " + Describe(node));
  const bool below = lo_open ? value <= lo : value < lo;
  if (below || value > hi) {
    std::string range = std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
                        (std::isinf(hi) ? std::string("inf)") : FormatNumber(hi) + "]");
    Fail(where, node, "expected a number in " + range + ", found " + Describe(node));
  }
  return value;
}

int64_t ReadInt(const YAML::Node& node, const Where& where, int64_t lo, int64_t hi) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  char* end = nullptr;
  errno = 0;
  const long long value = text.empty() ? 0 : std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    Fail(where, node, "expected an integer, found " + Describe(node));
  }
  if (value < lo || value > hi) {
    Fail(where, node,
         "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
             Describe(node));
  }
  return value;
}

uint64_t ReadUint64(const YAML::Node& node, const Where& where) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  char* end = nullptr;
  errno = 0;
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  const unsigned long long value = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
  if (!digits || errno == ERANGE) {
    Fail(where, node, "expected a non-negative integer, found " + Describe(node));
  }
  return value;
}

std::string ReadString(const YAML::Node& node, const Where& where) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    Fail(where, node, "expected a non-empty string, found " + Describe(node));
  }
  return node.Scalar();
}

int ReadChoice(const YAML::Node& node, const Where& where,
               const std::vector<std::string>& choices) {
  std::string expected;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (node.IsScalar() && node.Scalar() == choices[i]) return static_cast<int>(i);
    expected += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("'" + choices[i] + "'");
  }
  Fail(where, node, "expected " + expected + ", found " + Describe(node));
}

std::vector<double> ReadNumberList(const YAML::Node& node, const Where& where, size_t size) {
  if (!node.IsSequence() || node.size() == 0 || (size != 0 && node.size() != size)) {
    const std::string what = size == 0 ? "a non-empty list of numbers"
                                       : "a list of " + std::to_string(size) + " numbers";
    Fail(where, node, "expected " + what + ", found " + Describe(node));
  }
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    const Where item{where.file, where.key + "[" + std::to_string(i) + "]"};
    values.push_back(ReadDouble(node[i], item, -HUGE_VAL, HUGE_VAL));
  }
  return values;
}

std::filesystem::path ReadPath(const YAML::Node& node, const Where& where,
                               const std::filesystem::path& base) {
  std::filesystem::path path(ReadString(node, where));
  if (path.is_absolute() || base.empty()) return path;
  return base / path;
}

}  // namespace manitour::yaml
