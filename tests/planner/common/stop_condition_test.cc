#include "planner/common/stop_condition.h"

#include <gtest/gtest.h>

#include <thread>

namespace manitour {
namespace {

TEST(StopConditionTest, DefaultNeverFires) {
  const StopCondition dut;
  EXPECT_TRUE(dut.never());
  EXPECT_FALSE(dut());
}

TEST(StopConditionTest, DeadlineFiresAfterItsTime) {
  const StopCondition dut = StopCondition::After(0.02);
  EXPECT_FALSE(dut());
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_TRUE(dut());
  EXPECT_TRUE(StopCondition::After(0.0)());
}

TEST(StopConditionTest, FlagAndCallbackAndTheirUnion) {
  std::atomic<bool> flag{false};
  int calls = 0;
  bool answer = false;
  const StopCondition dut = StopCondition::OnFlag(&flag) | StopCondition::OnCallback([&] {
                              ++calls;
                              return answer;
                            });
  EXPECT_FALSE(dut());
  EXPECT_EQ(calls, 1);
  answer = true;
  EXPECT_TRUE(dut());
  answer = false;
  flag = true;
  EXPECT_TRUE(dut());
  EXPECT_EQ(calls, 2);  // the flag fired first
}

TEST(StopConditionTest, InterruptFlagDrivesOnInterrupt) {
  const StopCondition dut = StopCondition::OnInterrupt();
  InterruptFlag() = false;
  EXPECT_FALSE(dut());
  InterruptFlag() = true;
  EXPECT_TRUE(dut());
  InterruptFlag() = false;
}

}  // namespace
}  // namespace manitour
