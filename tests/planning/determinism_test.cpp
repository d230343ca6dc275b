// The same query and seed give the bit-identical path, whatever was planned before in the
// process (OMPL's own random seeding is process-wide; the planners seed their own streams).
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "problems.hpp"

namespace cutpour {
namespace {

bool identical(const std::vector<Se2>& a, const std::vector<Se2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Se2)) == 0;
}

bool identical(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].size() != b[i].size() ||
        std::memcmp(a[i].data(), b[i].data(), a[i].size() * sizeof(double)) != 0)
      return false;
  return true;
}

PlanResult<Se2> plan_base(std::uint32_t seed, const Se2& start, const Se2& goal) {
  BasePlannerOptions o;
  o.seed = seed;
  return BasePlanner(problems::kFloorMin, problems::kFloorMax,
                     problems::footprint_free(problems::kitchen_furniture()), o)
      .plan(start, goal);
}

PlanResult<Eigen::VectorXd> plan_arm(std::uint32_t seed, const Eigen::VectorXd& goal) {
  ArmPlannerOptions o;
  o.seed = seed;
  return ArmPlanner(problems::arm_bounds(), problems::wall_free(), o)
      .plan(problems::arm_start(), goal);
}

TEST(Determinism, BasePathIsTheSameAfterOtherPlanning) {
  const PlanResult<Se2> first = plan_base(7, problems::kBehindIsland, problems::kAtSink);
  ASSERT_TRUE(first) << first.reason;
  // Other queries in between: other problems, other seeds, the arm planner.
  ASSERT_TRUE(plan_base(3, problems::kAtSink, {-2.5, 3.5, 1.0}));
  ASSERT_TRUE(plan_arm(11, problems::arm_goal()));
  const PlanResult<Se2> again = plan_base(7, problems::kBehindIsland, problems::kAtSink);
  ASSERT_TRUE(again) << again.reason;
  EXPECT_TRUE(identical(first.path->waypoints, again.path->waypoints));
  EXPECT_TRUE(identical(first.path->corners, again.path->corners));
  EXPECT_EQ(first.stats.iterations, again.stats.iterations);
  EXPECT_EQ(first.stats.checks, again.stats.checks);
}

TEST(Determinism, ArmPathIsTheSameAfterOtherPlanning) {
  const PlanResult<Eigen::VectorXd> first = plan_arm(5, problems::arm_goal());
  ASSERT_TRUE(first) << first.reason;
  Eigen::VectorXd other = problems::arm_goal();
  other[1] = -1.0;
  ASSERT_TRUE(plan_arm(9, other));
  ASSERT_TRUE(plan_base(5, problems::kBehindIsland, problems::kAtSink));
  const PlanResult<Eigen::VectorXd> again = plan_arm(5, problems::arm_goal());
  ASSERT_TRUE(again) << again.reason;
  EXPECT_TRUE(identical(first.path->waypoints, again.path->waypoints));
  EXPECT_EQ(first.stats.checks, again.stats.checks);
}

TEST(Determinism, SameInConcurrentThreads) {
  const PlanResult<Eigen::VectorXd> alone = plan_arm(2, problems::arm_goal());
  const PlanResult<Se2> base_alone = plan_base(2, problems::kBehindIsland, problems::kAtSink);
  ASSERT_TRUE(alone && base_alone);
  PlanResult<Eigen::VectorXd> arm_result;
  PlanResult<Se2> base_result;
  std::thread arm([&] { arm_result = plan_arm(2, problems::arm_goal()); });
  std::thread base([&] { base_result = plan_base(2, problems::kBehindIsland, problems::kAtSink); });
  arm.join();
  base.join();
  ASSERT_TRUE(arm_result && base_result);
  EXPECT_TRUE(identical(alone.path->waypoints, arm_result.path->waypoints));
  EXPECT_TRUE(identical(base_alone.path->waypoints, base_result.path->waypoints));
}

TEST(Determinism, SeedsGiveDifferentSearches) {
  // The seed is used: two seeds explore differently (both succeed).
  const PlanResult<Eigen::VectorXd> a = plan_arm(1, problems::arm_goal());
  const PlanResult<Eigen::VectorXd> b = plan_arm(2, problems::arm_goal());
  ASSERT_TRUE(a && b);
  EXPECT_FALSE(identical(a.path->waypoints, b.path->waypoints));
}

}  // namespace
}  // namespace cutpour
