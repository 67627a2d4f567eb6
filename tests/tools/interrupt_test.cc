// Ctrl-C on `manitour plan`: the command stops early, exits 130 and says whether it wrote the best
// plan so far (then a complete, readable plan.json) or nothing (then no plan.json at all).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "planner/plan/plan_io.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;

std::string Run(const std::string& cmd) {
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  ::pclose(pipe);
  return out;
}

// Shell: waits (at most 5 s) until process $pid catches SIGINT (bit 1 of SigCgt in
// /proc/$pid/status): on a loaded machine a signal could land while the libraries still load,
// before the command installs its handler, and kill it whatever the command does.
const std::string kWaitForHandler =
    "i=0; while [ $i -lt 500 ]; do c=$(sed -n \"s/^SigCgt:[[:space:]]*//p\" /proc/$pid/status "
    "2>/dev/null); case \"${c#${c%?}}\" in 2|3|6|7|a|b|e|f) break;; esac; [ -z \"$c\" ] && "
    "break; sleep 0.01; i=$((i+1)); done;";

void InterruptAfter(double seconds, const std::string& name,
                    const std::string& scene = "scenes/airfoil-small/scene.yaml") {
  const fs::path dir = fs::temp_directory_path() / ("manitour_interrupt_" + name);
  fs::remove_all(dir);
  const std::string cmd = "sh -c '" + std::string(MANITOUR_BINARY_DIR) + "/manitour plan " + scene +
                          " --out " + dir.string() + " 2>&1 & pid=$!; sleep " +
                          std::to_string(seconds) + "; " + kWaitForHandler +
                          " kill -INT $pid; wait $pid; echo \"exit=$?\"'";
  const std::string out = Run(cmd);
  SCOPED_TRACE(out);
  EXPECT_NE(out.find("exit=130"), std::string::npos);
  std::smatch m;
  const bool wrote = std::regex_search(
      out, m, std::regex("interrupted during [a-z ]+: wrote the best plan so far"));
  const bool nothing = std::regex_search(
      out, m, std::regex("interrupted during [a-z ]+: no tour yet, nothing written"));
  EXPECT_NE(wrote, nothing) << "exactly one of the two outcomes must be reported";
  EXPECT_EQ(fs::exists(dir / "plan.json"), wrote);
  if (wrote) {
    const plan::Plan p = plan::ReadPlan(dir / "plan.json");
    EXPECT_TRUE(p.complete());
    EXPECT_TRUE(p.stats.interrupted);
  }
  // Nothing half-written: no temporary files left beside the outputs.
  if (fs::exists(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      EXPECT_EQ(e.path().filename(), "plan.json") << e.path();
    }
  }
}

TEST(InterruptTest, EarlyInterruptWritesNothingOrAWholePlanAndSaysWhich) {
  InterruptAfter(0.8, "early");
}

// The airfoil (~30 s to plan): still planning after 6 s on a machine several times faster.
TEST(InterruptTest, LateInterruptWritesNothingOrAWholePlanAndSaysWhich) {
  InterruptAfter(6.0, "late", "scenes/airfoil/scene.yaml");
}

}  // namespace
}  // namespace manitour
