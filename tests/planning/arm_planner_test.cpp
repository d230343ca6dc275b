#include "cutpour/planning/arm_planner.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "problems.hpp"

namespace cutpour {
namespace {

constexpr double kPi = std::numbers::pi;

/// Every waypoint valid and within limits, no joint moving more than a step between
/// consecutive ones, the ends as asked (continuous joints up to whole turns at the goal).
void expect_followable(const PlannedPath<Eigen::VectorXd>& path, const ArmValidity& valid,
                       const std::vector<JointBounds>& joints, const Eigen::VectorXd& start,
                       const Eigen::VectorXd& goal, double step) {
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front(), start);
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Eigen::VectorXd& q = path.waypoints[i];
    Eigen::VectorXd wrapped = q;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (joints[j].continuous) {
        wrapped[j] = std::remainder(q[j], 2 * kPi);
      } else {
        EXPECT_GE(q[j], joints[j].lower) << "waypoint " << i << " joint " << j;
        EXPECT_LE(q[j], joints[j].upper) << "waypoint " << i << " joint " << j;
      }
    }
    EXPECT_TRUE(valid(wrapped)) << "waypoint " << i << ": " << q.transpose();
    if (i > 0) {
      EXPECT_LE((q - path.waypoints[i - 1]).cwiseAbs().maxCoeff(), step + 1e-9) << "waypoint " << i;
    }
  }
  const Eigen::VectorXd& last = path.waypoints.back();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].continuous) {
      const double turns = (last[j] - goal[j]) / (2 * kPi);
      EXPECT_NEAR(turns, std::round(turns), 1e-12) << "joint " << j;
    } else {
      EXPECT_EQ(last[j], goal[j]) << "joint " << j;
    }
  }
}

TEST(ArmPlanner, PassesTheWindowOfAWall) {
  const ArmPlannerOptions o;
  const ArmPlanner planner(problems::arm_bounds(), problems::wall_free(), o);
  ASSERT_FALSE(planner.straight_line_valid(problems::arm_start(), problems::arm_goal()));
  const PlanResult<Eigen::VectorXd> r = planner.plan(problems::arm_start(), problems::arm_goal());
  ASSERT_TRUE(r) << r.reason;
  EXPECT_FALSE(r.stats.straight);
  expect_followable(*r.path, problems::wall_free(), problems::arm_bounds(), problems::arm_start(),
                    problems::arm_goal(), o.step);
  // It crossed the wall's plane through the window.
  bool through_window = false;
  for (const Eigen::VectorXd& q : r.path->waypoints)
    through_window = through_window || (std::abs(q[0]) < 0.25 && q[1] >= 1.0 && q[2] >= 0.5);
  EXPECT_TRUE(through_window);
  EXPECT_GE(r.path->corners.size(), 3u);
}

TEST(ArmPlanner, EverySeedFindsAValidPath) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    ArmPlannerOptions o;
    o.seed = seed;
    const PlanResult<Eigen::VectorXd> r =
        ArmPlanner(problems::arm_bounds(), problems::wall_free(), o)
            .plan(problems::arm_start(), problems::arm_goal());
    ASSERT_TRUE(r) << "seed " << seed << ": " << r.reason;
    expect_followable(*r.path, problems::wall_free(), problems::arm_bounds(), problems::arm_start(),
                      problems::arm_goal(), o.step);
  }
}

TEST(ArmPlanner, StraightLineWhenFree) {
  const ArmPlanner planner(problems::arm_bounds(), problems::wall_free());
  Eigen::VectorXd goal = problems::arm_start();
  goal[3] = 1.5;  // no crossing of the wall
  const PlanResult<Eigen::VectorXd> r = planner.plan(problems::arm_start(), goal);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_TRUE(r.stats.straight);
  ASSERT_EQ(r.path->corners.size(), 2u);
  EXPECT_EQ(r.path->waypoints.size(), 13u);  // 1.2 rad in 0.1 rad steps
}

TEST(ArmPlanner, ContinuousJointTurnsTheShortWay) {
  // Joint 0 is continuous: from 3.0 to -3.0 is 0.28 rad through pi, which misses the wall
  // around 0; bounded, the same motion must cross the wall through its window.
  std::vector<JointBounds> joints = problems::arm_bounds();
  joints[0].continuous = true;
  int outside = 0;
  const ArmValidity wall = problems::wall_free();
  const ArmValidity valid = [&](const Eigen::VectorXd& q) {
    if (q[0] < -kPi || q[0] >= kPi) ++outside;
    return wall(q);
  };
  Eigen::VectorXd start = Eigen::VectorXd::Zero(7), goal = Eigen::VectorXd::Zero(7);
  start[0] = 3.0 + 2 * kPi;  // one turn further: the waypoints continue from here
  goal[0] = -3.0;
  const ArmPlannerOptions o;
  const PlanResult<Eigen::VectorXd> r = ArmPlanner(joints, valid, o).plan(start, goal);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_TRUE(r.stats.straight);
  EXPECT_EQ(outside, 0);  // the callback saw joint 0 in [-pi, pi)
  expect_followable(*r.path, wall, joints, start, goal, o.step);
  EXPECT_NEAR(r.path->waypoints.back()[0], 2 * kPi + 2 * kPi - 3.0, 1e-12);
  EXPECT_EQ(r.path->waypoints.size(), 4u);  // 0.28 rad in 0.1 rad steps

  joints[0] = {-kPi, kPi, false};
  start[0] = 3.0;
  const PlanResult<Eigen::VectorXd> bounded = ArmPlanner(joints, wall, o).plan(start, goal);
  ASSERT_TRUE(bounded) << bounded.reason;
  EXPECT_FALSE(bounded.stats.straight);
  expect_followable(*bounded.path, wall, joints, start, goal, o.step);
  EXPECT_GT(bounded.path->waypoints.size(), 60u);  // 6 rad of joint 0 at most 0.1 a step
}

TEST(ArmPlanner, TakesTheFirstReachableOfSeveralGoals) {
  const ArmPlanner planner(problems::arm_bounds(), problems::wall_free());
  Eigen::VectorXd in_wall = Eigen::VectorXd::Zero(7), reachable = problems::arm_start();
  reachable[4] = 1.0;
  const PlanResult<Eigen::VectorXd> r =
      planner.plan_to_any(problems::arm_start(), {in_wall, problems::arm_goal(), reachable});
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.goal, 2u);  // the straight line reaches it; the second goal is behind the wall
  EXPECT_TRUE(r.stats.straight);
  EXPECT_EQ(r.path->waypoints.back(), reachable);

  const PlanResult<Eigen::VectorXd> behind =
      planner.plan_to_any(problems::arm_start(), {in_wall, problems::arm_goal()});
  ASSERT_TRUE(behind) << behind.reason;
  EXPECT_EQ(behind.goal, 1u);

  const PlanResult<Eigen::VectorXd> none =
      planner.plan_to_any(problems::arm_start(), {in_wall, in_wall});
  EXPECT_FALSE(none);
  EXPECT_EQ(none.reason.rfind("goal invalid: all 2 goals", 0), 0u) << none.reason;
}

TEST(ArmPlanner, InvalidEndsAreNamed) {
  const ArmPlanner planner(problems::arm_bounds(), problems::wall_free());
  const Eigen::VectorXd in_wall = Eigen::VectorXd::Zero(7);
  PlanResult<Eigen::VectorXd> r = planner.plan(in_wall, problems::arm_goal());
  EXPECT_EQ(r.reason.rfind("start invalid: ", 0), 0u) << r.reason;
  r = planner.plan(problems::arm_start(), in_wall);
  EXPECT_EQ(r.reason.rfind("goal invalid: ", 0), 0u) << r.reason;
  Eigen::VectorXd beyond = problems::arm_goal();
  beyond[5] = 2.5;
  r = planner.plan(problems::arm_start(), beyond);
  EXPECT_NE(r.reason.find("outside the limits: joint 5"), std::string::npos) << r.reason;
}

TEST(ArmPlanner, IterationBudgetBoundsTheWork) {
  // The goal sits in a closed shell (0.3 < max |q - goal| < 0.5 is blocked).
  const Eigen::VectorXd goal = problems::arm_goal();
  const ArmValidity shell = [goal](const Eigen::VectorXd& q) {
    const double d = (q - goal).cwiseAbs().maxCoeff();
    return !(d > 0.3 && d < 0.5);
  };
  std::int64_t checks_before = 0;
  for (int budget : {200, 400}) {
    ArmPlannerOptions o;
    o.budget.max_iterations = budget;
    const PlanResult<Eigen::VectorXd> r =
        ArmPlanner(problems::arm_bounds(), shell, o).plan(problems::arm_start(), goal);
    EXPECT_FALSE(r);
    EXPECT_EQ(r.reason, "no path found within " + std::to_string(budget) + " iterations");
    EXPECT_EQ(r.stats.iterations, budget);
    EXPECT_GT(r.stats.checks, checks_before);
    // Each iteration extends and connects: a few motions of at most the range, checked every
    // 0.02 rad; far below this bound.
    EXPECT_LT(r.stats.checks, std::int64_t{budget} * 1000);
    checks_before = r.stats.checks;
  }
}

TEST(ArmPlanner, JointBoundsFromLimits) {
  Eigen::VectorXd lower(3), upper(3);
  const double inf = std::numeric_limits<double>::infinity();
  lower << -1.0, -inf, 0.0;
  upper << 1.0, inf, 2.0;
  const std::vector<JointBounds> b = joint_bounds(lower, upper);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_FALSE(b[0].continuous);
  EXPECT_TRUE(b[1].continuous);
  EXPECT_EQ(b[2].upper, 2.0);
  EXPECT_THROW(joint_bounds(lower, Eigen::VectorXd(2)), InputError);
}

TEST(ArmPlanner, RefusesBadInput) {
  EXPECT_THROW(ArmPlanner({}, problems::wall_free()), InputError);
  EXPECT_THROW(ArmPlanner({{1.0, 0.0, false}}, problems::wall_free()), InputError);
  EXPECT_THROW(ArmPlanner(problems::arm_bounds(), ArmValidity{}), InputError);
  const ArmPlanner planner(problems::arm_bounds(), problems::wall_free());
  EXPECT_THROW(planner.plan(Eigen::VectorXd::Zero(6), problems::arm_goal()), InputError);
  Eigen::VectorXd nan = problems::arm_start();
  nan[2] = std::nan("");
  EXPECT_THROW(planner.plan(nan, problems::arm_goal()), InputError);
  EXPECT_THROW(planner.plan_to_any(problems::arm_start(), {}), InputError);
}

}  // namespace
}  // namespace cutpour
