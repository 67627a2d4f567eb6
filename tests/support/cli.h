#pragma once
// Test support: runs the built `manitour` command and captures its output and exit status.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace manitour::testing {

/// An empty folder `<temp>/<name>` for a test's outputs (emptied if it exists).
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct CommandResult {
  int status = -1;     ///< exit status, -1 if killed by a signal
  std::string output;  ///< stdout (and stderr when merged)
};

/// Runs the shell command `cmd` and captures its stdout.
inline CommandResult RunShell(const std::string& cmd) {
  CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

/// Runs `build/manitour ARGS`. With `merge_stderr`, stderr is captured too; otherwise it is
/// dropped.
inline CommandResult RunManitour(const std::string& args, bool merge_stderr = true) {
  return RunShell(std::string(MANITOUR_BINARY_DIR) + "/manitour " + args +
                  (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}

/// Runs `build/manitour ARGS` (stderr merged) under `ulimit -v VMEM_KB` and `timeout TIMEOUT_S`: a
/// hang exits 124, an out-of-memory abort or a crash shows as a status other than 2. An
/// AddressSanitizer build (make test-asan) cannot start under an address-space cap (its shadow
/// memory reserves terabytes of addresses): there the same amount is ASan's resident-memory limit,
/// which ends the process with a status other than 2 when crossed.
inline CommandResult RunManitourCapped(const std::string& args, long vmem_kb = 8000000,
                                       int timeout_s = 60) {
#if defined(__SANITIZE_ADDRESS__)
  const std::string cap =
      "export ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=" +
      std::to_string(vmem_kb / 1024) + "\"; ";
#else
  const std::string cap = "ulimit -v " + std::to_string(vmem_kb) + "; ";
#endif
  return RunShell(cap + "timeout " + std::to_string(timeout_s) + " " +
                  std::string(MANITOUR_BINARY_DIR) + "/manitour " + args + " 2>&1");
}

}  // namespace manitour::testing
