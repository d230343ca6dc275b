#pragma once
/// What the motion planners (BasePlanner, ArmPlanner) share: the budget of a query, its
/// statistics and its result. docs/planning.md describes the planning, its budgets and how it
/// is deterministic.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cutpour {

/// The work one query may do. The limits count work, not time, so that the same query gives
/// the same answer however loaded the machine is. They bound the whole query, all searches.
struct PlanningBudget {
  /// Independent RRTConnect searches (each with its own random streams); the shortest path
  /// wins. More searches make it likelier that the path goes the shorter way around obstacles.
  int searches = 1;
  /// RRTConnect iterations (one random sample each, then an extension and a connection).
  int max_iterations = 10000;
  /// Validity-callback calls during the search; tested between iterations, so one iteration
  /// may go past it by the checks of its extension and connection.
  std::int64_t max_checks = 2000000;
  /// Random shortcut attempts after the planner's path has had its vertices reduced.
  int shortcut_attempts = 100;
};

/// What a query did.
struct PlanningStats {
  bool straight = false;    ///< the straight line was free: no sampling
  int iterations = 0;       ///< RRTConnect iterations
  std::int64_t checks = 0;  ///< validity-callback calls in all phases
};

/// A planned path, as its corners and densified.
template <typename Waypoint>
struct PlannedPath {
  /// The shortened path's vertices, the start first and the goal last (two when the straight
  /// line was free).
  std::vector<Waypoint> corners;
  /// The same path densified: consecutive waypoints at most one step apart, every one of them
  /// a state the validity callback accepted.
  std::vector<Waypoint> waypoints;
};

/// The answer of a query: a path, or no path and why not.
template <typename Waypoint>
struct PlanResult {
  std::optional<PlannedPath<Waypoint>> path;  ///< empty when there is no path
  /// Why there is none, e.g. "start invalid: ...", "goal invalid: ...", "no path found within
  /// 10000 iterations"; empty on success.
  std::string reason;
  std::size_t goal = 0;  ///< index of the goal reached (for several goals)
  PlanningStats stats;

  explicit operator bool() const { return path.has_value(); }
};

}  // namespace cutpour
