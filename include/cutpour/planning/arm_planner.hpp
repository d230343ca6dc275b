#pragma once
/// Collision-free joint-space paths for one arm with OMPL: the straight joint-space line when
/// it is free, else RRTConnect, then shortcutting, corner rounding and densification.
/// Collisions come in as a callback. docs/planning.md.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "cutpour/planning/planning.hpp"

namespace cutpour {

/// One joint: its limits, or continuous.
struct JointBounds {
  double lower = 0.0, upper = 0.0;  ///< limits (rad or m); ignored for a continuous joint
  /// A joint without limits: planned on the circle, so a motion turns it the shorter way.
  /// Give a continuous joint finite limits and continuous = false to bound how far it winds.
  bool continuous = false;
};

/// Bounds from limit vectors; a joint with an infinite limit is continuous (as RobotModel and
/// ArmIk give them). @throws InputError for vectors of different sizes.
std::vector<JointBounds> joint_bounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

/// True when the arm may be at q (e.g. it collides with nothing). The planner passes
/// continuous joints in [-pi, pi).
using ArmValidity = std::function<bool(const Eigen::VectorXd& q)>;

struct ArmPlannerOptions {
  double resolution = 0.02;  ///< rad: largest move of any joint between validity checks
  double step = 0.1;         ///< rad: largest move of any joint between waypoints (>= resolution)
  /// RRTConnect's extension length (rad, Euclidean in joint space); 0: OMPL's default, a fifth
  /// of the space's extent.
  double range = 0.0;
  bool smooth = true;  ///< round the corners after shortcutting (two passes of corner cutting)
  PlanningBudget budget;
  std::uint32_t seed = 1;  ///< the same inputs and seed give the same path
};

class ArmPlanner {
 public:
  /// @throws InputError for no joints, empty or non-finite limits, an empty callback or bad
  /// options.
  ArmPlanner(std::vector<JointBounds> joints, ArmValidity valid, ArmPlannerOptions options = {});

  /// True when both ends are within limits and valid and so is every state along the straight
  /// joint-space line between them, checked at the resolution.
  /// @throws InputError for a wrong size or a non-finite entry.
  bool straight_line_valid(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;

  /// A path from start to goal: the straight line if it is free, else a path found by
  /// RRTConnect within the budget, shortened. The waypoints start with `start` exactly; the
  /// last is `goal`, exactly for bounded joints and up to whole turns for continuous ones
  /// (their values are unwrapped along the path, so consecutive waypoints never jump by 2 pi).
  /// Each call builds its own OMPL objects: nothing carries over from earlier calls.
  /// @throws InputError for a wrong size or a non-finite entry.
  PlanResult<Eigen::VectorXd> plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) const;
  /// The same to whichever of several goals (e.g. IK solutions) comes first: the first goal in
  /// order that the straight line reaches, else any the search connects to; `goal` in the
  /// result says which. Invalid goals are skipped; all invalid is "goal invalid".
  PlanResult<Eigen::VectorXd> plan_to_any(const Eigen::VectorXd& start,
                                          const std::vector<Eigen::VectorXd>& goals) const;

  int dof() const { return static_cast<int>(joints_.size()); }
  const ArmPlannerOptions& options() const { return options_; }

 private:
  std::vector<JointBounds> joints_;
  ArmValidity valid_;
  ArmPlannerOptions options_;
};

}  // namespace cutpour
