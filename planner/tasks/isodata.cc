#include "planner/tasks/isodata.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <tuple>

#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/tasks/task_mean.h"

namespace manitour::tasks {

void IsodataOptions::Validate() const {
  auto fail = [](const std::string& field, const std::string& expected, double found) {
    throw InputError("isodata." + field + ": expected " + expected + ", found " +
                     std::to_string(found));
  };
  if (k_init < 0) fail("k_init", "an integer >= 0 (0: automatic)", k_init);
  if (n_min < 1) fail("n_min", "an integer >= 1", n_min);
  if (i_max < 1) fail("i_max", "an integer >= 1", i_max);
  if (!std::isfinite(sigma_max) || sigma_max <= 0.0)
    fail("sigma_max", "a number > 0 (m)", sigma_max);
  if (!std::isfinite(l_min) || l_min < 0.0) fail("l_min", "a number >= 0 (m)", l_min);
  if (p_max < 0) fail("p_max", "an integer >= 0", p_max);
  if (!std::isfinite(alpha) || alpha <= 0.0 || alpha > 1.0)
    fail("alpha", "a number in (0, 1]", alpha);
  metric.Validate();
}

namespace {

struct Work {
  std::vector<Task> z;              // centroids
  std::vector<std::vector<int>> S;  // members
};

// Step 5: every task to its closest centroid (ties: lowest index).
void Allocate(const std::vector<Task>& tasks, Work& w, const TaskMetricOptions& metric) {
  w.S.assign(w.z.size(), {});
  for (int x = 0; x < static_cast<int>(tasks.size()); ++x) {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(w.z.size()); ++i) {
      const double d = TaskDistance(tasks[x], w.z[i], metric);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    w.S[best].push_back(x);
  }
}

double MeanDistance(const std::vector<Task>& tasks, const std::vector<int>& members, const Task& z,
                    const TaskMetricOptions& metric) {
  double sum = 0.0;
  for (int x : members) sum += TaskDistance(tasks[x], z, metric);
  return members.empty() ? 0.0 : sum / static_cast<double>(members.size());
}

// σ_il (step 15): RMS of each local coordinate around the centroid.
Vector6d Sigma(const std::vector<Task>& tasks, const std::vector<int>& members, const Task& z,
               const TaskMetricOptions& metric) {
  Vector6d sq = Vector6d::Zero();
  for (int x : members) sq += LocalCoordinates(z, tasks[x], metric).cwiseAbs2();
  if (!members.empty()) sq /= static_cast<double>(members.size());
  return sq.cwiseSqrt();
}

// Algorithm 2. Returns false (and leaves the outputs empty) when one side would be empty.
bool Split(const std::vector<Task>& tasks, const std::vector<int>& S, const Task& z,
           const Vector6d& sigma, const IsodataOptions& opt, std::vector<int>& S1,
           std::vector<int>& S2, Task& z1, Task& z2) {
  int pos = 0;
  sigma.maxCoeff(&pos);  // step 1 (first maximum)
  double offset = opt.alpha * sigma[pos];
  if (opt.split_rule == SplitRule::kThesis && pos < 3 && std::abs(z.p[pos]) > 0.0) {
    offset = opt.alpha * std::abs(z.p[pos]);
  }
  Vector6d delta = Vector6d::Zero();
  delta[pos] = offset;
  const Task c1 = Displace(z, -delta, opt.metric);  // steps 2–4
  const Task c2 = Displace(z, delta, opt.metric);
  S1.clear();
  S2.clear();
  for (int x : S) {  // steps 5–7
    const double d1 = TaskDistance(tasks[x], c1, opt.metric);
    const double d2 = TaskDistance(tasks[x], c2, opt.metric);
    (d1 <= d2 ? S1 : S2).push_back(x);
  }
  if (S1.empty() || S2.empty()) return false;
  z1 = MeanTask(tasks, S1, opt.metric.kind);  // step 8
  z2 = MeanTask(tasks, S2, opt.metric.kind);
  return true;
}

}  // namespace

Clustering Isodata(const std::vector<Task>& tasks, const IsodataOptions& opt) {
  opt.Validate();
  Clustering result;
  const int n = static_cast<int>(tasks.size());
  if (n == 0) return result;
  const TaskMetricOptions& metric = opt.metric;
  const int k_init = opt.k_init == 0 ? std::max(1, static_cast<int>(std::lround(n / 25.0)))
                                     : std::min(opt.k_init, n);

  // Steps 1–3: k_init distinct tasks drawn at random (partial Fisher–Yates).
  std::mt19937_64 rng(opt.seed);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  Work w;
  for (int i = 0; i < k_init; ++i) {
    const int j = i + static_cast<int>(rng() % static_cast<uint64_t>(n - i));
    std::swap(order[i], order[j]);
    w.z.push_back(tasks[order[i]]);
  }
  int iteration = 1;
  double l_min = opt.l_min;

  while (true) {
    ++iteration;                 // step 4
    Allocate(tasks, w, metric);  // step 5
    // Step 6: clusters smaller than n_min go (all of them never: the largest stays).
    bool removed = false;
    {
      size_t largest = 0;
      for (size_t i = 0; i < w.S.size(); ++i) {
        if (w.S[i].size() > w.S[largest].size()) largest = i;
      }
      Work kept;
      for (size_t i = 0; i < w.S.size(); ++i) {
        if (static_cast<int>(w.S[i].size()) < opt.n_min) {
          removed = true;
          ++result.removals;
          continue;
        }
        kept.z.push_back(w.z[i]);
        kept.S.push_back(w.S[i]);
      }
      if (kept.z.empty()) {  // every cluster was too small: keep the largest, then stop removing
        kept.z.push_back(w.z[largest]);
        kept.S.push_back(w.S[largest]);
        --result.removals;
        removed = w.S.size() > 1;
      }
      w = std::move(kept);
    }
    // Steps 7–8: centroids of the remaining clusters; k_clus = their number.
    for (size_t i = 0; i < w.z.size(); ++i) {
      if (!w.S[i].empty()) w.z[i] = MeanTask(tasks, w.S[i], metric.kind);
    }
    const int k = static_cast<int>(w.z.size());
    if (removed) continue;  // step 9

    // Step 10: Δ_i and Δ.
    std::vector<double> delta_i(k);
    double delta = 0.0;
    for (int i = 0; i < k; ++i) {
      delta_i[i] = MeanDistance(tasks, w.S[i], w.z[i], metric);
      delta += static_cast<double>(w.S[i].size()) * delta_i[i];
    }
    delta /= static_cast<double>(n);

    bool go_combine = false;
    if (iteration >= opt.i_max) {  // steps 11–12
      l_min = 0.0;
      go_combine = true;
    } else if (2 * k > k_init && (iteration % 2 == 0 || k >= 2 * k_init)) {  // steps 13–14
      go_combine = true;
    }

    if (!go_combine) {
      // Steps 15–20: split every cluster that qualifies.
      int k_clus = k;
      bool split_any = false;
      Work next;
      for (int i = 0; i < k; ++i) {
        const Vector6d sigma = Sigma(tasks, w.S[i], w.z[i], metric);
        const double sigma_i_max = sigma.maxCoeff();
        const int n_i = static_cast<int>(w.S[i].size());
        const bool wants =
            sigma_i_max > opt.sigma_max &&
            ((delta_i[i] > delta && n_i > 2 * (opt.n_min + 1)) || 2 * k_clus <= k_init);
        std::vector<int> S1, S2;
        Task z1, z2;
        if (wants && Split(tasks, w.S[i], w.z[i], sigma, opt, S1, S2, z1, z2)) {
          next.z.push_back(z1);
          next.S.push_back(S1);
          next.z.push_back(z2);
          next.S.push_back(S2);
          ++k_clus;
          ++result.splits;
          split_any = true;
        } else {
          next.z.push_back(w.z[i]);
          next.S.push_back(w.S[i]);
        }
      }
      w = std::move(next);
      if (split_any) continue;  // step 20
    }

    // Steps 21–23: combine up to P_max closest pairs below L_min, each cluster at most once.
    std::vector<std::tuple<double, int, int>> pairs;
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        const double d = TaskDistance(w.z[i], w.z[j], metric);
        if (d < l_min) pairs.emplace_back(d, i, j);
      }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> used(k, false);
    std::vector<bool> gone(k, false);
    int combined = 0;
    for (const auto& [d, i, j] : pairs) {
      if (combined >= opt.p_max) break;
      if (used[i] || used[j]) continue;
      used[i] = used[j] = true;
      std::vector<int> members = w.S[i];
      members.insert(members.end(), w.S[j].begin(), w.S[j].end());
      std::sort(members.begin(), members.end());
      w.S[i] = members;
      w.z[i] = MeanTask(tasks, members, metric.kind);
      gone[j] = true;
      ++combined;
      ++result.merges;
    }
    if (combined > 0) {
      Work next;
      for (int i = 0; i < k; ++i) {
        if (gone[i]) continue;
        next.z.push_back(w.z[i]);
        next.S.push_back(w.S[i]);
      }
      w = std::move(next);
    }
    if (iteration < opt.i_max) continue;  // step 24
    break;
  }

  // Step 25: the clusters, with their statistics.
  result.iterations = iteration;
  result.assignment.assign(n, -1);
  for (size_t i = 0; i < w.z.size(); ++i) {
    Cluster c;
    c.centroid = w.z[i];
    c.centroid.name = "cluster_" + std::to_string(i);
    c.members = w.S[i];
    c.mean_distance = MeanDistance(tasks, c.members, c.centroid, metric);
    c.sigma_max = Sigma(tasks, c.members, c.centroid, metric).maxCoeff();
    for (int x : c.members) result.assignment[x] = static_cast<int>(i);
    result.clusters.push_back(std::move(c));
  }
  for (int x = 0; x < n; ++x) MANITOUR_DEMAND(result.assignment[x] >= 0);
  return result;
}

}  // namespace manitour::tasks
