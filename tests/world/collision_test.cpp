#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "world_fixture.hpp"

namespace cutpour {
namespace {

CollisionOptions with_margin(double margin) {
  CollisionOptions o;
  o.margin = margin;
  return o;
}

/// A world with a 3 cm cube between the right gripper's fingers (not stepped: it floats).
World cube_in_right_hand() {
  World w(test::model());
  w.add_object({"cube-1", "weisswurst", make_pose({1.6, 0.0, 0.9}), Vec3(0.03, 0.03, 0.03)});
  w.set_object_pose("cube-1", w.link_pose("r_gripper_tool_frame"));
  return w;
}

TEST(Collision, ParkedRobotIsFree) {
  World w(test::model());
  for (CollisionMode m : {CollisionMode::AvoidAll, CollisionMode::AllowHand,
                          CollisionMode::AllowAttached, CollisionMode::AllowAll})
    EXPECT_FALSE(w.check_collisions(m, Arm::Left).colliding()) << collision_mode_name(m);
}

TEST(Collision, AvoidAllNamesTheHandAndTheObject) {
  World w = cube_in_right_hand();
  const CollisionReport r = w.check_collisions(CollisionMode::AvoidAll, Arm::Right);
  ASSERT_TRUE(r.colliding());
  EXPECT_EQ(r.pairs.front().b, "cube-1");
  EXPECT_EQ(r.pairs.front().a.rfind("r_gripper_", 0), 0u) << r.first();
  EXPECT_LT(r.pairs.front().distance, 0.0);
  for (const CollisionPair& p : r.pairs) EXPECT_EQ(p.a.rfind("r_gripper_", 0), 0u) << p.a;
}

TEST(Collision, AllowHandIgnoresOnlyThatArmsHand) {
  World w = cube_in_right_hand();
  EXPECT_FALSE(w.check_collisions(CollisionMode::AllowHand, Arm::Right).colliding());
  EXPECT_TRUE(w.check_collisions(CollisionMode::AllowHand, Arm::Left).colliding());
  EXPECT_FALSE(w.check_collisions(CollisionMode::AllowAll, Arm::Left).colliding());
}

TEST(Collision, AllowAttachedIgnoresWhatThatArmHolds) {
  World w = cube_in_right_hand();
  w.attach("cube-1", "r_gripper_tool_frame");
  EXPECT_FALSE(w.check_collisions(CollisionMode::AvoidAll, Arm::Right).colliding())
      << "the holding hand touches its own object";
  // A second cube overlaps the held one by 2 mm, 3 mm clear of the fingers.
  w.add_object({"cube-2", "weisswurst", make_pose({1.6, 0.3, 0.9}), Vec3(0.03, 0.03, 0.03)});
  w.set_object_pose("cube-2", w.link_pose("r_gripper_tool_frame") * make_pose({0.028, 0, 0}));
  const CollisionReport r = w.check_collisions(CollisionMode::AvoidAll, Arm::Right);
  ASSERT_EQ(r.pairs.size(), 1u) << r.first();
  EXPECT_EQ(r.pairs[0].a, "cube-1");
  EXPECT_EQ(r.pairs[0].b, "cube-2");
  EXPECT_NEAR(r.pairs[0].distance, -0.002, 1e-4);
  EXPECT_FALSE(w.check_collisions(CollisionMode::AllowAttached, Arm::Right).colliding());
  EXPECT_TRUE(w.check_collisions(CollisionMode::AllowAttached, Arm::Left).colliding());
  EXPECT_TRUE(w.check_collisions(CollisionMode::AllowHand, Arm::Right).colliding());
}

TEST(Collision, OnlyArmAndFirstOnlyNarrowTheQueryNotTheAnswer) {
  // A free cube between the right fingers; a cube held by the left hand overlapping a third,
  // free one: each arm's narrow report is the whole report's pairs that involve that arm, in the
  // same order.
  World w = cube_in_right_hand();
  w.add_object({"cube-2", "weisswurst", make_pose({1.6, 0.3, 0.9}), Vec3(0.03, 0.03, 0.03)});
  w.set_object_pose("cube-2", w.link_pose("l_gripper_tool_frame"));
  w.attach("cube-2", "l_gripper_tool_frame");
  w.add_object({"cube-3", "weisswurst", make_pose({1.6, -0.3, 0.9}), Vec3(0.03, 0.03, 0.03)});
  w.set_object_pose("cube-3", w.link_pose("l_gripper_tool_frame") * make_pose({0.028, 0, 0}));
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const std::string prefix = std::string(arm_prefix(arm)) + "_";
    const auto mine = [&](const std::string& name) {
      return name.starts_with(prefix) || (arm == Arm::Left && name == "cube-2");
    };
    std::vector<CollisionPair> expected;
    for (const CollisionPair& p : w.check_collisions(CollisionMode::AvoidAll, arm).pairs)
      if (mine(p.a) || mine(p.b)) expected.push_back(p);
    CollisionOptions narrow;
    narrow.only_arm = true;
    const CollisionReport r = w.check_collisions(CollisionMode::AvoidAll, arm, narrow);
    ASSERT_EQ(r.pairs.size(), expected.size()) << arm_name(arm);
    ASSERT_FALSE(expected.empty()) << arm_name(arm);
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(r.pairs[i].a, expected[i].a);
      EXPECT_EQ(r.pairs[i].b, expected[i].b);
      EXPECT_EQ(r.pairs[i].distance, expected[i].distance);
    }
    narrow.first_only = true;
    EXPECT_EQ(w.check_collisions(CollisionMode::AvoidAll, arm, narrow).pairs.size(), 1u);
  }
  CollisionOptions first;
  first.first_only = true;
  EXPECT_TRUE(World(test::model())
                  .check_collisions(CollisionMode::AvoidAll, Arm::Left, first)
                  .pairs.empty());
}

TEST(Collision, BaseDrivenIntoTheCounter) {
  World w(test::model());
  w.set_base({1.2, 0.6, 0.0});
  const CollisionReport r = w.check_collisions(CollisionMode::AvoidAll, Arm::Right);
  ASSERT_TRUE(r.colliding());
  bool base_vs_counter = false;
  for (const CollisionPair& p : r.pairs)
    base_vs_counter |= p.a == "base_link" && p.b == "sink-counter";
  EXPECT_TRUE(base_vs_counter) << r.first();
}

TEST(Collision, MarginCountsNearMisses) {
  World w(test::model());
  // base_link front face at x = base + 0.334; the counter starts at 1.28: 5 mm gap.
  w.set_base({1.28 - 0.334 - 0.005, 0.6, 0.0});
  EXPECT_FALSE(w.check_collisions(CollisionMode::AvoidAll, Arm::Right).colliding());
  EXPECT_TRUE(
      w.check_collisions(CollisionMode::AvoidAll, Arm::Right, with_margin(0.01)).colliding());
  EXPECT_THROW(w.check_collisions(CollisionMode::AvoidAll, Arm::Right, with_margin(-1.0)),
               InputError);
}

TEST(Collision, ModeNames) {
  EXPECT_EQ(parse_collision_mode("allow-attached"), CollisionMode::AllowAttached);
  EXPECT_EQ(collision_mode_name(CollisionMode::AllowHand), "allow-hand");
  EXPECT_THROW(parse_collision_mode("allow-some"), InputError);
}

TEST(Attachment, FollowsTheGripperAndDropsBackOnDetach) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  const Pose before = w.object_pose("bread-1");
  w.attach("bread-1", "r_gripper_tool_frame");
  ASSERT_EQ(w.attachments().size(), 1u);
  EXPECT_EQ(w.attachments()[0].link, "r_gripper_tool_frame");
  EXPECT_EQ(w.object("bread-1").attached_to, "r_gripper_tool_frame");
  const Pose link_T_object = w.attachments()[0].link_T_object;

  w.set_joint("torso_lift_joint", 0.33);
  EXPECT_NEAR(w.object_pose("bread-1").translation().z(), before.translation().z() + 0.03, 1e-9);
  JointPositions q = w.robot_state().joints;
  q[w.robot_model().position_index("r_shoulder_pan_joint")] += 0.4;
  q[w.robot_model().position_index("r_elbow_flex_joint")] += 0.5;
  w.set_joints(q);
  const Pose expected = w.link_pose("r_gripper_tool_frame") * link_T_object;
  EXPECT_TRUE(w.object_pose("bread-1").isApprox(expected, 1e-9));
  EXPECT_GT(translation_distance(w.object_pose("bread-1"), before), 0.05);
  w.step(0.5);  // kinematic while attached: gravity does nothing
  EXPECT_TRUE(w.object_pose("bread-1").isApprox(expected, 1e-9));

  EXPECT_THROW(w.attach("bread-1", "l_gripper_tool_frame"), InputError);
  EXPECT_THROW(w.attach("big-knife-1", "no_such_link"), InputError);
  // Back above the board, then let go.
  w.set_joints(w.start_robot_state().joints);
  w.detach("bread-1");
  EXPECT_TRUE(w.attachments().empty());
  w.settle();
  const ObjectState bread = w.object("bread-1");
  EXPECT_NEAR(test::bottom_of(bread), 0.85 + 0.025, 0.003);  // on the 0.025 m board
  EXPECT_EQ(bread.supported_by, "board-1");
  EXPECT_THROW(w.detach("bread-1"), InputError);
}

}  // namespace
}  // namespace cutpour
