#include "planner/plan/calibration.h"

#include <yaml-cpp/yaml.h>

#include <limits>

#include "planner/common/atomic_file.h"
#include "planner/common/yaml_fields.h"

namespace manitour::plan {

void ApplyCalibration(const std::string& path, CspaceMetricOptions* options) {
  ParseCalibration(ReadFile(path), path, options);
}

void ParseCalibration(const std::string& text, const std::string& path,
                      CspaceMetricOptions* options) {
  // metric: {k_config, k_base, arm, profile}, every key optional (the file validate-metric writes).
  const YAML::Node root = yaml::Load(text, path);
  yaml::MapFields top(root, yaml::Where{path, ""}, {"metric"});
  yaml::MapFields m(top.Required("metric"), top.Child("metric"),
                    {"k_config", "k_base", "arm", "profile"});
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (YAML::Node n = m.Optional("k_config"))
    options->k_config = yaml::ReadDouble(n, m.Child("k_config"), 0, kInf);
  if (YAML::Node n = m.Optional("k_base"))
    options->k_base = yaml::ReadDouble(n, m.Child("k_base"), 0, kInf);
  if (YAML::Node n = m.Optional("arm")) {
    options->arm =
        yaml::ReadChoice(n, m.Child("arm"), {"max", "l2"}) == 0 ? ArmMetric::kMax : ArmMetric::kL2;
  }
  if (YAML::Node n = m.Optional("profile")) {
    options->profile = yaml::ReadChoice(n, m.Child("profile"), {"velocity", "trapezoid"}) == 0
                           ? TimeProfile::kVelocity
                           : TimeProfile::kTrapezoid;
  }
}

}  // namespace manitour::plan
