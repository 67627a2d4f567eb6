// The heuristic solver: iterated large-neighbourhood search with local search, one chain per
// thread.
#include "planner/gtsp/solver.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "planner/common/error.h"
#include "planner/common/random.h"
#include "planner/gtsp/search_internal.h"

namespace manitour::gtsp {
namespace {

using internal::Deadline;
using internal::Insertion;
using internal::Removal;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Roulette-wheel choice among adaptive weights, with scores smoothed per segment (Ropke–Pisinger).
class Adaptive {
 public:
  explicit Adaptive(int n) : w_(n, 1.0), score_(n, 0.0), uses_(n, 0) {}
  int Pick(std::mt19937_64& rng) const {
    double total = 0.0;
    for (double w : w_) total += w;
    double r = std::uniform_real_distribution<double>(0.0, total)(rng);
    for (std::size_t i = 0; i + 1 < w_.size(); ++i) {
      if ((r -= w_[i]) < 0.0) return static_cast<int>(i);
    }
    return static_cast<int>(w_.size()) - 1;
  }
  void Reward(int i, double score) {
    score_[i] += score;
    ++uses_[i];
  }
  void EndSegment() {
    for (std::size_t i = 0; i < w_.size(); ++i) {
      if (uses_[i] > 0) w_[i] = 0.7 * w_[i] + 0.3 * (score_[i] / uses_[i]);
      w_[i] = std::max(w_[i], 0.05);
      score_[i] = 0.0;
      uses_[i] = 0;
    }
  }

 private:
  std::vector<double> w_, score_;
  std::vector<int> uses_;
};

struct ChainResult {
  Tour best;
  double best_cost = 0.0;
  double initial_cost = 0.0;
  double best_time_s = 0.0;
  int64_t iterations = 0;
  StopReason stop = StopReason::kTimeLimit;
};

struct ChainSetup {
  const Instance* instance;
  const SolverOptions* options;
  const Tour* warm;
  Clock::time_point start;
  double time_limit_s;
  int64_t stagnation_limit;
  int64_t restart_limit;
  std::atomic<bool>* stop_flag;
  const internal::ClusterNeighbors* neighbors;
};

ChainResult RunChain(const ChainSetup& s, uint64_t seed) {
  const Instance& inst = *s.instance;
  const SolverOptions& o = *s.options;
  const int m = inst.num_clusters();
  std::mt19937_64 rng(seed);
  const Deadline deadline(s.start + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(s.time_limit_s)),
                          s.stop_flag);
  internal::LocalSearch local(inst, *s.neighbors);
  ChainResult r;
  Tour cur = s.warm ? *s.warm : internal::Construct(inst, rng, deadline);
  r.initial_cost = TourCost(inst, cur);
  r.best = cur;
  r.best_cost = r.initial_cost;
  local.Run(cur, {}, deadline);
  double cur_cost = TourCost(inst, cur);
  const double eps = 1e-9 * std::max(1.0, std::fabs(r.initial_cost) / m);
  if (cur_cost < r.best_cost) {
    r.best = cur;
    r.best_cost = cur_cost;
    r.best_time_s = Seconds(s.start, Clock::now());
  }
  // Small instances need relatively larger removals to leave a local optimum.
  const int kmax =
      std::max(std::min(m - 1, 6), static_cast<int>(std::lround(o.max_removal_fraction * m)));
  const int size_limits[3] = {std::max(1, std::min(kmax, m / 20)),
                              std::max(1, std::min(kmax, m / 7)), kmax};
  Adaptive removal(static_cast<int>(Removal::kCount));
  Adaptive insertion(static_cast<int>(Insertion::kCount));
  Adaptive size(3);
  int64_t since_best = 0, since_restart = 0;
  std::vector<int> removed, dirty, pos(m);
  Tour cand;
  for (;;) {
    if (o.target_cost >= 0.0 && r.best_cost <= o.target_cost + eps) {
      r.stop = StopReason::kTargetReached;
      if (s.stop_flag) s.stop_flag->store(true);
      break;
    }
    if (o.max_iterations > 0 && r.iterations >= o.max_iterations) {
      r.stop = StopReason::kIterationLimit;
      break;
    }
    if (s.stagnation_limit > 0 && since_best >= s.stagnation_limit) {
      r.stop = StopReason::kStagnation;
      break;
    }
    if (deadline.Expired()) {
      r.stop = StopReason::kTimeLimit;
      break;
    }
    ++r.iterations;
    const int rop = removal.Pick(rng), iop = insertion.Pick(rng), sop = size.Pick(rng);
    const int lo = sop == 0 ? 1 : size_limits[sop - 1];
    const int k = std::uniform_int_distribution<int>(lo, size_limits[sop])(rng);
    cand = cur;
    internal::RemoveClusters(inst, static_cast<Removal>(rop), k, rng, cand, removed);
    internal::InsertClusters(inst, *s.neighbors, static_cast<Insertion>(iop), rng, cand, removed);
    for (int i = 0; i < m; ++i) pos[inst.cluster_of(cand[i])] = i;
    dirty.clear();
    for (int c : removed) {
      dirty.push_back(c);
      dirty.push_back(inst.cluster_of(cand[(pos[c] + 1) % m]));
      dirty.push_back(inst.cluster_of(cand[(pos[c] + m - 1) % m]));
    }
    local.Run(cand, dirty, deadline);
    const double c = TourCost(inst, cand);
    const double progress = o.max_iterations > 0 ? static_cast<double>(r.iterations) /
                                                       static_cast<double>(o.max_iterations)
                                                 : Seconds(s.start, Clock::now()) / s.time_limit_s;
    const double threshold = o.initial_threshold * std::max(0.0, 1.0 - progress);
    double score = 0.0;
    ++since_best;
    ++since_restart;
    if (c < r.best_cost - eps) {
      r.best = cand;
      r.best_cost = c;
      r.best_time_s = Seconds(s.start, Clock::now());
      since_best = 0;
      since_restart = 0;
      score = 3.0;
    }
    if (c < cur_cost - eps) {
      score = std::max(score, 1.5);
      cur.swap(cand);
      cur_cost = c;
    } else if (c <= r.best_cost + threshold * std::fabs(r.best_cost) && c > cur_cost + eps) {
      // Worse, but within the threshold of the best: accepted (equal-cost tours are not).
      score = std::max(score, 0.5);
      cur.swap(cand);
      cur_cost = c;
    }
    removal.Reward(rop, score);
    insertion.Reward(iop, score);
    size.Reward(sop, score);
    if (r.iterations % 50 == 0) {
      removal.EndSegment();
      insertion.EndSegment();
      size.EndSegment();
    }
    if (since_restart >= s.restart_limit) {
      cur = r.best;
      cur_cost = r.best_cost;
      since_restart = 0;
    }
  }
  return r;
}

}  // namespace

SolveResult Solve(const Instance& instance, const SolverOptions& options, const Tour* warm_start) {
  options.Validate();
  if (warm_start) {
    const std::string why = TourProblem(instance, *warm_start);
    if (!why.empty()) throw InputError("warm start: " + why);
  }
  const Clock::time_point start = Clock::now();
  const int m = instance.num_clusters();
  SolveResult result;
  if (m <= 2) {
    Tour t = warm_start ? *warm_start : Tour{};
    if (!warm_start) {
      for (int c = 0; c < m; ++c) t.push_back(instance.cluster(c)[0]);
    }
    result.initial_cost = TourCost(instance, t);
    result.cost = OptimizeVertices(instance, t);
    result.tour = t;
    result.stop = StopReason::kTrivial;
    result.time_s = Seconds(start, Clock::now());
    return result;
  }
  ChainSetup setup;
  setup.instance = &instance;
  setup.options = &options;
  setup.warm = warm_start;
  setup.start = start;
  setup.time_limit_s =
      options.time_limit_s > 0.0 ? options.time_limit_s : options.time_per_cluster_s * m;
  setup.stagnation_limit =
      options.stagnation_iterations > 0
          ? options.stagnation_iterations
          : (options.stagnation_per_cluster > 0.0
                 ? std::max<int64_t>(200, std::llround(options.stagnation_per_cluster * m))
                 : 0);
  setup.restart_limit = options.restart_iterations > 0 ? options.restart_iterations : 20 + m / 2;
  std::atomic<bool> stop_flag(false);
  setup.stop_flag = &stop_flag;

  const internal::ClusterNeighbors neighbors = internal::ComputeNeighbors(
      instance, options.neighbors,
      Deadline(start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(0.25 * setup.time_limit_s)),
               nullptr));
  setup.neighbors = &neighbors;
  std::vector<ChainResult> chains(options.num_threads);
  std::vector<std::thread> workers;
  for (int i = 1; i < options.num_threads; ++i) {
    workers.emplace_back([&, i] { chains[i] = RunChain(setup, DeriveSeed(options.seed, i)); });
  }
  chains[0] = RunChain(setup, DeriveSeed(options.seed, uint64_t{0}));
  for (std::thread& w : workers) w.join();

  int best = 0;
  for (int i = 1; i < options.num_threads; ++i) {
    if (chains[i].best_cost < chains[best].best_cost) best = i;
  }
  result.tour = chains[best].best;
  result.cost = TourCost(instance, result.tour);
  result.initial_cost = chains[best].initial_cost;
  result.best_time_s = chains[best].best_time_s;
  result.stop = chains[best].stop;
  for (const ChainResult& c : chains) result.iterations += c.iterations;
  result.time_s = Seconds(start, Clock::now());
  return result;
}

}  // namespace manitour::gtsp
