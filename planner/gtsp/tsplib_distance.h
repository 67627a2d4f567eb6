#pragma once
/// @file
/// TSPLIB's integer distance functions (Reinelt 1995, "TSPLIB 95", §2), and LKH's GEOM, for the
/// coordinate instances of GTSP-LIB. Costs are returned as doubles holding integers.
#include <string>

namespace manitour::gtsp {

enum class EdgeWeightType { kEuc2d, kCeil2d, kAtt, kGeo, kGeom, kExplicit };

/// "EUC_2D" → kEuc2d, …; returns false for a name this reader does not support.
bool ParseEdgeWeightType(const std::string& name, EdgeWeightType& type);

/// A node of a coordinate instance, with the derived quantities the metric needs.
struct CoordNode {
  double x = 0.0, y = 0.0;      ///< as read
  double lat = 0.0, lon = 0.0;  ///< radians (GEO: TSPLIB's degrees.minutes; GEOM: decimal degrees)
};

/// Fills lat/lon of `node` for GEO or GEOM (no-op for the planar types).
void PrepareNode(EdgeWeightType type, CoordNode& node);

/// TSPLIB distance between two prepared nodes: EUC_2D nint(‖·‖), CEIL_2D ⌈‖·‖⌉, ATT
/// pseudo-Euclidean, GEO idealised sphere in km, GEOM sphere in metres (LKH). Requires type !=
/// kExplicit.
double TsplibDistance(EdgeWeightType type, const CoordNode& a, const CoordNode& b);

}  // namespace manitour::gtsp
