#include "planner/common/trajectory.h"

#include "planner/common/error.h"

namespace manitour {

const char* ToString(LegKind kind) {
  switch (kind) {
    case LegKind::kArm:
      return "arm";
    case LegKind::kFold:
      return "fold";
    case LegKind::kBase:
      return "base";
    case LegKind::kUnfold:
      return "unfold";
  }
  return "arm";
}

LegKind LegKindFromString(const std::string& name) {
  if (name == "arm") return LegKind::kArm;
  if (name == "fold") return LegKind::kFold;
  if (name == "base") return LegKind::kBase;
  if (name == "unfold") return LegKind::kUnfold;
  throw InputError("unknown leg kind '" + name + "' (expected arm, fold, base or unfold)");
}

}  // namespace manitour
