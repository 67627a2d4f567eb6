#include "planner/gtsp/exact.h"

#include <limits>

#include "planner/common/demand.h"

namespace manitour::gtsp {

ExactResult SolveExact(const Instance& instance, const ExactOptions& options,
                       const StopCondition& stop) {
  ExactResult result;
  const int m = instance.num_clusters();
  if (m > options.max_clusters || m > 30) return result;
  if (m == 1) {
    result.status = ExactResult::Status::kOptimal;
    result.tour = {instance.cluster(0)[0]};
    result.cost = 0.0;
    return result;
  }
  // The start cluster is the smallest; the others are indexed 0..k-1 in the subset masks.
  int start = 0;
  for (int c = 1; c < m; ++c) {
    if (instance.cluster(c).size() < instance.cluster(start).size()) start = c;
  }
  std::vector<int> others;  // cluster ids by mask bit
  for (int c = 0; c < m; ++c)
    if (c != start) others.push_back(c);
  const int k = m - 1;
  // Compact vertex index over the non-start clusters, grouped by bit.
  std::vector<int> first(k + 1, 0), verts;
  for (int b = 0; b < k; ++b) {
    first[b] = static_cast<int>(verts.size());
    for (int v : instance.cluster(others[b])) verts.push_back(v);
  }
  first[k] = static_cast<int>(verts.size());
  const std::size_t width = verts.size();
  const std::size_t masks = std::size_t{1} << k;
  if (masks * width * sizeof(double) > options.max_table_bytes) return result;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dp(masks * width);
  std::vector<int> bit_of(width);
  for (int b = 0; b < k; ++b)
    for (int i = first[b]; i < first[b + 1]; ++i) bit_of[i] = b;

  double best = kInf;
  for (int s : instance.cluster(start)) {
    std::fill(dp.begin(), dp.end(), kInf);
    for (std::size_t i = 0; i < width; ++i) {
      dp[(std::size_t{1} << bit_of[i]) * width + i] = instance.Cost(s, verts[i]);
    }
    for (std::size_t mask = 1; mask < masks; ++mask) {
      if ((mask & 4095) == 0 && !stop.never() && stop()) {
        result.status = ExactResult::Status::kInterrupted;
        result.tour.clear();
        return result;
      }
      const double* row = &dp[mask * width];
      for (int b = 0; b < k; ++b) {
        if (!(mask >> b & 1)) continue;
        for (int i = first[b]; i < first[b + 1]; ++i) {
          const double here = row[i];
          if (here == kInf) continue;
          for (int c = 0; c < k; ++c) {
            if (mask >> c & 1) continue;
            double* next = &dp[(mask | (std::size_t{1} << c)) * width];
            for (int j = first[c]; j < first[c + 1]; ++j) {
              const double cand = here + instance.Cost(verts[i], verts[j]);
              if (cand < next[j]) next[j] = cand;
            }
          }
        }
      }
    }
    const std::size_t full = masks - 1;
    int last = -1;
    double close_best = kInf;
    for (std::size_t i = 0; i < width; ++i) {
      const double total = dp[full * width + i] + instance.Cost(verts[i], s);
      if (total < close_best) {
        close_best = total;
        last = static_cast<int>(i);
      }
    }
    if (close_best >= best) continue;
    best = close_best;
    // Walk back: the predecessor of (mask, i) is the (mask', j) whose value plus the arc gives it.
    Tour reversed;
    std::size_t mask = full;
    int i = last;
    while (true) {
      reversed.push_back(verts[i]);
      const std::size_t prev_mask = mask & ~(std::size_t{1} << bit_of[i]);
      if (prev_mask == 0) break;
      int pred = -1;
      for (std::size_t j = 0; j < width && pred < 0; ++j) {
        if (!(prev_mask >> bit_of[j] & 1)) continue;
        if (dp[prev_mask * width + j] + instance.Cost(verts[j], verts[i]) == dp[mask * width + i]) {
          pred = static_cast<int>(j);
        }
      }
      MANITOUR_DEMAND(pred >= 0);
      mask = prev_mask;
      i = pred;
    }
    reversed.push_back(s);
    result.tour.assign(reversed.rbegin(), reversed.rend());
  }
  result.status = ExactResult::Status::kOptimal;
  result.cost = TourCost(instance, result.tour);
  return result;
}

}  // namespace manitour::gtsp
