// The heuristic solver: iterated large-neighbourhood search with local search, one chain per
// thread.
#include "planner/gtsp/solver.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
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
  double cpu_start_s;  // ThreadCpuSeconds() of the caller's thread at the start
  double time_limit_s;
  int64_t iteration_limit;  // 0: none (the acceptance schedule then follows the clock)
  int64_t stagnation_limit;
  int64_t restart_limit;
  int population;            // 1: a single LNS walk
  int64_t child_iterations;  // LNS iterations per population member
  internal::StopState* stop_state;
  const StopCondition* user_stop;  // evaluated by chain 0 only (the caller's thread)
  const internal::ClusterNeighbors* neighbors;
};

// From this many clusters on, the first tour follows a space-filling curve (near-linear) instead
// of the randomised cheapest insertion.
constexpr int kLargeClusters = 1500;

ChainResult RunChain(const ChainSetup& s, uint64_t seed, bool caller_thread) {
  const Instance& inst = *s.instance;
  const SolverOptions& o = *s.options;
  const int m = inst.num_clusters();
  std::mt19937_64 rng(seed);
  const StopCondition* user = caller_thread ? s.user_stop : nullptr;
  // With CPU time, the caller's thread counts from Solve()'s start, another from its own.
  const double cpu_start = caller_thread ? s.cpu_start_s : internal::ThreadCpuSeconds();
  const Deadline deadline =
      o.cpu_time ? Deadline::OnThreadCpu(cpu_start + s.time_limit_s, s.stop_state, user)
                 : Deadline(s.start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(s.time_limit_s)),
                            s.stop_state, user);
  auto elapsed_s = [&]() {
    return o.cpu_time ? internal::ThreadCpuSeconds() - cpu_start : Seconds(s.start, Clock::now());
  };
  internal::LocalSearch local(inst, *s.neighbors);
  internal::LnsWalk walk(inst, *s.neighbors, local, o.max_removal_fraction, s.restart_limit);
  ChainResult r;
  auto construct = [&]() {
    return m >= kLargeClusters ? internal::ConstructLarge(inst, *s.neighbors, deadline)
                               : internal::Construct(inst, *s.neighbors, rng, deadline);
  };
  Tour first = s.warm ? *s.warm : construct();
  r.initial_cost = TourCost(inst, first);
  r.best = first;
  r.best_cost = r.initial_cost;
  const double eps = 1e-9 * std::max(1.0, std::fabs(r.initial_cost) / m);
  int64_t since_best = 0;
  auto offer = [&](const Tour& t, double cost) {
    if (cost < r.best_cost - eps) {
      r.best = t;
      r.best_cost = cost;
      r.best_time_s = Seconds(s.start, Clock::now());
      since_best = 0;
    }
  };
  local.Run(first, {}, deadline);
  offer(first, TourCost(inst, first));

  // The stagnation stop applies once the population is built.
  bool population_built = s.population <= 1;
  auto stopped = [&]() {
    if (o.target_cost >= 0.0 && r.best_cost <= o.target_cost + eps) {
      r.stop = StopReason::kTargetReached;
      s.stop_state->stop.store(true);
      return true;
    }
    if (s.iteration_limit > 0 && r.iterations >= s.iteration_limit) {
      r.stop = StopReason::kIterationLimit;
      return true;
    }
    if (population_built && s.stagnation_limit > 0 && since_best >= s.stagnation_limit) {
      r.stop = StopReason::kStagnation;
      return true;
    }
    if (deadline.Expired()) {
      r.stop = StopReason::kTimeLimit;
      return true;
    }
    return false;
  };
  // `budget` LNS iterations from `start`; the walk's best is then walk.best().
  auto improve = [&](const Tour& start, int64_t budget) {
    walk.Reset(start);
    for (int64_t i = 0; i < budget && !stopped(); ++i) {
      ++r.iterations;
      ++since_best;
      const double progress = s.iteration_limit > 0 ? static_cast<double>(r.iterations) /
                                                          static_cast<double>(s.iteration_limit)
                                                    : elapsed_s() / s.time_limit_s;
      const double threshold = o.initial_threshold * std::max(0.0, 1.0 - progress);
      if (walk.Step(rng, threshold, deadline)) offer(walk.best(), walk.best_cost());
    }
  };
  if (s.population <= 1) {
    improve(first, std::numeric_limits<int64_t>::max());
    return r;
  }

  // Memetic layer: a population of LNS-improved tours; children by ordered crossover, each
  // improved by the local search and a short LNS walk; the worst member is replaced.
  const std::size_t capacity = static_cast<std::size_t>(s.population);
  internal::Population pop(eps);
  auto fill = [&](const Tour* start) {
    for (std::size_t attempt = 0; pop.size() < capacity && attempt < 2 * capacity; ++attempt) {
      if (stopped()) return;
      Tour t = start && attempt == 0 ? *start : construct();
      if (!start || attempt > 0) local.Run(t, {}, deadline);
      improve(t, s.child_iterations);
      pop.Offer(walk.best(), walk.best_cost(), capacity);
    }
  };
  fill(&first);
  population_built = true;
  since_best = 0;
  int64_t generations_since_best = 0;
  double last_best = r.best_cost;
  while (!stopped()) {
    const Tour& a = pop.Tournament(rng);
    const Tour* b = &pop.Tournament(rng);
    for (int retry = 0; retry < 3 && b == &a; ++retry) b = &pop.Tournament(rng);
    Tour child = internal::OrderedCrossover(inst, a, *b, rng);
    local.Run(child, {}, deadline);
    improve(child, s.child_iterations);
    pop.Offer(walk.best(), walk.best_cost(), capacity);
    if (r.best_cost < last_best) {
      last_best = r.best_cost;
      generations_since_best = 0;
    } else if (++generations_since_best >= 3 * s.population) {
      // The population has converged: keep its best, rebuild the others.
      pop.KeepBest();
      fill(nullptr);
      generations_since_best = 0;
    }
  }
  return r;
}

}  // namespace

namespace internal {
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace internal

SolveResult Solve(const Instance& instance, const SolverOptions& options, const Tour* warm_start,
                  const StopCondition& stop) {
  options.Validate();
  if (warm_start) {
    const std::string why = TourProblem(instance, *warm_start);
    if (!why.empty()) throw InputError("warm start: " + why);
  }
  const Clock::time_point start = Clock::now();
  const double cpu_start_s = internal::ThreadCpuSeconds();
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
  setup.cpu_start_s = cpu_start_s;
  setup.time_limit_s =
      std::max(options.time_limit_s > 0.0 ? options.time_limit_s : options.time_per_cluster_s * m,
               options.min_time_per_cluster_s * m);
  setup.iteration_limit =
      options.max_iterations > 0
          ? options.max_iterations
          : (options.iterations_per_cluster > 0.0
                 ? std::max<int64_t>(options.min_iterations,
                                     std::llround(options.iterations_per_cluster * m))
                 : 0);
  setup.stagnation_limit =
      options.stagnation_iterations > 0
          ? options.stagnation_iterations
          : (options.stagnation_per_cluster > 0.0
                 ? std::max<int64_t>(200, std::llround(options.stagnation_per_cluster * m))
                 : 0);
  setup.restart_limit = options.restart_iterations > 0 ? options.restart_iterations : 20 + m / 2;
  setup.population = options.population_size > 0 ? options.population_size
                                                 : (m <= internal::kSingleWalkClusters ? 12 : 1);
  setup.child_iterations =
      options.child_iterations > 0 ? options.child_iterations : std::max<int64_t>(20, m / 2);
  internal::StopState state;
  setup.stop_state = &state;
  setup.user_stop = &stop;

  // The candidate lists may take a quarter of the time cap; without them the moves scan the tour.
  internal::StopState neighbors_state;
  const internal::ClusterNeighbors neighbors = internal::ComputeNeighbors(
      instance, options.neighbors,
      options.cpu_time
          ? Deadline::OnThreadCpu(cpu_start_s + 0.25 * setup.time_limit_s, &neighbors_state, &stop)
          : Deadline(start + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(0.25 * setup.time_limit_s)),
                     &neighbors_state, &stop));
  if (neighbors_state.timed_out.load()) state.timed_out.store(true);
  if (neighbors_state.interrupted.load()) state.interrupted.store(true), state.stop.store(true);
  setup.neighbors = &neighbors;
  std::vector<ChainResult> chains(options.num_threads);
  std::vector<std::thread> workers;
  for (int i = 1; i < options.num_threads; ++i) {
    workers.emplace_back(
        [&, i] { chains[i] = RunChain(setup, DeriveSeed(options.seed, i), false); });
  }
  chains[0] = RunChain(setup, DeriveSeed(options.seed, uint64_t{0}), true);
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
  if (state.interrupted.load() && result.stop != StopReason::kTargetReached) {
    result.stop = StopReason::kInterrupted;
  }
  result.hit_time_limit = state.timed_out.load();
  for (const ChainResult& c : chains) result.iterations += c.iterations;
  result.time_s = Seconds(start, Clock::now());
  return result;
}

}  // namespace manitour::gtsp
