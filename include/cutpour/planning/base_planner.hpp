#pragma once
/// Collision-free paths for a holonomic base in SE(2) = (x, y, yaw) with OMPL: the straight
/// segment when it is free, else RRTConnect, then shortcutting, corner rounding and
/// densification. Collisions come in as a callback. docs/planning.md.
#include <cstdint>
#include <functional>

#include <Eigen/Core>

#include "cutpour/planning/planning.hpp"

namespace cutpour {

/// A base configuration: position on the floor (m) and heading about z (rad).
struct Se2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// True when the base may stand at (x, y, yaw), e.g. its footprint collides with nothing. The
/// planner passes yaw in [-pi, pi).
using BaseValidity = std::function<bool(double x, double y, double yaw)>;

struct BasePlannerOptions {
  double resolution = 0.02;      ///< m: largest xy move between validity checks along a motion
  double yaw_resolution = 0.04;  ///< rad: largest turn between checks (0.02 m at a PR2 corner)
  double step = 0.05;            ///< m: largest xy move between returned waypoints (>= resolution)
  double yaw_step = 0.1;         ///< rad: largest turn between waypoints (>= yaw_resolution)
  /// RRTConnect's extension length in OMPL's SE(2) metric (m + 0.5 rad); 0: OMPL's default, a
  /// fifth of the space's extent.
  double range = 0.0;
  bool smooth = true;  ///< round the corners after shortcutting (two passes of corner cutting)
  /// Four searches: one alone goes the long way around the kitchen island 1 time in 10.
  PlanningBudget budget{.searches = 4};
  std::uint32_t seed = 1;  ///< the same inputs and seed give the same path
};

class BasePlanner {
 public:
  /// A planner for x in [lower.x, upper.x], y in [lower.y, upper.y] (m).
  /// @throws InputError for empty or non-finite bounds, an empty callback or bad options.
  BasePlanner(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, BaseValidity valid,
              BasePlannerOptions options = {});

  /// True when both ends are in bounds and valid and so is every state along the straight
  /// segment between them (the shorter turn), checked at the resolution.
  /// @throws InputError for a non-finite configuration.
  bool straight_line_valid(const Se2& from, const Se2& to) const;

  /// A path from start to goal: the straight segment if it is free, else a path found by
  /// RRTConnect within the budget, shortened. The waypoints start with `start` and end with
  /// `goal` exactly as given; the yaws between are in [-pi, pi). Each call builds its own OMPL
  /// objects: nothing carries over from earlier calls. @throws InputError for non-finite input.
  PlanResult<Se2> plan(const Se2& start, const Se2& goal) const;

  const BasePlannerOptions& options() const { return options_; }

 private:
  Eigen::Vector2d lower_, upper_;
  BaseValidity valid_;
  BasePlannerOptions options_;
};

}  // namespace cutpour
