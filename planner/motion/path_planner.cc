#include "planner/motion/path_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <mutex>

#include "planner/common/demand.h"
#include "planner/common/random.h"

namespace manitour::motion {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* ToString(PathStatus status) {
  switch (status) {
    case PathStatus::kStraight:
      return "straight";
    case PathStatus::kPlanned:
      return "planned";
    case PathStatus::kStartInCollision:
      return "start_in_collision";
    case PathStatus::kGoalInCollision:
      return "goal_in_collision";
    case PathStatus::kNoPath:
      return "no_path";
    case PathStatus::kNotClean:
      return "not_clean";
    case PathStatus::kNotDrivable:
      return "not_drivable";
  }
  return "no_path";
}

namespace {
// A nonzero 32-bit seed from the options' seed and the problem (splitmix64 steps).
std::uint_fast32_t ProblemSeed(uint64_t seed, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                               const std::vector<int>& moving) {
  uint64_t h = seed;
  auto mix = [&h](uint64_t x) {
    h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h = Mix64(h + 0x9e3779b97f4a7c15ull);
  };
  for (const Eigen::VectorXd* q : {&a, &b}) {
    for (Eigen::Index i = 0; i < q->size(); ++i) {
      // Rounded to 1e-9 (rad or m), so that a leg ending a few ulp off its goal (a time
      // parametrisation's last sample) starts the next problem with the same seed.
      mix(static_cast<uint64_t>(std::llround((*q)[i] * 1e9)));
    }
  }
  for (int j : moving) mix(static_cast<uint64_t>(j));
  return static_cast<std::uint_fast32_t>((h ^ (h >> 32)) & 0xffffffffu) | 1u;
}
}  // namespace

namespace {
// 0 (unseeded: OMPL's global generator) stays 0; otherwise a distinct nonzero 32-bit seed per use
// (OMPL's generators take 32 bits; DeriveSeed's 64 would change every planned path).
std::uint_fast32_t SubSeed(std::uint_fast32_t seed, uint32_t use) {
  if (seed == 0) return 0;
  const uint64_t z = Mix64((static_cast<uint64_t>(seed) << 8 | use) + 0x9e3779b97f4a7c15ull);
  return static_cast<std::uint_fast32_t>(z & 0xffffffffu) | 1u;
}

// OMPL's uniform sampler, planner and simplifier with their generators seeded locally (their
// `rng_` members are protected for this).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : RRTConnect(si) {
    if (seed != 0) rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : PathSimplifier(si) {
    if (seed != 0) rng_.setLocalSeed(seed);
  }
};

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

bool SeedMotionPlanning(uint64_t seed) {
  static std::mutex mutex;
  static bool seeded = false;
  static uint64_t seeded_with = 0;
  std::lock_guard<std::mutex> lock(mutex);
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  if (seeded) return seeded_with == seed;
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>((seed ^ (seed >> 32)) & 0xffffffffu) | 1u);
  seeded = true;
  seeded_with = seed;
  return true;
}

bool SegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                   const Eigen::VectorXd& b, double check_step, double margin_m,
                   CollisionPair* pair) {
  MANITOUR_DEMAND(check_step > 0 && a.size() == b.size());
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / check_step)));
  Eigen::VectorXd q(a.size());
  for (int i = 0; i <= steps; ++i) {
    q = a + (b - a) * (static_cast<double>(i) / steps);
    if (!checker.IsFreeWithMargin(q, margin_m, pair)) return false;
  }
  return true;
}

SweepResolution PathPlannerOptions::resolution() const {
  SweepResolution r;
  r.check_step = check_step;
  r.lever_arm_m = lever_arm_m;
  r.sweep_step_m = sweep_step_m > 0 ? sweep_step_m : std::max(margin_m, 1e-3) / 2;
  return r;
}

bool SegmentIsFree(const CollisionChecker& checker, const Eigen::VectorXd& a,
                   const Eigen::VectorXd& b, const PathPlannerOptions& options,
                   CollisionPair* pair) {
  return SweptSegmentIsFree(checker, a, b, options.resolution(), options.margin_m, pair);
}

PathResult PlanPath(const CollisionChecker& checker, const Eigen::VectorXd& q_start,
                    const Eigen::VectorXd& q_goal, const std::vector<int>& moving,
                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                    const PathPlannerOptions& options) {
  MANITOUR_DEMAND(q_start.size() == q_goal.size() && lower.size() == q_start.size() &&
                  upper.size() == q_start.size() && !moving.empty());
  PathResult result;
  if (!checker.IsFreeWithMargin(q_start, options.margin_m, &result.blocking)) {
    result.status = PathStatus::kStartInCollision;
    return result;
  }
  if (!checker.IsFreeWithMargin(q_goal, options.margin_m, &result.blocking)) {
    result.status = PathStatus::kGoalInCollision;
    return result;
  }
  if (SegmentIsFree(checker, q_start, q_goal, options)) {
    result.status = PathStatus::kStraight;
    result.waypoints = {q_start, q_goal};
    return result;
  }

  // Seeded per problem, without global state: the sampler, the planner and the simplifier each
  // get their own generator seeded from the problem (OMPL's global generator, which would seed
  // them otherwise, is shared by every thread), so problems can be planned concurrently and each
  // gives the same path on every run.
  const std::uint_fast32_t problem_seed =
      options.seed != 0 ? ProblemSeed(options.seed, q_start, q_goal, moving) : 0;
  static std::once_flag quiet;  // OMPL reports every solve on its console
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });

  const unsigned dim = static_cast<unsigned>(moving.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
  ob::RealVectorBounds bounds(dim);
  for (unsigned i = 0; i < dim; ++i) {
    const int j = moving[i];
    bounds.setLow(i, lower[j]);
    bounds.setHigh(i, upper[j]);
  }
  space->setBounds(bounds);
  if (problem_seed != 0) {
    space->setStateSamplerAllocator([problem_seed](const ob::StateSpace* sp) {
      return std::make_shared<SeededSampler>(sp, problem_seed);
    });
  }
  og::SimpleSetup setup(space);
  const Eigen::VectorXd base_q = q_start;
  auto to_full = [&moving, &base_q, dim](const ob::State* s) {
    Eigen::VectorXd q = base_q;
    const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < dim; ++i) q[moving[i]] = rv->values[i];
    return q;
  };
  const double margin = options.margin_m;
  setup.setStateValidityChecker([&checker, &to_full, margin, &space](const ob::State* s) {
    return space->satisfiesBounds(s) && checker.IsFreeWithMargin(to_full(s), margin);
  });
  // OMPL's resolution is a fraction of the space's maximum extent (its diagonal). The longest
  // unchecked step in the state distance (L2 over the moving coordinates): check_step and, with
  // lever arms, sweep / ‖lever‖ (a point moves at most Σ lever_i |Δ_i| ≤ ‖lever‖ · ‖Δ‖).
  double step = options.check_step;
  if (options.lever_arm_m.size() == q_start.size()) {
    double lever2 = 0;
    for (int j : moving) lever2 += options.lever_arm_m[j] * options.lever_arm_m[j];
    // The tree's edges at twice the segment sweep step (the margin): the path found keeps at least
    // margin / 2, and every leg is checked densely afterwards (tour_motion.h: verify_margin_m).
    if (lever2 > 0)
      step = std::min(step, 2 * options.resolution().sweep_step_m / std::sqrt(lever2));
  }
  setup.getSpaceInformation()->setStateValidityCheckingResolution(
      std::min(0.5, step / std::max(space->getMaximumExtent(), 1e-9)));
  ob::ScopedState<> start(space), goal(space);
  for (unsigned i = 0; i < dim; ++i) {
    start[i] = q_start[moving[i]];
    goal[i] = q_goal[moving[i]];
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(
      std::make_shared<SeededRRTConnect>(setup.getSpaceInformation(), SubSeed(problem_seed, 1)));
  setup.setup();

  // The cap counts the planning thread's CPU time, not the clock: a loaded machine plans the same
  // paths (the iteration budget decides), only slower.
  int iterations = 0;
  const double deadline = ThreadCpuSeconds() + options.max_time_s;
  ob::PlannerTerminationCondition ptc(
      [&]() { return ++iterations > options.max_iterations || ThreadCpuSeconds() > deadline; });
  const ob::PlannerStatus status = setup.getPlanner()->solve(ptc);
  result.iterations = iterations;
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = PathStatus::kNoPath;
    return result;
  }
  og::PathGeometric path =
      *setup.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(setup.getSpaceInformation(), SubSeed(problem_seed, 2));
  simplifier.reduceVertices(path, static_cast<unsigned>(options.simplify_steps));
  simplifier.shortcutPath(path, static_cast<unsigned>(options.simplify_steps));
  simplifier.reduceVertices(path, static_cast<unsigned>(options.simplify_steps));
  result.status = PathStatus::kPlanned;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    result.waypoints.push_back(to_full(path.getState(i)));
  }
  result.waypoints.front() = q_start;
  result.waypoints.back() = q_goal;
  return result;
}

}  // namespace manitour::motion
