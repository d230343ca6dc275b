#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "world_fixture.hpp"

namespace cutpour {
namespace {

FailureKind failure_of(const World& w, const PerceptionQuery& q) {
  try {
    w.detect(q);
  } catch (const Failure& f) {
    return f.kind();
  }
  return FailureKind::DesignatorUnresolvable;  // "no failure"
}

TEST(Perception, LookAtPointsTheOpticalAxisAtTheTarget) {
  World w = test::load_scene("cut-bread-sink");
  const Vec3 target(1.40, 0.60, 0.88);
  const HeadAngles h = w.point_head_at(target);
  EXPECT_TRUE(h.within_limits);
  EXPECT_GT(h.tilt, 0.5);  // looking down at the counter
  const Vec3 c = w.link_pose("head_camera_optical_frame").inverse() * target;
  EXPECT_GT(c.z(), 0.5);
  EXPECT_NEAR(c.x() / c.z(), 0.0, 1e-6);
  EXPECT_NEAR(c.y() / c.z(), 0.0, 1e-6);
  const HeadAngles behind = w.look_at({-2.0, 0.6, 3.0});
  EXPECT_FALSE(behind.within_limits);  // above the tilt range
}

TEST(Perception, DetectsTheBreadAndTheKnifeByTypeAndName) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  w.point_head_at(w.object_pose("bread-1").translation());
  const std::vector<Detection> bread = w.detect({"bread", std::nullopt});
  ASSERT_EQ(bread.size(), 1u);
  EXPECT_EQ(bread[0].name, "bread-1");
  EXPECT_GE(bread[0].visible_fraction, 0.9);
  EXPECT_TRUE(bread[0].pose.isApprox(w.object_pose("bread-1")));
  EXPECT_DOUBLE_EQ(bread[0].size.x(), 0.262);
  w.point_head_at(w.object_pose("big-knife-1").translation());  // the knife is 0.37 m long
  const std::vector<Detection> cutlery = w.detect({"cutlery", std::nullopt});
  ASSERT_EQ(cutlery.size(), 1u);
  EXPECT_EQ(cutlery[0].name, "big-knife-1");
  EXPECT_EQ(w.detect({std::nullopt, "big-knife-1"}).size(), 1u);
  EXPECT_GE(w.detect({"thing", std::nullopt}).size(), 2u);  // the knife, the board if in view
  EXPECT_EQ(failure_of(w, {"container", std::nullopt}), FailureKind::PerceptionObjectNotFound);
  EXPECT_EQ(failure_of(w, {"bread", "big-knife-1"}), FailureKind::PerceptionObjectNotFound);
  EXPECT_EQ(failure_of(w, {std::nullopt, "bread-7"}), FailureKind::PerceptionObjectNotFound);
  EXPECT_THROW(w.detect({"spaceship", std::nullopt}), InputError);
}

TEST(Perception, ContainersMatchCupsAndBottle) {
  World w = test::load_scene("pour-island");
  w.settle();
  w.point_head_at(w.object_pose("cup-2").translation());
  const std::vector<Detection> d = w.detect({"container", std::nullopt});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].name, "bottle-1");
  EXPECT_EQ(d[1].name, "cup-1");
  EXPECT_EQ(d[2].name, "cup-2");
  EXPECT_EQ(w.detect({"cup", std::nullopt}).size(), 2u);
}

TEST(Perception, OccludedBehindABigBoxIsNotDetected) {
  const Knowledge k = test::objects().extended(
      "types:\n  screen: {is-a: thing, size: [0.05, 0.5, 0.4]}\n", "screen.yaml");
  World w = World::from_scene(test::model_with(k),
                              Scene::from_yaml_file(test::scene_path("cut-bread-sink")));
  w.settle();
  w.point_head_at(w.object_pose("bread-1").translation());
  ASSERT_EQ(w.detect({"bread", std::nullopt}).size(), 1u);
  w.add_object({"screen-1", "screen", make_pose({1.31, 0.60, 0.88 + 0.2}), std::nullopt});
  EXPECT_LT(w.visible_fraction("bread-1"), 0.1);
  EXPECT_EQ(failure_of(w, {"bread", std::nullopt}), FailureKind::PerceptionObjectNotFound);
  w.point_head_at(w.object_pose("screen-1").translation());  // 0.5 m wide and near: look at it
  EXPECT_EQ(w.detect({"screen", std::nullopt}).size(), 1u);
}

TEST(Perception, PartlyHiddenCountsTheVisibleFraction) {
  const Knowledge k = test::objects().extended(
      "types:\n  screen: {is-a: thing, size: [0.05, 0.5, 0.4]}\n", "screen.yaml");
  World w = World::from_scene(test::model_with(k),
                              Scene::from_yaml_file(test::scene_path("cut-bread-sink")));
  w.settle();
  w.point_head_at(w.object_pose("bread-1").translation());
  // The screen hides the bread's half at y > 0.64 (bread spans y 0.509 .. 0.771).
  w.add_object({"screen-1", "screen", make_pose({1.31, 0.64 + 0.25, 0.88 + 0.2}), std::nullopt});
  const double f = w.visible_fraction("bread-1");
  EXPECT_GT(f, 0.2);
  EXPECT_LT(f, 0.8);
  EXPECT_EQ(failure_of(w, {"bread", std::nullopt}), FailureKind::PerceptionObjectNotFound);
}

TEST(Perception, OutsideTheFieldOfViewIsNotDetected) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  w.point_head_at(w.object_pose("bread-1").translation());
  ASSERT_EQ(w.detect({"bread", std::nullopt}).size(), 1u);
  w.set_joint("head_pan_joint", 1.2);  // looking to the left
  EXPECT_EQ(w.visible_fraction("bread-1"), 0.0);
  EXPECT_EQ(failure_of(w, {"bread", std::nullopt}), FailureKind::PerceptionObjectNotFound);
  w.set_joint("head_pan_joint", 0.0);
  w.set_joint("head_tilt_joint", -0.4);  // looking up
  EXPECT_EQ(failure_of(w, {"food", std::nullopt}), FailureKind::PerceptionObjectNotFound);
}

TEST(Perception, TheRobotsOwnArmOccludes) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  const Vec3 bread = w.object_pose("bread-1").translation();
  w.point_head_at(bread);
  // Put the right forearm across the line of sight: arm straight out, at the torso top.
  JointPositions q = w.robot_state().joints;
  for (const char* j :
       {"r_shoulder_pan_joint", "r_shoulder_lift_joint", "r_upper_arm_roll_joint",
        "r_elbow_flex_joint", "r_forearm_roll_joint", "r_wrist_flex_joint", "r_wrist_roll_joint"})
    q[w.robot_model().position_index(j)] = 0.0;
  q[w.robot_model().position_index("r_shoulder_pan_joint")] = 0.6;
  q[w.robot_model().position_index("r_shoulder_lift_joint")] = -0.5;
  w.set_joints(q);
  EXPECT_FALSE(w.check_collisions(CollisionMode::AvoidAll, Arm::Right).colliding());
  EXPECT_LT(w.visible_fraction("bread-1"), 0.1);
  EXPECT_EQ(failure_of(w, {"bread", std::nullopt}), FailureKind::PerceptionObjectNotFound);
}

}  // namespace
}  // namespace cutpour
