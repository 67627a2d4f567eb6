#pragma once
// Test support: loads a report in headless Chromium through tests/planner/report/browser_check.js
// (the DevTools protocol over a pipe, Node only), or in Firefox through firefox_check.js (WebDriver
// BiDi), and returns what the script found, as JSON ({"error": …} when the script failed).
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

/// $MANITOUR_FIREFOX or Debian's /usr/bin/firefox-esr.
inline std::string FirefoxPath() {
  const char* env = std::getenv("MANITOUR_FIREFOX");
  return env ? env : "/usr/bin/firefox-esr";
}

/// The last JSON object a driver script printed, or {"error": …}.
inline nlohmann::json RunDriver(const std::string& cmd) {
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
  if (pipe) ::pclose(pipe);
  const auto start = out.rfind("\n{");
  try {
    return nlohmann::json::parse(start == std::string::npos ? out : out.substr(start + 1));
  } catch (const std::exception&) {
    return {{"error", "the driver printed no JSON: " + out}};
  }
}

/// Loads `html` in Firefox under xvfb-run through tests/planner/report/firefox_check.js
/// (WebDriver BiDi); screenshots go to `out_dir`.
inline nlohmann::json CheckInFirefox(const std::filesystem::path& html,
                                     const std::filesystem::path& out_dir) {
  return RunDriver("node --experimental-websocket '" + std::string(MANITOUR_SOURCE_DIR) +
                   "/tests/planner/report/firefox_check.js' '" + FirefoxPath() + "' '" +
                   html.string() + "' '" + out_dir.string() + "' 2>&1");
}

/// Screenshots go to `out_dir`; `flag` is "" or "--no-webgl".
inline nlohmann::json CheckInBrowser(const std::filesystem::path& html,
                                     const std::filesystem::path& out_dir,
                                     const std::string& flag = "") {
  return RunDriver("node '" + std::string(MANITOUR_SOURCE_DIR) +
                   "/tests/planner/report/browser_check.js' '" + ChromiumPath() + "' '" +
                   html.string() + "' '" + out_dir.string() + "' " + flag + " 2>&1");
}

}  // namespace manitour::testing
