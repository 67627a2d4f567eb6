#pragma once
/// @file
/// Convex pieces of a mesh for collision checking (issue 11). MuJoCo (like most physics engines)
/// collides a mesh geom as its convex hull: a barrel section seen from inside, a concave panel or
/// any bracket with an inner corner would fill its own concavity, so that every configuration
/// working inside it is "in collision" and the planner finds no base. The mesh is split by
/// recursive median cuts of its triangles until every piece is convex within a tolerance (no
/// vertex of a piece lies more than `tolerance_m` in front of a triangle of the piece), so that
/// the union of the pieces' hulls covers the surface and exceeds it by at most the tolerance.
/// A mesh that is convex within the tolerance is one piece.

#include <Eigen/Core>
#include <vector>

#include "planner/surface/mesh.h"

namespace manitour::surface {

struct ConvexPiecesOptions {
  /// Largest concavity (m) a piece may keep: how far its hull may bridge over free space, > 0.
  /// Default 3 mm (below the planner's 1 cm clearance).
  double tolerance_m = 0.003;
  /// At most this many pieces, ≥ 1; when reached, the pieces left are kept as they are (their
  /// concavity is reported). Default 512.
  int max_pieces = 512;
  /// Each piece's surface points are also offset this far (m) into the solid along their
  /// triangle's inward normal (both ways for an open mesh), so that no hull is flat, > 0.
  /// Default 2 mm.
  double thickness_m = 0.002;
};

struct ConvexPieces {
  bool convex = false;  ///< the whole mesh is convex within the tolerance (one piece, unchanged)
  /// The points whose convex hull is each piece (mesh frame, m).
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  double max_concavity_m = 0.0;  ///< the largest concavity left in a piece
};

/// The largest distance (m) by which a vertex of `triangles` lies in front of the plane of one of
/// them (0 for a convex patch), stopping as soon as it exceeds `stop_above_m`. For an open mesh
/// (`two_sided`), behind counts as in front.
double Concavity(const TriangleMesh& mesh, const std::vector<int>& triangles, bool two_sided,
                 double stop_above_m);

/// Splits `mesh` (outward normals when closed; see OrientOutward) into convex pieces.
ConvexPieces DecomposeConvex(const TriangleMesh& mesh, const ConvexPiecesOptions& options = {});

}  // namespace manitour::surface
