#pragma once
// Every MuJoCo warning fails the test that is running (as in MuJoCo's own test fixture), unless the
// test expects warnings (ExpectMujocoWarnings). Included by the sim test fixtures.
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "sim/mujoco_warnings.h"

namespace manitour::testing {

inline std::atomic<bool>& MujocoWarningsExpected() {
  static std::atomic<bool> expected{false};
  return expected;
}

inline const int kFailOnMujocoWarning =
    sim::AddMujocoWarningListener([](const std::string& message) {
      if (!MujocoWarningsExpected()) ADD_FAILURE() << "MuJoCo warning: " << message;
    });

/// Within its scope, MuJoCo warnings do not fail the test.
class ExpectMujocoWarnings {
 public:
  ExpectMujocoWarnings() { MujocoWarningsExpected() = true; }
  ~ExpectMujocoWarnings() { MujocoWarningsExpected() = false; }
  ExpectMujocoWarnings(const ExpectMujocoWarnings&) = delete;
  ExpectMujocoWarnings& operator=(const ExpectMujocoWarnings&) = delete;
};

}  // namespace manitour::testing
