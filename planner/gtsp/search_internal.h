#pragma once
/// @file
/// Internals of the heuristic solver (not a public API): the deadline, the local search over the
/// cluster order with vertex re-selection, and the removal / insertion operators of the LNS.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "planner/common/stop_condition.h"
#include "planner/gtsp/instance.h"

namespace manitour::gtsp::internal {

/// Above this many clusters the solver runs a single LNS walk, not a population of 12 (Solve's
/// automatic population size: the population's first members alone take 6 × clusters iterations,
/// most of a 0.02 s × clusters budget on the 235–1183-cluster GTSP-LIB instances), and the search
/// changes with it: larger removals are capped (LnsWalk), and on
/// instances with points the candidate lists take quadrants and the local search moves in place.
constexpr int kSingleWalkClusters = 220;

/// Why the threads of one Solve() stop, shared by them.
struct StopState {
  std::atomic<bool> stop{false};         ///< every thread: return now with the best tour
  std::atomic<bool> timed_out{false};    ///< the time cap cut a step short somewhere
  std::atomic<bool> interrupted{false};  ///< the caller's StopCondition fired
};

/// CPU time used by the calling thread, in seconds (CLOCK_THREAD_CPUTIME_ID).
double ThreadCpuSeconds();

/// A time cap — on the wall clock, or on the CPU time of the thread that evaluates it — plus the
/// shared stop state and, on the caller's thread only, the caller's StopCondition (so its
/// callback runs on the thread that called Solve()).
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline(Clock::time_point end, StopState* state, const StopCondition* user = nullptr)
      : end_(end), state_(state), user_(user != nullptr && !user->never() ? user : nullptr) {}
  /// Expires once ThreadCpuSeconds() (on the evaluating thread) reaches `cpu_end_s`.
  static Deadline OnThreadCpu(double cpu_end_s, StopState* state, const StopCondition* user) {
    Deadline d(Clock::time_point::max(), state, user);
    d.cpu_end_s_ = cpu_end_s;
    return d;
  }
  bool Expired() const {
    if (state_ && state_->stop.load(std::memory_order_relaxed)) return true;
    if (cpu_end_s_ >= 0.0 ? ThreadCpuSeconds() >= cpu_end_s_ : Clock::now() >= end_) {
      if (state_) state_->timed_out.store(true), state_->stop.store(true);
      return true;
    }
    if (user_ && (*user_)()) {
      if (state_) state_->interrupted.store(true), state_->stop.store(true);
      return true;
    }
    return false;
  }

 private:
  Clock::time_point end_;
  double cpu_end_s_ = -1.0;  // < 0: the wall clock
  StopState* state_;
  const StopCondition* user_;
};

/// The planar centroids of the clusters (the mean of their vertices' Instance::points()) and
/// their bounding box. @pre the instance has points (MANITOUR_DEMAND).
struct ClusterCentroids {
  std::vector<double> x, y;
  double lo_x = 0, lo_y = 0, hi_x = 0, hi_y = 0;
};
ClusterCentroids ComputeClusterCentroids(const Instance& instance);

/// The `k` nearest clusters of every cluster, by the cheapest arc between their vertices in either
/// direction (exact when n² is small; else by the planar distance of the cluster centroids when
/// the instance has points, or between the first vertices of the clusters). Empty when the
/// instance is too large for it (then the moves scan the whole tour).
struct ClusterNeighbors {
  int k = 0;
  std::vector<int> list;  ///< list[c * k + i]: the i-th nearest cluster of c
  bool empty() const { return k == 0; }
  const int* of(int c) const { return &list[static_cast<std::size_t>(c) * k]; }
};
ClusterNeighbors ComputeNeighbors(const Instance& instance, int k, const Deadline& deadline);

/// Local search over a tour: cluster re-insertion with the best vertex (GLNS "move"), 2-opt (with
/// prefix sums, so asymmetric costs are exact), or-opt of 2–3 clusters in both orientations, and
/// the exact cluster optimisation (over the whole tour, or above 1000 clusters in windows around
/// the changed clusters), driven by a queue of "dirty" clusters (don't-look bits). On instances
/// with points above 220 clusters, with symmetric costs, also the or-opt of segments of any
/// length, found through the candidate lists (a sequential 3-opt move), and the cluster
/// optimisation in windows from 220 clusters on.
class LocalSearch {
 public:
  LocalSearch(const Instance& instance, const ClusterNeighbors& neighbors);
  /// Improves `tour` in place to a local optimum (or until the deadline). Moves start from the
  /// clusters in `dirty` (all clusters if `dirty` is empty). Never makes the tour worse.
  void Run(Tour& tour, const std::vector<int>& dirty, const Deadline& deadline);

 private:
  bool TryReinsert(int p);
  bool TryTwoOpt(int p);
  bool TryOrOpt(int p, int length);
  // Or-opt of a segment of any length (symmetric costs, geometric instances): see
  // local_search.cc.
  bool TrySegmentInsertion(int p);
  void Mark(int vertex);
  // The cluster optimisation of large tours: OptimizeWindow() around the touched clusters.
  bool OptimizeTouchedWindows();
  // OptimizeVertices() on the whole tour; true (and the changed clusters marked) if it improved.
  bool OptimizeWholeTour();
  void Reindex();
  // pos_ of the clusters at positions from..to of t_.
  void ReindexRange(int from, int to);
  void UpdatePrefix();
  double D(int u, int v) const { return instance_.Cost(u, v); }

  const Instance& instance_;
  const ClusterNeighbors& nb_;
  int m_ = 0;
  double eps_ = 1e-9;
  Tour t_;
  std::vector<int> pos_;     // position of each cluster in t_
  std::vector<char> dirty_;  // per cluster
  std::vector<int> queue_;
  std::vector<int> touched_;        // clusters marked since the last cluster optimisation
  std::vector<char> touched_flag_;  // per cluster
  // Above this many clusters the cluster optimisation is windowed, not over the whole tour.
  static constexpr int kWindowedClusters = 1000;
  // Instances with points (Instance::points(), GTSP-LIB) above kSingleWalkClusters (where the
  // solver runs a single LNS walk) are "geometric": their clusters are compact, and the search adds
  // the segment insertion, the cluster optimisation windowed from here on (not from
  // kWindowedClusters), or-opt in place and the final passes over every cluster. Plans (no points)
  // keep the search as it was: on the airfoil plan's instance (337 clusters of up to 30
  // configurations) the windowed cluster optimisation and the segment insertion gave worse tours.
  bool geometric_ = false;
  static constexpr int kWindowMargin = 4;
  // Edges tried by the current move: seen_[i] == stamp_ (i: a position, or an offset from it).
  void NewStamp();
  bool Seen(int i) {
    if (seen_[i] == stamp_) return true;
    seen_[i] = stamp_;
    return false;
  }
  std::vector<uint32_t> seen_;
  uint32_t stamp_ = 0;
  std::vector<double> pf_, pb_;  // prefix sums of forward / backward arc costs
  bool prefix_valid_ = false;
  Tour scratch_;
};

/// Or-opt's move in place: the `length` entries of `t` at p, p+1, … (cyclic) go between positions q
/// and q + 1 (cyclic, outside the segment: q = p + off with length ≤ off ≤ m − 2), reversed or
/// not. The result is the cycle b…x, segment, y…a (x = t[q], y = t[q + 1], a and b around the
/// segment) in some rotation: only the entries between the segment and the edge on the shorter
/// side are rewritten, unless that stretch wraps around the array's end (then the whole array is
/// rotated first). Returns the first and last index rewritten.
std::pair<int, int> MoveSegment(Tour& t, int p, int length, int q, bool reversed);

/// The exact vertex choice of the `len` consecutive positions from..from+len-1 (cyclic) of `tour`,
/// the vertices before and after them fixed: a shortest path through their layers. 1 ≤ len ≤
/// m − 2. Changes `tour` only if that is strictly shorter; returns the gain (≥ 0).
double OptimizeWindow(const Instance& instance, Tour& tour, int from, int len);

/// Removal heuristics of the LNS.
enum class Removal { kRandom, kSegment, kWorst, kRelated, kCount };
/// Insertion heuristics of the LNS.
enum class Insertion { kCheapest, kNoisy, kCount };

/// Removes `k` clusters from `tour` (which keeps at least one vertex); their ids go to `removed`.
void RemoveClusters(const Instance& instance, Removal how, int k, std::mt19937_64& rng, Tour& tour,
                    std::vector<int>& removed);
/// Cheapest place for cluster `c` in `tour` (a partial tour): returns the cost increase, sets the
/// vertex `best_w` and the edge `best_q` (insert after position best_q; -1 for an empty tour).
/// With candidate lists (`nb` not empty, `pos` the positions of the clusters in the tour, -1 if
/// absent) only the edges next to c's nearby clusters are tried, unless none is in the tour.
/// `noise` > 0 scales each cost by a random factor in [1 - noise, 1 + noise].
double BestInsertion(const Instance& instance, const ClusterNeighbors* nb,
                     const std::vector<int>* pos, const Tour& tour, int c, double noise,
                     std::mt19937_64& rng, int& best_w, int& best_q);
/// Inserts every cluster of `removed` (in random order) at its cheapest position with its best
/// vertex; kNoisy perturbs the insertion costs by a factor in [1 - 0.15, 1 + 0.15].
void InsertClusters(const Instance& instance, const ClusterNeighbors& neighbors, Insertion how,
                    std::mt19937_64& rng, Tour& tour, std::vector<int> removed);
/// A first tour: clusters in random order, each inserted at its cheapest position with its best
/// vertex (with candidate lists when `neighbors` is not empty). If the deadline passes, the
/// remaining clusters are appended (still a valid tour).
Tour Construct(const Instance& instance, const ClusterNeighbors& neighbors, std::mt19937_64& rng,
               const Deadline& deadline);
/// A first tour in O(m log m + n·max|C|) for large instances: the clusters in the order of their
/// representatives along a Hilbert curve (the instance's vertex points) or, without points, a
/// greedy nearest-neighbour walk over the candidate lists; then the exact vertex choice.
Tour ConstructLarge(const Instance& instance, const ClusterNeighbors& neighbors,
                    const Deadline& deadline);

/// Roulette-wheel choice among adaptive weights, with scores smoothed per segment
/// (Ropke–Pisinger).
class Adaptive {
 public:
  explicit Adaptive(int n) : w_(n, 1.0), score_(n, 0.0), uses_(n, 0) {}
  int Pick(std::mt19937_64& rng) const;
  void Reward(int i, double score) {
    score_[i] += score;
    ++uses_[i];
  }
  void EndSegment();

 private:
  std::vector<double> w_, score_;
  std::vector<int> uses_;
};

/// One trajectory of the large-neighbourhood search: the current tour, the best tour since the
/// last Reset(), adaptive operator weights (kept across resets) and the restart to the best.
class LnsWalk {
 public:
  /// `restart_limit`: iterations without a new walk best before the walk returns to its best.
  LnsWalk(const Instance& instance, const ClusterNeighbors& neighbors, LocalSearch& local,
          double max_removal_fraction, int64_t restart_limit);
  /// Starts from `tour` (a valid tour, ideally a local optimum).
  void Reset(const Tour& tour);
  /// One destroy–repair–improve step. A candidate replaces the current tour if it is better, or
  /// worse but within `threshold` × |best| of the walk's best. Returns true on a new walk best.
  bool Step(std::mt19937_64& rng, double threshold, const Deadline& deadline);
  const Tour& best() const { return best_; }
  double best_cost() const { return best_cost_; }

 private:
  const Instance& inst_;
  const ClusterNeighbors& nb_;
  LocalSearch& local_;
  int m_;
  int64_t restart_limit_;
  int size_limits_[3];
  Adaptive removal_, insertion_, size_;
  int64_t steps_ = 0, since_improvement_ = 0;
  double eps_ = 1e-9;
  Tour cur_, best_, cand_;
  double cur_cost_ = 0.0, best_cost_ = 0.0;
  std::vector<int> removed_, dirty_, pos_;
};

/// GK-style ordered crossover on the cluster sequences: a random segment of `a` (with its
/// vertices), then the other clusters in the cyclic order in which `b` visits them (with b's
/// vertices), starting after the segment's last cluster. For symmetric instances `b` is read in
/// the direction that agrees with more of a's successions. The result is a valid tour when a and
/// b are.
Tour OrderedCrossover(const Instance& instance, const Tour& a, const Tour& b, std::mt19937_64& rng);

/// A population of distinct tours (GK memetic algorithm): binary-tournament parents,
/// replacement of the worst, duplicates (same cost) rejected.
class Population {
 public:
  explicit Population(double eps) : eps_(eps) {}
  /// Adds `tour` if its cost differs from every member's; when `capacity` is reached it replaces
  /// the worst member, and only if it is better. Returns true if added.
  bool Offer(const Tour& tour, double cost, std::size_t capacity);
  /// A member chosen by a binary tournament (the better of two random members).
  const Tour& Tournament(std::mt19937_64& rng) const;
  std::size_t size() const { return members_.size(); }
  /// Keeps only the best member.
  void KeepBest();

 private:
  struct Member {
    Tour tour;
    double cost;
  };
  double eps_;
  std::vector<Member> members_;
};

}  // namespace manitour::gtsp::internal
