// Planning benchmark: the base around the kitchen island to the sink and the arm through the
// window of a joint-space wall (tests/planning/problems.hpp), each planned with seeds 1..N.
// Prints JSON: success rate, median and 90th percentile of wall time, iterations and
// validity checks. Usage: cutpour_planning_bench [runs] (default 50).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "problems.hpp"

namespace {

using namespace cutpour;

struct Run {
  bool ok = false;
  double ms = 0;
  double iterations = 0, checks = 0, length = 0;
  std::string reason;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * v.size())) - 1;
  return v[std::min(i, v.size() - 1)];
}

template <typename F>
std::string measure(const std::string& name, double reference, int runs, F plan_once) {
  std::vector<double> ms, iterations, checks, length;
  plan_once(std::uint32_t{1000});  // warm up (allocator, caches), not measured
  int ok = 0;
  std::map<std::string, int> reasons;
  for (int seed = 1; seed <= runs; ++seed) {
    const auto t0 = std::chrono::steady_clock::now();
    const Run r = plan_once(static_cast<std::uint32_t>(seed));
    const double elapsed =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ms.push_back(elapsed);
    iterations.push_back(r.iterations);
    checks.push_back(r.checks);
    if (r.ok) {
      ++ok;
      length.push_back(r.length);
    } else {
      ++reasons[r.reason];
    }
  }
  std::string failures;
  for (const auto& [reason, count] : reasons)
    failures += fmt::format("{}\"{}\": {}", failures.empty() ? "" : ", ", reason, count);
  return fmt::format(
      "  \"{}\": {{\"runs\": {}, \"success_rate\": {:.3f}, \"median_ms\": {:.3f}, "
      "\"p90_ms\": {:.3f}, \"median_iterations\": {}, \"median_checks\": {}, "
      "\"p90_checks\": {}, \"median_length\": {:.3f}, \"reference_length\": {:.3f}, "
      "\"failures\": {{{}}}}}",
      name, runs, double(ok) / runs, percentile(ms, 0.5), percentile(ms, 0.9),
      percentile(iterations, 0.5), percentile(checks, 0.5), percentile(checks, 0.9),
      percentile(length, 0.5), reference, failures);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 50;
  if (runs <= 0) {
    std::fprintf(stderr, "usage: cutpour_planning_bench [runs > 0]\n");
    return 2;
  }
  // Reference lengths: for the base the shortest path of a base that never turns (xy, m), for
  // the arm the straight joint-space line through the wall (rad, Euclidean).
  const double base_reference = problems::shortest_xy(problems::kBehindIsland, problems::kAtSink,
                                                      problems::kitchen_furniture());
  const double arm_reference = (problems::arm_goal() - problems::arm_start()).norm();
  const std::string base =
      measure("base_island_to_sink", base_reference, runs, [](std::uint32_t seed) {
        BasePlannerOptions o;
        o.seed = seed;
        const BasePlanner planner(problems::kFloorMin, problems::kFloorMax,
                                  problems::footprint_free(problems::kitchen_furniture()), o);
        const PlanResult<Se2> r = planner.plan(problems::kBehindIsland, problems::kAtSink);
        return Run{bool(r),
                   0,
                   double(r.stats.iterations),
                   double(r.stats.checks),
                   r ? problems::xy_length(r.path->waypoints) : 0.0,
                   r.reason};
      });
  const std::string arm =
      measure("arm_wall_window_7d", arm_reference, runs, [](std::uint32_t seed) {
        ArmPlannerOptions o;
        o.seed = seed;
        const ArmPlanner planner(problems::arm_bounds(), problems::wall_free(), o);
        const PlanResult<Eigen::VectorXd> r =
            planner.plan(problems::arm_start(), problems::arm_goal());
        double length = 0;
        if (r)
          for (std::size_t i = 1; i < r.path->waypoints.size(); ++i)
            length += (r.path->waypoints[i] - r.path->waypoints[i - 1]).norm();
        return Run{bool(r), 0,       double(r.stats.iterations), double(r.stats.checks),
                   length,  r.reason};
      });
  std::printf("{\n%s,\n%s\n}\n", base.c_str(), arm.c_str());
  return 0;
}
