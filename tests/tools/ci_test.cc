// CI (.ci/run) runs the suite and then the fuzz smoke targets, and the smoke run fails CI on a
// finding: `make fuzz-smoke` installs its own compiler (install_deps.sh fuzz) on a fresh machine
// and tests/fuzz/run.sh exits 1 when a target reports anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/cli.h"

namespace manitour {
namespace {

namespace fs = std::filesystem;
const std::string kSource = MANITOUR_SOURCE_DIR;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CiTest, RunsTheSuiteThenTheFuzzSmokeTargetsAndStopsOnAFailure) {
  const std::string ci = Slurp(kSource + "/.ci/run");
  EXPECT_NE(ci.find("set -euo pipefail"), std::string::npos);
  const size_t test = ci.find("\nmake test\n");
  const size_t smoke =
      ci.find("\nFUZZ_TIMEOUT=10 FUZZ_SEED=1 make fuzz-smoke");  // slow inputs: make fuzz's
  ASSERT_NE(test, std::string::npos) << ci;
  ASSERT_NE(smoke, std::string::npos) << ci;
  EXPECT_LT(test, smoke);
}

TEST(CiTest, FuzzSmokeInstallsClangItselfOnAFreshMachine) {
  const fs::path fresh = fs::temp_directory_path() / "manitour_ci_test_fresh_fuzz_dir";
  fs::remove_all(fresh);
  const auto r = testing::RunShell("make -n -C " + kSource +
                                   " fuzz-smoke FUZZ_DIR=" + fresh.string() + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  const size_t deps = r.output.find("tools/install_deps.sh fuzz");
  const size_t configure = r.output.find("-DMANITOUR_FUZZ=ON");
  const size_t run = r.output.find("tests/fuzz/run.sh " + fresh.string() + " 5");
  ASSERT_NE(deps, std::string::npos) << r.output;
  ASSERT_NE(configure, std::string::npos) << r.output;
  ASSERT_NE(run, std::string::npos) << r.output;
  EXPECT_LT(deps, configure);
  EXPECT_LT(configure, run);
  const std::string install = Slurp(kSource + "/tools/install_deps.sh");
  EXPECT_NE(install.find("clang libclang-rt-14-dev"), std::string::npos);
}

// A stand-in libFuzzer target: prints the final stats, exits `status`, and leaves a reproducer
// when `finding`.
void FakeTarget(const fs::path& dir, const std::string& name, int status, bool finding) {
  const fs::path exe = dir / (name + "_fuzz");
  std::ofstream(exe) << "#!/bin/sh\n"
                        "for a; do case $a in -artifact_prefix=*) p=${a#-artifact_prefix=};; "
                        "esac; done\n"
                     << (finding ? "echo x > \"${p}crash-1\"\n" : "")
                     << "echo 'stat::number_of_executed_units: 7'\nexit " << status << "\n";
  fs::permissions(exe, fs::perms::owner_all);
}

TEST(CiTest, FuzzRunFailsOnAFindingAndPassesWithout) {
  const fs::path dir = fs::temp_directory_path() / "manitour_ci_test_fake_fuzz";
  fs::remove_all(dir);
  fs::create_directories(dir);
  FakeTarget(dir, "clean", 0, false);
  const std::string run = kSource + "/tests/fuzz/run.sh " + dir.string() + " 1";
  auto r = testing::RunShell(run + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("clean"), std::string::npos) << r.output;
  FakeTarget(dir, "crashy", 77, true);
  r = testing::RunShell(run + " 2>&1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("crashy: exit 77"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace manitour
