// The model/state split: a state is a value that copies, compares and round-trips through the
// scene format, and a world built from a state gives it back.
#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::load_scene;

TEST(WorldState, AWorldBuiltFromAStateGivesItBackBitForBit) {
  World a = load_scene("pour-sink");
  a.settle();
  a.attach("cup-1", "l_gripper_tool_frame");
  a.step(0.1);
  const WorldState s = a.state();
  const World b(a.model_ptr(), s);
  EXPECT_TRUE(b.state() == s);
  WorldState other = s;
  other.objects[1].pose.translation().x() += 1e-12;
  EXPECT_FALSE(other == s);
  // The copy is independent: moving one world leaves the other as it was.
  a.step(0.5);
  a.set_base({0.6, 0.6, 0});
  EXPECT_TRUE(b.state() == s);
}

TEST(WorldState, TwoStatesDifferingInOneParticleDiffer) {
  World a = load_scene("pour-sink");
  a.step(0.05);
  const WorldState s = a.state();
  ASSERT_GT(s.liquid.positions.size(), 1u);
  ASSERT_EQ(s.liquid.velocities.size(), s.liquid.positions.size());
  EXPECT_TRUE(WorldState(s) == s);
  const size_t last = s.liquid.positions.size() - 1;
  WorldState moved = s;  // one particle a picometre off
  moved.liquid.positions[last].z() += 1e-12;
  EXPECT_FALSE(moved == s);
  WorldState faster = s;  // one particle's velocity
  faster.liquid.velocities[0].x() += 1e-12;
  EXPECT_FALSE(faster == s);
  WorldState fewer = s;  // one particle less
  fewer.liquid.positions.pop_back();
  fewer.liquid.velocities.pop_back();
  EXPECT_FALSE(fewer == s);
  WorldState spaced = s;
  spaced.liquid.spacing *= 1 + 1e-12;
  EXPECT_FALSE(spaced == s);
}

TEST(WorldState, RoundTripsThroughTheSceneFormat) {
  World a = load_scene("cut-bread-island");
  a.settle();
  a.set_joint("r_elbow_flex_joint", -1.0);
  a.set_object_pose("bread-1",
                    a.object_pose("bread-1") * make_pose(Vec3(0.01, 0, 0.05), Vec3(0.1, 0.2, 0.3)));
  a.attach("big-knife-1", "r_gripper_tool_frame");
  const WorldState s = a.state();
  const std::string yaml = to_scene(s, a.model()).to_yaml();
  const WorldState back = state_from_scene(a.model(), Scene::from_yaml_string(yaml, "back.yaml"));
  EXPECT_EQ(back.robot.base.x, s.robot.base.x);
  EXPECT_EQ(back.robot.base.yaw, s.robot.base.yaw);
  EXPECT_EQ(back.robot.joints, s.robot.joints);
  ASSERT_EQ(back.objects.size(), s.objects.size());
  for (size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].name, s.objects[i].name);
    EXPECT_EQ(back.objects[i].size, s.objects[i].size);
    EXPECT_LT(translation_distance(back.objects[i].pose, s.objects[i].pose), 1e-12);
    EXPECT_LT(rotation_distance(back.objects[i].pose, s.objects[i].pose), 1e-9);
    EXPECT_EQ(back.objects[i].held_by, s.objects[i].held_by);
    EXPECT_LT(translation_distance(back.objects[i].link_T_object, s.objects[i].link_T_object),
              1e-9);
  }
  // And the scene builds a world again.
  const World again = World::from_scene(a.model_ptr(), Scene::from_yaml_string(yaml, "back.yaml"));
  EXPECT_EQ(again.object("big-knife-1").held_by, Arm::Right);
}

TEST(WorldState, AViewAnswersFromTheStateAlone) {
  // No World, no physics: a state written by hand.
  const WorldModel& m = *test::model();
  WorldState s;
  s.robot = {m.config().start_base, m.start_joints()};
  ObjectState cup;
  cup.name = "cup-1";
  cup.type = "cup";
  cup.size = *m.knowledge().type("cup").size;
  cup.shape = ShapeKind::Container;
  cup.pose = make_pose(Vec3(1.4, 0.5, 0.85 + cup.size.z() / 2));
  s.objects.push_back(cup);
  const WorldView v(m, s);
  EXPECT_EQ(v.object("cup-1").supported_by, "sink-counter");
  EXPECT_NEAR(v.link_pose("base_footprint").translation().x(), 0.73, 1e-12);
  EXPECT_THROW(v.object("nothing"), InputError);
  // The liquid in a cavity is counted as World::objects() counts it.
  EXPECT_EQ(v.object("cup-1").liquid_ml, 0);
  fill_container(s.liquid, m, cup, 0.5);
  const WorldView filled(m, s);
  EXPECT_NEAR(filled.object("cup-1").liquid_ml, 0.5 * inner_volume_ml(m, cup),
              s.liquid.ml_per_particle());
}

}  // namespace
}  // namespace cutpour
