// SIGINT and SIGTERM at seeded random points of `manitour replay`, `demo`, `validate-metric` and
// `plan`: the command exits by itself (not killed by the signal) within a few seconds with 130 or
// 143 and one line naming the signal, and its output folder holds, for every file, either the
// previous complete version or a new complete one (or none) — never a truncated plan.json,
// replay.json, report, MP4 or PNG, and no temporary file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "planner/plan/plan_io.h"
#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kBinary = std::string(MANITOUR_BINARY_DIR) + "/manitour";
const std::string kScene =
    std::string(MANITOUR_SOURCE_DIR) + "/tests/data/python/pylon6/scene.yaml";
const std::string kAirfoil = std::string(MANITOUR_SOURCE_DIR) + "/scenes/airfoil-small/scene.yaml";

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

fs::path TempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("manitour_interrupt_outputs_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
       std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Outcome {
  bool exited = false;          ///< exited by itself (false: killed by a signal)
  bool finished_first = false;  ///< it had exited before the signal was due (a faster run)
  int status = -1;              ///< exit status when exited
  double run_s = 0;   ///< from the start to the signal (or to the exit when there was none)
  double stop_s = 0;  ///< from the signal to the exit
  std::string log;    ///< stdout and stderr
};

// Whether process `pid` has a handler for `signal` (the SigCgt mask of /proc/PID/status).
bool Catches(pid_t pid, int signal) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) != 0) continue;
    const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
    return (mask >> (signal - 1)) & 1u;
  }
  return false;
}

// Runs `manitour ARGS` from the source folder; sends `signal` after `delay_s` (no signal when
// `delay_s` < 0) and waits for the exit.
Outcome RunAndSignal(const std::vector<std::string>& args, double delay_s, int signal,
                     const fs::path& log) {
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    if (::chdir(MANITOUR_SOURCE_DIR) != 0) ::_exit(127);
    std::vector<char*> argv{const_cast<char*>(kBinary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kBinary.c_str(), argv.data());
    ::_exit(127);
  }
  Outcome o;
  int st = 0;
  auto t_signal = Clock::now();
  if (delay_s >= 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    // A signal before the command installs its handler (while a loaded machine still loads the
    // libraries, before main) kills any program: wait until the child catches it (SigCgt in
    // /proc/PID/status), at most 5 s, so that the test checks the command's handling.
    for (const auto t_wait = Clock::now();
         !Catches(pid, signal) && Clock::now() - t_wait < std::chrono::seconds(5);) {
      siginfo_t info{};
      if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
          info.si_pid == pid)
        break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    t_signal = Clock::now();
    siginfo_t info{};
    o.finished_first =
        ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid == pid;
    if (!o.finished_first) ::kill(pid, signal);
  }
  ::waitpid(pid, &st, 0);
  const auto t1 = Clock::now();
  o.exited = WIFEXITED(st);
  o.status = o.exited ? WEXITSTATUS(st) : -1;
  o.run_s = std::chrono::duration<double>((delay_s >= 0 ? t_signal : t1) - t0).count();
  o.stop_s = delay_s >= 0 ? std::chrono::duration<double>(t1 - t_signal).count() : 0.0;
  o.log = Slurp(log);
  return o;
}

using Snapshot = std::map<std::string, std::string>;  // path relative to the folder → contents

Snapshot Take(const fs::path& dir) {
  Snapshot s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) s[fs::relative(e.path(), dir).string()] = Slurp(e.path());
  }
  return s;
}

void Restore(const fs::path& dir, const Snapshot& s) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [rel, contents] : s) {
    fs::create_directories((dir / rel).parent_path());
    std::ofstream(dir / rel, std::ios::binary) << contents;
  }
}

// A new (changed) output is complete: it parses or ends as its format ends.
void ExpectComplete(const fs::path& path) {
  SCOPED_TRACE(path.string());
  const std::string text = Slurp(path);
  const std::string ext = path.extension().string();
  if (path.filename() == "plan.json") {
    EXPECT_NO_THROW(plan::ReadPlan(path));
  } else if (ext == ".json") {
    EXPECT_TRUE(nlohmann::json::accept(text));
  } else if (ext == ".html") {
    EXPECT_TRUE(EndsWith(text, "</html>\n"));
  } else if (ext == ".svg") {
    EXPECT_TRUE(EndsWith(text, "</svg>\n"));
  } else if (ext == ".png") {
    EXPECT_TRUE(EndsWith(text, std::string("IEND\xae\x42\x60\x82", 8)));
  } else if (ext == ".jpg") {
    EXPECT_TRUE(EndsWith(text, "\xff\xd9"));
  } else if (ext == ".mp4") {
    const auto r = testing::RunShell(
        "ffprobe -v error -show_entries format=duration -of csv=p=0 '" + path.string() + "' 2>&1");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_GT(std::atof(r.output.c_str()), 1.0) << r.output;
  } else if (ext == ".yaml") {
    EXPECT_NE(text.find("k_config"), std::string::npos);
  } else {
    ADD_FAILURE() << "unexpected output";
  }
}

// Every file in `dir` is the previous version or a complete new one; no temporaries.
void ExpectPreviousOrComplete(const fs::path& dir, const Snapshot& previous) {
  for (const auto& [rel, contents] : Take(dir)) {
    EXPECT_EQ(rel.find(".tmp."), std::string::npos) << "temporary left behind: " << rel;
    const auto it = previous.find(rel);
    if (it != previous.end() && it->second == contents) continue;
    ExpectComplete(dir / rel);
  }
}

// Stops by itself with 128 + the signal and says so on one line.
void ExpectStoppedBy(const Outcome& o, int signal) {
  ASSERT_TRUE(o.exited) << "killed by the signal instead of stopping:\n" << o.log;
  const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
  EXPECT_EQ(o.status, 128 + signal) << o.log;
  EXPECT_NE(o.log.find("manitour: " + name + ": interrupted"), std::string::npos) << o.log;
  EXPECT_LT(o.stop_s, 5.0) << "took " << o.stop_s << " s to stop";
}

// The whole run once (its outputs are the "previous" ones), then `kills` runs each stopped by a
// signal (alternately SIGINT and SIGTERM) at a seeded random point of the first 90 % of that run's
// duration, half of them over the previous outputs and half into an empty folder.
void KillAtRandomPoints(const std::vector<std::string>& args, const fs::path& dir, int kills,
                        uint64_t seed, const Snapshot& inputs = {}) {
  Restore(dir, inputs);
  const Outcome full =
      RunAndSignal(args, -1, 0, dir.parent_path() / (dir.filename().string() + ".log"));
  ASSERT_TRUE(full.exited && full.status == 0) << full.log;
  const Snapshot previous = Take(dir);
  std::mt19937_64 rng(seed);
  // From 0.5 s (the handler is installed once the libraries are loaded, ~0.25 s; RunAndSignal
  // waits for it when a loaded machine is slower).
  std::uniform_real_distribution<double> when(0.5, 0.9 * full.run_s);
  for (int k = 0; k < kills; ++k) {
    const int signal = k % 2 == 0 ? SIGINT : SIGTERM;
    const double delay = when(rng);
    Restore(dir, k % 4 < 2 ? previous : inputs);
    const Outcome o =
        RunAndSignal(args, delay, signal, dir.parent_path() / (dir.filename().string() + ".log"));
    SCOPED_TRACE("kill " + std::to_string(k) + " after " + std::to_string(delay) + " s of " +
                 std::to_string(full.run_s) + " s");
    if (o.finished_first) {
      std::printf("  finished before the signal after %.2f s (of %.2f s)\n", delay, full.run_s);
      EXPECT_TRUE(o.exited && o.status == 0) << o.log;
    } else {
      ExpectStoppedBy(o, signal);
    }
    ExpectPreviousOrComplete(dir, previous);
    std::printf("  %s after %.2f s of %.2f s: exit %d, stopped in %.3f s\n",
                signal == SIGINT ? "SIGINT" : "SIGTERM", delay, full.run_s, o.status, o.stop_s);
  }
}

// plan.json of the small scene, planned once per test.
Snapshot PlannedInputs(const fs::path& dir) {
  const auto r = testing::RunManitour("plan " + kScene + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  Snapshot s = Take(dir);
  fs::remove_all(dir);
  return s;
}

TEST(InterruptOutputsTest, ReplayWithVideoAndReportStopsAndLeavesPreviousOrCompleteOutputs) {
  const fs::path dir = TempDir() / "out";
  const Snapshot inputs = PlannedInputs(dir);
  KillAtRandomPoints(
      {"replay", (dir / "plan.json").string(), "--video", (dir / "video.mp4").string(), "--frames",
       (dir / "frames").string(), "--report", dir.string(), "--fast"},
      dir, 4, 15, inputs);
  fs::remove_all(dir.parent_path());
}

TEST(InterruptOutputsTest, DemoStopsAndLeavesPreviousOrCompleteOutputs) {
  const fs::path dir = TempDir() / "out";
  KillAtRandomPoints({"demo", "--scene", kScene, "--no-compare", "--fast", "--out", dir.string()},
                     dir, 2, 16);
  fs::remove_all(dir.parent_path());
}

TEST(InterruptOutputsTest, ValidateMetricStopsAndLeavesPreviousOrCompleteOutputs) {
  const fs::path dir = TempDir() / "out";
  KillAtRandomPoints({"validate-metric", kScene, "--pairs", "8", "--out", dir.string()}, dir, 4,
                     17);
  fs::remove_all(dir.parent_path());
}

TEST(InterruptOutputsTest, PlanStopsOnSigtermWithExit143AndAWholePlanOrNone) {
  const fs::path dir = TempDir() / "out";
  const fs::path log = dir.parent_path() / "plan.log";
  std::mt19937_64 rng(18);
  for (int k = 0; k < 2; ++k) {
    const double delay = std::uniform_real_distribution<double>(0.3, 3.0)(rng);
    fs::remove_all(dir);
    const Outcome o = RunAndSignal({"plan", kAirfoil, "--out", dir.string()}, delay, SIGTERM, log);
    SCOPED_TRACE("SIGTERM after " + std::to_string(delay) + " s");
    ExpectStoppedBy(o, SIGTERM);
    const bool wrote = o.log.find("wrote the best plan so far") != std::string::npos;
    EXPECT_NE(wrote, o.log.find("nothing written") != std::string::npos) << o.log;
    EXPECT_EQ(fs::exists(dir / "plan.json"), wrote);
    if (wrote) {
      EXPECT_TRUE(plan::ReadPlan(dir / "plan.json").stats.interrupted);
    }
    if (fs::exists(dir)) ExpectPreviousOrComplete(dir, {});
  }
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace manitour
