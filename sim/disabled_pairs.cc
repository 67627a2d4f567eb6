#include "sim/disabled_pairs.h"

#include <yaml-cpp/yaml.h>

#include <regex>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"

namespace manitour::sim {

namespace {

std::vector<LinkPair> ParseSrdf(const std::string& text, const std::string& source) {
  std::vector<LinkPair> pairs;
  static const std::regex element(R"(<\s*disable_collisions\b([^>]*)>)");
  static const std::regex link1(R"(\blink1\s*=\s*"([^"]*)\")");
  static const std::regex link2(R"(\blink2\s*=\s*"([^"]*)\")");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1].str();
    std::smatch a, b;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + it->position(),
                                                     '\n'));
    if (!std::regex_search(attributes, a, link1) || !std::regex_search(attributes, b, link2)) {
      throw InputError(AtLine(source, line,
                              "disable_collisions needs attributes link1 and link2, found '" +
                                  attributes + "'"));
    }
    pairs.emplace_back(a[1].str(), b[1].str());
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
