#include "ompl_support.hpp"

#include <algorithm>
#include <mutex>

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace cutpour::planning_detail {
namespace {

/// Counts the calls of the validity callback.
class CountingChecker : public ob::StateValidityChecker {
 public:
  CountingChecker(const ob::SpaceInformationPtr& si, std::function<bool(const ob::State*)> valid,
                  Counters* counters)
      : ob::StateValidityChecker(si), valid_(std::move(valid)), counters_(counters) {}
  bool isValid(const ob::State* state) const override {
    ++counters_->checks;
    return valid_(state);
  }

 private:
  std::function<bool(const ob::State*)> valid_;
  Counters* counters_;
};

/// RRTConnect with its own RNG seeded (OMPL 1.5's RRTConnect declares one but draws nothing
/// from it: the samples come from the space's sampler) and exact linear nearest-neighbour
/// search in its trees: OMPL's default GNAT picks its first pivot with an RNG of its own that
/// cannot be seeded, which could change the answer on ties.
class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();
  }
};

/// OMPL's path simplifier with its RNG (protected in 1.5) seeded; reduceVertices draws from it.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

/// Replaces the stretch of the path from the point at fraction t0 of segment k0 to the point at
/// t1 of segment k1 (k0 < k1) by a straight segment, when that is shorter and valid. The cut
/// pieces of segments k0 and k1 are new segments and checked as well.
bool cut(og::PathGeometric& path, std::size_t k0, double t0, std::size_t k1, double t1) {
  if (t0 >= 1.0) ++k0, t0 = 0.0;
  if (t1 <= 0.0) {
    if (k1 == 0) return false;
    --k1, t1 = 1.0;
  }
  if (k0 >= k1) return false;
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<ob::State*>& states = path.getStates();
  ob::State* a = nullptr;  // the new vertices, if inside segments
  ob::State* b = nullptr;
  if (t0 > 0.0)
    si->getStateSpace()->interpolate(states[k0], states[k0 + 1], t0, a = si->allocState());
  if (t1 < 1.0)
    si->getStateSpace()->interpolate(states[k1], states[k1 + 1], t1, b = si->allocState());
  const ob::State* p0 = a ? a : states[k0];
  const ob::State* p1 = b ? b : states[k1 + 1];
  double before = si->distance(p0, states[k0 + 1]) + si->distance(states[k1], p1);
  for (std::size_t j = k0 + 1; j < k1; ++j) before += si->distance(states[j], states[j + 1]);
  const bool better = si->distance(p0, p1) < before * (1.0 - 1e-9) && si->checkMotion(p0, p1) &&
                      (!a || si->checkMotion(states[k0], a)) &&
                      (!b || si->checkMotion(b, states[k1 + 1]));
  if (!better) {
    if (a) si->freeState(a);
    if (b) si->freeState(b);
    return false;
  }
  for (std::size_t j = k0 + 1; j <= k1; ++j) si->freeState(states[j]);
  states.erase(states.begin() + k0 + 1, states.begin() + k1 + 1);
  std::vector<ob::State*> added;
  if (a) added.push_back(a);
  if (b) added.push_back(b);
  states.insert(states.begin() + k0 + 1, added.begin(), added.end());
  return true;
}

/// One shortcut attempt between two random points on the path, the second within a third of
/// the path's length from the first (as OMPL's shortcutPath), snapped to a vertex when within
/// half a percent of the length of it.
void random_shortcut(og::PathGeometric& path, ompl::RNG& rng) {
  const std::size_t n = path.getStateCount();
  if (n < 3) return;
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<double> along(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    along[i] = along[i - 1] + si->distance(path.getState(i - 1), path.getState(i));
  const double length = along.back();
  if (length <= 0.0) return;
  const double d0 = rng.uniformReal(0.0, length);
  const double d1 =
      rng.uniformReal(std::max(0.0, d0 - length / 3), std::min(length, d0 + length / 3));
  auto locate = [&](double d, std::size_t& k, double& t) {
    k = std::min<std::size_t>(std::upper_bound(along.begin(), along.end(), d) - along.begin(),
                              n - 1) -
        1;
    const double segment = along[k + 1] - along[k];
    t = segment > 0.0 ? (d - along[k]) / segment : 0.0;
    if (t * segment < 0.005 * length) t = 0.0;
    if ((1.0 - t) * segment < 0.005 * length) t = 1.0;
  };
  std::size_t k0 = 0, k1 = 0;
  double t0 = 0.0, t1 = 0.0;
  locate(std::min(d0, d1), k0, t0);
  locate(std::max(d0, d1), k1, t1);
  cut(path, k0, t0, k1, t1);
}

}  // namespace

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::msg::noOutputHandler();
  });
}

std::uint_fast32_t stream_seed(std::uint32_t seed, std::uint32_t stream) {
  // splitmix64 of (seed, stream)
  std::uint64_t z = (std::uint64_t{seed} << 32 | stream) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<std::uint32_t>(z ^ (z >> 31));
}

BoxSampler::BoxSampler(const ob::StateSpace* space, std::vector<double> lower,
                       std::vector<double> upper, std::uint_fast32_t seed, Counters* counters)
    : ob::StateSampler(space),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      values_(lower_.size()),
      counters_(counters) {
  rng_.setLocalSeed(seed);
}

void BoxSampler::sampleUniform(ob::State* state) {
  ++counters_->iterations;
  for (std::size_t i = 0; i < values_.size(); ++i)
    values_[i] = rng_.uniformReal(lower_[i], upper_[i]);
  space_->copyFromReals(state, values_);
}

void BoxSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  space_->copyToReals(values_, near);
  for (double& v : values_) v += rng_.uniformReal(-distance, distance);
  space_->copyFromReals(state, values_);
  space_->enforceBounds(state);
}

void BoxSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  space_->copyToReals(values_, mean);
  for (double& v : values_) v += rng_.gaussian(0.0, std_dev);
  space_->copyFromReals(state, values_);
  space_->enforceBounds(state);
}

ob::SpaceInformationPtr make_space_information(const ob::StateSpacePtr& space,
                                               std::vector<double> lower, std::vector<double> upper,
                                               std::function<bool(const ob::State*)> valid,
                                               Counters* counters, std::uint32_t seed) {
  quiet_ompl();
  // The k-th sampler allocated in the query draws stream 1000 + k: the query's code path, and
  // so the order of allocations, is itself deterministic.
  space->setStateSamplerAllocator([=](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<BoxSampler>(s, lower, upper,
                                        stream_seed(seed, 1000 + counters->samplers++), counters);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CountingChecker>(si, std::move(valid), counters));
  si->setup();
  return si;
}

Search search(const ob::SpaceInformationPtr& si, const ob::State* start,
              const std::vector<const ob::State*>& goals, const SearchOptions& options,
              Counters& counters) {
  Search out;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (si->checkMotion(start, goals[i])) {
      out.path = std::make_shared<og::PathGeometric>(si, start, goals[i]);
      out.goal = i;
      out.straight = true;
      return out;
    }
  }

  // Independent searches, each with its own random streams; the shortest after vertex
  // reduction is shortened further. The budget is the whole query's.
  const PlanningBudget& budget = options.budget;
  // Counted, never timed: RRTConnect tests this once per iteration.
  const ob::PlannerTerminationCondition stop([&] {
    return counters.iterations >= budget.max_iterations || counters.checks >= budget.max_checks;
  });
  for (int s = 0; s < budget.searches && !stop; ++s) {
    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    problem->addStartState(start);
    auto goal_states = std::make_shared<ob::GoalStates>(si);
    for (const ob::State* g : goals) goal_states->addState(g);
    problem->setGoal(goal_states);
    auto planner = std::make_shared<SeededRRTConnect>(si, stream_seed(options.seed, 100 + s));
    if (options.range > 0) planner->setRange(options.range);
    planner->setProblemDefinition(problem);
    planner->setup();
    planner->solve(stop);
    if (!problem->hasExactSolution()) break;  // the budget is spent
    auto path =
        std::make_shared<og::PathGeometric>(*problem->getSolutionPath()->as<og::PathGeometric>());
    // Vertex to vertex only: keeps every segment checked as it stands (see below).
    SeededSimplifier(si, stream_seed(options.seed, 200 + s)).reduceVertices(*path);
    if (!out.path || path->length() < out.path->length()) out.path = path;
  }
  if (!out.path) {
    out.reason = counters.iterations >= budget.max_iterations
                     ? fmt::format("no path found within {} iterations", budget.max_iterations)
                     : fmt::format("no path found within {} validity checks", budget.max_checks);
    return out;
  }
  const ob::State* reached = out.path->getStates().back();
  for (std::size_t i = 0; i < goals.size(); ++i)
    if (si->equalStates(reached, goals[i])) {
      out.goal = i;
      break;
    }

  // Shorten. Every step keeps each segment of the path checked as it stands (checkMotion(a, b)
  // of its own ends, in the path's direction), as RRTConnect's path is: so the densified
  // waypoints, which lie on those checks' grids, are all states the callback accepted.
  ompl::RNG rng(stream_seed(options.seed, 300));
  for (int i = 0; i < budget.shortcut_attempts; ++i) random_shortcut(*out.path, rng);
  if (options.smooth) {
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t k = 1; k + 1 < out.path->getStateCount(); ++k)
        if (cut(*out.path, k - 1, 0.75, k, 0.25)) ++k;  // the corner became two vertices
  }
  return out;
}

std::vector<std::vector<double>> corners(const og::PathGeometric& path) {
  const ob::StateSpacePtr& space = path.getSpaceInformation()->getStateSpace();
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    std::vector<double> reals;
    space->copyToReals(reals, path.getState(i));
    out.push_back(std::move(reals));
  }
  return out;
}

std::vector<std::vector<double>> densified(const og::PathGeometric& path, int stride) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const ob::StateSpacePtr& space = si->getStateSpace();
  std::vector<std::vector<double>> out;
  std::vector<double> reals;
  space->copyToReals(reals, path.getState(0));
  out.push_back(reals);
  ob::State* between = si->allocState();
  for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k) {
    const ob::State* a = path.getState(k);
    const ob::State* b = path.getState(k + 1);
    // The same fractions i / n as DiscreteMotionValidator::checkMotion tests.
    const int n = static_cast<int>(space->validSegmentCount(a, b));
    for (int i = stride; i < n; i += stride) {
      space->interpolate(a, b, static_cast<double>(i) / n, between);
      space->copyToReals(reals, between);
      out.push_back(reals);
    }
    space->copyToReals(reals, b);
    out.push_back(reals);
  }
  si->freeState(between);
  return out;
}

int stride_of(double step, double resolution) {
  return std::max(1, static_cast<int>(std::floor(step / resolution + 1e-9)));
}

}  // namespace cutpour::planning_detail
