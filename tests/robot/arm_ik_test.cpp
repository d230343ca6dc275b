#include "cutpour/robot/arm_ik.hpp"

#include <random>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/robot/robot_model.hpp"

namespace cutpour {
namespace {

const RobotModel& pr2() {
  static const RobotModel model = RobotModel::from_urdf_file(default_urdf_path());
  return model;
}

ArmJoints random_arm(const ArmIk& ik, std::mt19937_64& rng) {
  ArmJoints q;
  for (int i = 0; i < 7; ++i) {
    const double lo = std::isfinite(ik.lower()[i]) ? ik.lower()[i] : -M_PI;
    const double hi = std::isfinite(ik.upper()[i]) ? ik.upper()[i] : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

TEST(ArmIk, ForwardMatchesTheModel) {
  const ArmIk ik(pr2(), Arm::Right, "r_gripper_tool_frame");
  std::mt19937_64 rng(7);
  for (int s = 0; s < 50; ++s) {
    JointPositions q = pr2().mid_limit_positions();
    const ArmJoints a = random_arm(ik, rng);
    ik.insert(a, &q);
    const Pose torso_T_tool = pr2().link_pose(q, "torso_lift_link").inverse() *
                              pr2().link_pose(q, "r_gripper_tool_frame");
    EXPECT_TRUE(ik.forward(a).isApprox(torso_T_tool, 1e-12));
  }
}

class ArmIkRoundTrip : public ::testing::TestWithParam<std::tuple<Arm, const char*>> {};

TEST_P(ArmIkRoundTrip, RandomConfigurationsAreSolvedWithinLimits) {
  const auto [arm, tip_suffix] = GetParam();
  const ArmIk ik(pr2(), arm, std::string(arm_prefix(arm)) + tip_suffix);
  std::mt19937_64 rng(arm == Arm::Left ? 11 : 12);
  ArmJoints seed = (ik.lower() + ik.upper()) / 2;
  seed[4] = seed[6] = 0;
  int solved = 0;
  const int samples = 500;
  for (int s = 0; s < samples; ++s) {
    const Pose target = ik.forward(random_arm(ik, rng));
    const std::optional<ArmJoints> q = ik.solve(target, seed);
    if (!q) continue;
    ++solved;
    EXPECT_TRUE(ik.within_limits(*q));
    EXPECT_LE(translation_distance(ik.forward(*q), target), 1e-5);
    EXPECT_LE(rotation_distance(ik.forward(*q), target), 1e-5);
  }
  EXPECT_GE(solved, samples - 2);
}

INSTANTIATE_TEST_SUITE_P(BothArms, ArmIkRoundTrip,
                         ::testing::Values(std::make_tuple(Arm::Right, "_wrist_roll_link"),
                                           std::make_tuple(Arm::Left, "_wrist_roll_link"),
                                           std::make_tuple(Arm::Right, "_gripper_tool_frame"),
                                           std::make_tuple(Arm::Left, "_gripper_tool_frame")));

TEST(ArmIk, PrefersTheSolutionNearTheSeed) {
  const ArmIk ik(pr2(), Arm::Right, "r_gripper_tool_frame");
  ArmJoints truth;
  truth << -0.6, 0.3, -1.2, -1.1, 0.7, -0.9, 1.4;
  const std::optional<ArmJoints> q = ik.solve(ik.forward(truth), truth);
  ASSERT_TRUE(q);
  EXPECT_LT((*q - truth).norm(), 1e-6);
  // Seeded near the truth, the solution stays near it.
  ArmJoints near = truth;
  near.array() += 0.05;
  const std::optional<ArmJoints> q2 = ik.solve(ik.forward(truth), near);
  ASSERT_TRUE(q2);
  EXPECT_LT((*q2 - truth).cwiseAbs().maxCoeff(), 0.15);
}

TEST(ArmIk, ContinuousJointsStayNearTheSeedTurn) {
  const ArmIk ik(pr2(), Arm::Right, "r_gripper_tool_frame");
  ArmJoints truth;
  truth << -0.6, 0.3, -1.2, -1.1, 0.7 + 4 * M_PI, -0.9, 1.4 - 2 * M_PI;
  const std::optional<ArmJoints> q = ik.solve(ik.forward(truth), truth);
  ASSERT_TRUE(q);
  EXPECT_NEAR((*q)[4], truth[4], 1e-6);
  EXPECT_NEAR((*q)[6], truth[6], 1e-6);
}

TEST(ArmIk, UnreachablePosesAreReportedAsSuch) {
  const ArmIk ik(pr2(), Arm::Right, "r_gripper_tool_frame");
  const ArmJoints seed = ArmJoints::Zero();
  EXPECT_FALSE(ik.solve(make_pose(Vec3(2.0, 0, 0)), seed));       // 2 m away
  EXPECT_FALSE(ik.solve(make_pose(Vec3(0.0, -0.188, 0)), seed));  // inside the shoulder
  EXPECT_FALSE(ik.solve(make_pose(Vec3(-0.6, -0.2, 0)), seed));   // behind the robot
  Pose nan = Pose::Identity();
  nan.translation().y() = NAN;
  EXPECT_THROW(ik.solve(nan, seed), InputError);
  ArmJoints bad_seed = seed;
  bad_seed[3] = INFINITY;
  EXPECT_THROW(ik.solve(make_pose(Vec3(0.6, -0.2, 0)), bad_seed), InputError);
}

TEST(ArmIk, RejectsATipThatIsNotOnTheWrist) {
  EXPECT_THROW(ArmIk(pr2(), Arm::Right, "l_gripper_tool_frame"), InputError);
  EXPECT_THROW(ArmIk(pr2(), Arm::Right, "r_gripper_l_finger_tip_link"), InputError);
  EXPECT_THROW(ArmIk(pr2(), Arm::Right, "no_such_link"), InputError);
}

}  // namespace
}  // namespace cutpour
