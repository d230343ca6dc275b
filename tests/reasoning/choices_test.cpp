// The steps of the cutting and pouring rules, each on its own, on states with no physics.
#include "cutpour/reasoning/choices.hpp"

#include <gtest/gtest.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::SceneState;

Designator action(const std::string& text) {
  return validate(parse_sexpr(text));
}

Pose base_of(const SceneState& s) {
  return planar_pose(s.state.robot.base.x, s.state.robot.base.y, s.state.robot.base.yaw);
}

TEST(CutChoices, EnumerateArmsGraspsAndBladeDirectionsRightHandFirst) {
  const SceneState s = test::scene_state("cut-bread-sink");
  std::optional<Failure> why;
  const auto choices = cut_choices(action("(an action (type cutting) (object (an object (type "
                                          "bread))))"),
                                   s.view(), base_of(s), why);
  // 2 arms x 2 knife grasps x turned x 2 tips. The knife lies on the board with its handle
  // 8.6 cm over the board's front edge (x 1.36), so both grasps, which close the fingers across
  // the blade's thickness, have the lower finger under the handle in the air, above the counter:
  // the handle grasp (along the knife, the knowledge's first) and the thesis' front grasp (from
  // the robot's side). Lying flat on the counter both are refused (DesignatorMeaning tests).
  ASSERT_EQ(choices.size(), 16u);
  EXPECT_FALSE(why);
  EXPECT_EQ(choices.front().arm, Arm::Right);
  EXPECT_EQ(choices.front().holder, Arm::Left);
  EXPECT_TRUE(choices.front().tip_away);
  EXPECT_EQ(choices.front().grasp, "handle");
  EXPECT_EQ(choices.back().arm, Arm::Left);
  for (size_t i = 0; i < choices.size(); ++i) {
    const CutChoice& c = choices[i];
    EXPECT_EQ(c.arm, i < 8 ? Arm::Right : Arm::Left) << i;
    EXPECT_EQ(c.grasp, i % 8 < 4 ? "handle" : "front") << i;  // each arm: handle first
    EXPECT_EQ(c.turned, i % 4 >= 2) << i;
    EXPECT_EQ(c.tip_away, (i % 2 == 0) == (c.arm == Arm::Right)) << i;  // natural tip first
    EXPECT_EQ(c.plan.planes_y.size(), 9u);
    EXPECT_NEAR(c.hold_offset, 0.10, 1e-12);
  }
}

TEST(CutChoices, NoneNamesWhy) {
  SceneState s = test::scene_state("cut-bread-sink");
  s.remove("big-knife-1");
  std::optional<Failure> why;
  EXPECT_TRUE(cut_choices(action("(an action (type cutting) (object (an object (type bread))))"),
                          s.view(), base_of(s), why)
                  .empty());
  ASSERT_TRUE(why);
  EXPECT_EQ(why->kind(), FailureKind::NoSuitableTool);
}

TEST(CutAction, OneChoiceBuildsEverySegmentInThePlansOrder) {
  const SceneState s = test::scene_state("cut-bread-sink");
  std::optional<Failure> why;
  const Designator d = action("(an action (type cutting) (object (an object (type bread))))");
  const CutChoice c = cut_choices(d, s.view(), base_of(s), why).front();
  const ResolvedAction a = cut_action(c, s.view(), base_of(s));
  std::vector<std::string> labels;
  for (const TrajectorySegment& seg : a.segments) labels.push_back(seg.label);
  EXPECT_EQ(labels, (std::vector<std::string>{
                        "tool-pre-grasp", "tool-grasp", "tool-lift", "pre-hold", "hold", "slice-up",
                        "slice-down", "release", "tool-pre-place", "tool-place", "tool-retreat"}));
  EXPECT_EQ(a.segment(Phase::SliceDown)->poses.size(), 9u);
  EXPECT_EQ(a.cut().slice_count, 9);
  EXPECT_EQ(a.cut().hold, HoldMode::Press);
  EXPECT_TRUE(a.explanations.empty());  // explaining is its own step
  ResolvedAction explained = a;
  explain_cut(c, d, s.view(), explained);
  EXPECT_NE(explained.explanations.at("slice_count").find("9 cuts"), std::string::npos);
  EXPECT_NE(explained.explanations.at("hold").find("press"), std::string::npos);
}

TEST(PourChoices, SidesInOrderAndTheGraspThatMakesTheTiltAWristRoll) {
  const SceneState s = test::scene_state("pour-sink");
  std::optional<Failure> why;
  const Designator d = action(
      "(an action (type pouring) (object (an object (name cup-2))) (source (an object (name "
      "bottle-1))))");
  const auto choices = pour_choices(d, s.view(), base_of(s), why);
  ASSERT_GE(choices.size(), 4u);
  // The bottle stands to the robot's left of cup-2: the left arm, its own side first.
  EXPECT_EQ(choices[0].arm, Arm::Left);
  EXPECT_EQ(choices[0].side, PourSide::Left);
  EXPECT_EQ(choices[0].grasp, "front");  // tilting to the side is a wrist roll
  EXPECT_EQ(choices[1].side, PourSide::Front);
  EXPECT_EQ(choices[1].grasp, "left");  // forward or back: from the arm's own side
  const ResolvedAction a = pour_action(choices[0], d, s.view(), base_of(s));
  EXPECT_EQ(a.segment(Phase::Tilt)->poses.size(), 10u);
  EXPECT_DOUBLE_EQ(a.pour().tilt_angle_deg, 100);
  ResolvedAction explained = a;
  explain_pour(choices[0], d, s.view(), explained);
  EXPECT_NE(explained.explanations.at("side").find("left"), std::string::npos);
}

}  // namespace
}  // namespace cutpour
