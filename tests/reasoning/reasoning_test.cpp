#include "cutpour/reasoning/reasoning.hpp"

#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::load_scene;
using test::scene_from_text;

std::vector<ResolvedAction> resolve_in(const World& w, const std::string& text) {
  return resolve(parse_sexpr(text), w);
}

FailureKind failure_of(const World& w, const std::string& text) {
  try {
    resolve_in(w, text);
  } catch (const Failure& f) {
    return f.kind();
  }
  ADD_FAILURE() << "no failure for " << text;
  return FailureKind::DesignatorUnresolvable;
}

Pose base_of(const World& w) {
  const BasePose& b = w.robot_state().base;
  return planar_pose(b.x, b.y, b.yaw);
}

const char* kCutBread = "(an action (type cutting) (object (an object (type bread))))";

TEST(Reasoning, CuttingBreadAtTheSinkIsFullySpecified) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  const auto alternatives = resolve_in(w, kCutBread);
  ASSERT_GE(alternatives.size(), 4u);
  const ResolvedAction& a = alternatives.front();
  EXPECT_EQ(a.type, "cutting");
  EXPECT_EQ(a.object, "bread-1");
  EXPECT_EQ(a.tool, "big-knife-1");
  EXPECT_EQ(a.arm, Arm::Right);
  EXPECT_EQ(a.holding_arm, Arm::Left);
  EXPECT_EQ(a.hold, "press");  // 0.097 m across is more than the gripper opens
  EXPECT_EQ(a.thesis_slices, 13);
  EXPECT_NEAR(a.slice_thickness, 0.262 / 13, 1e-9);
  EXPECT_EQ(a.slice_count, 8);
  for (const char* label :
       {"tool-pre-grasp", "tool-grasp", "tool-lift", "pre-hold", "hold", "slice-up", "slice-down",
        "release", "tool-pre-place", "tool-place", "tool-retreat"})
    EXPECT_NE(a.segment(label), nullptr) << label;
  EXPECT_EQ(a.segment("slice-down")->poses.size(), 8u);
  for (const char* why :
       {"object", "tool", "arm", "holding_arm", "grasp", "hold", "slice_thickness", "slice_count"})
    EXPECT_FALSE(a.explanations.at(why).empty()) << why;
  // Both arm assignments are offered.
  bool left_cuts = false;
  for (const ResolvedAction& alt : alternatives)
    left_cuts |= alt.arm == Arm::Left && alt.holding_arm == Arm::Right;
  EXPECT_TRUE(left_cuts);
}

TEST(Reasoning, TheGivenArmAndThicknessWin) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  const auto alternatives = resolve_in(w,
                                       "(an action (type slicing) (object (an object (type "
                                       "bread))) (arm left) (slice-thickness 0.03))");
  for (const ResolvedAction& a : alternatives) {
    EXPECT_EQ(a.arm, Arm::Left);
    EXPECT_EQ(a.holding_arm, Arm::Right);
    EXPECT_EQ(a.thesis_slices, 9);  // round(0.262 / 0.03)
  }
  EXPECT_EQ(
      resolve_in(w, "(an action (type cutting) (object (an object (type bread))) (slice-count 3))")
          .front()
          .slice_count,
      3);
}

// The knife edge at each slice-down pose lies on a plane across the loaf, stepping along it.
void expect_slices_across(const ResolvedAction& a, const Pose& bread, const Vec3& bread_size) {
  const TrajectorySegment* down = a.segment("slice-down");
  ASSERT_NE(down, nullptr);
  ASSERT_GE(down->poses.size(), 2u);
  std::vector<double> along;
  for (const Pose& p : down->poses) {
    const Vec3 local = bread.inverse() * p.translation();
    along.push_back(local.x());
    EXPECT_LT(std::abs(local.x()), bread_size.x() / 2);
  }
  for (size_t i = 1; i < along.size(); ++i)
    EXPECT_NEAR(std::abs(along[i] - along[i - 1]), a.slice_thickness, 1e-6);
}

TEST(Reasoning, ARotatedLoafIsCutAcrossAndHeldAtTheRightEnd) {
  for (double yaw_deg : {-90.0, 30.0, 90.0}) {
    const std::string scene = fmt::format(
        "robot: {{base: {{x: 0.73, y: 0.6, yaw: 0.0}}, torso: 0.3}}\n"
        "objects:\n"
        "  - {{name: bread-1, type: bread, position: [1.45, 0.55], yaw: {}}}\n"
        "  - {{name: big-knife-1, type: big-knife, position: [1.50, 0.95], yaw: 1.5707963}}\n",
        yaw_deg * M_PI / 180);
    World w = scene_from_text(scene);
    w.settle();
    const ObjectState bread = w.object("bread-1");
    for (const ResolvedAction& a : resolve_in(w, kCutBread)) {
      expect_slices_across(a, bread.pose, bread.size);
      // The holding hand is at the loaf's end on its own side, seen from the robot.
      const Vec3 hold = base_of(w).inverse() * a.segment("hold")->poses.front().translation();
      const Vec3 centre = base_of(w).inverse() * bread.pose.translation();
      if (a.holding_arm == Arm::Left)
        EXPECT_GT(hold.y(), centre.y()) << yaw_deg;
      else
        EXPECT_LT(hold.y(), centre.y()) << yaw_deg;
    }
  }
}

TEST(Reasoning, PouringPicksASourceSideAndAngle) {
  World w = load_scene("pour-sink");
  w.settle();
  const auto alternatives =
      resolve_in(w, "(an action (type pouring) (object (an object (type cup) (name cup-2))))");
  const ResolvedAction& a = alternatives.front();
  EXPECT_EQ(a.object, "cup-2");
  EXPECT_TRUE(a.tool == "cup-1" || a.tool == "bottle-1") << a.tool;
  EXPECT_DOUBLE_EQ(a.tilt_angle_deg, 100);
  ASSERT_TRUE(a.side);
  for (const char* label : {"source-pre-grasp", "source-grasp", "source-lift", "approach", "tilt",
                            "tilt-back", "retract"})
    EXPECT_NE(a.segment(label), nullptr) << label;
  // All four sides are among the alternatives, each with its own lip place.
  std::set<std::string> sides;
  for (const ResolvedAction& alt : alternatives)
    sides.insert(std::string(pour_side_name(*alt.side)));
  EXPECT_EQ(sides.size(), 4u);
  const auto given =
      resolve_in(w,
                 "(an action (type pouring) (object (an object (type cup) (name cup-2))) "
                 "(source (an object (type bottle))) (side back) (arm right) (tilt-angle 80))");
  for (const ResolvedAction& g : given) {
    EXPECT_EQ(g.tool, "bottle-1");
    EXPECT_EQ(*g.side, PourSide::Back);
    EXPECT_EQ(g.arm, Arm::Right);
    EXPECT_DOUBLE_EQ(g.tilt_angle_deg, 80);
  }
}

TEST(Reasoning, EveryActionTypeResolvesInTheThesisScenes) {
  World w = load_scene("pour-island");
  w.settle();
  EXPECT_EQ(
      resolve_in(w, "(an action (type picking-up) (object (an object (type cup) (name cup-1))))")
          .front()
          .segments.size(),
      3u);
  EXPECT_EQ(resolve_in(w, "(an action (type detecting) (object (an object (type bottle))))")
                .front()
                .object,
            "bottle-1");
  EXPECT_TRUE(resolve_in(w, "(an action (type looking) (object (an object (type bottle))))")
                  .front()
                  .look_point);
  EXPECT_TRUE(
      resolve_in(w, "(an action (type navigating) (pose (0.0 0.9 0.0)))").front().target_pose);
  EXPECT_EQ(resolve_in(w, "(an action (type parking))").front().type, "parking");
  const ResolvedAction atomic =
      resolve_in(w, "(an action (type approaching) (left-poses ((-0.7 0.6 1.0) (-0.7 0.6 0.95))))")
          .front();
  ASSERT_EQ(atomic.segments.size(), 1u);
  EXPECT_EQ(atomic.segments[0].arm, Arm::Left);
  EXPECT_EQ(atomic.segments[0].poses.size(), 2u);
  EXPECT_EQ(atomic.collision_mode, "allow-all");
  World cut = load_scene("cut-weisswurst-sink");
  cut.settle();
  const ResolvedAction hold =
      resolve_in(cut,
                 "(an action (type holding) (object (an object (type weisswurst))) (arm left))")
          .front();
  EXPECT_EQ(hold.hold, "grasp");  // the sausage fits between the fingers
  // Placing needs the object in a hand.
  cut.attach("knife-1", "r_gripper_tool_frame");
  const ResolvedAction place =
      resolve_in(cut, "(an action (type placing) (object (an object (type knife))))").front();
  EXPECT_EQ(place.arm, Arm::Right);
  EXPECT_NE(place.segment("place"), nullptr);
}

TEST(Reasoning, NamedFailuresWhenTheWorldHasNoSolution) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  EXPECT_EQ(failure_of(w, "(an action (type cutting) (object (an object (type weisswurst))))"),
            FailureKind::ObjectNowhereToBeFound);
  EXPECT_EQ(failure_of(w, "(an action (type cutting) (object (an object (type cup))))"),
            FailureKind::ObjectNowhereToBeFound);
  w.remove_object("big-knife-1");
  EXPECT_EQ(failure_of(w, kCutBread), FailureKind::NoSuitableTool);
  World busy = load_scene("pour-sink");
  busy.settle();
  busy.attach("cup-1", "l_gripper_tool_frame");
  busy.attach("bottle-1", "r_gripper_tool_frame");
  EXPECT_EQ(failure_of(
                busy, "(an action (type picking-up) (object (an object (type cup) (name cup-2))))"),
            FailureKind::NoFreeHand);
  EXPECT_THROW(resolve_in(w, "(an action (type cutting) (object (an object (type unicorn))))"),
               InputError);
  EXPECT_THROW(resolve_in(w,
                          "(an action (type cutting) (object (an object (type bread))) (arm left) "
                          "(holding-arm left))"),
               InputError);
}

TEST(Reasoning, ANewFoodIsDataOnly) {
  const Knowledge k = test::objects().extended(
      "types:\n"
      "  cucumber:\n"
      "    is-a: food\n"
      "    size: [0.20, 0.04, 0.04]\n"
      "    manipulation: {hold: {offset: 0.07, mode: grasp}, cut: {tools: [knife], thickness: "
      "0.01}}\n",
      "cucumber.yaml");
  World w = World::from_scene(
      test::model_with(k),
      Scene::from_yaml_string(
          "objects:\n"
          "  - {name: cucumber-1, type: cucumber, position: [1.45, 0.60], yaw: 1.5707963}\n"
          "  - {name: knife-1, type: knife, position: [1.38, 0.36], yaw: 1.5707963}\n",
          "scene.yaml"));
  w.settle();
  const ResolvedAction a =
      resolve_in(w, "(an action (type cutting) (object (an object (type cucumber))))").front();
  EXPECT_EQ(a.tool, "knife-1");
  EXPECT_EQ(a.hold, "grasp");
  EXPECT_EQ(a.thesis_slices, 20);
  EXPECT_GT(a.slice_count, 5);
}

}  // namespace
}  // namespace cutpour
