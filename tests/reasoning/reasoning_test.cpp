#include "cutpour/reasoning/reasoning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

// Reasoning reads a model and a state: these tests build states from scenes, with no physics.
using test::SceneState;

std::vector<ResolvedAction> resolve_in(const SceneState& w, const std::string& text) {
  return resolve(parse_sexpr(text), w.view());
}

FailureKind failure_of(const SceneState& w, const std::string& text) {
  try {
    resolve_in(w, text);
  } catch (const Failure& f) {
    return f.kind();
  }
  ADD_FAILURE() << "no failure for " << text;
  return FailureKind::DesignatorUnresolvable;
}

Pose base_of(const SceneState& w) {
  const BasePose& b = w.state.robot.base;
  return planar_pose(b.x, b.y, b.yaw);
}

const char* kCutBread = "(an action (type cutting) (object (an object (type bread))))";

TEST(Reasoning, CuttingBreadAtTheSinkIsFullySpecified) {
  SceneState w = test::scene_state("cut-bread-sink");
  const auto alternatives = resolve_in(w, kCutBread);
  ASSERT_GE(alternatives.size(), 4u);
  const ResolvedAction& a = alternatives.front();
  EXPECT_EQ(a.type, ActionType::Cutting);
  EXPECT_EQ(a.object, "bread-1");
  EXPECT_EQ(a.tool, "big-knife-1");
  EXPECT_EQ(a.arm, Arm::Right);
  EXPECT_EQ(a.cut().holding_arm, Arm::Left);
  EXPECT_EQ(a.cut().hold, HoldMode::Press);  // 0.097 m across is more than the gripper opens
  EXPECT_EQ(a.cut().thesis_slices, 13);
  EXPECT_DOUBLE_EQ(a.cut().slice_thickness, 0.02);  // as asked; the heel is what remains
  EXPECT_EQ(a.cut().slice_count, 9);
  for (const char* label :
       {"tool-pre-grasp", "tool-grasp", "tool-lift", "pre-hold", "hold", "slice-up", "slice-down",
        "release", "tool-pre-place", "tool-place", "tool-retreat"})
    EXPECT_TRUE(std::any_of(a.segments.begin(), a.segments.end(), [&](const TrajectorySegment& s) {
      return s.label == label;
    })) << label;
  EXPECT_EQ(a.segment(Phase::SliceDown)->poses.size(), 9u);
  ASSERT_NE(a.segment(Phase::Grasp, SegmentRole::Tool), nullptr);
  EXPECT_EQ(a.segment(Phase::Grasp, SegmentRole::Tool)->label, "tool-grasp");
  EXPECT_EQ(a.segment(Phase::Grasp), nullptr);  // the food is held, not grasped
  for (const char* why :
       {"object", "tool", "arm", "holding_arm", "grasp", "hold", "slice_thickness", "slice_count"})
    EXPECT_FALSE(a.explanations.at(why).empty()) << why;
  // Both arm assignments are offered.
  bool left_cuts = false;
  for (const ResolvedAction& alt : alternatives)
    left_cuts |= alt.arm == Arm::Left && alt.cut().holding_arm == Arm::Right;
  EXPECT_TRUE(left_cuts);
}

TEST(Reasoning, TheGivenArmAndThicknessWin) {
  SceneState w = test::scene_state("cut-bread-sink");
  const auto alternatives = resolve_in(w,
                                       "(an action (type slicing) (object (an object (type "
                                       "bread))) (arm left) (slice-thickness 0.03))");
  for (const ResolvedAction& a : alternatives) {
    EXPECT_EQ(a.arm, Arm::Left);
    EXPECT_EQ(a.cut().holding_arm, Arm::Right);
    EXPECT_EQ(a.cut().thesis_slices, 9);  // round(0.262 / 0.03)
  }
  EXPECT_EQ(
      resolve_in(w, "(an action (type cutting) (object (an object (type bread))) (slice-count 3))")
          .front()
          .cut()
          .slice_count,
      3);
}

// The knife edge at each slice-down pose lies on a plane across the loaf, stepping along it.
void expect_slices_across(const ResolvedAction& a, const Pose& bread, const Vec3& bread_size) {
  const TrajectorySegment* down = a.segment(Phase::SliceDown);
  ASSERT_NE(down, nullptr);
  ASSERT_GE(down->poses.size(), 2u);
  std::vector<double> along;
  for (const Pose& p : down->poses) {
    const Vec3 local = bread.inverse() * p.translation();
    along.push_back(local.x());
    EXPECT_LT(std::abs(local.x()), bread_size.x() / 2);
  }
  for (size_t i = 1; i < along.size(); ++i)
    EXPECT_NEAR(std::abs(along[i] - along[i - 1]), a.cut().slice_thickness, 1e-6);
}

TEST(Reasoning, ARotatedLoafIsCutAcrossAndHeldAtTheRightEnd) {
  for (double yaw_deg : {-90.0, 30.0, 90.0}) {
    const std::string scene = fmt::format(
        "robot: {{base: {{x: 0.73, y: 0.6, yaw: 0.0}}, torso: 0.3}}\n"
        "objects:\n"  // as cut-bread-sink, the loaf turned on the board
        "  - {{name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}}\n"
        "  - {{name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: {}}}\n"
        "  - {{name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}}\n",
        yaw_deg * M_PI / 180);
    SceneState w = test::scene_state_from_text(scene);
    const ObjectState bread = w.view().object("bread-1");
    for (const ResolvedAction& a : resolve_in(w, kCutBread)) {
      expect_slices_across(a, bread.pose, bread.size);
      // The holding hand is at the loaf's end on its own side, seen from the robot.
      const Vec3 hold = base_of(w).inverse() * a.segment(Phase::Hold)->poses.front().translation();
      const Vec3 centre = base_of(w).inverse() * bread.pose.translation();
      if (a.cut().holding_arm == Arm::Left)
        EXPECT_GT(hold.y(), centre.y()) << yaw_deg;
      else
        EXPECT_LT(hold.y(), centre.y()) << yaw_deg;
    }
  }
}

TEST(Reasoning, ALoafPointingAtTheRobotIsCutFromItsEndOverTheBoard) {
  // The board is 0.28 m deep; the 0.262 m loaf points at the robot with one end over the
  // board's near or far edge. The first slice is cut at the other end, so that it does not fall.
  for (const double shift : {0.02, -0.02}) {
    const std::string scene = fmt::format(
        "robot: {{base: {{x: 0.73, y: 0.6, yaw: 0.0}}, torso: 0.3}}\n"
        "objects:\n"
        "  - {{name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}}\n"
        "  - {{name: bread-1, type: bread, position: [{}, 0.60, 0.909], yaw: 0.05}}\n"
        "  - {{name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}}\n",
        1.5 + shift);
    SceneState w = test::scene_state_from_text(scene);
    for (const ResolvedAction& a : resolve_in(w, kCutBread)) {
      const std::vector<Pose>& up = a.segment(Phase::SliceUp)->poses;
      ASSERT_GE(up.size(), 2u);
      // Shifted away from the robot, the far end is over the edge: the cuts go from near to far.
      const double first = up.front().translation().x(), last = up.back().translation().x();
      if (shift > 0)
        EXPECT_LT(first, last) << shift;
      else
        EXPECT_GT(first, last) << shift;
    }
  }
}

TEST(Reasoning, PouringPicksASourceSideAndAngle) {
  SceneState w = test::scene_state("pour-sink");
  const auto alternatives =
      resolve_in(w, "(an action (type pouring) (object (an object (type cup) (name cup-2))))");
  const ResolvedAction& a = alternatives.front();
  EXPECT_EQ(a.object, "cup-2");
  EXPECT_TRUE(a.tool == "cup-1" || a.tool == "bottle-1") << a.tool;
  EXPECT_DOUBLE_EQ(a.pour().tilt_angle_deg, 100);
  ASSERT_TRUE(std::holds_alternative<PourDetails>(a.details));
  for (const char* label : {"source-pre-grasp", "source-grasp", "source-lift", "approach", "tilt",
                            "tilt-back", "retract"})
    EXPECT_TRUE(std::any_of(a.segments.begin(), a.segments.end(), [&](const TrajectorySegment& s) {
      return s.label == label;
    })) << label;
  // All four sides are among the alternatives, each with its own lip place.
  std::set<std::string> sides;
  for (const ResolvedAction& alt : alternatives)
    sides.insert(std::string(pour_side_name(alt.pour().side)));
  EXPECT_EQ(sides.size(), 4u);
  const auto given =
      resolve_in(w,
                 "(an action (type pouring) (object (an object (type cup) (name cup-2))) "
                 "(source (an object (type bottle))) (side back) (arm right) (tilt-angle 80))");
  for (const ResolvedAction& g : given) {
    EXPECT_EQ(g.tool, "bottle-1");
    EXPECT_EQ(g.pour().side, PourSide::Back);
    EXPECT_EQ(g.arm, Arm::Right);
    EXPECT_DOUBLE_EQ(g.pour().tilt_angle_deg, 80);
  }
}

// A handle is a grasp of its name: the hand comes toward the wall pitched down, its fingers
// across the handle (1.2 cm for the mug's); the pitcher's body is wider than the gripper
// opens, so it is poured only by its handle, and only from sides that tilt it as a wrist roll.
TEST(Reasoning, ContainersWithHandlesAreTakenByThemAndThePitcherOnlySo) {
  SceneState w = test::scene_state_from_text(
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n"
      "  - {name: mug-1, type: mug, position: [1.40, 0.38]}\n"
      "  - {name: pitcher-1, type: pitcher, position: [1.40, 0.80], yaw: 0.5}\n"
      "  - {name: bowl-1, type: bowl, position: [1.45, 0.60]}\n");
  const auto mugs = resolve_in(w, "(an action (type picking-up) (object (an object (type mug))))");
  ASSERT_FALSE(mugs.empty());
  EXPECT_EQ(mugs.front().grasp, "handle");
  EXPECT_EQ(mugs.front().explanations.at("grasp"), "handle: the handle of mug-1");
  EXPECT_NEAR(mugs.front().gripper_opening, 0.09, 1e-9);    // the knowledge's 10 cm, as it opens
  const Pose tool = mugs.front().segments[1].poses.back();  // the grasp itself
  const Pose mug = w.view().object_pose("mug-1");
  EXPECT_TRUE((mug.inverse() * tool.translation()).isApprox(Vec3(0, -0.0585, 0.005), 1e-6));
  EXPECT_NEAR(tool.linear().col(0).z(), -std::sin(20 * std::numbers::pi / 180),
              1e-9);                                         // pitched down
  EXPECT_NEAR(std::abs(tool.linear().col(1).x()), 1, 1e-9);  // the fingers across x
  const auto pours = resolve_in(
      w,
      "(an action (type pouring) (object (an object (type bowl))) (source (an object (type "
      "pitcher))))");
  ASSERT_FALSE(pours.empty());
  for (const ResolvedAction& a : pours) {
    EXPECT_EQ(a.grasp, "handle");
    EXPECT_EQ(a.explanations.at("grasp"), "handle: pitcher-1 is taken by its handle");
  }
  try {
    resolve_in(w,
               "(an action (type pouring) (object (an object (type bowl))) (source (an object "
               "(type pitcher))) (grasp front))");
    ADD_FAILURE() << "the pitcher's body is taken";
  } catch (const Failure& f) {
    EXPECT_NE(std::string(f.what()).find("pitcher-1 is 0.105 m across the fingers of the front "
                                         "grasp, but the gripper opens only 0.09 m"),
              std::string::npos)
        << f.what();
  }
}

// A mug whose handle points at the target is turned on its way so that the handle does not
// hang under the stream; a tilt that would still hang it there is refused by name.
TEST(Reasoning, AMugIsTurnedSoThatItsHandleStaysOutOfTheStream) {
  SceneState w = test::scene_state_from_text(
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n"
      "  - {name: mug-1, type: mug, position: [1.40, 0.38], yaw: 3.14159}\n"  // handle at +y
      "  - {name: bowl-1, type: bowl, position: [1.45, 0.62]}\n");
  const auto pours =
      resolve_in(w, "(an action (type pouring) (object (an object (type bowl))) (side right))");
  ASSERT_FALSE(pours.empty());
  const Pose mug = w.view().object_pose("mug-1");
  for (const ResolvedAction& a : pours) {
    SCOPED_TRACE(a.grasp);
    // Where the hand holds the mug at the most tilt, its handle (+y of the map now) points
    // no lower than 30 degrees below level.
    const Pose grasp = a.segments[1].poses.back();
    const Pose tilted = a.pour().pivot.tilted(a.pour().tilt_angle_deg * std::numbers::pi / 180);
    const Vec3 handle = (tilted * grasp.inverse() * mug).linear() * -Vec3::UnitY();
    EXPECT_GE(handle.z(), -0.5) << handle.transpose();
  }
}

// The pitcher's spout (+y, opposite its handle) is turned toward the target wherever the
// pitcher stands, and the lip it pours over is the notch's bottom, 2 cm under the rim: at the
// most tilt the spout points down, its notch the lowest point of the rim, over the target.
TEST(Reasoning, APitcherIsTurnedSoThatItPoursByItsSpout) {
  for (const double yaw : {0.0, 1.5707963, -2.3}) {
    SCOPED_TRACE(yaw);
    SceneState w = test::scene_state_from_text(fmt::format(
        "robot:\n  base: {{x: 0.73, y: 0.60, yaw: 0.0}}\n  torso: 0.3\nobjects:\n"
        "  - {{name: pitcher-1, type: pitcher, position: [1.40, 0.36], yaw: {}, fill: 0.35}}\n"
        "  - {{name: cup-1, type: cup, position: [1.42, 0.66]}}\n",
        yaw));
    const auto pours = resolve_in(w, "(an action (type pouring) (object (an object (type cup))))");
    ASSERT_FALSE(pours.empty());
    const Pose pitcher = w.view().object_pose("pitcher-1");
    const ObjectType& type = w.view().knowledge().type("pitcher");
    ASSERT_TRUE(type.spout.present());
    for (const ResolvedAction& a : pours) {
      SCOPED_TRACE(a.grasp);
      const Pose grasp = a.segments[1].poses.back();
      const Pose tilted = a.pour().pivot.tilted(a.pour().tilt_angle_deg * std::numbers::pi / 180) *
                          grasp.inverse() * pitcher;
      EXPECT_LT((tilted.linear() * type.spout.side).z(), -0.9);
      // The notch is where the pivot's lip is, at the approach (the pitcher upright).
      const Pose upright = a.pour().pivot.approach * grasp.inverse() * pitcher;
      const Vec3 notch = upright * spout_lip(*type.size, type.spout);
      EXPECT_LT((notch - a.pour().pivot.lip).norm(), 0.006)
          << notch.transpose() << " vs " << a.pour().pivot.lip.transpose();
    }
  }
}

/// The message of the failure resolving `text` raises ("" for none).
std::string failure_message(const SceneState& w, const std::string& text) {
  try {
    resolve_in(w, text);
  } catch (const Failure& f) {
    return f.what();
  }
  return "";
}

// A pot is poured with both hands, one on each handle (its knowledge's pour.hands 2): the right
// hand leads, the left keeps its place to it at every pose of the pour (a closed chain), each
// hand has its own way to its handle and back. One arm, a pot turned with its handles front and
// back, or both arms on a cup are refused by name; with a cup at hand the cup is taken first.
TEST(Reasoning, APotIsPouredWithBothHandsOneOnEachHandle) {
  const std::string robot = "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\n";
  const std::string pot = "  - {name: pot-1, type: pot, position: [1.40, 0.80]}\n";
  const std::string bowl = "  - {name: bowl-1, type: bowl, position: [1.60, 0.45], fill: 0}\n";
  const SceneState w = test::scene_state_from_text(robot + "objects:\n" + pot + bowl);
  const char* into_bowl = "(an action (type pouring) (object (an object (type bowl))))";
  for (const std::string& text :
       {std::string(into_bowl),
        std::string("(an action (type pouring) (object (an object (type bowl))) (arm both))")}) {
    SCOPED_TRACE(text);
    const ResolvedAction a = resolve_in(w, text).front();
    ASSERT_EQ(a.arm, Arm::Right);
    ASSERT_EQ(a.pour().second_arm, Arm::Left);
    EXPECT_EQ(a.grasp, "right-handle");
    EXPECT_EQ(a.pour().side, PourSide::Front);
    EXPECT_EQ(a.explanations.at("arm").rfind("both", 0), 0u) << a.explanations.at("arm");
    const Pose& tool_T_second = a.pour().tool_T_second;
    // The hands are the handles' width apart, facing each other.
    EXPECT_NEAR(tool_T_second.translation().norm(), 0.245, 1e-9);
    EXPECT_NEAR(tool_T_second.linear().col(0).dot(Vec3::UnitX()), -1, 1e-9);
    for (Phase phase : {Phase::Approach, Phase::Tilt, Phase::TiltBack, Phase::Retract}) {
      const TrajectorySegment* right = a.segment(phase, SegmentRole::Own, Arm::Right);
      const TrajectorySegment* left = a.segment(phase, SegmentRole::Own, Arm::Left);
      ASSERT_TRUE(right && left) << phase_name(phase);
      ASSERT_EQ(right->poses.size(), left->poses.size());
      for (size_t k = 0; k < right->poses.size(); ++k)
        EXPECT_TRUE((right->poses[k] * tool_T_second).isApprox(left->poses[k], 1e-12));
    }
    for (Phase phase : {Phase::PreGrasp, Phase::Grasp, Phase::Lift})
      for (Arm arm : {Arm::Left, Arm::Right})
        EXPECT_NE(a.segment(phase, SegmentRole::Source, arm), nullptr) << phase_name(phase);
    const TrajectorySegment& left_grasp = *a.segment(Phase::Grasp, SegmentRole::Source, Arm::Left);
    EXPECT_GT(left_grasp.poses.back().translation().y(), 0.80);  // on the pot's left
  }
  EXPECT_NE(failure_message(w,
                            "(an action (type pouring) (object (an object (type bowl))) (arm "
                            "left))")
                .find("pot-1 (pot) is poured with both hands, one on each handle: (arm both)"),
            std::string::npos);
  const SceneState turned = test::scene_state_from_text(
      robot + "objects:\n  - {name: pot-1, type: pot, position: [1.40, 0.80], yaw: 1.5707963}\n" +
      bowl);
  EXPECT_NE(failure_message(turned, into_bowl)
                .find("pot-1's handles are not to the robot's left and right as it stands"),
            std::string::npos)
      << failure_message(turned, into_bowl);
  const SceneState with_cup = test::scene_state_from_text(
      robot + "objects:\n" + pot + bowl + "  - {name: cup-1, type: cup, position: [1.40, 0.30]}\n");
  const ResolvedAction by_cup = resolve_in(with_cup, into_bowl).front();
  EXPECT_EQ(by_cup.tool, "cup-1");
  EXPECT_FALSE(by_cup.pour().second_arm);
  EXPECT_NE(failure_message(with_cup,
                            "(an action (type pouring) (object (an object (type bowl))) (source "
                            "(an object (type cup))) (arm both))")
                .find("cup-1 (cup) is poured with one hand"),
            std::string::npos);
}

TEST(Reasoning, AFullerSourceComesInLessTiltedThanItsLiquidWouldFlow) {
  // The cup's knowledge pre-tilt is 30 degrees; filled to 80 % an ideal liquid leaves it at
  // atan(2 (1 - 0.8) 0.083 / 0.071) = 25.1 degrees, so it comes in 5 degrees below that.
  const auto pre_tilt = [](double fill) {
    const SceneState w = test::scene_state_from_text(fmt::format(R"(robot:
  base: {{x: 0.73, y: 0.60, yaw: 0.0}}
  torso: 0.3
objects:
  - {{name: cup-1, type: cup, position: [1.40, 0.40], fill: {}}}
  - {{name: cup-2, type: cup, position: [1.40, 0.60], yaw: 1.5707963, fill: 0}}
)",
                                                                 fill));
    const ResolvedAction a = resolve_in(w,
                                        "(an action (type pouring) (source (an object (name "
                                        "cup-1))) (object (an object (name cup-2))))")
                                 .front();
    EXPECT_NE(a.explanations.at("pre_tilt").find(fill > 0.7 ? "would start to flow" : "knowledge"),
              std::string::npos)
        << a.explanations.at("pre_tilt");
    return a.pour().pre_tilt_deg;
  };
  EXPECT_DOUBLE_EQ(pre_tilt(0.6), 30);
  EXPECT_NEAR(pre_tilt(0.8), 20.1, 0.1);
  EXPECT_NEAR(pre_tilt(0.85), 14.3, 0.1);
}

TEST(Reasoning, EveryActionTypeResolvesInTheThesisScenes) {
  SceneState w = test::scene_state("pour-island");
  EXPECT_EQ(
      resolve_in(w, "(an action (type picking-up) (object (an object (type cup) (name cup-1))))")
          .front()
          .segments.size(),
      3u);
  EXPECT_EQ(resolve_in(w, "(an action (type detecting) (object (an object (type bottle))))")
                .front()
                .object,
            "bottle-1");
  EXPECT_LT((resolve_in(w, "(an action (type looking) (object (an object (type bottle))))")
                 .front()
                 .look()
                 .look_point -
             w.view().object_pose("bottle-1").translation())
                .norm(),
            1e-9);
  EXPECT_NEAR(resolve_in(w, "(an action (type navigating) (pose (0.0 0.9 0.0)))")
                  .front()
                  .navigate()
                  .target.translation()
                  .y(),
              0.9, 1e-12);
  EXPECT_EQ(resolve_in(w, "(an action (type parking))").front().type, ActionType::Parking);
  const ResolvedAction atomic =
      resolve_in(w, "(an action (type approaching) (left-poses ((-0.7 0.6 1.0) (-0.7 0.6 0.95))))")
          .front();
  ASSERT_EQ(atomic.segments.size(), 1u);
  EXPECT_EQ(atomic.segments[0].arm, Arm::Left);
  EXPECT_EQ(atomic.segments[0].poses.size(), 2u);
  EXPECT_EQ(atomic.atomic().collision, CollisionMode::AllowAll);
  SceneState cut = test::scene_state("cut-weisswurst-sink");
  const ResolvedAction hold =
      resolve_in(cut,
                 "(an action (type holding) (object (an object (type weisswurst))) (arm left))")
          .front();
  EXPECT_EQ(hold.holding().hold, HoldMode::Grasp);  // the sausage fits between the fingers
  // Placing needs the object in a hand.
  cut.hold("knife-1", Arm::Right);
  const ResolvedAction place =
      resolve_in(cut, "(an action (type placing) (object (an object (type knife))))").front();
  EXPECT_EQ(place.arm, Arm::Right);
  EXPECT_NE(place.segment(Phase::Place), nullptr);
  // Laid on its cutting board, turned as the location's pose says: on the board's top.
  SceneState food = test::scene_state("cut-weisswurst-sink");
  food.hold("weisswurst-1", Arm::Left);
  const ResolvedAction lay =
      resolve_in(food,
                 "(an action (type placing) (object (an object (name weisswurst-1))) (location (a "
                 "location (pose (1.5 0.6 0.95 0 0 0.7071068 0.7071068)))))")
          .front();
  Pose gripper_T_food = Pose::Identity();
  for (const ObjectState& o : food.state.objects)
    if (o.name == "weisswurst-1") gripper_T_food = o.link_T_object;
  const Pose laid = lay.segment(Phase::Place)->poses.front() * gripper_T_food;
  EXPECT_NEAR(laid.translation().z(), 0.875 + 0.016 + 0.002, 1e-3);  // board top, half of it
  EXPECT_NEAR(yaw_of(laid), std::numbers::pi / 2, 1e-6);
  EXPECT_NE(lay.explanations.at("location").find("on board-1"), std::string::npos);
}

TEST(Reasoning, TheTechniqueIsTheDesignatorsOrTheKnowledgesAndSaysWhy) {
  SceneState w = test::scene_state_from_text(
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n"
      "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n"
      "  - {name: cucumber-1, type: cucumber, position: [1.50, 0.64, 0.9095], yaw: -1.5707963}\n"
      "  - {name: carrot-1, type: carrot, position: [1.40, 1.00, 0.864], yaw: -1.5707963}\n"
      "  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}\n");
  const std::string cucumber = "(an action (type cutting) (object (an object (type cucumber)))";
  const ResolvedAction sliced = resolve_in(w, cucumber + ")").front();
  EXPECT_EQ(sliced.cut().technique, CutTechnique::Slicing);
  EXPECT_EQ(sliced.explanations.at("technique"),
            "slicing: cucumber knowledge (cut technique), for a long food");
  const ResolvedAction halved = resolve_in(w, cucumber + " (technique halving))").front();
  EXPECT_EQ(halved.cut().technique, CutTechnique::Halving);
  EXPECT_EQ(halved.cut().slice_count, 1);
  EXPECT_NEAR(halved.cut().slice_thickness, 0.105, 1e-9);
  EXPECT_EQ(halved.explanations.at("technique"), "halving: the designator's");
  const ResolvedAction quartered = resolve_in(w, cucumber + " (technique quartering))").front();
  EXPECT_EQ(quartered.cut().slice_count, 3);
  EXPECT_NEAR(quartered.cut().slice_thickness, 0.0525, 1e-9);
  // Slices do not go with halves; the carrot is too short for a hold beside its quarter cut.
  for (const std::string& text :
       {cucumber + " (technique halving) (slice-count 3))",
        std::string("(an action (type cutting) (object (an object (type carrot))) (technique "
                    "quartering))")}) {
    SCOPED_TRACE(text);
    try {
      resolve_in(w, text);
      ADD_FAILURE() << "resolved";
    } catch (const Failure& f) {
      EXPECT_EQ(f.kind(), FailureKind::DesignatorUnresolvable);
      EXPECT_TRUE(std::string(f.what()).find("are for slicing") != std::string::npos ||
                  std::string(f.what()).find(
                      "quartering carrot-1 (0.18 m long) would cut within") != std::string::npos)
          << f.what();
    }
  }
}

TEST(Reasoning, NamedFailuresWhenTheWorldHasNoSolution) {
  SceneState w = test::scene_state("cut-bread-sink");
  EXPECT_EQ(failure_of(w, "(an action (type cutting) (object (an object (type weisswurst))))"),
            FailureKind::ObjectNowhereToBeFound);
  EXPECT_EQ(failure_of(w, "(an action (type cutting) (object (an object (type cup))))"),
            FailureKind::ObjectNowhereToBeFound);
  w.remove("big-knife-1");
  EXPECT_EQ(failure_of(w, kCutBread), FailureKind::NoSuitableTool);
  SceneState busy = test::scene_state("pour-sink");
  busy.hold("cup-1", Arm::Left);
  busy.hold("bottle-1", Arm::Right);
  EXPECT_EQ(failure_of(
                busy, "(an action (type picking-up) (object (an object (type cup) (name cup-2))))"),
            FailureKind::NoFreeHand);
  // A bowl is poured into, not from (no hand takes it): named as the source, it says so.
  const SceneState bowl = test::scene_state_from_text(
      "objects:\n  - {name: bowl-1, type: bowl, position: [1.45, 0.40]}\n"
      "  - {name: glass-1, type: glass, position: [1.40, 0.70]}\n");
  try {
    resolve_in(bowl,
               "(an action (type pouring) (object (an object (type glass))) (source (an object "
               "(type bowl))))");
    ADD_FAILURE() << "the bowl was taken as a source";
  } catch (const Failure& f) {
    EXPECT_EQ(f.kind(), FailureKind::DesignatorUnresolvable);
    EXPECT_NE(std::string(f.what()).find("bowl-1 (bowl) cannot be poured from"), std::string::npos)
        << f.what();
  }
  // A baguette laid on a board shorter than itself (two numbers put it on the board, its ends
  // over the counter) is not cut there: its end pieces would fall off the board.
  const SceneState across = test::scene_state_from_text(
      "objects:\n  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n"
      "  - {name: baguette-1, type: baguette, position: [1.50, 0.62], yaw: 1.5707963}\n"
      "  - {name: big-knife-1, type: big-knife, position: [1.39, 0.30], yaw: 0.0}\n");
  EXPECT_EQ(across.view().object("baguette-1").supported_by, "board-1");
  try {
    resolve_in(across, "(an action (type cutting) (object (an object (type baguette))))");
    ADD_FAILURE() << "the baguette was cut across the board";
  } catch (const Failure& f) {
    EXPECT_EQ(f.kind(), FailureKind::DesignatorUnresolvable);
    EXPECT_NE(std::string(f.what()).find("baguette-1 (0.6 m long) lies across board-1 (0.4 m "
                                         "long), its ends over the sink-counter"),
              std::string::npos)
        << f.what();
  }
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
      "  zucchini:\n"
      "    is-a: food\n"
      "    size: [0.20, 0.04, 0.04]\n"
      "    manipulation: {hold: {offset: 0.07, mode: grasp}, cut: {tools: [knife], thickness: "
      "0.01}}\n",
      "zucchini.yaml");
  SceneState w = test::scene_state_from_text(
      "objects:\n"  // as cut-weisswurst-sink
      "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n"
      "  - {name: zucchini-1, type: zucchini, position: [1.50, 0.62, 0.896], yaw: 1.5707963}\n"
      "  - {name: knife-1, type: knife, position: [1.39, 0.48, 0.878], yaw: 0.0}\n",
      test::model_with(k));
  const ResolvedAction a =
      resolve_in(w, "(an action (type cutting) (object (an object (type zucchini))))").front();
  EXPECT_EQ(a.tool, "knife-1");
  EXPECT_EQ(a.cut().hold, HoldMode::Grasp);
  EXPECT_EQ(a.cut().thesis_slices, 20);
  EXPECT_GT(a.cut().slice_count, 5);
}

// The bread is sawn (its knowledge's cut stroke), back and forth along the blade in the cut's
// plane; the weisswurst pressed straight down. A knife whose edge is too short to saw across a
// food presses it, and one a little longer saws no farther than keeps the edge across it.
TEST(Reasoning, TheStrokeIsTheKnowledgesSawingGoesAlongTheBladeInTheCutsPlane) {
  const SceneState bread = test::scene_state("cut-bread-sink");
  const ResolvedAction sawn = resolve_in(bread, kCutBread).front();
  const CutDetails& cd = sawn.cut();
  EXPECT_EQ(cd.stroke, CutStroke::Sawing);
  EXPECT_NEAR(cd.saw.amplitude, 0.03, 1e-12);
  EXPECT_EQ(cd.saw.passes, 4);
  EXPECT_EQ(sawn.explanations.at("stroke"),
            "sawing: bread knowledge (cut stroke); the blade goes 0.03 m each way along itself 4 "
            "times on the way down");
  const TrajectorySegment& up = *sawn.segment(Phase::SliceUp);
  const TrajectorySegment& down = *sawn.segment(Phase::SliceDown);
  for (size_t k = 0; k < up.poses.size(); ++k) {
    const std::vector<Pose> path = stroke_down(up.poses[k], down.poses[k], cd.saw);
    ASSERT_EQ(path.size(), 5u);
    EXPECT_TRUE(path.back().isApprox(down.poses[k]));
    double lowest = up.poses[k].translation().z();
    for (size_t i = 0; i < path.size(); ++i) {
      const Vec3 d = path[i].translation() - up.poses[k].translation();
      const double along = d.dot(cd.saw.along);
      EXPECT_NEAR(std::abs(along), i + 1 < path.size() ? 0.03 : 0.0, 1e-9) << k << " " << i;
      // Back and forth: each pass the other way.
      const double before =
          i == 0 ? 0 : (path[i - 1].translation() - up.poses[k].translation()).dot(cd.saw.along);
      if (i > 0 && i + 1 < path.size()) EXPECT_LT(along * before, 0) << k << " " << i;
      // In the cut's plane: nothing across the blade, which is horizontal and across the loaf.
      EXPECT_NEAR((d - along * cd.saw.along - Vec3(0, 0, d.z())).norm(), 0, 1e-9);
      EXPECT_LT(path[i].translation().z(), lowest);
      lowest = path[i].translation().z();
      EXPECT_TRUE(path[i].linear().isApprox(down.poses[k].linear()));
    }
  }
  EXPECT_NEAR(cd.saw.along.z(), 0, 1e-12);
  const ResolvedAction pressed =
      resolve_in(test::scene_state("cut-weisswurst-sink"),
                 "(an action (type cutting) (object (an object (type weisswurst))))")
          .front();
  EXPECT_EQ(pressed.cut().stroke, CutStroke::Press);
  EXPECT_EQ(pressed.cut().saw.amplitude, 0);
  EXPECT_EQ(stroke_down(pressed.segment(Phase::SliceUp)->poses[0],
                        pressed.segment(Phase::SliceDown)->poses[0], pressed.cut().saw)
                .size(),
            1u);
  EXPECT_EQ(pressed.explanations.at("stroke"),
            "press: weisswurst knowledge (cut stroke), straight down through it");
  // Sawing foods cut with the small knife (an edge of 0.11 m): one as wide as the bread is
  // pressed, one 0.06 m wide sawn 0.02 m each way.
  const Knowledge k = test::objects().extended(
      "types:\n"
      "  loaf:\n    is-a: food\n    size: [0.20, 0.097, 0.06]\n"
      "    manipulation: {hold: {offset: 0.06, mode: press}, cut: {tools: [knife], stroke: "
      "sawing}}\n"
      "  roll:\n    is-a: food\n    size: [0.20, 0.06, 0.06]\n"
      "    manipulation: {hold: {offset: 0.06, mode: press}, cut: {tools: [knife], stroke: "
      "sawing}}\n",
      "sawn.yaml");
  for (const auto& [food, amplitude] : {std::pair{"loaf", 0.0}, std::pair{"roll", 0.02}}) {
    SCOPED_TRACE(food);
    const SceneState w = test::scene_state_from_text(
        fmt::format("objects:\n"
                    "  - {{name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: "
                    "1.5707963}}\n"
                    "  - {{name: {0}-1, type: {0}, position: [1.50, 0.62], yaw: 1.5707963}}\n"
                    "  - {{name: knife-1, type: knife, position: [1.39, 0.48, 0.878], yaw: 0.0}}\n",
                    food),
        test::model_with(k));
    const ResolvedAction a =
        resolve_in(w,
                   fmt::format("(an action (type cutting) (object (an object (type {}))))", food))
            .front();
    EXPECT_NEAR(a.cut().saw.amplitude, amplitude, 1e-9);
    EXPECT_EQ(a.cut().stroke, amplitude > 0 ? CutStroke::Sawing : CutStroke::Press);
    EXPECT_NE(a.explanations.at("stroke").find(
                  amplitude > 0 ? "no farther than keeps its 0.11 m edge across the 0.06 m width"
                                : "is not long enough"),
              std::string::npos)
        << a.explanations.at("stroke");
  }
}

TEST(Reasoning, FoodFarInOnACounterIsGivenAPlaceNearerTheEdgeAlongIt) {
  const auto place = [](const std::string& objects) {
    const SceneState w = test::scene_state_from_text("objects:\n" + objects);
    return nearer_place(w.view(), "weisswurst-1", 0.18, 0.14);
  };
  const std::string far =
      "  - {name: weisswurst-1, type: weisswurst, position: [1.55, 0.98], yaw: 0.3}\n";
  // 0.27 m in from the sink counter's front edge (x = 1.28): 0.14 m in, along the edge (map y),
  // turned the lesser way (from 0.3 rad to pi/2).
  const std::optional<Pose> p = place(far);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->translation().x(), 1.28 + 0.14, 1e-9);
  EXPECT_NEAR(p->translation().y(), 0.98, 1e-9);
  EXPECT_NEAR(yaw_of(*p), M_PI / 2, 1e-9);
  // A knife lying there: the next free place along the edge.
  const std::optional<Pose> beside =
      place(far + "  - {name: knife-1, type: knife, position: [1.40, 0.98], yaw: 0}\n");
  ASSERT_TRUE(beside.has_value());
  EXPECT_GT(std::abs(beside->translation().y() - 0.98), 0.04);
  // Near enough already, or on a board: nothing.
  EXPECT_FALSE(place("  - {name: weisswurst-1, type: weisswurst, position: [1.42, 0.98]}\n"));
  EXPECT_FALSE(place("  - {name: board-1, type: cutting-board, position: [1.55, 0.98]}\n" + far));
}

TEST(Reasoning, FoodPointingAtTheEdgeIsPushedAtEitherEndThenNearerTheEdge) {
  const auto pushes = [](double x, double y, double yaw, double enough_deg,
                         const std::string& more = "") {
    const SceneState w = test::scene_state_from_text(
        fmt::format("objects:\n  - {{name: bread-1, type: bread, position: [{}, {}], yaw: {}}}\n{}",
                    x, y, yaw, more));
    return food_pushes(w.view(), "bread-1", enough_deg, 0.18, 0.14);
  };
  // Pointing at the sink counter's front edge (x = 1.28), turned 0.2 rad counter-clockwise: the
  // lesser turn to along the edge (map y) is counter-clockwise. First its far end (toward +x) is
  // pushed toward +y from its -y side by the right hand, then its near end toward -y by the
  // left; 30 mm in from the end, 25 mm over the counter (top 0.85 m). Between those, the same
  // turn just beyond its middle about the right hand posted at its near end. 78.5 degrees off,
  // the greater turn is pushed too, after those.
  const std::vector<FoodPush> p = pushes(1.45, 0.60, 0.2, 30);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_NEAR(p[0].off_deg, 90 - 0.2 * 180 / M_PI, 1e-6);
  EXPECT_TRUE(p[0].turns);
  const Vec3 far_from = p[0].poses[1].translation(), far_to = p[0].poses[2].translation();
  EXPECT_EQ(p[0].arm, Arm::Right);
  EXPECT_GT(far_from.x(), 1.45);
  EXPECT_LT(far_from.y(), far_to.y());
  EXPECT_NEAR(far_from.z(), 0.85 + 0.035, 1e-3);
  EXPECT_NEAR(p[0].poses[0].translation().z() - far_from.z(), 0.1, 1e-9);
  EXPECT_NEAR(p[0].poses[1].linear().col(0).z(), -1, 1e-9);  // the fingers point down
  EXPECT_TRUE(p[0].post.empty());
  // Posted: the right hand at the near end's -y side, the left pushing toward +y from that side
  // round the post (its way keeps its distance from the post).
  ASSERT_EQ(p[1].post.size(), 2u);
  EXPECT_EQ(p[1].arm, Arm::Left);
  const Vec3 post = p[1].post[1].translation();
  EXPECT_LT(post.x(), 1.45 - 0.08);
  EXPECT_LT(post.y(), 0.60 - 0.0485);
  EXPECT_NEAR(post.z(), far_from.z(), 1e-9);
  const Vec3 start = p[1].poses[2].translation(), end = p[1].poses.end()[-2].translation();
  EXPECT_GT(start.x(), 1.45);
  EXPECT_GT(end.y(), start.y());
  EXPECT_NEAR((end - post).head<2>().norm(), (start - post).head<2>().norm(), 0.03);
  EXPECT_EQ(p[2].arm, Arm::Left);
  EXPECT_TRUE(p[2].post.empty());
  EXPECT_LT(p[2].poses[1].translation().x(), 1.45);
  EXPECT_GT(p[2].poses[1].translation().y(), p[2].poses[2].translation().y());
  // Something lying just beside its far end, on the side that push would shove it to: that way
  // is not offered.
  const std::vector<FoodPush> q =
      pushes(1.45, 0.60, 0.2, 30, "  - {name: cup-1, type: cup, position: [1.55, 0.74]}\n");
  ASSERT_FALSE(q.empty());
  for (const FoodPush& f : q)
    EXPECT_FALSE(f.poses[1].translation().x() > 1.45 && f.poses.end()[-2].translation().y() > 0.6);
  // Along the edge but 0.27 m in: its far side pushed toward the edge, by 0.1 m at most.
  const std::vector<FoodPush> nearer = pushes(1.55, 0.60, M_PI / 2, 30);
  ASSERT_EQ(nearer.size(), 1u);
  EXPECT_FALSE(nearer[0].turns);
  EXPECT_NEAR(nearer[0].poses[1].translation().x() - nearer[0].poses[2].translation().x(),
              0.035 + 0.1, 1e-6);
  EXPECT_NEAR(nearer[0].poses[1].translation().x(), 1.55 + 0.097 / 2 + 0.035, 1e-6);
  // Along it and near it, or within the turn asked for: nothing.
  EXPECT_TRUE(pushes(1.40, 0.60, M_PI / 2 - 0.3, 30).empty());
  EXPECT_TRUE(pushes(1.40, 0.60, 0.2, 90).empty());
}

}  // namespace
}  // namespace cutpour
