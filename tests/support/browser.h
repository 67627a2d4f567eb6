#pragma once
// Test support: loads a report in headless Chromium through tests/planner/report/browser_check.js
// (the DevTools protocol over a pipe, Node only) and returns what the script found, as JSON
// ({"error": …} when the script failed).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace manitour::testing {

/// $MANITOUR_CHROMIUM or Debian's /usr/bin/chromium.
inline std::string ChromiumPath() {
  const char* env = std::getenv("MANITOUR_CHROMIUM");
  return env ? env : "/usr/bin/chromium";
}

/// Screenshots go to `out_dir`; `flag` is "" or "--no-webgl".
inline nlohmann::json CheckInBrowser(const std::filesystem::path& html,
                                     const std::filesystem::path& out_dir,
                                     const std::string& flag = "") {
  const std::string cmd = "node '" + std::string(MANITOUR_SOURCE_DIR) +
                          "/tests/planner/report/browser_check.js' '" + ChromiumPath() + "' '" +
                          html.string() + "' '" + out_dir.string() + "' " + flag + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
  if (pipe) ::pclose(pipe);
  const auto start = out.rfind("\n{");
  try {
    return nlohmann::json::parse(start == std::string::npos ? out : out.substr(start + 1));
  } catch (const std::exception&) {
    return {{"error", "browser_check.js printed no JSON: " + out}};
  }
}

}  // namespace manitour::testing
