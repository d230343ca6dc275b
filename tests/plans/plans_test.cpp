#include "cutpour/plans/plans.hpp"

#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::load_scene;

struct Episode {
  Outcome outcome;
  std::vector<std::string> lines;
};

Episode run(World& w, const std::string& designator) {
  Episode e;
  EpisodeLog log([&](const std::string& line) { e.lines.push_back(line); });
  SimulatedRobot robot(w, log);
  e.outcome = perform(parse_sexpr(designator), robot, log);
  return e;
}

/// The food was turned (taken up and laid down) where it lay, its long axis across the view of
/// a robot at the sink counter (facing +x, give or take its search's headings: along y), and
/// then cut.
void expect_turned_across_where_it_lay(const Episode& e, const Vec3& lay) {
  std::optional<Pose> turned;
  for (const std::string& l : e.lines)
    if (const auto j = nlohmann::json::parse(l); j.value("recovery", "") == "food turned")
      turned = make_pose(Vec3(j["pose"][0], j["pose"][1], j["pose"][2]),
                         Quat(j["pose"][6], j["pose"][3], j["pose"][4], j["pose"][5]));
  ASSERT_TRUE(turned.has_value());
  EXPECT_LT((turned->translation() - lay).head<2>().norm(), 0.03);
  EXPECT_GT(std::abs(turned->linear().col(0).y()), 0.9);
  ASSERT_TRUE(e.outcome.checks.cut_outcome.has_value());
  EXPECT_GE(e.outcome.checks.cut_outcome->slices_made, 2);
}

int count_events(const Episode& e, const std::string& event) {
  int n = 0;
  for (const std::string& l : e.lines) n += nlohmann::json::parse(l).value("event", "") == event;
  return n;
}

TEST(Plans, CuttingBreadAtTheSink) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  const Pose knife_before = w.object_pose("big-knife-1");
  const ObjectState bread_before = w.object("bread-1");
  const Episode e = run(w, "(an action (type cutting) (object (an object (type bread))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  const ResolvedAction& a = *e.outcome.action;
  EXPECT_EQ(e.outcome.checks.cut->strokes_through, a.cut().slice_count);
  EXPECT_EQ(count_events(e, "slice"), a.cut().slice_count);
  // The food was cut where it lay: the remainder (its centre moves as slices come off) and every
  // slice rest on the board within 1 cm of the loaf's box. The knife is back where it lay on
  // the board (dropped from 5 mm), both hands free.
  ASSERT_EQ(bread_before.supported_by, "board-1");
  int slices = 0;
  for (const ObjectState& o : w.objects()) {
    if (o.name != "bread-1" && !o.name.starts_with("bread-1-slice-")) continue;
    slices += o.name != "bread-1";
    EXPECT_EQ(o.supported_by, "board-1") << o.name;
    const Vec3 c = bread_before.pose.inverse() * o.pose.translation();
    for (int i = 0; i < 3; ++i)
      EXPECT_LE(std::abs(c[i]), bread_before.size[i] / 2 + 0.01) << o.name << " " << i;
  }
  EXPECT_EQ(slices, a.cut().slice_count);
  EXPECT_TRUE(w.has_object("bread-1"));
  EXPECT_LT(translation_distance(w.object_pose("big-knife-1"), knife_before), 0.01);
  EXPECT_EQ(w.object("big-knife-1").supported_by, "board-1");
  EXPECT_TRUE(w.attachments().empty());
  EXPECT_GT(e.outcome.sim_time, 5.0);
}

TEST(Plans, CuttingWithTheLeftHandHoldsWithTheRight) {
  World w = load_scene("cut-weisswurst-island");
  w.settle();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type weisswurst))) (arm left))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  EXPECT_EQ(e.outcome.action->cut().holding_arm, Arm::Right);
  EXPECT_EQ(e.outcome.action->cut().hold, HoldMode::Grasp);
  EXPECT_EQ(e.outcome.checks.cut->strokes_through, e.outcome.checks.cut->slices_planned);
}

TEST(Plans, PouringFromTheBottleFillsTheCupWithoutSpilling) {
  World w = load_scene("pour-island");
  w.settle();
  const Episode e = run(w,
                        "(an action (type pouring) (object (an object (type cup) (name cup-2))) "
                        "(source (an object (type bottle))) (side front))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  const PourOutcome& p = *e.outcome.checks.pour_outcome;
  // The bottle holds more than the cup takes when full (90 % of its cavity): the pour stops
  // there, not over.
  const double full = 0.9 * inner_volume_ml(w.model(), w.object("cup-2"));
  EXPECT_GT(p.liquid_ml, full);
  EXPECT_GT(p.poured_ml, 0.95 * full);
  EXPECT_LT(p.poured_ml, full + 0.02 * p.liquid_ml);
  EXPECT_GT(p.remaining_ml, 0.05 * p.liquid_ml);
  EXPECT_LE(p.spilled_ml, 0.02 * p.liquid_ml);
  EXPECT_EQ(count_events(e, "poured"), 1);
  // The bottle is back, upright, on the island.
  EXPECT_GT(w.object_pose("bottle-1").linear().col(2).z(), 0.99);
  EXPECT_EQ(w.object("bottle-1").supported_by, "kitchen-island");
}

TEST(Plans, SameSceneSameLog) {
  std::vector<std::string> first;
  for (int i = 0; i < 2; ++i) {
    World w = load_scene("pour-sink");
    w.settle();
    const Episode e = run(
        w, "(an action (type pouring) (object (an object (type cup) (name cup-2))) (side left))");
    EXPECT_TRUE(e.outcome.success);
    if (i == 0)
      first = e.lines;
    else
      EXPECT_EQ(e.lines, first);
  }
}

TEST(Plans, AHandThatCannotParkWhatItTookUpBacksTheBaseAwayFirst) {
  // A campaign scene (seed 1, trial 34): cup-1 taken up from the sink counter, next to cup-2.
  // Its park posture from the place chosen puts the cup into the counter; the base backs away
  // and the arm parks from there, the cup in hand.
  World w = test::scene_from_text(R"(robot:
  base: {x: 2.7166, y: 2.2023, yaw: 0.3701}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [1.3820, 0.3656], yaw: 2.1005, size: [0.0819, 0.0829, 0.0900]}
  - {name: cup-2, type: cup, position: [1.3874, 0.5924], yaw: 0.9050, size: [0.0819, 0.0829, 0.0900], fill: 0}
  - {name: bottle-1, type: bottle, position: [1.3676, 0.7826], yaw: 0.0246}
)");
  const Episode e = run(w, "(an action (type picking-up) (object (an object (name cup-1))))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << ": " << e.outcome.detail;
  bool backed = false;
  for (const std::string& l : e.lines)
    backed =
        backed || nlohmann::json::parse(l).value("recovery", "") == "backed the base away to park";
  EXPECT_TRUE(backed);
  EXPECT_TRUE(w.object("cup-1").held_by.has_value());
  EXPECT_GT(w.object("cup-1").liquid_ml, 240.0);
}

TEST(Plans, ARetractWhoseJointsWouldJumpIsMadeAFreeMove) {
  // A campaign scene (seed 1, trial 238): after the pour, tilted back, the straight line up to
  // the retract pose would make the left arm's joints jump 2.37 rad. The pour had succeeded;
  // the retract, away from the work, goes there by a free move instead.
  World w = test::scene_from_text(R"(robot:
  base: {x: -0.1835, y: 0.7569, yaw: 3.2431}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [-0.8255, 0.7176], yaw: -2.2702, size: [0.0750, 0.0760, 0.0825]}
  - {name: cup-2, type: cup, position: [-0.8306, 0.9603], yaw: 0.3093, size: [0.0750, 0.0760, 0.0825], fill: 0}
  - {name: bottle-1, type: bottle, position: [-0.8147, 1.1307], yaw: -0.4225}
)");
  w.settle();
  const Episode e = run(w,
                        "(an action (type pouring) (source (an object (name cup-1))) (object (an "
                        "object (name cup-2))) (side right))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << ": " << e.outcome.detail;
  int free_moves = 0;
  for (const std::string& l : e.lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    if (j.value("recovery", "") == "a free move instead of the straight line") {
      ++free_moves;
      EXPECT_EQ(j["motion"], "retracting");
      EXPECT_NE(j["after"].get<std::string>().find("would jump"), std::string::npos);
    }
  }
  EXPECT_EQ(free_moves, 1);
  EXPECT_GT(w.object("cup-2").liquid_ml, 190.0);
}

TEST(Plans, WhatThePlacementProjectsIsWhatIsCheckedOnArrival) {
  // A campaign scene (seed 1, trial 937): the placement found a base 0.2 m ahead from which the
  // projection reached every pose of the cut, but it projected the base's pose rebuilt from its
  // yaw once more than the robot rebuilds it on arrival: a yaw one rounding apart, and the
  // marginal pose's IK went out of reach there (twice: "choose the place again on arrival", then
  // object-unreachable). Projected as the robot will stand, it is reached on arrival.
  World w = test::scene_from_text(R"(robot:
  base: {x: 0.6177, y: 0.4001, yaw: 0.1113}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.5000, 0.5450], yaw: 1.5708}
  - {name: weisswurst-1, type: weisswurst, position: [1.5142, 0.5650, 0.8904], yaw: -1.3865, size: [0.0886, 0.0509, 0.0268]}
  - {name: knife-1, type: knife, position: [1.3900, 0.4250, 0.8780], yaw: 0.0000}
)");
  w.settle();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type weisswurst))) (arm right))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << ": " << e.outcome.detail;
  int placements = 0;
  for (const std::string& l : e.lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    placements += j.value("event", "") == "placement";
    EXPECT_NE(j.value("recovery", ""), "choose the place again on arrival");
  }
  EXPECT_EQ(placements, 1);
}

TEST(Plans, ASourceIsPutBackWhereItStoodAfterThePour) {
  // A campaign scene (seed 1, trial 116): the pour ended at 100 degrees, and lowering the cup
  // onto its place from there brought the left elbow against the island; that failed the
  // episode (manipulation-low-level-failure) with the liquid in cup-2, and then the arm parked
  // with the cup and put it back from there. Since the walls no longer hold the last drops
  // (docs/fluid.md) the cup is empty at 97 degrees and the way down from there is clear; no
  // scene found triggers the recovery now (docs/plans.md). Whichever way, the cup is back.
  World w = test::scene_from_text(R"(robot:
  base: {x: -0.0881, y: 3.5007, yaw: -1.8848}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [-0.8408, 0.6399], yaw: 0.6234, size: [0.0819, 0.0829, 0.0901]}
  - {name: cup-2, type: cup, position: [-0.8228, 0.8946], yaw: 2.2632, size: [0.0819, 0.0829, 0.0901], fill: 0}
)");
  w.settle();
  const Pose cup_at = w.object_pose("cup-1");
  const Episode e = run(w,
                        "(an action (type pouring) (source (an object (name cup-1))) (object (an "
                        "object (name cup-2))) (side back))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << ": " << e.outcome.detail;
  int first_tries = 0, put_back = 0;
  for (const std::string& l : e.lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    if (j.value("during", "") == "putting the source back") {
      ++first_tries;
      EXPECT_NE(j["detail"].get<std::string>().find("collision"), std::string::npos);
    }
    if (j.value("recovery", "") == "put back from the parked arm") ++put_back;
  }
  EXPECT_EQ(put_back, first_tries);  // a failed first try is followed by the recovery
  EXPECT_LE(first_tries, 1);
  EXPECT_FALSE(w.object("cup-1").held_by.has_value());
  EXPECT_LT((w.object_pose("cup-1").translation() - cup_at.translation()).norm(), 0.01);
  EXPECT_GT(w.object("cup-2").liquid_ml, 250.0);
}

TEST(Plans, TheKnifeGoesOverTheCutWithoutTouchingTheFood) {
  // A campaign scene (seed 1, trial 850): the knife, taken up first, came to its first pose
  // over the cut allowed to touch the loaf, swept through its end and pushed it 4.3 cm along;
  // the first slice came out 63 mm thick instead of 20.4.
  World w = test::scene_from_text(R"(robot:
  base: {x: 1.5658, y: 4.0156, yaw: -2.7230}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.5000, 0.5724], yaw: 1.5708}
  - {name: bread-1, type: bread, position: [1.5235, 0.6124, 0.9134], yaw: -2.6717, size: [0.3059, 0.1015, 0.0727]}
  - {name: big-knife-1, type: big-knife, position: [1.4600, 0.4224, 0.8770], yaw: 0.0000}
)");
  w.settle();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type bread))) (arm left))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << ": " << e.outcome.detail;
  ASSERT_TRUE(e.outcome.checks.cut_outcome.has_value());
  EXPECT_LT(e.outcome.checks.cut_outcome->slice_thickness_max_error, 1e-3);
  for (const std::string& l : e.lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    if (j.value("kind", "") == "contact" && j.value("motion", "") == "approaching") {
      EXPECT_NE(j.value("part", ""), "big-knife-1") << l;
    }
  }
}

TEST(Plans, AMissingKnifeFailsByNameAndTheLogKeepsIt) {
  World w = load_scene("cut-bread-sink");
  w.remove_object("big-knife-1");
  w.settle();
  const Episode e = run(w, "(an action (type cutting) (object (an object (type bread))))");
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.failure, "no-suitable-tool");
  EXPECT_EQ(nlohmann::json::parse(e.lines.front())["event"], "start");
  EXPECT_EQ(nlohmann::json::parse(e.lines.back())["failure"], "no-suitable-tool");
}

TEST(Plans, FoodOutOfReachFromEveryBasePoseFails) {
  World w = test::scene_from_text(
      "robot: {base: {x: 0.73, y: 0.6, yaw: 0.0}}\n"
      "objects:\n"  // the board and knife as in cut-bread-sink, the loaf at the counter's back
      "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n"
      "  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}\n"
      "  - {name: bread-1, type: bread, position: [1.80, -0.20], yaw: 1.5707963}\n");
  w.settle();
  const Episode e = run(w, "(an action (type cutting) (object (an object (type bread))))");
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.failure, "object-unreachable");
}

TEST(Plans, BothHandsBusyIsNoFreeHand) {
  World w = load_scene("pour-sink");
  w.settle();
  w.attach("cup-1", "l_gripper_tool_frame");
  w.attach("bottle-1", "r_gripper_tool_frame");
  const Episode e =
      run(w, "(an action (type picking-up) (object (an object (type cup) (name cup-2))))");
  EXPECT_EQ(e.outcome.failure, "no-free-hand");
}

TEST(Plans, TheBaseGoesOnlyWhereThereIsFloorAndRoom) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  EXPECT_EQ(run(w, "(an action (type navigating) (pose (10 0 0)))").outcome.failure,
            "navigation-pose-unreachable");
  EXPECT_EQ(run(w, "(an action (type navigating) (pose (1.3 0.6 0)))").outcome.failure,
            "navigation-pose-unreachable");
  EXPECT_NEAR(w.robot_state().base.x, 0.73, 1e-12);  // refused moves leave the robot where it was
  const Episode e = run(w, "(an action (type navigating) (pose (0.3 0.6 0)))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.detail;
  EXPECT_NEAR(w.robot_state().base.x, 0.3, 1e-12);
}

/// The shipped scene `name` with the robot starting at (x, y, yaw).
World with_robot_at(const std::string& name, double x, double y, double yaw) {
  std::string text = test::scene_text(name);
  const size_t from = text.find("base: {"), to = text.find('}', from);
  text.replace(from, to - from + 1, fmt::format("base: {{x: {}, y: {}, yaw: {}}}", x, y, yaw));
  World w = test::scene_from_text(text);
  w.settle();
  return w;
}

TEST(Plans, TheBaseGoesAroundTheIslandFromTheFarSideOfTheKitchen) {
  World w = with_robot_at("cut-bread-sink", -2.0, 1.7, 0.0);  // the island between it and the sink
  const Episode e = run(w, "(an action (type navigating) (pose (0.73 0.6 0)))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  EXPECT_NEAR(w.robot_state().base.x, 0.73, 1e-12);
  EXPECT_NEAR(w.robot_state().base.y, 0.6, 1e-12);
  // A planned route: the straight line runs through the island, so the route goes around it.
  AABB island;
  for (const KitchenBody& b : w.kitchen().bodies)
    if (b.name == "kitchen-island") island = b.box;
  bool routed = false;
  for (const std::string& l : e.lines) {
    const nlohmann::json r = nlohmann::json::parse(l);
    if (r.value("motion", "") != "move-base" || !r.contains("route")) continue;
    routed = true;
    for (const auto& c : r["route"])
      EXPECT_FALSE(island.contains(Vec3(c[0], c[1], 0.4), 0.25)) << c.dump();  // half the base
  }
  EXPECT_TRUE(routed);
}

TEST(Plans, NavigatingNearTheCupOnTheIslandFromTheSink) {
  World far = with_robot_at("pour-island", 0.73, 0.6, 0.0);  // at the sink, 1.6 m away
  const Episode e = run(far,
                        "(an action (type navigating) (location (a location (near (an object (name "
                        "cup-2))))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  const BasePose at = far.robot_state().base;
  EXPECT_NEAR(at.x, -0.85 + 0.04 + 0.55, 0.01);  // 0.55 m from the cup's edge, on its +x side
  EXPECT_NEAR(at.y, 0.9, 0.01);
}

TEST(Plans, ABaseThatCannotGetThereIsNamed) {
  // The floor split by a wall from one side of the kitchen to the other.
  const Kitchen k = Kitchen::from_yaml_string(
      "name: split\nbodies:\n"
      "  - {name: floor, type: floor, min: [-4.0, -3.0, -0.05], max: [4.0, 5.0, 0.0]}\n"
      "  - {name: wall, type: wall, min: [-0.05, -3.0, 0.0], max: [0.05, 5.0, 2.0]}\n",
      "split.yaml");
  const auto m =
      std::make_shared<const WorldModel>(test::pr2(), test::model()->config(), test::objects(), k);
  World w = test::scene_from_text("robot: {base: {x: -1.0, y: 0.0, yaw: 0.0}}\nobjects: []\n", m);
  const Episode e = run(w, "(an action (type navigating) (pose (1.0 0.0 0)))");
  EXPECT_EQ(e.outcome.failure, "navigation-pose-unreachable");
  EXPECT_NE(e.outcome.detail.find("no collision-free way"), std::string::npos) << e.outcome.detail;
  EXPECT_NEAR(w.robot_state().base.x, -1.0, 1e-12);  // nothing moved
}

TEST(Plans, CuttingAndPouringFromAnywhereInTheKitchen) {
  // Starts far from the work, facing away or sideways: the base pose comes from where the
  // action's poses are reachable, and the base drives there around the furniture.
  for (const auto& [scene, x, y, yaw] :
       {std::tuple{"cut-bread-sink", -2.0, 1.7, 3.14}, std::tuple{"pour-island", 2.5, 3.0, 3.14},
        std::tuple{"cut-weisswurst-island", 0.0, -2.0, 0.5}}) {
    World w = with_robot_at(scene, x, y, yaw);
    const std::string d =
        std::string(scene).starts_with("pour")
            ? "(an action (type pouring) (object (an object (type cup) (name cup-2))))"
            : fmt::format(
                  "(an action (type cutting) (object (an object (type {}))))",
                  std::string(scene).find("bread") != std::string::npos ? "bread" : "weisswurst");
    const Episode e = run(w, d);
    EXPECT_TRUE(e.outcome.success) << scene << ": " << e.outcome.failure << " " << e.outcome.detail;
  }
}

TEST(Plans, AKnifeOutOfReachFromTheCutIsTakenUpFirstAndPutBack) {
  // The knife lies with its handle toward the robot at the island's edge: from any place that
  // reaches the sausage, the hand would start its approach inside the robot. It is taken up
  // first from a place of its own, the sausage is cut with it in hand, and it goes back where
  // it lay from where it was taken up (a campaign trial, seed 1, trial 5).
  World w = test::scene_from_text(R"(robot:
  base: {x: -0.2249, y: 1.1367, yaw: 3.2387}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [-0.8700, 0.8078], yaw: 1.5708}
  - {name: weisswurst-1, type: weisswurst, position: [-0.8938, 0.7878, 0.8940], yaw: -0.8301, size: [0.1280, 0.0374, 0.0320]}
  - {name: knife-1, type: knife, position: [-0.7600, 0.9278, 0.8790], yaw: 3.1416}
)");
  w.settle();
  const Pose knife_at_start = w.object_pose("knife-1");
  const Episode e = run(w, "(an action (type cutting) (object (an object (type weisswurst))))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  int fetched = 0;
  for (const std::string& l : e.lines)
    fetched += nlohmann::json::parse(l).value("recovery", "") == "take up the knife first";
  EXPECT_EQ(fetched, 1);
  ASSERT_TRUE(e.outcome.checks.cut_outcome.has_value());
  EXPECT_GE(e.outcome.checks.cut_outcome->slices_made, 2);
  const ObjectState knife = w.object("knife-1");
  EXPECT_FALSE(knife.held_by.has_value());
  EXPECT_LT(translation_distance(knife.pose, knife_at_start), 0.02);
}

TEST(Plans, ASausagePointingAtTheRobotIsTurnedAcrossBeforeItIsCut) {
  // Toward the back of the sink counter, pointing at the robot: no place reaches both of its
  // ends, one to hold and one to cut (a campaign trial, seed 1, trial 163). The sausage is taken
  // up and laid down where it lay, across the robot's view, then cut; the verdict judges the
  // held end from where it was laid.
  World w = test::scene_from_text(R"(robot:
  base: {x: 0.6405, y: 0.7888, yaw: -0.1068}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.5000, 0.5025], yaw: 1.5708}
  - {name: weisswurst-1, type: weisswurst, position: [1.5121, 0.5225, 0.8905], yaw: -2.4101, size: [0.1312, 0.0455, 0.0270]}
  - {name: knife-1, type: knife, position: [1.3900, 0.3825, 0.8780], yaw: 0.0000}
)");
  w.settle();
  const Vec3 lay = w.object_pose("weisswurst-1").translation();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type weisswurst))) (arm right))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  expect_turned_across_where_it_lay(e, lay);
}

TEST(Plans, ANarrowLoafPointingAtTheRobotIsTurnedAcrossBeforeItIsCut) {
  // At the sink, pointing at the robot and the right hand named to cut (campaign seed 1, trial
  // 14): no place reaches the cut and the hold, not even held at its middle. The loaf is 84 mm
  // wide, narrower than the gripper opens, so it is taken up from above and laid down across the
  // view, then cut.
  World w = test::scene_from_text(R"(robot:
  base: {x: -2.2076, y: 1.0069, yaw: 0.3839}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.5000, 0.6864], yaw: 1.5708}
  - {name: bread-1, type: bread, position: [1.5214, 0.7264, 0.9107], yaw: -2.5326, size: [0.2626, 0.0844, 0.0675]}
  - {name: big-knife-1, type: big-knife, position: [1.4600, 0.5364, 0.8770], yaw: 0.0000}
)");
  w.settle();
  const Vec3 lay = w.object_pose("bread-1").translation();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type bread))) (arm right))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  expect_turned_across_where_it_lay(e, lay);
}

TEST(Plans, ALoafPointingAtTheRobotIsHeldAtItsMiddleWhenItsEndIsOutOfReach) {
  // At the back of the sink counter, pointing at the robot (a campaign trial, seed 1, trial
  // 579, the loaf 96 mm wide instead of 80.6): no place reaches the loaf's far end, and it is
  // too wide to take up and turn. Held at its middle, it is cut, with fewer slices.
  World w = test::scene_from_text(R"(robot:
  base: {x: 0.6501, y: 0.8487, yaw: 0.1049}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.5000, 0.4786], yaw: 1.5708}
  - {name: bread-1, type: bread, position: [1.4746, 0.5186, 0.9129], yaw: -2.1096, size: [0.2650, 0.0960, 0.0718]}
  - {name: big-knife-1, type: big-knife, position: [1.4600, 0.3286, 0.8770], yaw: 0.0000}
)");
  w.settle();
  const Pose loaf = w.object_pose("bread-1");
  const Episode e = run(w, "(an action (type cutting) (object (an object (type bread))))");
  EXPECT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  bool held_at_middle = false;
  for (const std::string& l : e.lines)
    held_at_middle = held_at_middle || nlohmann::json::parse(l).value("recovery", "") ==
                                           "hold the food at its middle";
  EXPECT_TRUE(held_at_middle);
  ASSERT_TRUE(e.outcome.action.has_value());
  const Vec3 hold =
      loaf.inverse() * e.outcome.action->segment(Phase::Hold)->poses.front().translation();
  EXPECT_LT(std::abs(hold.x()), 0.01);  // the middle of the loaf as it lay
  ASSERT_TRUE(e.outcome.checks.cut_outcome.has_value());
  EXPECT_GE(e.outcome.checks.cut_outcome->slices_made, 2);
}

TEST(Plans, FoodTooShortToHoldAtItsMiddleStaysOutOfReach) {
  // A short sausage that no place reaches (campaign seed 1, trial 454): held at its middle, no
  // slice would fit beside the hand, so that is not tried and the failure keeps its name.
  World w = test::scene_from_text(R"(robot:
  base: {x: 2.3186, y: 2.7278, yaw: -0.4390}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.5000, 0.5705], yaw: 1.5708}
  - {name: weisswurst-1, type: weisswurst, position: [1.5056, 0.5905, 0.8927], yaw: -2.5142, size: [0.0899, 0.0394, 0.0314]}
  - {name: knife-1, type: knife, position: [1.3900, 0.4505, 0.8780], yaw: 0.0000}
)");
  w.settle();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type weisswurst))) (arm right))");
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.failure, "object-unreachable") << e.outcome.detail;
  for (const std::string& l : e.lines)
    EXPECT_NE(nlohmann::json::parse(l).value("recovery", ""), "hold the food at its middle");
}

TEST(Plans, ClosingOnNothingIsGripperClosedCompletely) {
  World w = load_scene("pour-sink");
  w.settle();
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  robot.open_gripper(Arm::Right, 0.09);
  try {
    robot.close_gripper(Arm::Right, 50);
    FAIL();
  } catch (const Failure& f) {
    EXPECT_EQ(f.kind(), FailureKind::GripperClosedCompletely);
  }
}

}  // namespace
}  // namespace cutpour
