#include "planner/robot/srdf.h"

#include <algorithm>
#include <cctype>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/text.h"

namespace manitour::robot {
namespace {

// Value of attribute `name="…"` in an element's attribute text, or false when absent.
bool Attribute(const std::string& attributes, const std::string& name, std::string* value) {
  for (size_t at = attributes.find(name); at != std::string::npos;
       at = attributes.find(name, at + 1)) {
    const bool starts_word =
        at == 0 || std::isspace(static_cast<unsigned char>(attributes[at - 1]));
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

}  // namespace

std::vector<DisabledCollision> ParseSrdfDisabledCollisions(const std::string& text,
                                                           const std::string& source) {
  // No std::regex here: GCC 12 warns inside <regex> under the sanitizer build.
  std::vector<DisabledCollision> pairs;
  const std::string tag = "<disable_collisions";
  for (size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
    const size_t close = text.find('>', at);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    if (close == std::string::npos) {
      throw InputError(AtLine(source, line, "unterminated disable_collisions element"));
    }
    const std::string attributes = text.substr(at + tag.size(), close - at - tag.size());
    DisabledCollision pair;
    if (!Attribute(attributes, "link1", &pair.link_a) ||
        !Attribute(attributes, "link2", &pair.link_b)) {
      throw InputError(AtLine(
          source, line,
          "disable_collisions needs attributes link1 and link2, found '" + attributes + "'"));
    }
    Attribute(attributes, "reason", &pair.reason);
    pair.reason = ToLower(pair.reason);
    pairs.push_back(pair);
  }
  return pairs;
}

std::vector<DisabledCollision> ReadDisabledCollisions(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') {
    return ParseSrdfDisabledCollisions(text, path.string());
  }
  return LoadDisabledCollisions(path);
}

}  // namespace manitour::robot
