// Kitchens as a person sets them up (docs/plans.md, "The knife laid at an edge"): a knife lying
// flat anywhere on a counter, food with no board, the thickness asked for.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/plans/verdict.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

struct Episode {
  Outcome outcome;
  std::vector<nlohmann::json> events;
};

Episode run(World& w, const std::string& designator) {
  Episode e;
  EpisodeLog log([&](const std::string& line) { e.events.push_back(nlohmann::json::parse(line)); });
  SimulatedRobot robot(w, log);
  e.outcome = perform(parse_sexpr(designator), robot, log);
  return e;
}

/// The "prepared" events' steps, in order, and the pose of the one named `step`.
std::vector<std::string> prepared_steps(const Episode& e) {
  std::vector<std::string> steps;
  for (const nlohmann::json& j : e.events)
    if (j.value("event", "") == "prepared") steps.push_back(j["step"]);
  return steps;
}
Pose prepared_pose(const Episode& e, const std::string& step) {
  for (const nlohmann::json& j : e.events)
    if (j.value("event", "") == "prepared" && j["step"] == step)
      return make_pose(Vec3(j["pose"][0], j["pose"][1], j["pose"][2]),
                       Quat(j["pose"][6], j["pose"][3], j["pose"][4], j["pose"][5]));
  ADD_FAILURE() << "no prepared step " << step;
  return Pose::Identity();
}

double turned_deg(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / M_PI;
}

/// The sink where the thesis' robot stands: the board (unless `board` is false), then `objects`
/// (scene entries, one per line).
std::string sink(const std::vector<std::string>& objects, bool board = true) {
  std::string text = "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n";
  if (board)
    text += "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n";
  for (const std::string& o : objects) text += "  - " + o + "\n";
  return text;
}

/// The sink with the bread on its board (or on the counter) and the knife of `knife_line`.
std::string sink_scene(const std::string& knife_line, bool board = true) {
  return sink({board ? "{name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: 1.5707963}"
                     : "{name: bread-1, type: bread, position: [1.47, 0.64], yaw: 1.5707963}",
               knife_line},
              board);
}

constexpr const char* kCutBread = "(an action (type cutting) (object (an object (type bread))))";

TEST(AnyKitchen, AKnifeLyingFlatOnTheCounterIsLaidAtAnEdgeCutWithAndLaidBackAtEightYaws) {
  for (int k = 0; k < 8; ++k) {
    const double yaw = -M_PI + k * M_PI / 4;
    SCOPED_TRACE(fmt::format("knife yaw {:.3f}", yaw));
    World w = test::scene_from_text(sink_scene(fmt::format(
        "{{name: big-knife-1, type: big-knife, position: [1.45, 0.12], yaw: {}}}", yaw)));
    w.settle();
    const Pose lay = w.object_pose("big-knife-1");
    const Episode e = run(w, kCutBread);
    EXPECT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
    EXPECT_EQ(prepared_steps(e),
              (std::vector<std::string>{"lay the knife at an edge", "knife laid at an edge",
                                        "lay the knife back", "knife laid back"}));
    // At the edge its handle is over the counter's front edge (x = 1.28), the tip pointing in.
    const Pose edge = prepared_pose(e, "knife laid at an edge");
    EXPECT_LT((edge * Vec3(-0.126, 0, 0)).x(), 1.28);
    EXPECT_GT(edge.linear().col(0).x(), 0.99);
    ASSERT_TRUE(e.outcome.checks.cut_outcome.has_value());
    EXPECT_EQ(e.outcome.checks.cut_outcome->slices_made, e.outcome.action->cut().slice_count);
    // And back where it lay.
    const ObjectState knife = w.object("big-knife-1");
    EXPECT_FALSE(knife.held_by.has_value());
    EXPECT_LT(translation_distance(knife.pose, lay), 0.01);
    EXPECT_LT(turned_deg(knife.pose, lay), 5.0);
  }
}

/// The grasps of the alternatives carried out that take `object` (or cut with it), in order.
std::vector<std::string> grasps_on(const Episode& e, const std::string& object) {
  std::vector<std::string> grasps;
  for (const nlohmann::json& j : e.events)
    if (j.value("event", "") == "alternative" && j["resolved"]["grasp"].is_string() &&
        (j["resolved"].value("object", "") == object || j["resolved"].value("tool", "") == object))
      grasps.push_back(j["resolved"]["grasp"]);
  return grasps;
}

TEST(AnyKitchen, AKnifeWhoseHandleLiesOutOfReachIsTakenUpByItsBladeAndLaidBack) {
  // Its tip toward the robot, the handle 0.45 m in from the counter's front edge: beyond a
  // hand pointing down, where the blade's middle (0.26 m in) is not.
  World w = test::scene_from_text(
      sink_scene("{name: big-knife-1, type: big-knife, position: [1.60, 0.15], yaw: 3.1415926}"));
  w.settle();
  const Pose lay = w.object_pose("big-knife-1");
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  // Taken up by the blade, cut with in the handle grasp, laid back by the blade.
  EXPECT_EQ(grasps_on(e, "big-knife-1"), (std::vector<std::string>{"blade", "handle", "blade"}));
  const ObjectState knife = w.object("big-knife-1");
  EXPECT_LT(translation_distance(knife.pose, lay), 0.01);
  EXPECT_LT(turned_deg(knife.pose, lay), 5.0);
}

TEST(AnyKitchen, AKnifeThatFellOffTheEdgeIsAViolationOfTheVerdict) {
  World w = test::scene_from_text(
      sink_scene("{name: big-knife-1, type: big-knife, position: [1.60, 0.15], yaw: 0.7}"));
  w.settle();
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  EXPECT_TRUE(e.outcome.violations.empty());
  // The same end, but the knife fallen from where it lay at the edge onto the floor.
  std::vector<ObjectState> end = e.outcome.world_end;
  for (ObjectState& o : end)
    if (o.name == "big-knife-1") {
      o.pose = prepared_pose(e, "knife laid at an edge");
      o.pose.translation() += Vec3(-0.3, 0, -0.85);
      o.supported_by = "floor";
    }
  ObjectRoles roles;
  roles.food = "bread-1";
  roles.returned = {"big-knife-1"};
  const std::vector<Violation> broken = judge_world(e.outcome.world_start, end, roles);
  ASSERT_FALSE(broken.empty());
  EXPECT_EQ(broken.front().object, "big-knife-1");
}

/// As many slices of `food` as the cut planned, each resting on `surface`.
void expect_slices_on(const World& w, const Episode& e, const std::string& food,
                      const std::string& surface) {
  int slices = 0;
  for (const ObjectState& o : w.objects())
    if (o.name.starts_with(food + "-slice-")) {
      ++slices;
      EXPECT_EQ(o.supported_by, surface) << o.name;
    }
  EXPECT_EQ(slices, e.outcome.action->cut().slice_count);
}

TEST(AnyKitchen, AKnifeTakenByItsTipBacksAwayWhenItsParkWouldMeetTheCounter) {
  // Taken up by its tip at the island, the knife's handle would touch the counter in the park
  // posture: the base backs away, the arm parks, and the knife is carried to the board's counter.
  World w = test::scene_from_text(
      "robot:\n  base: {x: 3.163, y: -1.026, yaw: -0.6474}\n  torso: 0.3\nobjects:\n"
      "  - {name: weisswurst-1, type: weisswurst, position: [-0.836, 1.393], yaw: 2.2144}\n"
      "  - {name: board-1, type: cutting-board, position: [1.521, 0.138], yaw: -1.8907}\n"
      "  - {name: big-knife-1, type: big-knife, position: [-1.162, 2.415], yaw: 2.3049}\n");
  w.settle();
  const Episode e = run(w, "(an action (type cutting) (object (an object (type weisswurst))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  int backed = 0;
  for (const nlohmann::json& j : e.events)
    backed += j.value("recovery", "") == "backed the base away to park";
  EXPECT_GE(backed, 1);
  const std::vector<std::string> steps = prepared_steps(e);
  EXPECT_NE(std::find(steps.begin(), steps.end(), "knife laid at an edge"), steps.end());
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "board-1");
}

TEST(AnyKitchen, FoodWithNoBoardIsCutWhereItLiesAndTheResultSaysSo) {
  World w = test::scene_from_text(
      sink_scene("{name: big-knife-1, type: big-knife, position: [1.60, 0.20], yaw: -1.2}", false));
  w.settle();
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "sink-counter");
  expect_slices_on(w, e, "bread-1", "sink-counter");
}

TEST(AnyKitchen, FoodFarInWithNoBoardIsBroughtNearerTheEdgeAndCutThere) {
  // At the island, 0.27 m in from its front edge (x = -0.67): a hand holding the small knife
  // level does not reach its cut planes there. The knife lies at the island's far end.
  World w = test::scene_from_text(
      "robot:\n  base: {x: -0.06, y: 1.30, yaw: 3.06}\n  torso: 0.3\nobjects:\n"
      "  - {name: weisswurst-1, type: weisswurst, position: [-0.94, 1.384], yaw: -1.1459}\n"
      "  - {name: knife-1, type: knife, position: [-1.15, 2.81], yaw: 2.4801}\n");
  w.settle();
  const Episode e = run(w, "(an action (type cutting) (object (an object (type weisswurst))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  const std::vector<std::string> steps = prepared_steps(e);
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[0], "bring the food nearer the edge");
  EXPECT_EQ(steps[1], "food brought nearer the edge");
  const Pose nearer = prepared_pose(e, "food brought nearer the edge");
  EXPECT_NEAR(nearer.translation().x(), -0.67 - 0.14, 0.01);
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "kitchen-island");
  expect_slices_on(w, e, "weisswurst-1", "kitchen-island");
}

TEST(AnyKitchen, FoodBesideTheBoardIsPutOnItAndCutThere) {
  World w = test::scene_from_text(
      sink({"{name: weisswurst-1, type: weisswurst, position: [1.42, 1.00], yaw: 1.2}",
            "{name: knife-1, type: knife, position: [1.39, 0.48, 0.878], yaw: 0.0}"}));
  w.settle();
  const Episode e = run(w, "(an action (type cutting) (object (an object (type weisswurst))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  EXPECT_EQ(prepared_steps(e),
            (std::vector<std::string>{"put the food on the board", "food put on the board"}));
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "board-1");
  int slices = 0;
  for (const ObjectState& o : w.objects())
    if (o.name.starts_with("weisswurst-1-slice-")) {
      ++slices;
      EXPECT_EQ(o.supported_by, "board-1") << o.name;
    }
  EXPECT_GE(slices, 2);
  // A slice fallen from the board onto the counter where the sausage lay at the start fails the
  // cut's outcome.
  const CutDetails& cd = e.outcome.action->cut();
  std::vector<ObjectState> end = e.outcome.world_end;
  EXPECT_EQ(measure_cut(e.outcome.world_start, end, "weisswurst-1", cd.slice_count,
                        cd.slice_thickness, "board-1")
                .shortfall(),
            "");
  for (ObjectState& o : end)
    if (o.name == "weisswurst-1-slice-1") o.supported_by = "sink-counter";
  EXPECT_NE(measure_cut(e.outcome.world_start, end, "weisswurst-1", cd.slice_count,
                        cd.slice_thickness, "board-1")
                .shortfall(),
            "");
}

TEST(AnyKitchen, ALoafLyingAcrossABoardNarrowerThanItIsLongIsPutOnItAgainTurnedAQuarter) {
  // 0.31 m long across the board's 0.28 m: its end slices would fall off the board's edges.
  World w = test::scene_from_text(
      sink({"{name: bread-1, type: bread, position: [1.50, 0.60, 0.909], yaw: 0.0, size: [0.31, "
            "0.082, 0.07]}",
            "{name: big-knife-1, type: big-knife, position: [1.46, 0.25, 0.877], yaw: 0.0}"}));
  w.settle();
  const Pose lay = w.object_pose("bread-1");
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  const std::vector<std::string> steps = prepared_steps(e);
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[0], "put the food on the board");
  EXPECT_NEAR(turned_deg(prepared_pose(e, "food put on the board"), lay), 90, 15);
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "board-1");
  for (const ObjectState& o : w.objects())
    if (o.name.starts_with("bread-1")) {
      EXPECT_EQ(o.supported_by, "board-1") << o.name;
    }
}

TEST(AnyKitchen, ABaguetteAcrossABoardShorterThanItIsLaidBesideItAndCutThere) {
  // 0.6 m long on the 0.4 m board at the island: its ends over the counter, what is cut off
  // there would fall off the board. It is taken off and laid on the counter beside the board,
  // along the island's edge, and cut there; nothing of it is left on the board.
  World w = test::scene_from_text(
      "robot:\n  base: {x: -0.30, y: 0.90, yaw: 3.1415927}\n  torso: 0.3\nobjects:\n"
      "  - {name: board-1, type: cutting-board, position: [-0.87, 1.00], yaw: 0}\n"
      "  - {name: baguette-1, type: baguette, position: [-0.87, 1.00], yaw: 1.5707963}\n"
      "  - {name: big-knife-1, type: big-knife, position: [-0.80, 0.62], yaw: 3.1415927}\n");
  w.settle();
  ASSERT_EQ(w.object("baguette-1").supported_by, "board-1");
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type baguette))) (slice-count 4))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  const std::vector<std::string> steps = prepared_steps(e);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps[1], "take the food off the board too short for it");
  EXPECT_EQ(steps[2], "food laid on the counter beside the board");
  const Pose laid = prepared_pose(e, "food laid on the counter beside the board");
  EXPECT_GT(laid.translation().y() - 0.30, 1.14);  // its near end beyond the board's far side
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "kitchen-island");
  expect_slices_on(w, e, "baguette-1", "kitchen-island");
}

TEST(AnyKitchen, ALoafTooWideToTakeUpIsCutWhereItLiesBesideTheBoard) {
  World w = test::scene_from_text(
      sink({"{name: bread-1, type: bread, position: [1.42, 1.00], yaw: 1.2}",
            "{name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}"}));
  w.settle();
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  const std::vector<std::string> steps = prepared_steps(e);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_NE(steps[0].find("cut where it lies: designator-unresolvable: bread-1 is 0.097 m across"),
            std::string::npos)
      << steps[0];
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "sink-counter");
}

TEST(AnyKitchen, ALoafTooWideToTakeUpPointingAtTheRobotIsPushedRoundAndCut) {
  // Pointing at the robot, no hand holding the knife level reaches its cut planes (the forearm
  // would lie on the counter), and no hand takes it up to turn it (0.097 m across).
  World w = test::scene_from_text(
      sink({"{name: bread-1, type: bread, position: [1.45, 0.60], yaw: 0.0}",
            "{name: big-knife-1, type: big-knife, position: [1.40, 0.20], yaw: 0.0}"},
           false));
  w.settle();
  const Pose lay = w.object_pose("bread-1");
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  // Where the last push left it.
  std::optional<Pose> pushed;
  for (const nlohmann::json& j : e.events)
    if (j.value("event", "") == "prepared" && j["step"] == "food pushed round")
      pushed = make_pose(Vec3(j["pose"][0], j["pose"][1], j["pose"][2]),
                         Quat(j["pose"][6], j["pose"][3], j["pose"][4], j["pose"][5]));
  ASSERT_TRUE(pushed.has_value());
  const Pose at = *pushed;
  // Within 30 degrees of along the counter's front edge (the map's y), on the counter.
  const double along_y = std::abs(std::abs(yaw_of(at)) - M_PI / 2) * 180 / M_PI;
  EXPECT_LE(along_y, 30.0) << yaw_of(at);
  EXPECT_GT(turned_deg(lay, at), 60.0);
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "sink-counter");
  expect_slices_on(w, e, "bread-1", "sink-counter");
  // Judged from where it was pushed to: the loaf moved back where it lay fails the verdict.
  std::vector<ObjectState> end = e.outcome.world_end;
  for (ObjectState& o : end)
    if (o.name == "bread-1") o.pose = lay;
  ObjectRoles roles;
  roles.food = "bread-1";
  roles.food_laid = at;
  roles.food_laid_on = "sink-counter";
  bool moved = false;
  for (const Violation& v : judge_world(e.outcome.world_start, end, roles))
    moved = moved || (v.object == "bread-1" && v.rule == "food-moved");
  EXPECT_TRUE(moved);
}

TEST(AnyKitchen, AFarInLoafIsTurnedAboutTheOtherHandPostedAtItsNearEndAndComesNearer) {
  // 0.21 m in from the sink counter's front edge (x = 1.28), pointing at the robot: its far end
  // is out of reach of a push, and pushed at its near end alone it would turn about its far end,
  // going farther in. The right hand stands at its near end while the left pushes it round.
  World w = test::scene_from_text(
      "robot:\n  base: {x: 0.697, y: 0.901, yaw: -0.2730}\n  torso: 0.3\nobjects:\n"
      "  - {name: bread-1, type: bread, position: [1.489, 0.929], yaw: -2.6942}\n"
      "  - {name: big-knife-1, type: big-knife, position: [1.613, 0.120], yaw: 0.2401}\n");
  w.settle();
  const double depth = w.object_pose("bread-1").translation().x() - 1.28;
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  int posts = 0;
  for (const nlohmann::json& j : e.events)
    if (j.value("label", "") == "post") ++posts;
  EXPECT_GE(posts, 1);
  const Pose pushed = prepared_pose(e, "food pushed round");  // the first push
  EXPECT_LT(pushed.translation().x() - 1.28, depth);
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "sink-counter");
  expect_slices_on(w, e, "bread-1", "sink-counter");
}

TEST(AnyKitchen, TheThicknessAskedIsTheThicknessMadeAndTheHeelIsTheRest) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  const double length = w.object("bread-1").size.x();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type bread))) (slice-thickness 0.05))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  const CutOutcome& cut = *e.outcome.checks.cut_outcome;
  ASSERT_GE(cut.slices_made, 2);
  EXPECT_NEAR(cut.slice_thickness_mean, 0.05, 0.001);
  EXPECT_LT(cut.slice_thickness_max_error, 0.001);
  // The heel: what remains of the loaf, its length less the slices'.
  const ObjectState heel = w.object("bread-1");
  EXPECT_NEAR(heel.size.x(), length - cut.slices_made * 0.05, 0.001);
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "board-1");
}

TEST(AnyKitchen, APourFromAnotherCounterCarriesTheSourceToTheTargetAndBack) {
  // The cup of water on the sink counter, the empty one on the island, 2.3 m apart: one
  // pouring action, no task.
  World w = test::load_scene("across-the-kitchen");
  w.settle();
  const Pose source_at = w.object_pose("cup-1");
  const double water = w.object("cup-1").liquid_ml;
  const Episode e = run(w, "(an action (type pouring) (object (an object (name cup-2))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  int fetched = 0;
  for (const nlohmann::json& j : e.events)
    fetched += j.value("recovery", "") == "take up the source first";
  EXPECT_EQ(fetched, 1);
  EXPECT_GT(w.object("cup-2").liquid_ml, 0.9 * water);
  EXPECT_LT(translation_distance(w.object_pose("cup-1"), source_at), 0.01);
  EXPECT_FALSE(w.object("cup-1").held_by.has_value());
}

TEST(AnyKitchen, ASourceThatCannotPourFromTheHandItWasTakenUpInIsSetDownByTheTarget) {
  // Campaign trial 18 of seed 1: the cup taken up at the sink reaches no place at the island to
  // pour from its right side as it is held; set down beside the target, it is taken up again.
  World w = test::scene_from_text(R"(robot:
  base: {x: -0.2016, y: 1.1504, yaw: 3.2791}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [1.4188, 0.3756], yaw: -1.5803, size: [0.0804, 0.0814, 0.0884]}
  - {name: cup-2, type: cup, position: [-0.8296, 0.9464], yaw: 2.3431, size: [0.0804, 0.0814, 0.0884], fill: 0}
)");
  w.settle();
  const double water = w.object("cup-1").liquid_ml;
  const Episode e = run(w,
                        "(an action (type pouring) (source (an object (name cup-1))) (object (an "
                        "object (name cup-2))) (side right))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  std::vector<std::string> recoveries;
  for (const nlohmann::json& j : e.events)
    if (j.value("kind", "") == "recovery" &&
        j.value("recovery", "") != "navigated to a base pose that reaches every pose")
      recoveries.push_back(j["recovery"]);
  EXPECT_EQ(recoveries, (std::vector<std::string>{"take up the source first",
                                                  "source set down by the target"}));
  EXPECT_GT(w.object("cup-2").liquid_ml, 0.9 * water);
  const WorldState end = w.state();
  const WorldView view(w.model(), end);
  EXPECT_EQ(view.object("cup-1").supported_by, "kitchen-island");
  EXPECT_FALSE(w.object("cup-1").held_by.has_value());
}

/// The sink with the board and bread of the thesis and a knife block beside the board.
std::string block_scene(const std::string& knives) {
  return sink_scene("{name: knife-block-1, type: knife-block, position: [1.45, 0.30]}\n" + knives);
}

TEST(KnifeBlock, KnivesStandInTheDeepestFreeSlotThatLeavesAThirdOfThemAbove) {
  World w = test::scene_from_text(
      block_scene("  - {name: big-knife-1, type: big-knife, in: knife-block-1}\n"
                  "  - {name: knife-1, type: knife, in: knife-block-1}\n"
                  "  - {name: big-knife-2, type: big-knife, in: knife-block-1}\n"));
  const Pose block = w.object_pose("knife-block-1");
  const double floor_deep = block.translation().z() - 0.12 + 0.01;   // under the 0.23 m slots
  const double floor_short = block.translation().z() - 0.12 + 0.13;  // under the 0.11 m ones
  // Slot centres across the block's x: walls of (0.10 - 4 x 0.008) / 5 between them.
  const double wall = (0.10 - 4 * 0.008) / 5;
  auto slot_x = [&](int i) {
    return block.translation().x() - 0.05 + wall * (i + 1) + 0.008 * i + 0.004;
  };
  const struct {
    const char* name;
    int slot;
    double floor, length;
  } expected[] = {{"big-knife-1", 0, floor_deep, 0.372},
                  {"knife-1", 2, floor_short, 0.200},
                  {"big-knife-2", 1, floor_deep, 0.372}};
  for (const auto& k : expected) {
    SCOPED_TRACE(k.name);
    const Pose p = w.object_pose(k.name);
    EXPECT_NEAR(p.translation().x(), slot_x(k.slot), 1e-6);
    EXPECT_NEAR(p.translation().z() - k.length / 2, k.floor, 1e-6);  // the tip on the floor
    EXPECT_NEAR(p.linear().col(0).z(), -1, 1e-9);                    // pointing down
  }
  w.settle();
  const WorldState settled = w.state();
  const WorldView view(w.model(), settled);
  for (const auto& k : expected) {
    SCOPED_TRACE(k.name);
    EXPECT_EQ(view.object(k.name).supported_by, "knife-block-1");
    EXPECT_LT(view.object(k.name).pose.linear().col(0).z(), -0.999);  // still standing in it
  }
}

TEST(KnifeBlock, AKnifeInItsBlockIsDrawnOutLaidAtAnEdgeCutWithAndPutBackIntoItsSlot) {
  // Drawn out in a grasp it cuts in, pointing down, the long knife's handle would come to
  // 1.43 m, where the PR2's hand cannot point down: it is drawn out with the top pinch from the
  // block's front, laid at the counter's edge as a knife lying flat is, and put back after.
  World w = test::scene_from_text(
      sink_scene("{name: knife-block-1, type: knife-block, position: [1.45, 0.15]}\n"
                 "  - {name: big-knife-1, type: big-knife, in: knife-block-1}"));
  w.settle();
  const Pose stood = w.object_pose("big-knife-1");
  const double block_top = w.object_pose("knife-block-1").translation().z() + 0.12;
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  EXPECT_EQ(prepared_steps(e),
            (std::vector<std::string>{"lay the knife at an edge", "knife laid at an edge",
                                      "lay the knife back", "knife laid back"}));
  // While in hand it came out of the block: its tip 3 cm over the top after the lift.
  double highest_tip = -INFINITY;
  for (const nlohmann::json& j : e.events)
    if (j.value("kind", "") == "sample")
      highest_tip = std::max(highest_tip, j["poses"][3][2].get<double>() - 0.186);
  EXPECT_GT(highest_tip, block_top + 0.029);
  EXPECT_GE(e.outcome.checks.cut_outcome->slices_made, 8);
  EXPECT_FALSE(w.object("big-knife-1").held_by.has_value());
  EXPECT_LT(translation_distance(w.object_pose("big-knife-1"), stood), 0.01);
  EXPECT_LT(turned_deg(w.object_pose("big-knife-1"), stood), 3);
  const WorldState end = w.state();
  EXPECT_EQ(WorldView(w.model(), end).object("big-knife-1").supported_by, "knife-block-1");
  EXPECT_TRUE(e.outcome.violations.empty());
  // The same end, but the knife left flat on the counter's edge where it was cut with: it does
  // not stand as it stood, and the verdict says so.
  std::vector<ObjectState> left = e.outcome.world_end;
  for (ObjectState& o : left)
    if (o.name == "big-knife-1") {
      o.pose = prepared_pose(e, "knife laid at an edge");
      o.supported_by = "sink-counter";
    }
  ObjectRoles roles;
  roles.food = "bread-1";
  roles.returned = {"big-knife-1"};
  const std::vector<Violation> broken = judge_world(e.outcome.world_start, left, roles);
  ASSERT_EQ(broken.size(), 1u);
  EXPECT_EQ(broken.front().object, "big-knife-1");
  EXPECT_EQ(broken.front().rule, "not-upright");
}

TEST(KnifeBlock, AKnifeLaidAtAnEdgeBehindItsBlockIsTakenFromWhereItWasLaid) {
  // Laid at the edge beside the block, the knife is hidden behind it from where the robot cuts:
  // the robot laid it there itself and takes it from there unseen, not failing to detect it.
  World w = test::scene_from_text(
      sink_scene("{name: knife-block-1, type: knife-block, position: [1.37, 0.29]}\n"
                 "  - {name: big-knife-1, type: big-knife, in: knife-block-1}"));
  w.settle();
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  EXPECT_EQ(prepared_steps(e),
            (std::vector<std::string>{"lay the knife at an edge", "knife laid at an edge",
                                      "the knife lies where it was laid, out of view",
                                      "lay the knife back", "knife laid back"}));
  EXPECT_EQ(WorldView(w.model(), w.state()).object("big-knife-1").supported_by, "knife-block-1");
}

}  // namespace
}  // namespace cutpour
