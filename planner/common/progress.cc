#include "planner/common/progress.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>

namespace manitour {

namespace {
std::atomic<int>& EnabledFlag() {
  static std::atomic<int> flag{-1};  // -1: decide from isatty
  return flag;
}
bool Enabled() {
  int f = EnabledFlag().load();
  if (f < 0) {
    f = ::isatty(STDERR_FILENO) ? 1 : 0;
    EnabledFlag().store(f);
  }
  return f == 1;
}
}  // namespace

void Progress::SetEnabled(bool enabled) { EnabledFlag().store(enabled ? 1 : 0); }

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), start_(std::chrono::steady_clock::now()), last_() {}

Progress::~Progress() { Finish(); }

void Progress::Update(std::size_t done) {
  if (!Enabled() || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100) && done != total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (total_ > 0) {
    std::fprintf(stderr, "\r%s: %zu/%zu (%3.0f%%) %.1f s ", label_.c_str(), done, total_,
                 100.0 * static_cast<double>(done) / static_cast<double>(total_), elapsed);
  } else {
    std::fprintf(stderr, "\r%s: %zu %.1f s ", label_.c_str(), done, elapsed);
  }
  std::fflush(stderr);
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!Enabled() || last_ == std::chrono::steady_clock::time_point()) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s: done in %.2f s%20s\n", label_.c_str(), elapsed, "");
  std::fflush(stderr);
}

}  // namespace manitour
