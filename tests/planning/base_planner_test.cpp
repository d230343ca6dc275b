#include "cutpour/planning/base_planner.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "problems.hpp"

namespace cutpour {
namespace {

using problems::Box2;

BasePlanner kitchen_planner(BasePlannerOptions options = {}) {
  return BasePlanner(problems::kFloorMin, problems::kFloorMax,
                     problems::footprint_free(problems::kitchen_furniture()), options);
}

double turn(double a, double b) {
  return std::abs(std::remainder(b - a, 2 * std::numbers::pi));
}

/// Every waypoint valid and in bounds, consecutive ones at most one step apart, the ends as
/// asked.
void expect_followable(const PlannedPath<Se2>& path, const BaseValidity& valid, const Se2& start,
                       const Se2& goal, const BasePlannerOptions& o) {
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front().x, start.x);
  EXPECT_EQ(path.waypoints.front().yaw, start.yaw);
  EXPECT_EQ(path.waypoints.back().y, goal.y);
  EXPECT_EQ(path.waypoints.back().yaw, goal.yaw);
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Se2& w = path.waypoints[i];
    EXPECT_TRUE(valid(w.x, w.y, w.yaw)) << "waypoint " << i << " (" << w.x << ", " << w.y << ")";
    EXPECT_TRUE(w.x >= problems::kFloorMin.x() && w.x <= problems::kFloorMax.x());
    if (i == 0) continue;
    const Se2& p = path.waypoints[i - 1];
    EXPECT_LE(std::hypot(w.x - p.x, w.y - p.y), o.step + 1e-9) << "waypoint " << i;
    EXPECT_LE(turn(p.yaw, w.yaw), o.yaw_step + 1e-9) << "waypoint " << i;
  }
}

TEST(BasePlanner, GoesAroundTheIslandToTheSink) {
  const BasePlannerOptions o;
  const BaseValidity valid = problems::footprint_free(problems::kitchen_furniture());
  const BasePlanner planner = kitchen_planner(o);
  ASSERT_FALSE(planner.straight_line_valid(problems::kBehindIsland, problems::kAtSink));

  const PlanResult<Se2> r = planner.plan(problems::kBehindIsland, problems::kAtSink);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_FALSE(r.stats.straight);
  EXPECT_GT(r.stats.iterations, 0);
  expect_followable(*r.path, valid, problems::kBehindIsland, problems::kAtSink, o);

  // Not much longer than the shortest path of a base that never turns (a turning base can cut
  // corners a little, so it may be shorter).
  const double shortest = problems::shortest_xy(problems::kBehindIsland, problems::kAtSink,
                                                problems::kitchen_furniture());
  const double straight = std::hypot(problems::kAtSink.x - problems::kBehindIsland.x,
                                     problems::kAtSink.y - problems::kBehindIsland.y);
  const double length = problems::xy_length(r.path->waypoints);
  EXPECT_GT(shortest, straight + 0.5);  // the island is in the way
  EXPECT_LT(length, 1.15 * shortest) << "shortest " << shortest;
  EXPECT_GT(length, straight);
}

TEST(BasePlanner, EverySeedFindsAShortPath) {
  const double shortest = problems::shortest_xy(problems::kBehindIsland, problems::kAtSink,
                                                problems::kitchen_furniture());
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    BasePlannerOptions o;
    o.seed = seed;
    const PlanResult<Se2> r = kitchen_planner(o).plan(problems::kBehindIsland, problems::kAtSink);
    ASSERT_TRUE(r) << "seed " << seed << ": " << r.reason;
    EXPECT_LT(problems::xy_length(r.path->waypoints), 1.25 * shortest) << "seed " << seed;
  }
}

TEST(BasePlanner, StraightLineWhenFree) {
  const BasePlannerOptions o;
  const BaseValidity valid = problems::footprint_free(problems::kitchen_furniture());
  const Se2 from{-2.0, -1.5, 2.8}, to{2.5, -1.8, -2.8};  // along the open floor south of all
  const BasePlanner planner = kitchen_planner(o);
  EXPECT_TRUE(planner.straight_line_valid(from, to));
  const PlanResult<Se2> r = planner.plan(from, to);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_TRUE(r.stats.straight);
  EXPECT_EQ(r.stats.iterations, 0);
  ASSERT_EQ(r.path->corners.size(), 2u);
  EXPECT_EQ(r.path->corners.front().x, from.x);
  EXPECT_EQ(r.path->corners.back().yaw, to.yaw);
  expect_followable(*r.path, valid, from, to, o);
  // 4.51 m at <= 5 cm, and the turn the shorter way (2.8 -> -2.8 through pi: 0.68 rad)
  EXPECT_GE(r.path->waypoints.size(), 91u);
  double turned = 0;
  for (std::size_t i = 1; i < r.path->waypoints.size(); ++i)
    turned += turn(r.path->waypoints[i - 1].yaw, r.path->waypoints[i].yaw);
  EXPECT_NEAR(turned, 2 * std::numbers::pi - 5.6, 1e-6);
}

TEST(BasePlanner, WalledInGoalFailsWithTheReason) {
  // Four walls around (2.5, 3.5): the goal itself is free, but nothing reaches it.
  std::vector<Box2> boxes = problems::kitchen_furniture();
  boxes.push_back({{1.5, 2.5}, {3.5, 2.6}});
  boxes.push_back({{1.5, 4.4}, {3.5, 4.5}});
  boxes.push_back({{1.5, 2.5}, {1.6, 4.5}});
  boxes.push_back({{3.4, 2.5}, {3.5, 4.5}});
  BasePlannerOptions o;
  o.budget.max_iterations = 400;
  const BasePlanner planner(problems::kFloorMin, problems::kFloorMax,
                            problems::footprint_free(boxes), o);
  const PlanResult<Se2> r = planner.plan(problems::kAtSink, {2.5, 3.5, 0.0});
  EXPECT_FALSE(r);
  EXPECT_EQ(r.reason, "no path found within 400 iterations");
  EXPECT_EQ(r.stats.iterations, 400);
}

TEST(BasePlanner, InvalidEndsAreNamed) {
  const BasePlanner planner = kitchen_planner();
  const Se2 on_island{-1.0, 1.5, 0.0};
  PlanResult<Se2> r = planner.plan(problems::kAtSink, on_island);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.reason.rfind("goal invalid: ", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("rejected by the validity check"), std::string::npos) << r.reason;
  r = planner.plan(on_island, problems::kAtSink);
  EXPECT_EQ(r.reason.rfind("start invalid: ", 0), 0u) << r.reason;
  r = planner.plan(problems::kAtSink, {5.0, 0.0, 0.0});
  EXPECT_EQ(r.reason.rfind("goal invalid: ", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("outside the bounds"), std::string::npos) << r.reason;
  EXPECT_EQ(r.stats.iterations, 0);
}

TEST(BasePlanner, CheckBudgetStopsTheSearch) {
  std::vector<Box2> boxes = problems::kitchen_furniture();
  boxes.push_back({{-4.0, -0.3}, {-0.2, 0.2}});  // a wall from the west edge to the island's south
  boxes.push_back({{-4.0, 3.1}, {-0.2, 3.5}});   // and one to its north
  boxes.push_back({{-0.9, 0.0}, {-0.3, 3.5}});   // closing the east side: the start is walled in
  BasePlannerOptions o;
  o.budget.max_checks = 2000;
  const BasePlanner planner(problems::kFloorMin, problems::kFloorMax,
                            problems::footprint_free(boxes), o);
  const PlanResult<Se2> r = planner.plan(problems::kBehindIsland, problems::kAtSink);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.reason, "no path found within 2000 validity checks");
  EXPECT_GE(r.stats.checks, 2000);
  // One iteration past the limit at most: an extension and a connection, checked every 2 cm.
  EXPECT_LT(r.stats.checks, 2000 + 500);
  EXPECT_LT(r.stats.iterations, o.budget.max_iterations);
}

TEST(BasePlanner, RefusesBadInput) {
  const BaseValidity valid = problems::footprint_free({});
  EXPECT_THROW(BasePlanner({1.0, 0.0}, {0.0, 1.0}, valid), InputError);
  EXPECT_THROW(BasePlanner({0.0, 0.0}, {1.0, std::numeric_limits<double>::infinity()}, valid),
               InputError);
  EXPECT_THROW(BasePlanner({0.0, 0.0}, {1.0, 1.0}, BaseValidity{}), InputError);
  BasePlannerOptions o;
  o.step = o.resolution / 2;
  EXPECT_THROW(BasePlanner({0.0, 0.0}, {1.0, 1.0}, valid, o), InputError);
  const BasePlanner planner({0.0, 0.0}, {1.0, 1.0}, valid);
  EXPECT_THROW(planner.plan({std::nan(""), 0.0, 0.0}, {0.5, 0.5, 0.0}), InputError);
}

}  // namespace
}  // namespace cutpour
