// One trajectory of the large-neighbourhood search: destroy, repair, local search, threshold
// acceptance, adaptive operator weights and the return to the best tour.
#include <algorithm>
#include <cmath>

#include "planner/gtsp/search_internal.h"

namespace manitour::gtsp::internal {

int Adaptive::Pick(std::mt19937_64& rng) const {
  double total = 0.0;
  for (double w : w_) total += w;
  double r = std::uniform_real_distribution<double>(0.0, total)(rng);
  for (std::size_t i = 0; i + 1 < w_.size(); ++i) {
    if ((r -= w_[i]) < 0.0) return static_cast<int>(i);
  }
  return static_cast<int>(w_.size()) - 1;
}

void Adaptive::EndSegment() {
  for (std::size_t i = 0; i < w_.size(); ++i) {
    if (uses_[i] > 0) w_[i] = 0.7 * w_[i] + 0.3 * (score_[i] / uses_[i]);
    w_[i] = std::max(w_[i], 0.05);
    score_[i] = 0.0;
    uses_[i] = 0;
  }
}

namespace {
// Removals beyond this many clusters only rebuild a poor tour on large instances.
constexpr int kMaxRemoved = 100;
// Above kSingleWalkClusters clusters (where the solver runs a single walk, not a population),
// removals of at most kMaxRemovedLarge clusters: cheaper steps, more of them in the same time
// (479pr2392 at 0.02 CPU s per cluster: 1.34 % above the best known with 100, 0.97 % with 30).
constexpr int kMaxRemovedLarge = 30;
}  // namespace

LnsWalk::LnsWalk(const Instance& instance, const ClusterNeighbors& neighbors, LocalSearch& local,
                 double max_removal_fraction, int64_t restart_limit)
    : inst_(instance),
      nb_(neighbors),
      local_(local),
      m_(instance.num_clusters()),
      restart_limit_(restart_limit),
      removal_(static_cast<int>(Removal::kCount)),
      insertion_(static_cast<int>(Insertion::kCount)),
      size_(3),
      pos_(instance.num_clusters()) {
  // Small instances need relatively larger removals to leave a local optimum.
  const int kmax = std::max(std::min(m_ - 1, 6),
                            std::min(m_ > kSingleWalkClusters ? kMaxRemovedLarge : kMaxRemoved,
                                     static_cast<int>(std::lround(max_removal_fraction * m_))));
  size_limits_[0] = std::max(1, std::min(kmax, m_ / 20));
  size_limits_[1] = std::max(1, std::min(kmax, m_ / 7));
  size_limits_[2] = kmax;
}

void LnsWalk::Reset(const Tour& tour) {
  cur_ = tour;
  best_ = tour;
  cur_cost_ = best_cost_ = TourCost(inst_, tour);
  eps_ = 1e-9 * std::max(1.0, std::fabs(cur_cost_) / m_);
  since_improvement_ = 0;
}

bool LnsWalk::Step(std::mt19937_64& rng, double threshold, const Deadline& deadline) {
  ++steps_;
  const int rop = removal_.Pick(rng), iop = insertion_.Pick(rng), sop = size_.Pick(rng);
  const int lo = sop == 0 ? 1 : size_limits_[sop - 1];
  const int k = std::uniform_int_distribution<int>(lo, size_limits_[sop])(rng);
  cand_ = cur_;
  RemoveClusters(inst_, static_cast<Removal>(rop), k, rng, cand_, removed_);
  InsertClusters(inst_, nb_, static_cast<Insertion>(iop), rng, cand_, removed_);
  for (int i = 0; i < m_; ++i) pos_[inst_.cluster_of(cand_[i])] = i;
  dirty_.clear();
  for (int c : removed_) {
    dirty_.push_back(c);
    dirty_.push_back(inst_.cluster_of(cand_[(pos_[c] + 1) % m_]));
    dirty_.push_back(inst_.cluster_of(cand_[(pos_[c] + m_ - 1) % m_]));
  }
  local_.Run(cand_, dirty_, deadline);
  const double c = TourCost(inst_, cand_);
  double score = 0.0;
  bool improved = false;
  ++since_improvement_;
  if (c < best_cost_ - eps_) {
    best_ = cand_;
    best_cost_ = c;
    since_improvement_ = 0;
    improved = true;
    score = 3.0;
  }
  if (c < cur_cost_ - eps_) {
    score = std::max(score, 1.5);
    cur_.swap(cand_);
    cur_cost_ = c;
  } else if (c <= best_cost_ + threshold * std::fabs(best_cost_) && c > cur_cost_ + eps_) {
    // Worse, but within the threshold of the best: accepted (equal-cost tours are not).
    score = std::max(score, 0.5);
    cur_.swap(cand_);
    cur_cost_ = c;
  }
  removal_.Reward(rop, score);
  insertion_.Reward(iop, score);
  size_.Reward(sop, score);
  if (steps_ % 50 == 0) {
    removal_.EndSegment();
    insertion_.EndSegment();
    size_.EndSegment();
  }
  if (since_improvement_ >= restart_limit_) {
    cur_ = best_;
    cur_cost_ = best_cost_;
    since_improvement_ = 0;
  }
  return improved;
}

}  // namespace manitour::gtsp::internal
