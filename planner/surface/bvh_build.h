#pragma once
/// @file
/// Construction of the 4-wide bounding-volume hierarchy behind Bvh: a binary tree by the binned
/// surface-area heuristic (Wald, "On fast construction of SAH-based bounding volume hierarchies",
/// IEEE RT 2007), collapsed into nodes of up to four children whose boxes are stored in float,
/// structure of arrays, so that one node answers four box tests with packed instructions.

#include <Eigen/Geometry>
#include <vector>

namespace manitour::surface::internal {

/// Number of children of a wide node.
inline constexpr int kBvhWidth = 4;

/// One node of the wide tree: 128 bytes, two cache lines. Child k's box is
/// [lo[0][k], hi[0][k]] × [lo[1][k], hi[1][k]] × [lo[2][k], hi[2][k]] (float, rounded outwards so
/// that it contains the double box of its triangles). count[k] > 0: child k is a leaf of count[k]
/// consecutive entries of the order from child[k]; count[k] == 0: child k is node child[k];
/// count[k] < 0: no child (its box is empty: lo = +inf, hi = −inf).
struct alignas(64) WideNode {
  float lo[3][kBvhWidth];
  float hi[3][kBvhWidth];
  int child[kBvhWidth];
  int count[kBvhWidth];
};

struct WideBvhOptions {
  int max_leaf_size = 4;        ///< a leaf holds at most this many triangles, unless they cannot be
                                ///< split (coincident centroids, depth limit); ≥ 1
  int bins = 16;                ///< SAH bins per axis, ≥ 2
  double traversal_cost = 1.0;  ///< cost of a box test relative to a triangle test, ≥ 0
  int max_depth = 64;           ///< binary depth beyond which the rest becomes one leaf, 1..64
};

struct WideBvh {
  std::vector<WideNode> nodes;  ///< nodes[0] is the root
  std::vector<int> order;       ///< leaf entry i holds triangle order[i]
  int depth = 0;                ///< levels of wide nodes (1 for a lone root)
};

/// Builds the tree over triangles with the given bounding boxes (one per triangle, finite).
/// @pre boxes is non-empty and the options are in range (MANITOUR_DEMAND).
WideBvh BuildWideBvh(const std::vector<Eigen::AlignedBox3d>& boxes,
                     const WideBvhOptions& options = {});

}  // namespace manitour::surface::internal
