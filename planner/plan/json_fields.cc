#include "planner/plan/json_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "planner/common/error.h"

namespace manitour::plan::internal {

using nlohmann::json;

namespace {

constexpr double kBig = 1e300;

std::string FormatNumber(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

}  // namespace

std::string DescribeJson(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "a list of " + std::to_string(value.size());
    case json::value_t::string: {
      std::string s = value.get_ref<const std::string&>();
      if (s.size() > 40) s = s.substr(0, 40) + "…";
      return "the string \"" + s + "\"";
    }
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
      return std::to_string(value.get<int64_t>());
    case json::value_t::number_unsigned:
      return std::to_string(value.get<uint64_t>());
    case json::value_t::number_float:
      return FormatNumber(value.get<double>());
    default:
      return "binary data";
  }
}

std::string JsonSyntaxError(const json::parse_error& error, const std::string& text) {
  // Position of the byte the parser stopped at (1-based, may be one past the end).
  const size_t at = error.byte == 0 ? 0 : std::min<size_t>(error.byte - 1, text.size());
  size_t line = 1, column = 1;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: WHAT".
  std::string what = error.what();
  const size_t colon = what.find(": ", what.find("parse error"));
  if (colon != std::string::npos) what = what.substr(colon + 2);
  if (what.rfind("syntax error while parsing value - ", 0) == 0) what = what.substr(35);
  if (at >= text.size()) return "the file ends early (" + what + ")";
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what;
}

std::string JsonParserError(const json::exception& error) {
  std::string what = error.what();
  const size_t bracket = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
    what = what.substr(bracket + 2);
  return what;
}

json ParseJson(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source + ": not valid JSON: " + JsonSyntaxError(e, text));
  } catch (const json::exception& e) {  // a number beyond a double (out_of_range 406)
    throw InputError(source + ": not valid JSON: " + JsonParserError(e));
  }
}

void Field::Fail(const std::string& message) const {
  if (path_.empty()) throw InputError(source_ + ": " + message);
  throw InputError(source_ + ": field '" + path_ + "': " + message);
}

bool Field::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

Field Field::At(const std::string& key) const {
  if (!value_->is_object()) Fail("expected an object, found " + DescribeJson(*value_));
  const auto it = value_->find(key);
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (it == value_->end()) throw InputError(source_ + ": missing field '" + child + "'");
  return Field(*it, source_, child);
}

size_t Field::ListSize(size_t max_size) const {
  if (!value_->is_array()) Fail("expected a list, found " + DescribeJson(*value_));
  if (value_->size() > max_size) {
    Fail("expected at most " + std::to_string(max_size) + " entries, found " +
         std::to_string(value_->size()));
  }
  return value_->size();
}

Field Field::Item(size_t i) const {
  return Field((*value_)[i], source_, path_ + "[" + std::to_string(i) + "]");
}

double Field::Number(double lo, double hi) const {
  if (!value_->is_number()) Fail("expected a number, found " + DescribeJson(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) Fail("expected a finite number, found " + DescribeJson(*value_));
  if (v < lo || v > hi) {
    Fail("expected a number in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "], found " +
         DescribeJson(*value_));
  }
  return v;
}

int64_t Field::Int(int64_t lo, int64_t hi) const {
  const bool fits =
      value_->is_number_integer() &&
      !(value_->is_number_unsigned() && value_->get<uint64_t>() > static_cast<uint64_t>(INT64_MAX));
  if (!fits) Fail("expected an integer, found " + DescribeJson(*value_));
  const int64_t v = value_->get<int64_t>();
  if (v < lo || v > hi) {
    if (hi < lo) Fail("expected nothing to refer to, found " + std::to_string(v));
    Fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
         std::to_string(v));
  }
  return v;
}

uint64_t Field::Uint64() const {
  if (value_->is_number_unsigned()) return value_->get<uint64_t>();
  Fail("expected a non-negative integer, found " + DescribeJson(*value_));
}

std::string Field::String() const {
  if (!value_->is_string()) Fail("expected a string, found " + DescribeJson(*value_));
  return value_->get<std::string>();
}

bool Field::Bool() const {
  if (!value_->is_boolean()) Fail("expected true or false, found " + DescribeJson(*value_));
  return value_->get<bool>();
}

Eigen::VectorXd Field::Vector(size_t size) const {
  if (!value_->is_array() || (size != 0 && value_->size() != size)) {
    Fail("expected a list of " +
         (size == 0 ? std::string("numbers") : std::to_string(size) + " numbers") + ", found " +
         DescribeJson(*value_));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(value_->size()));
  for (size_t i = 0; i < value_->size(); ++i) {
    const json& x = (*value_)[i];
    if (!x.is_number()) Item(i).Fail("expected a number, found " + DescribeJson(x));
    double v = x.get<double>();
    if (std::isnan(v)) Item(i).Fail("expected a number, found NaN");
    if (v >= kBig) v = std::numeric_limits<double>::infinity();
    if (v <= -kBig) v = -std::numeric_limits<double>::infinity();
    out[static_cast<Eigen::Index>(i)] = v;
  }
  return out;
}

Eigen::VectorXd Field::FiniteVector(size_t size) const {
  Eigen::VectorXd v = Vector(size);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      Item(static_cast<size_t>(i))
          .Fail("expected a finite number (|x| < 1e300), found " +
                DescribeJson((*value_)[static_cast<size_t>(i)]));
    }
  }
  return v;
}

}  // namespace manitour::plan::internal
