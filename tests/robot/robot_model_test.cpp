#include "cutpour/robot/robot_model.hpp"

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/robot/body_ik.hpp"

namespace cutpour {
namespace {

const RobotModel& pr2() {
  static const RobotModel model = RobotModel::from_urdf_file(default_urdf_path());
  return model;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModel, LoadsThePr2) {
  EXPECT_EQ(pr2().name(), "pr2");
  EXPECT_EQ(pr2().root().name, "base_footprint");
  // torso, head pan and tilt, 2 x 7 arm joints, 2 grippers (the fingers mimic them)
  EXPECT_EQ(pr2().dof(), 1 + 2 + 14 + 2);
  const Joint& pan = pr2().joints()[pr2().joint_index("r_shoulder_pan_joint")];
  EXPECT_NEAR(pan.lower, -2.2853981634, 1e-9);
  EXPECT_NEAR(pan.upper, 0.714601836603, 1e-9);
  const Joint& roll = pr2().joints()[pr2().joint_index("l_forearm_roll_joint")];
  EXPECT_EQ(roll.type, JointType::Continuous);
  EXPECT_FALSE(std::isfinite(roll.upper));
}

TEST(RobotModel, ZeroPoseToolFrameIsStraightAhead) {
  const JointPositions q = pr2().neutral_positions();
  const Pose torso = pr2().link_pose(q, "torso_lift_link");
  // base_footprint -> base_link 0.051, -> torso (-0.05, 0, 0.739675) at torso 0.
  EXPECT_TRUE(torso.translation().isApprox(Vec3(-0.05, 0, 0.790675), 1e-12));
  for (const char* side : {"r", "l"}) {
    const double y = side[0] == 'r' ? -0.188 : 0.188;
    const Pose tool =
        torso.inverse() * pr2().link_pose(q, std::string(side) + "_gripper_tool_frame");
    EXPECT_NEAR(tool.translation().x(), 0.1 + 0.4 + 0.321 + 0.18, 1e-12);
    EXPECT_NEAR(tool.translation().y(), y, 1e-12);
    EXPECT_NEAR(tool.translation().z(), 0.0, 1e-12);
    EXPECT_TRUE(tool.linear().isApprox(Mat3::Identity(), 1e-12));
  }
}

TEST(RobotModel, HandComputedArmPoses) {
  JointPositions q = pr2().neutral_positions();
  const Pose torso_T_shoulder = make_pose(Vec3(0, -0.188, 0));
  auto tool_in_shoulder = [&] {
    return torso_T_shoulder.inverse() * pr2().link_pose(q, "torso_lift_link").inverse() *
           pr2().link_pose(q, "r_gripper_tool_frame");
  };
  // Pan 90 degrees to the left: the whole arm points along +y of the torso.
  q[pr2().position_index("r_shoulder_pan_joint")] = M_PI / 2 - 1.0;  // within [-2.29, 0.71]
  const double c = std::cos(M_PI / 2 - 1.0), s = std::sin(M_PI / 2 - 1.0);
  EXPECT_TRUE(tool_in_shoulder().translation().isApprox(1.001 * Vec3(c, s, 0), 1e-12));
  // Elbow bent 90 degrees (negative flex lifts the forearm): forearm + gripper point up.
  q = pr2().neutral_positions();
  q[pr2().position_index("r_elbow_flex_joint")] = -M_PI / 2;
  EXPECT_TRUE(tool_in_shoulder().translation().isApprox(Vec3(0.5, 0, 0.501), 1e-12));
  // Shoulder lift 0.5 rad (down), wrist flex -0.5 rad: the gripper is level again.
  q = pr2().neutral_positions();
  q[pr2().position_index("r_shoulder_lift_joint")] = 0.5;
  q[pr2().position_index("r_wrist_flex_joint")] = -0.5;
  const Pose t = tool_in_shoulder();
  EXPECT_TRUE(t.translation().isApprox(
      Vec3(0.1 + 0.721 * std::cos(0.5) + 0.18, 0, -0.721 * std::sin(0.5)), 1e-12));
  EXPECT_TRUE(t.linear().isApprox(Mat3::Identity(), 1e-12));
}

TEST(RobotModel, GripperFingersMimicTheOpening) {
  JointPositions q = pr2().neutral_positions();
  q[pr2().position_index("r_gripper_joint")] = 0.08;
  const Pose palm = pr2().link_pose(q, "r_gripper_palm_link");
  const double l =
      (palm.inverse() * pr2().link_pose(q, "r_gripper_l_finger_tip_link")).translation().y();
  const double r =
      (palm.inverse() * pr2().link_pose(q, "r_gripper_r_finger_tip_link")).translation().y();
  EXPECT_NEAR(l - r, 0.08 + 0.01, 1e-12);  // opening plus the two 5 mm pad offsets
  EXPECT_NEAR(l + r, 0.0, 1e-12);
}

TEST(RobotModel, CameraLooksAlongTheHeadsX) {
  const JointPositions q = pr2().neutral_positions();
  const Pose cam = pr2().link_pose(q, "head_camera_optical_frame");
  EXPECT_TRUE(cam.linear().col(2).isApprox(Vec3::UnitX(), 1e-9));  // optical z = forward
  EXPECT_GT(cam.translation().z(), 1.2);
}

TEST(RobotModel, LimitsAndClamping) {
  JointPositions q = pr2().mid_limit_positions();
  EXPECT_TRUE(pr2().within_limits(q));
  q[pr2().position_index("torso_lift_joint")] = 0.5;
  EXPECT_FALSE(pr2().within_limits(q));
  EXPECT_NEAR(pr2().clamped(q)[pr2().position_index("torso_lift_joint")], 0.33, 1e-12);
  q[pr2().position_index("r_wrist_roll_joint")] = 100.0;  // continuous: no limit
  EXPECT_NEAR(pr2().clamped(q)[pr2().position_index("r_wrist_roll_joint")], 100.0, 0);
  q = pr2().mid_limit_positions();
  q[0] = NAN;
  EXPECT_FALSE(pr2().within_limits(q));
}

TEST(RobotModel, BadNamesAndSizesAreErrors) {
  EXPECT_NE(error_of([] { pr2().link_index("r_gripper_tool_fram"); }).find("r_gripper_tool_fram"),
            std::string::npos);
  EXPECT_NE(error_of([] { pr2().joint_index("elbow"); }).find("'elbow'"), std::string::npos);
  EXPECT_NE(error_of([] { pr2().position_index("r_gripper_tool_joint"); }).find("not actuated"),
            std::string::npos);
  EXPECT_NE(
      error_of([] { pr2().forward_kinematics(JointPositions::Zero(3)); }).find("3 joint positions"),
      std::string::npos);
  EXPECT_NE(error_of([] { pr2().chain("r_gripper_tool_frame", "base_link"); }).find("not below"),
            std::string::npos);
}

TEST(RobotModel, MalformedDescriptionsAreOneLineErrors) {
  const std::string missing =
      error_of([] { RobotModel::from_urdf_file("/nonexistent/robot.urdf"); });
  EXPECT_NE(missing.find("/nonexistent/robot.urdf"), std::string::npos);
  const std::string garbage =
      error_of([] { RobotModel::from_urdf_string("<robot name='x'><link", "bad.urdf"); });
  EXPECT_NE(garbage.find("bad.urdf"), std::string::npos);
  const std::string no_limits = error_of([] {
    RobotModel::from_urdf_string(
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'>"
        "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint></robot>",
        "nolimit.urdf");
  });
  EXPECT_NE(no_limits.find("nolimit.urdf"), std::string::npos);
  const std::string bad_limits = error_of([] {
    RobotModel::from_urdf_string(
        "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'>"
        "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
        "<limit lower='1' upper='-1' effort='1' velocity='1'/></joint></robot>",
        "swapped.urdf");
  });
  EXPECT_NE(bad_limits.find("'j'"), std::string::npos);
  for (const std::string& e : {missing, garbage, no_limits, bad_limits})
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// The project's PR2 model must agree with the public description on the arm kinematics.
TEST(RobotModel, ArmKinematicsMatchThePublicDescription) {
  const std::string reference =
      std::string(CUTPOUR_SOURCE_DIR) + "/../shared/reference/pr2_description.urdf";
  if (!std::filesystem::exists(reference))
    GTEST_SKIP() << "no reference description at " << reference;
  const RobotModel ref = RobotModel::from_urdf_file(reference);
  std::mt19937_64 rng(3);
  for (int s = 0; s < 20; ++s) {
    JointPositions ours = pr2().mid_limit_positions(), theirs = ref.mid_limit_positions();
    for (int i = 0; i < pr2().dof(); ++i) {
      const Joint& j = pr2().actuated_joint(i);
      const double lo = std::isfinite(j.lower) ? j.lower : -M_PI,
                   hi = std::isfinite(j.upper) ? j.upper : M_PI;
      ours[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
      theirs[ref.position_index(j.name)] = ours[i];
    }
    for (const char* link : {"r_gripper_tool_frame", "l_gripper_tool_frame", "head_plate_frame",
                             "r_elbow_flex_link"}) {
      EXPECT_TRUE(pr2().link_pose(ours, link).isApprox(ref.link_pose(theirs, link), 1e-6)) << link;
    }
  }
}

TEST(BodyIk, UsesTheTorsoWhenAllowed) {
  const BodyIk ik(pr2(), "l_gripper_tool_frame", "r_gripper_tool_frame");
  JointPositions seed = pr2().neutral_positions();
  // A pose 1.35 m above the floor is out of reach at torso 0 but reachable with the lift.
  const Pose target = make_pose(Vec3(0.55, -0.2, 1.45), Vec3(0, 0, 0));
  EXPECT_FALSE(ik.solve(Arm::Right, target, seed));
  BodyIkOptions options;
  options.use_torso = true;
  const std::optional<JointPositions> q = ik.solve(Arm::Right, target, seed, options);
  ASSERT_TRUE(q);
  EXPECT_GT((*q)[ik.torso_index()], 0.05);
  EXPECT_TRUE(pr2().within_limits(*q));
  EXPECT_LE(translation_distance(pr2().link_pose(*q, "r_gripper_tool_frame"), target), 1e-5);
  // The other arm and the head did not move.
  const ArmIk& left = ik.arm(Arm::Left);
  EXPECT_TRUE(left.extract(*q).isApprox(left.extract(seed)));
}

TEST(BodyIk, BothArmsReachTheirSideOfATable) {
  const BodyIk ik(pr2(), "l_gripper_tool_frame", "r_gripper_tool_frame");
  const JointPositions seed = pr2().neutral_positions();
  // Gripper pointing down 10 cm above a 0.85 m table, 0.6 m ahead.
  const Pose down = make_pose(Vec3(0.6, 0.0, 0.95), Vec3(0, M_PI / 2, 0));
  for (Arm arm : {Arm::Left, Arm::Right}) {
    BodyIkOptions options;
    options.use_torso = true;
    const auto q = ik.solve(arm, down, seed, options);
    ASSERT_TRUE(q) << arm_name(arm);
    EXPECT_LE(rotation_distance(
                  pr2().link_pose(*q, std::string(arm_prefix(arm)) + "_gripper_tool_frame"), down),
              1e-5);
  }
}

}  // namespace
}  // namespace cutpour

#include "cutpour/robot/arm_motion.hpp"

namespace cutpour {
namespace {

TEST(ArmMotion, StraightLineWithContinuousJoints) {
  const BodyIk ik(pr2(), "l_gripper_tool_frame", "r_gripper_tool_frame");
  JointPositions start = pr2().neutral_positions();
  start[ik.torso_index()] = 0.2;
  const Pose down = make_pose(Vec3(0.6, -0.1, 1.0), Vec3(0, M_PI / 2, 0));
  const Pose lower = make_pose(Vec3(0.6, -0.1, 0.9), Vec3(0, M_PI / 2, 0));
  ArmMotionOptions options;
  options.first_leg_straight = false;  // from the straight-arm zero posture
  const ArmMotion m = plan_arm_motion(ik, Arm::Right, start, {down, lower}, options);
  ASSERT_EQ(m.waypoint_steps.size(), 2u);
  const JointPositions& end = m.path[m.waypoint_steps[1]];
  EXPECT_LE(translation_distance(pr2().link_pose(end, "r_gripper_tool_frame"), lower), 1e-5);
  // Between the two waypoints the tool stays on the vertical line.
  for (size_t i = m.waypoint_steps[0]; i <= m.waypoint_steps[1]; ++i) {
    const Vec3 p = pr2().link_pose(m.path[i], "r_gripper_tool_frame").translation();
    EXPECT_NEAR(p.x(), 0.6, 1e-5);
    EXPECT_NEAR(p.y(), -0.1, 1e-5);
  }
  for (size_t i = 1; i < m.path.size(); ++i)
    EXPECT_LE((m.path[i] - m.path[i - 1]).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_NEAR(end[ik.torso_index()], 0.2, 0);  // torso not allowed to move
}

TEST(ArmMotion, UnreachableWaypointIsANamedFailure) {
  const BodyIk ik(pr2(), "l_gripper_tool_frame", "r_gripper_tool_frame");
  try {
    ArmMotionOptions options;
    options.first_leg_straight = false;
    plan_arm_motion(ik, Arm::Left, pr2().neutral_positions(),
                    {make_pose(Vec3(0.6, 0.2, 1.0)), make_pose(Vec3(2.5, 0, 1))}, options);
    FAIL();
  } catch (const Failure& f) {
    EXPECT_EQ(f.name(), "manipulation-pose-unreachable");
    EXPECT_NE(std::string(f.what()).find("waypoint 1"), std::string::npos);
  }
}

TEST(ArmMotion, AFreeMoveEndsWhereTheLegsAfterItCanBeFollowed) {
  const BodyIk ik(pr2(), "l_gripper_tool_frame", "r_gripper_tool_frame");
  const ArmIk& arm = ik.arm(Arm::Right);
  JointPositions start = pr2().neutral_positions();
  start[ik.torso_index()] = 0.2;
  const Pose above = make_pose(Vec3(0.6, -0.1, 1.0), Vec3(0, M_PI / 2, 0));
  const Pose lower = make_pose(Vec3(0.6, -0.1, 0.9), Vec3(0, M_PI / 2, 0));
  // Two seeds that end on different postures of the same pose: a turn of the (continuous)
  // wrist roll apart.
  const int joint = 6;
  std::vector<JointPositions> seeds(2, start);
  for (int k = 0; k < 2; ++k) {
    ArmJoints q = arm.extract(start);
    q[joint] = k * 2 * M_PI;
    arm.insert(q, &seeds[k]);
  }
  // No wall-clock budget, so that a busy machine cannot cut a search short.
  BodyIkOptions goal_ik;
  goal_ik.arm.timeout_s = 60;
  ArmMotionOptions legs;
  legs.ik = goal_ik;
  const std::vector<JointPositions> any =
      free_move_goals(ik, Arm::Right, seeds, above, {}, goal_ik, legs);
  ASSERT_EQ(any.size(), 2u);
  // The leg down is possible only on the second posture's side of that joint (as an obstacle
  // would allow it): from the first the joints would jump, so only the second is kept.
  const double between = (arm.extract(any[0])[joint] + arm.extract(any[1])[joint]) / 2;
  ArmMotionOptions blocked = legs;
  blocked.ik.accept = [&](const JointPositions& q) { return arm.extract(q)[joint] > between; };
  const std::vector<JointPositions> kept =
      free_move_goals(ik, Arm::Right, seeds, above, {lower}, goal_ik, blocked);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_LE((kept[0] - any[1]).cwiseAbs().maxCoeff(), 1e-9);
  // When no posture can follow the legs every solution is returned (the legs fail by name).
  ArmMotionOptions nowhere = legs;
  nowhere.ik.accept = [](const JointPositions&) { return false; };
  EXPECT_GE(free_move_goals(ik, Arm::Right, seeds, above, {lower}, goal_ik, nowhere).size(), 2u);
}

}  // namespace
}  // namespace cutpour
