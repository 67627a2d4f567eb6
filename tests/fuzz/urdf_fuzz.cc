// URDF (planner/robot/robot_model.h, through urdfdom): any text gives a RobotModel or an
// InputError.
#include "planner/common/error.h"
#include "planner/robot/robot_model.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    manitour::robot::RobotModel::FromUrdfString(manitour::fuzz::Text(data, size), {}, "fuzz.urdf");
  } catch (const manitour::InputError&) {
  }
  return 0;
}
