#include "planner/gtsp/tsplib_distance.h"

#include <cmath>

#include "planner/common/demand.h"

namespace manitour::gtsp {
namespace {

// TSPLIB's GEO uses this value of pi, not M_PI.
constexpr double kTsplibPi = 3.141592;
constexpr double kGeoRadiusKm = 6378.388;
constexpr double kGeomRadiusM = 6378388.0;
constexpr double kPi = 3.14159265358979323846264;

// TSPLIB's nint, as its documentation defines it (distances are non-negative).
double Nint(double x) {
  return static_cast<double>(
      static_cast<long long>(x + 0.5));  // NOLINT(bugprone-incorrect-roundings)
}

}  // namespace

bool ParseEdgeWeightType(const std::string& name, EdgeWeightType& type) {
  if (name == "EUC_2D")
    type = EdgeWeightType::kEuc2d;
  else if (name == "CEIL_2D")
    type = EdgeWeightType::kCeil2d;
  else if (name == "ATT")
    type = EdgeWeightType::kAtt;
  else if (name == "GEO")
    type = EdgeWeightType::kGeo;
  else if (name == "GEOM")
    type = EdgeWeightType::kGeom;
  else if (name == "EXPLICIT")
    type = EdgeWeightType::kExplicit;
  else
    return false;
  return true;
}

void PrepareNode(EdgeWeightType type, CoordNode& node) {
  if (type == EdgeWeightType::kGeo) {
    // DDD.MM: whole degrees (truncated, as in TSPLIB's reference code) and minutes.
    const double deg_x = std::trunc(node.x);
    const double deg_y = std::trunc(node.y);
    node.lat = kTsplibPi * (deg_x + 5.0 * (node.x - deg_x) / 3.0) / 180.0;
    node.lon = kTsplibPi * (deg_y + 5.0 * (node.y - deg_y) / 3.0) / 180.0;
  } else if (type == EdgeWeightType::kGeom) {
    node.lat = kPi * node.x / 180.0;
    node.lon = kPi * node.y / 180.0;
  }
}

double TsplibDistance(EdgeWeightType type, const CoordNode& a, const CoordNode& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  switch (type) {
    case EdgeWeightType::kEuc2d:
      return Nint(std::sqrt(dx * dx + dy * dy));
    case EdgeWeightType::kCeil2d:
      return std::ceil(std::sqrt(dx * dx + dy * dy));
    case EdgeWeightType::kAtt: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const double t = Nint(r);
      return t < r ? t + 1.0 : t;
    }
    case EdgeWeightType::kGeo: {
      const double q1 = std::cos(a.lon - b.lon);
      const double q2 = std::cos(a.lat - b.lat);
      const double q3 = std::cos(a.lat + b.lat);
      return static_cast<double>(static_cast<long long>(
          kGeoRadiusKm * std::acos(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3)) + 1.0));
    }
    case EdgeWeightType::kGeom: {
      const double dlon = a.lon - b.lon;
      const double q1 = std::cos(b.lat) * std::sin(dlon);
      const double q3 = std::sin(dlon / 2.0);
      const double q4 = std::cos(dlon / 2.0);
      const double q2 = std::sin(b.lat - a.lat) * q4 * q4 + std::sin(a.lat + b.lat) * q3 * q3;
      const double q5 = std::cos(a.lat - b.lat) * q4 * q4 - std::cos(a.lat + b.lat) * q3 * q3;
      return static_cast<double>(static_cast<long long>(
          kGeomRadiusM * std::atan2(std::sqrt(q1 * q1 + q2 * q2), q5) + 1.0));
    }
    case EdgeWeightType::kExplicit:
      break;
  }
  MANITOUR_DEMAND_MSG(false, "TsplibDistance called for an explicit instance");
  return 0.0;
}

}  // namespace manitour::gtsp
