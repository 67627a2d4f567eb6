#include "planner/plan/calibration.h"

#include <yaml-cpp/yaml.h>

#include "planner/common/error.h"

namespace manitour::plan {

void ApplyCalibration(const std::string& path, CspaceMetricOptions* options) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read calibration: " + e.what());
  }
  const YAML::Node m = root["metric"];
  if (!m || !m.IsMap()) throw InputError(path + ": expected a map 'metric: {k_config, k_base, arm, profile}'");
  for (const auto& kv : m) {
    const std::string key = kv.first.as<std::string>();
    try {
      if (key == "k_config") {
        options->k_config = kv.second.as<double>();
      } else if (key == "k_base") {
        options->k_base = kv.second.as<double>();
      } else if (key == "arm") {
        options->arm = ArmMetricFromString(kv.second.as<std::string>(), path + ": metric.arm");
      } else if (key == "profile") {
        options->profile =
            TimeProfileFromString(kv.second.as<std::string>(), path + ": metric.profile");
      } else {
        throw InputError(path + ": unknown key 'metric." + key + "'");
      }
    } catch (const YAML::Exception& e) {
      throw InputError(path + ": metric." + key + ": " + e.what());
    }
  }
  if (!(options->k_config >= 0) || !(options->k_base >= 0)) {
    throw InputError(path + ": k_config and k_base must be finite and >= 0");
  }
}

}  // namespace manitour::plan
