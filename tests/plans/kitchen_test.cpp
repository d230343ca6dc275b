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

std::string sink_scene(const std::string& knife_line, bool board = true) {
  return fmt::format(R"(robot:
  base: {{x: 0.73, y: 0.60, yaw: 0.0}}
  torso: 0.3
objects:
{}  - {}
  - {}
)",
                     board ? "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], "
                             "yaw: 1.5707963}\n"
                           : "",
                     board ? "{name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: "
                             "1.5707963}"
                           : "{name: bread-1, type: bread, position: [1.47, 0.64], yaw: 1.5707963}",
                     knife_line);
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

TEST(AnyKitchen, FoodWithNoBoardIsCutWhereItLiesAndTheResultSaysSo) {
  World w = test::scene_from_text(
      sink_scene("{name: big-knife-1, type: big-knife, position: [1.60, 0.20], yaw: -1.2}", false));
  w.settle();
  const Episode e = run(w, kCutBread);
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  EXPECT_EQ(e.outcome.to_json()["cut_on"], "sink-counter");
  int slices = 0;
  for (const ObjectState& o : w.objects())
    if (o.name.starts_with("bread-1-slice-")) {
      ++slices;
      EXPECT_EQ(o.supported_by, "sink-counter") << o.name;
    }
  EXPECT_EQ(slices, e.outcome.action->cut().slice_count);
}

/// The sink with the board at its thesis place and `food_line` elsewhere on the counter, the knife
/// on the board with its handle over the board's front edge.
std::string board_elsewhere(const std::string& food_line, const std::string& knife_line) {
  return fmt::format(R"(robot:
  base: {{x: 0.73, y: 0.60, yaw: 0.0}}
  torso: 0.3
objects:
  - {{name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}}
  - {}
  - {}
)",
                     food_line, knife_line);
}

TEST(AnyKitchen, FoodBesideTheBoardIsPutOnItAndCutThere) {
  World w = test::scene_from_text(
      board_elsewhere("{name: weisswurst-1, type: weisswurst, position: [1.42, 1.00], yaw: 1.2}",
                      "{name: knife-1, type: knife, position: [1.39, 0.48, 0.878], yaw: 0.0}"));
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

TEST(AnyKitchen, ALoafTooWideToTakeUpIsCutWhereItLiesBesideTheBoard) {
  World w = test::scene_from_text(board_elsewhere(
      "{name: bread-1, type: bread, position: [1.42, 1.00], yaw: 1.2}",
      "{name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}"));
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

}  // namespace
}  // namespace cutpour
