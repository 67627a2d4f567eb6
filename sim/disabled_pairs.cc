#include "sim/disabled_pairs.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"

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

LinkPair PairFromYaml(const YAML::Node& item, const std::string& source) {
  const int line = item.Mark().line + 1;
  if (item.IsSequence() && item.size() >= 2 && item[0].IsScalar() && item[1].IsScalar()) {
    return {item[0].as<std::string>(), item[1].as<std::string>()};
  }
  if (item.IsMap() && item["link1"] && item["link2"]) {
    return {item["link1"].as<std::string>(), item["link2"].as<std::string>()};
  }
  throw InputError(AtLine(source, line,
                          "expected a disabled pair [link_a, link_b(, reason)] or {link1: a, link2: b}"));
}

YAML::Node FindList(const YAML::Node& root) {
  if (!root.IsMap()) return root;
  for (const char* key : {"disabled_collisions", "disabled_pairs"}) {
    if (root[key]) return root[key];
  }
  for (const auto& kv : root) {
    if (kv.second.IsSequence()) return kv.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::vector<LinkPair> ParseYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(AtLine(source, e.mark.line + 1, "not valid YAML: " + e.msg));
  }
  // yaml-cpp's Node::operator= writes through to the referenced node: pick the list without it.
  const YAML::Node list = FindList(root);
  if (!list.IsDefined() || !list.IsSequence()) {
    throw InputError(source +
                     ": expected a list of disabled pairs, or a key 'disabled_collisions' holding one");
  }
  std::vector<LinkPair> pairs;
  for (const auto& item : list) pairs.push_back(PairFromYaml(item, source));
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
