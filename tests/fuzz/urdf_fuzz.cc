// URDF (planner/robot/robot_model.h, through urdfdom), then the URDF → MJCF conversion and MuJoCo's
// compilation of the result (sim/urdf_to_mjcf.h): any text gives a RobotModel and a compiled
// model, or an InputError.
#include <filesystem>

#include "planner/common/error.h"
#include "planner/robot/robot_model.h"
#include "sim/urdf_to_mjcf.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = manitour::fuzz::Text(data, size);
  try {
    manitour::robot::RobotModel::FromUrdfString(text, {}, "fuzz.urdf");
  } catch (const manitour::InputError&) {
  }
  try {
    manitour::sim::UrdfConversionOptions options;
    options.urdf_dir = std::filesystem::temp_directory_path().string();  // relative meshes
    manitour::sim::ConvertUrdf(text, "fuzz.urdf", options);
  } catch (const manitour::InputError&) {
  }
  return 0;
}
