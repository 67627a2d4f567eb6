#include "planner/surface/bvh_build.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planner/common/demand.h"

namespace manitour::surface::internal {
namespace {

// A node of the intermediate binary tree: left < 0 marks a leaf of entries [first, first + count).
struct BinaryNode {
  Eigen::AlignedBox3d box;
  int left = -1, right = -1;
  int first = 0, count = 0;
};

double HalfArea(const Eigen::AlignedBox3d& box) {
  if (box.isEmpty()) return 0.0;
  const Eigen::Vector3d s = box.sizes();
  return s.x() * s.y() + s.y() * s.z() + s.z() * s.x();
}

class BinaryBuilder {
 public:
  BinaryBuilder(const std::vector<Eigen::AlignedBox3d>& boxes, const WideBvhOptions& options,
                std::vector<int>& order)
      : boxes_(boxes), options_(options), order_(order) {
    centroids_.reserve(boxes.size());
    for (const auto& b : boxes) centroids_.emplace_back(b.center());
  }

  std::vector<BinaryNode> nodes;

  int Build(int first, int count, int depth) {
    const int index = static_cast<int>(nodes.size());
    nodes.emplace_back();
    Eigen::AlignedBox3d box, centres;
    for (int i = first; i < first + count; ++i) {
      box.extend(boxes_[order_[i]]);
      centres.extend(centroids_[order_[i]]);
    }
    nodes[index].box = box;
    nodes[index].first = first;
    nodes[index].count = count;
    if (count <= 1 || depth >= options_.max_depth) return index;

    const int mid = Split(first, count, box, centres);
    if (mid < 0) return index;  // a leaf is cheaper
    const int left = Build(first, mid - first, depth + 1);
    const int right = Build(mid, first + count - mid, depth + 1);
    nodes[index].left = left;
    nodes[index].right = right;
    return index;
  }

 private:
  // Partitions [first, first + count) and returns the first entry of the right half, or −1 when
  // the entries should stay one leaf.
  int Split(int first, int count, const Eigen::AlignedBox3d& box,
            const Eigen::AlignedBox3d& centres) {
    const int bins = options_.bins;
    const Eigen::Vector3d& lo = centres.min();
    const Eigen::Vector3d extent = centres.sizes();
    auto bin_of = [&](int t, int axis) {
      const double x = (centroids_[t][axis] - lo[axis]) * (bins / extent[axis]);
      // Written so that a NaN lands in bin 0 instead of being cast.
      return x >= bins - 1 ? bins - 1 : (x >= 0.0 ? static_cast<int>(x) : 0);
    };
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_split = 0;
    std::vector<Eigen::AlignedBox3d> bin_box(bins), right_box(bins);
    std::vector<int> bin_count(bins), right_count(bins);
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0)) continue;
      std::fill(bin_box.begin(), bin_box.end(), Eigen::AlignedBox3d());
      std::fill(bin_count.begin(), bin_count.end(), 0);
      for (int i = first; i < first + count; ++i) {
        const int b = bin_of(order_[i], axis);
        bin_box[b].extend(boxes_[order_[i]]);
        ++bin_count[b];
      }
      // right_*[s]: bins s .. bins − 1.
      Eigen::AlignedBox3d acc;
      int n = 0;
      for (int s = bins - 1; s >= 1; --s) {
        acc.extend(bin_box[s]);
        n += bin_count[s];
        right_box[s] = acc;
        right_count[s] = n;
      }
      acc.setEmpty();
      n = 0;
      for (int s = 1; s < bins; ++s) {
        acc.extend(bin_box[s - 1]);
        n += bin_count[s - 1];
        if (n == 0 || right_count[s] == 0) continue;
        const double cost = HalfArea(acc) * n + HalfArea(right_box[s]) * right_count[s];
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = s;
        }
      }
    }
    auto* begin = order_.data() + first;
    auto* end = begin + count;
    if (best_axis < 0) {
      // Every centroid coincides: split by index so that leaves stay small.
      return count <= options_.max_leaf_size ? -1 : first + count / 2;
    }
    const double area = HalfArea(box);
    const double split_cost = options_.traversal_cost * area + best_cost;
    if (count <= options_.max_leaf_size && !(split_cost < area * count)) return -1;
    const int axis = best_axis, split = best_split;
    auto* mid = std::partition(begin, end, [&](int t) { return bin_of(t, axis) < split; });
    MANITOUR_DEMAND(mid != begin && mid != end);
    return first + static_cast<int>(mid - begin);
  }

  const std::vector<Eigen::AlignedBox3d>& boxes_;
  const WideBvhOptions& options_;
  std::vector<int>& order_;
  std::vector<Eigen::Vector3d> centroids_;
};

// Float bounds that contain the double ones.
float Down(double x) {
  return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity());
}
float Up(double x) {
  return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity());
}

class Collapser {
 public:
  Collapser(const std::vector<BinaryNode>& binary, WideBvh& out) : binary_(binary), out_(out) {}

  // Makes the wide node whose children are the binary node's descendants `kids` (at most
  // kBvhWidth) and returns its index.
  int Make(std::vector<int> kids, int level) {
    out_.depth = std::max(out_.depth, level);
    // Open the internal child of largest area until the node is full.
    while (static_cast<int>(kids.size()) < kBvhWidth) {
      int open = -1;
      for (int k = 0; k < static_cast<int>(kids.size()); ++k) {
        const BinaryNode& b = binary_[kids[k]];
        if (b.left >= 0 && (open < 0 || HalfArea(b.box) > HalfArea(binary_[kids[open]].box)))
          open = k;
      }
      if (open < 0) break;
      const BinaryNode& b = binary_[kids[open]];
      kids[open] = b.left;
      kids.insert(kids.begin() + open + 1, b.right);
    }
    const int index = static_cast<int>(out_.nodes.size());
    out_.nodes.emplace_back();
    for (int k = 0; k < kBvhWidth; ++k) {
      int child = 0, count = -1;
      float lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::numeric_limits<float>::infinity();
        hi[a] = -std::numeric_limits<float>::infinity();
      }
      if (k < static_cast<int>(kids.size())) {
        const BinaryNode& b = binary_[kids[k]];
        for (int a = 0; a < 3; ++a) {
          lo[a] = Down(b.box.min()[a]);
          hi[a] = Up(b.box.max()[a]);
        }
        if (b.left < 0) {
          child = b.first;
          count = b.count;
        } else {
          child = Make({b.left, b.right}, level + 1);
          count = 0;
        }
      }
      // Written after the recursion, which may reallocate the node vector.
      WideNode& node = out_.nodes[index];
      for (int a = 0; a < 3; ++a) {
        node.lo[a][k] = lo[a];
        node.hi[a][k] = hi[a];
      }
      node.child[k] = child;
      node.count[k] = count;
    }
    return index;
  }

 private:
  const std::vector<BinaryNode>& binary_;
  WideBvh& out_;
};

}  // namespace

WideBvh BuildWideBvh(const std::vector<Eigen::AlignedBox3d>& boxes, const WideBvhOptions& options) {
  MANITOUR_DEMAND_MSG(!boxes.empty(), "a BVH needs at least one triangle");
  MANITOUR_DEMAND(options.max_leaf_size >= 1 && options.bins >= 2 &&
                  options.traversal_cost >= 0.0 && options.max_depth >= 1 &&
                  options.max_depth <= 64);
  const int n = static_cast<int>(boxes.size());
  WideBvh out;
  out.order.resize(n);
  std::iota(out.order.begin(), out.order.end(), 0);
  BinaryBuilder builder(boxes, options, out.order);
  builder.Build(0, n, 0);
  out.nodes.reserve(builder.nodes.size() / 2 + 1);
  Collapser collapser(builder.nodes, out);
  // A lone leaf becomes the root's only child.
  if (builder.nodes[0].left < 0) {
    collapser.Make({0}, 1);
  } else {
    collapser.Make({builder.nodes[0].left, builder.nodes[0].right}, 1);
  }
  return out;
}

}  // namespace manitour::surface::internal
