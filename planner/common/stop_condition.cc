#include "planner/common/stop_condition.h"

#include <csignal>
#include <utility>

namespace manitour {

namespace {
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

extern "C" void HandleInterrupt(int signal) {
  if (g_interrupted.load()) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_signal.store(signal);
  g_interrupted.store(true);
}
}  // namespace

StopCondition StopCondition::After(double seconds) {
  StopCondition c;
  c.deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(seconds < 0 ? 0.0 : seconds));
  return c;
}

StopCondition StopCondition::OnFlag(const std::atomic<bool>* flag) {
  StopCondition c;
  c.flag_ = flag;
  return c;
}

StopCondition StopCondition::OnCallback(std::function<bool()> callback) {
  StopCondition c;
  c.callback_ = std::move(callback);
  return c;
}

StopCondition StopCondition::OnInterrupt() { return OnFlag(&g_interrupted); }

StopCondition StopCondition::operator|(const StopCondition& other) const {
  if (never()) return other;
  if (other.never()) return *this;
  StopCondition c = *this;
  if (c.other_) {
    c.other_ = std::make_shared<const StopCondition>(*c.other_ | other);
  } else {
    c.other_ = std::make_shared<const StopCondition>(other);
  }
  return c;
}

bool StopCondition::operator()() const {
  if (flag_ != nullptr && flag_->load(std::memory_order_relaxed)) return true;
  if (deadline_ && Clock::now() >= *deadline_) return true;
  if (callback_ && callback_()) return true;
  return other_ && (*other_)();
}

std::atomic<bool>& InterruptFlag() { return g_interrupted; }

int InterruptSignal() { return g_signal.load(); }

int InterruptExitCode() { return 128 + (g_signal.load() != 0 ? g_signal.load() : SIGINT); }

std::string InterruptName() {
  switch (g_signal.load()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "interrupt";
  }
}

void InstallInterruptHandler() {
  std::signal(SIGINT, HandleInterrupt);
  std::signal(SIGTERM, HandleInterrupt);
}

}  // namespace manitour
