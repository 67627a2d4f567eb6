#include "sim/disabled_pairs.h"

#include <algorithm>
#include <cctype>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/robot/model_info.h"

namespace manitour::sim {

namespace {

// Value of attribute `name="…"` in an element's attribute text, or false when absent.
bool Attribute(const std::string& attributes, const std::string& name, std::string* value) {
  for (size_t at = attributes.find(name); at != std::string::npos;
       at = attributes.find(name, at + 1)) {
    const bool starts_word = at == 0 || std::isspace(static_cast<unsigned char>(attributes[at - 1]));
    size_t p = at + name.size();
    while (p < attributes.size() && std::isspace(static_cast<unsigned char>(attributes[p]))) ++p;
    if (!starts_word || p >= attributes.size() || attributes[p] != '=') continue;
    ++p;
    while (p < attributes.size() && std::isspace(static_cast<unsigned char>(attributes[p]))) ++p;
    if (p >= attributes.size() || (attributes[p] != '"' && attributes[p] != '\'')) continue;
    const size_t close = attributes.find(attributes[p], p + 1);
    if (close == std::string::npos) return false;
    *value = attributes.substr(p + 1, close - p - 1);
    return true;
  }
  return false;
}

std::vector<LinkPair> ParseSrdf(const std::string& text, const std::string& source) {
  // No std::regex here: GCC 12 warns inside <regex> under the sanitizer build.
  std::vector<LinkPair> pairs;
  const std::string tag = "<disable_collisions";
  for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
    const size_t close = text.find('>', at);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    if (close == std::string::npos) {
      throw InputError(AtLine(source, line, "unterminated disable_collisions element"));
    }
    const std::string attributes = text.substr(at + tag.size(), close - at - tag.size());
    std::string a, b;
    if (!Attribute(attributes, "link1", &a) || !Attribute(attributes, "link2", &b)) {
      throw InputError(AtLine(source, line,
                              "disable_collisions needs attributes link1 and link2, found '" +
                                  attributes + "'"));
    }
    pairs.emplace_back(a, b);
  }
  return pairs;
}

// The YAML form is read by the robot model's strict reader (unknown keys, malformed pairs and
// unknown reasons are errors naming the file, line and field).
std::vector<LinkPair> ParseYaml(const std::string& text, const std::string& source) {
  std::vector<LinkPair> pairs;
  for (const auto& p : robot::ParseDisabledCollisions(text, source)) pairs.emplace_back(p.link_a, p.link_b);
  return pairs;
}

}  // namespace

std::vector<LinkPair> ParseDisabledPairs(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') return ParseSrdf(text, source);
  return ParseYaml(text, source);
}

std::vector<LinkPair> ReadDisabledPairs(const std::string& path) {
  return ParseDisabledPairs(ReadFile(path), path);
}

}  // namespace manitour::sim
