// Smoke tests of the manitour command line: help, unknown commands, exit statuses.
#include "tests/support/cli.h"

#include <gtest/gtest.h>

namespace manitour {
namespace {

using testing::RunManitour;

TEST(CliTest, HelpListsCommandsAndExitsZero) {
  auto r = RunManitour("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("Commands:"), std::string::npos);
}

TEST(CliTest, UnknownCommandIsUsageError) {
  auto r = RunManitour("no-such-command");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("manitour: error: unknown command 'no-such-command'"), std::string::npos);
}

TEST(CliTest, NoArgumentsIsUsageError) { EXPECT_EQ(RunManitour("").status, 2); }

}  // namespace
}  // namespace manitour
