#pragma once
// What BasePlanner and ArmPlanner share on top of OMPL (private to src/planning): seeded
// samplers and simplifiers, counted validity checks, the search pipeline and densification.
// docs/planning.md explains why each random source is seeded here.
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/geometric/PathGeometric.h>

#include "cutpour/planning/planning.hpp"

namespace cutpour::planning_detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Wraps an angle into [-pi, pi), as OMPL's SO(2) does.
inline double wrap(double a) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  return a - kTwoPi * std::floor((a + std::numbers::pi) / kTwoPi);
}

/// Silences OMPL's console output (process-wide, once).
void quiet_ompl();

/// The seed of one random stream of a query (sampler, planner, simplifier), mixed from the
/// query's seed so that the streams differ.
std::uint_fast32_t stream_seed(std::uint32_t seed, std::uint32_t stream);

/// Work done so far in one query.
struct Counters {
  int iterations = 0;          // uniform samples drawn: one per RRTConnect iteration
  std::int64_t checks = 0;     // validity-callback calls
  std::uint32_t samplers = 0;  // samplers allocated
};

/// Uniform sampling in the box [lower, upper] of a space's real coordinates (in the order of
/// copyToReals; angles as [-pi, pi)) with its own seeded RNG. Counts its uniform samples.
class BoxSampler : public ob::StateSampler {
 public:
  BoxSampler(const ob::StateSpace* space, std::vector<double> lower, std::vector<double> upper,
             std::uint_fast32_t seed, Counters* counters);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override;

 private:
  std::vector<double> lower_, upper_, values_;
  Counters* counters_;
};

/// Space information for `space` with a counted validity check and seeded box sampling. The
/// motion validator is OMPL's discrete one, whose resolution the space's validSegmentCount sets.
ob::SpaceInformationPtr make_space_information(const ob::StateSpacePtr& space,
                                               std::vector<double> lower, std::vector<double> upper,
                                               std::function<bool(const ob::State*)> valid,
                                               Counters* counters, std::uint32_t seed);

struct SearchOptions {
  PlanningBudget budget;
  double range = 0.0;  // 0: OMPL's default
  bool smooth = true;
  std::uint32_t seed = 1;
};

struct Search {
  std::shared_ptr<og::PathGeometric> path;  // null when none was found
  std::string reason;
  std::size_t goal = 0;
  bool straight = false;
};

/// A path from a valid start to one of the valid goals: the straight line to the first goal it
/// reaches, else the shortest of budget.searches RRTConnect searches within the budget,
/// shortened and (if asked) its corners rounded.
Search search(const ob::SpaceInformationPtr& si, const ob::State* start,
              const std::vector<const ob::State*>& goals, const SearchOptions& options,
              Counters& counters);

/// Real coordinates of every vertex of the path.
std::vector<std::vector<double>> corners(const og::PathGeometric& path);
/// Real coordinates of the path densified: each segment's states on its motion-validation grid
/// (those a checkMotion of the segment tested), every `stride`-th of them and the segment's end.
std::vector<std::vector<double>> densified(const og::PathGeometric& path, int stride);

/// How many validation steps make one output step: floor(step / resolution), at least 1.
int stride_of(double step, double resolution);

}  // namespace cutpour::planning_detail
