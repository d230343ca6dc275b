// Issue 9's outcome tests: the cut and the pour judged from what the simulated world holds at
// the end (slices that exist, liquid where it is), and the verdict turning to failure when the
// world is broken on purpose.
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/plans/verdict.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

Outcome run(World& w, const std::string& designator) {
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  return perform(parse_sexpr(designator), robot, log);
}

/// A shipped scene's text with one object's yaw replaced.
std::string with_yaw(const std::string& scene, const std::string& object, double yaw) {
  std::string s = test::scene_text(scene);
  const size_t at = s.find("{name: " + object + ",");
  const size_t y = s.find("yaw: ", at);
  const size_t end = s.find('}', y);
  EXPECT_TRUE(at != std::string::npos && y < end) << object << " in " << scene;
  return s.replace(y + 5, end - y - 5, std::to_string(yaw));
}

struct CutCase {
  const char* scene;
  const char* food;
  double yaw;
};

class PhysicalCut : public testing::TestWithParam<CutCase> {};

TEST_P(PhysicalCut, MakesThePlannedSlicesThatRestOnTheBoard) {
  const CutCase& c = GetParam();
  World w = test::scene_from_text(with_yaw(c.scene, std::string(c.food) + "-1", c.yaw));
  w.settle();
  const double mass = w.object(std::string(c.food) + "-1").mass;
  const Outcome o =
      run(w, fmt::format("(an action (type cutting) (object (an object (type {}))))", c.food));
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  const CutOutcome& cut = *o.checks.cut_outcome;
  EXPECT_EQ(cut.slices_made, cut.slices_planned);
  EXPECT_GE(cut.slices_planned, 3);
  EXPECT_NEAR(cut.slice_thickness_mean, cut.thickness_planned, 0.001);
  EXPECT_LT(cut.slice_thickness_max_error, 0.001);
  EXPECT_LT(cut.mass_conserved, 1e-6);
  // One second later every piece is at rest on the board, and they weigh what the food did.
  w.step(1.0);
  double pieces = 0;
  int slices = 0;
  for (const ObjectState& o2 : w.objects()) {
    if (o2.name.rfind(std::string(c.food) + "-1", 0) != 0) continue;
    SCOPED_TRACE(o2.name);
    EXPECT_EQ(o2.supported_by, "board-1");
    EXPECT_LT(o2.linear_velocity.norm(), 0.01);
    EXPECT_GT(o2.pose.linear()(2, 2), 0.99);  // lying as cut, not toppled
    pieces += o2.mass;
    slices += o2.name.find("-slice-") != std::string::npos;
  }
  EXPECT_EQ(slices, cut.slices_planned);
  EXPECT_NEAR(pieces, mass, 1e-9);
}

// -1.3, -1.0 and -0.785 (45 deg off the board) failed until the projection took the knife out
// of its place once grasped: the knife lying where the first slice is made blocked the cut.
// (The weisswurst still fails at -0.5, 0, -2.2 and -2.8: docs/results.md, "Campaigns".)
INSTANTIATE_TEST_SUITE_P(BreadAndWeisswurstAtFourYaws, PhysicalCut,
                         testing::Values(CutCase{"cut-bread-sink", "bread", -M_PI / 2},
                                         CutCase{"cut-bread-sink", "bread", -1.85},
                                         CutCase{"cut-bread-sink", "bread", -1.3},
                                         CutCase{"cut-bread-sink", "bread", -0.785},
                                         CutCase{"cut-weisswurst-sink", "weisswurst", -M_PI / 2},
                                         CutCase{"cut-weisswurst-sink", "weisswurst", -1.85},
                                         CutCase{"cut-weisswurst-sink", "weisswurst", -1.3},
                                         CutCase{"cut-weisswurst-sink", "weisswurst", -1.0}));

// The bread is sawn (its knowledge's stroke): each stroke goes down in the passes back and forth
// along the blade and through, the slices as thick as planned (nothing shoved); the weisswurst is
// pressed straight down.
TEST(PhysicalCut, TheBreadIsSawnThroughAndTheWeisswurstPressed) {
  for (const auto& [scene, food, stroke, waypoints] :
       {std::tuple{"cut-bread-sink", "bread", "sawing", 5},
        std::tuple{"cut-weisswurst-sink", "weisswurst", "press", 1}}) {
    SCOPED_TRACE(food);
    World w = test::load_scene(scene);
    w.settle();
    EpisodeLog log;
    SimulatedRobot robot(w, log);
    const Outcome o = perform(
        parse_sexpr(fmt::format("(an action (type cutting) (object (an object (type {}))))", food)),
        robot, log);
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    EXPECT_EQ(o.to_json()["stroke"], stroke);
    const CutOutcome& cut = *o.checks.cut_outcome;
    EXPECT_EQ(o.checks.cut->strokes_through, cut.slices_planned);
    EXPECT_EQ(cut.slices_made, cut.slices_planned);
    EXPECT_LT(cut.slice_thickness_max_error, 0.0005);
    int strokes = 0;
    for (const nlohmann::json& m : log.of_kind("motion"))
      if (m.value("label", "") == "slicing" && m.value("motion", "") == "move-arm") {
        EXPECT_EQ(m["waypoints"], waypoints);
        ++strokes;
      }
    EXPECT_EQ(strokes, cut.slices_planned);
  }
}

// A baguette (0.6 m) is longer than the board (0.4 m): it is cut where it lies on the counter,
// sawn as bread is, every slice at rest there; the board is not taken.
TEST(PhysicalCut, ABaguetteLongerThanTheBoardIsSawnWhereItLies) {
  World w = test::scene_from_text(
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n"
      "  - {name: board-1, type: cutting-board, position: [1.55, 1.05], yaw: 1.5707963}\n"
      "  - {name: baguette-1, type: baguette, position: [1.42, 0.50], yaw: -1.5707963}\n"
      "  - {name: big-knife-1, type: big-knife, position: [1.38, 0.05], yaw: 0.3}\n");
  w.settle();
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  const Outcome o = perform(
      parse_sexpr("(an action (type cutting) (object (an object (type baguette))))"), robot, log);
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  EXPECT_EQ(o.to_json()["stroke"], "sawing");
  EXPECT_EQ(o.to_json()["cut_on"], "sink-counter");
  const CutOutcome& cut = *o.checks.cut_outcome;
  EXPECT_EQ(cut.slices_made, cut.slices_planned);
  EXPECT_GE(cut.slices_planned, 20);
  EXPECT_LT(cut.slice_thickness_max_error, 0.001);
  EXPECT_TRUE(cut.not_on_support.empty());
  bool said = false;
  for (const nlohmann::json& e : log.of_kind("event"))
    said |= e.value("step", "").starts_with("no board holds it: baguette-1 (0.6 by 0.06 m)");
  EXPECT_TRUE(said);
  EXPECT_TRUE(w.object("board-1").pose.translation().isApprox(Vec3(1.55, 1.05, 0.8625), 1e-3));
}

/// cut-bread-sink with `food` on the board in the bread's place, its size from the knowledge.
std::string with_food(const std::string& food) {
  std::string scene = test::scene_text("cut-bread-sink");
  const std::string bread = "{name: bread-1, type: bread, position: [1.50, 0.64, 0.909]";
  EXPECT_NE(scene.find(bread), std::string::npos);
  return scene.replace(scene.find(bread), bread.size(),
                       fmt::format("{{name: {}-1, type: {}, position: [1.50, 0.64]", food, food));
}

// The long foods the knowledge adds by data alone, on the thesis' board with no size in the
// scene: sliced to their knowledge's thickness, every slice at rest on the board.
TEST(PhysicalCut, TheCucumberAndTheCarrotAreSlicedByTheirKnowledgeAlone) {
  for (const std::string food : {"cucumber", "carrot"}) {
    SCOPED_TRACE(food);
    World w = test::scene_from_text(with_food(food));
    w.settle();
    const Outcome o =
        run(w, fmt::format("(an action (type cutting) (object (an object (type {}))))", food));
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    const CutOutcome& cut = *o.checks.cut_outcome;
    EXPECT_EQ(cut.slices_made, cut.slices_planned);
    EXPECT_GE(cut.slices_planned, 10);
    EXPECT_NEAR(cut.thickness_planned, 0.01, 1e-9);
    EXPECT_LT(cut.slice_thickness_max_error, 0.001);
    EXPECT_TRUE(cut.not_on_support.empty());
    EXPECT_LT(cut.mass_conserved, 1e-6);
  }
}

TEST(PhysicalCut, TheCucumberIsHalvedAndQuarteredIntoEqualPiecesAtRestOnTheBoard) {
  for (const auto& [technique, pieces] : {std::pair{"halving", 2}, std::pair{"quartering", 4}}) {
    SCOPED_TRACE(technique);
    World w = test::scene_from_text(with_food("cucumber"));
    w.settle();
    const double mass = w.object("cucumber-1").mass;
    const Outcome o = run(w, fmt::format("(an action (type cutting) (object (an object (type "
                                         "cucumber))) (technique {}))",
                                         technique));
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    EXPECT_EQ(o.to_json()["technique"], technique);
    const CutOutcome& cut = *o.checks.cut_outcome;
    EXPECT_EQ(cut.slices_made, pieces - 1);
    EXPECT_NEAR(cut.thickness_planned, 0.21 / pieces, 1e-9);
    ASSERT_TRUE(cut.equal_within.has_value());
    EXPECT_LT(cut.piece_mass_spread, 0.02);
    int found = 0;
    for (const ObjectState& p : w.objects())
      if (p.name.starts_with("cucumber-1")) {
        ++found;
        EXPECT_EQ(p.supported_by, "board-1") << p.name;
        EXPECT_NEAR(p.mass, mass / pieces, 0.1 * mass / pieces) << p.name;
      }
    EXPECT_EQ(found, pieces);
    // Broken on purpose: one half a fifth heavier than the other is no halving.
    std::vector<ObjectState> end = o.world_end;
    for (ObjectState& p : end)
      if (p.name == "cucumber-1") p.mass *= 1.2;
    CutOutcome unequal = measure_cut(o.world_start, end, "cucumber-1", cut.slices_planned,
                                     cut.thickness_planned, std::string("board-1"));
    unequal.equal_within = cut.equal_within;
    EXPECT_NE(unequal.shortfall().find("the pieces' masses differ"), std::string::npos)
        << unequal.shortfall();
  }
}

/// The knowledge with a peach added by data alone (a round food no code names).
Knowledge with_a_peach() {
  return test::objects().extended(
      "types:\n"
      "  peach:\n"
      "    is-a: food\n"
      "    shape: ellipsoid\n"
      "    rolling-friction: 0.005\n"
      "    size: [0.065, 0.065, 0.060]\n"
      "    mass: 0.150\n"
      "    manipulation:\n"
      "      hold: {offset: 0.022, mode: press}\n"
      "      cut: {tools: [knife, big-knife], technique: halving, thickness: 0.008, above: 0.03,"
      " stop: 0.0005, clearance: 0.018}\n",
      "peach.yaml");
}

// The round foods, and a peach that a test's own knowledge adds by data alone: halved by their
// knowledge (two pieces within 10 % of equal mass, on the board), sliced on request (slices
// within 1 mm), held by closed fingers bearing down on them (the result's `hold`). Each piece
// lies on the board, turned over where it fell or not.
TEST(PhysicalCut, RoundFoodsAreHalvedAndSlicedIntoTheirRealPiecesOnTheBoard) {
  const Knowledge k = with_a_peach();
  for (const std::string food : {"apple", "tomato", "onion", "peach"})
    for (const std::string technique : {"", "slicing"}) {
      SCOPED_TRACE(food + " " + technique);
      World w = test::scene_from_text(with_food(food), test::model_with(k));
      w.settle();
      const double mass = w.object(food + "-1").mass;
      const Outcome o =
          run(w, fmt::format("(an action (type cutting) (object (an object (type {}))){})", food,
                             technique.empty() ? "" : " (technique " + technique + ")"));
      ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
      EXPECT_EQ(o.to_json()["technique"], technique.empty() ? "halving" : technique);
      EXPECT_EQ(o.to_json()["hold"], "press");
      EXPECT_EQ(o.action->explanations.at("technique"),
                technique.empty()
                    ? fmt::format("halving: {} knowledge (cut technique), for a round food", food)
                    : "slicing: the designator's");
      EXPECT_NE(o.action->explanations.at("hold").find("is round; closed fingers bear down"),
                std::string::npos)
          << o.action->explanations.at("hold");
      const CutOutcome& cut = *o.checks.cut_outcome;
      EXPECT_EQ(cut.slices_made, cut.slices_planned);
      EXPECT_LT(cut.slice_thickness_max_error, 0.001);
      EXPECT_LT(cut.mass_conserved, 1e-6);
      if (technique.empty()) {
        EXPECT_EQ(cut.slices_planned, 1);
        EXPECT_LT(cut.piece_mass_spread, 0.10);
      } else {
        EXPECT_GE(cut.slices_planned, 3);
      }
      double pieces = 0;
      for (const ObjectState& p : o.world_end)
        if (p.name.starts_with(food + "-1")) {
          EXPECT_EQ(p.supported_by, "board-1") << p.name;
          ASSERT_TRUE(p.piece.has_value());
          pieces += p.mass;
        }
      EXPECT_NEAR(pieces, mass, 1e-9);
      // Broken on purpose: the held piece rolled away along the board is no longer where it was
      // held.
      std::vector<ObjectState> end = o.world_end;
      for (ObjectState& p : end)
        if (p.name == food + "-1") p.pose.translation() += Vec3(0.09, 0, 0);
      ObjectRoles roles;
      roles.food = food + "-1";
      roles.returned = {"big-knife-1"};
      EXPECT_TRUE(judge_world(o.world_start, o.world_end, roles).empty());
      const auto violations = judge_world(o.world_start, end, roles);
      EXPECT_TRUE(std::any_of(violations.begin(), violations.end(),
                              [&](const Violation& v) { return v.rule == "food-moved"; }));
    }
}

// Quartering a round food: halved, then each half where it came to rest on its back, cut face
// up, cut through its middle the same way (unheld: it rests on its dome). Four wedges, each a
// quarter of the whole's mass within 15 % (the geometry's masses), at rest on the board; a wedge
// taken away or off the board fails the verdict.
TEST(PhysicalCut, RoundFoodsAreQuarteredIntoFourWedgesOnTheBoard) {
  const Knowledge k = with_a_peach();
  for (const std::string food : {"apple", "tomato", "onion", "peach"}) {
    SCOPED_TRACE(food);
    World w = test::scene_from_text(with_food(food), test::model_with(k));
    w.settle();
    const double mass = w.object(food + "-1").mass;
    EpisodeLog log;
    SimulatedRobot robot(w, log);
    const Outcome o = perform(
        parse_sexpr(fmt::format(
            "(an action (type cutting) (object (an object (type {}))) (technique quartering))",
            food)),
        robot, log);
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    EXPECT_EQ(o.to_json()["technique"], "quartering");
    EXPECT_EQ(o.to_json()["slices_planned"], 3);
    EXPECT_NE(o.action->explanations.at("slice_count").find("each half"), std::string::npos);
    const CutOutcome& cut = *o.checks.cut_outcome;
    EXPECT_EQ(cut.slices_made, 3);
    EXPECT_LT(cut.piece_mass_spread, 0.15);
    EXPECT_LT(cut.mass_conserved, 1e-6);
    int wedges = 0, halvings = 0;
    for (const ObjectState& p : o.world_end)
      if (p.name.starts_with(food + "-1")) {
        ++wedges;
        ASSERT_TRUE(p.piece.has_value()) << p.name;
        EXPECT_TRUE(p.piece->cut_in_z()) << p.name;
        EXPECT_EQ(p.supported_by, "board-1") << p.name;
        EXPECT_NEAR(p.mass, mass / 4, 0.15 * mass / 4) << p.name;
      }
    EXPECT_EQ(wedges, 4);
    for (const nlohmann::json& e : log.of_kind("event"))
      halvings += e.value("step", "") == "halving a half where it lies, cut face up";
    EXPECT_EQ(halvings, 2);
    // Broken on purpose: a wedge gone, or fallen to the counter, is no quartering.
    std::vector<ObjectState> end = o.world_end;
    std::erase_if(end, [&](const ObjectState& p) { return p.name == food + "-1-slice-3"; });
    EXPECT_NE(measure_cut(o.world_start, end, food + "-1", 3, cut.thickness_planned,
                          std::string("board-1"))
                  .shortfall()
                  .find("2 of 3 slices made"),
              std::string::npos);
    end = o.world_end;
    for (ObjectState& p : end)
      if (p.name == food + "-1-slice-2") p.supported_by = "sink-counter";
    EXPECT_NE(measure_cut(o.world_start, end, food + "-1", 3, cut.thickness_planned,
                          std::string("board-1"))
                  .shortfall()
                  .find("not at rest where the food lay"),
              std::string::npos);
  }
  // A half is not quartered again.
  World w = test::scene_from_text(with_food("apple"));
  w.settle();
  ASSERT_TRUE(run(w, "(an action (type cutting) (object (an object (type apple))))").success);
  const Outcome again = run(
      w, "(an action (type cutting) (object (an object (name apple-1))) (technique quartering))");
  EXPECT_EQ(again.failure, "designator-unresolvable");
  EXPECT_NE(again.detail.find("apple-1 is a piece of a cut apple: quartering takes a whole one"),
            std::string::npos)
      << again.detail;
}

TEST(PhysicalCut, ASliceTakenAwayOrStillSlidingFailsTheVerdict) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  const Outcome o = run(w, "(an action (type cutting) (object (an object (type bread))))");
  ASSERT_TRUE(o.success) << o.detail;
  const CutDetails& cd = o.action->cut();
  std::vector<ObjectState> end = w.objects();
  EXPECT_EQ(
      measure_cut(o.world_start, end, "bread-1", cd.slice_count, cd.slice_thickness).shortfall(),
      "");
  // A slice still sliding when the episode ends is not judged where it happens to be.
  for (ObjectState& s : end)
    if (s.name == "bread-1-slice-2") s.linear_velocity = Vec3(0.05, 0, 0);
  EXPECT_EQ(
      measure_cut(o.world_start, end, "bread-1", cd.slice_count, cd.slice_thickness).shortfall(),
      "not at rest where the food lay: bread-1-slice-2");
  w.remove_object("bread-1-slice-3");
  const CutOutcome broken =
      measure_cut(o.world_start, w.objects(), "bread-1", cd.slice_count, cd.slice_thickness);
  EXPECT_EQ(broken.slices_made, cd.slice_count - 1);
  EXPECT_NE(broken.shortfall(), "");
}

/// Particles per container and elsewhere add up to all of them.
void expect_liquid_conserved(const World& w) {
  const LiquidState l = w.liquid();
  const double per = std::pow(l.spacing, 3) * 1e6;
  long counted = w.liquid_elsewhere();
  for (const ObjectState& o : w.objects()) counted += std::lround(o.liquid_ml / per);
  EXPECT_EQ(counted, static_cast<long>(l.positions.size()));
}

/// The targets for a pour: at least 95 % of what left the source in the target, at most
/// 2 % of the liquid spilled.
void expect_the_pour_targets_met(const PourOutcome& p) {
  EXPECT_GE(p.poured_ml, 0.95 * (p.liquid_ml - p.remaining_ml));
  EXPECT_LE(p.spilled_ml, 0.02 * p.liquid_ml);
}

constexpr const char* kCupPour =
    "(an action (type pouring) (object (an object (name cup-2))) (source (an object (name "
    "cup-1))) (side front)";

TEST(PhysicalPour, EmptiesTheCupIntoTheOtherAndConservesTheLiquid) {
  World w = test::load_scene("pour-sink");
  w.settle();
  const Outcome o = run(w, std::string(kCupPour) + ")");
  ASSERT_TRUE(o.success) << o.detail;
  const PourOutcome& p = *o.checks.pour_outcome;
  EXPECT_NEAR(p.liquid_ml, 247.5, 1.0);
  expect_the_pour_targets_met(p);
  EXPECT_NEAR(p.poured_ml + p.spilled_ml + p.remaining_ml, p.liquid_ml, 1e-6);
  expect_liquid_conserved(w);
  // Broken on purpose: the full cup knocked over. The same measure now sees the spill.
  Pose tipped = w.object_pose("cup-2");
  tipped.linear() = Eigen::AngleAxisd(2.0, Vec3::UnitY()).toRotationMatrix();
  w.set_object_pose("cup-2", tipped);
  w.step(1.5);
  expect_liquid_conserved(w);
  const PourOutcome after = measure_pour(o.world_start, w.objects(), "cup-1", "cup-2", {});
  EXPECT_GT(after.spilled_ml, 0.5 * p.liquid_ml);
  EXPECT_NE(after.shortfall(), "");
}

TEST(PhysicalPour, AHalfAmountIsMet) {
  World w = test::load_scene("pour-sink");
  w.settle();
  const Outcome o = run(w, std::string(kCupPour) + " (amount 120))");
  ASSERT_TRUE(o.success) << o.detail;
  const PourOutcome& p = *o.checks.pour_outcome;
  EXPECT_NEAR(p.poured_ml, 120, 0.05 * p.liquid_ml);
  EXPECT_GT(p.remaining_ml, 0.4 * p.liquid_ml);  // the rest stayed in the source
  EXPECT_LE(p.spilled_ml, 0.02 * p.liquid_ml);
  expect_liquid_conserved(w);
}

TEST(PhysicalPour, ANearlyFullCupComesInHighAndPoursWithItsLipLow) {
  // Filled to 90 %, an ideal liquid would flow at 13.2 degrees: the cup comes in at 8.2, its
  // lip 15 cm or more over the rim so that its wall clears it, and comes down as it leans (it
  // stayed up there and spilled 2 % before).
  std::string scene = test::scene_text("pour-sink");
  scene.replace(scene.find("position: [1.40, 0.40]}"), 23, "position: [1.40, 0.40], fill: 0.9}");
  World w = test::scene_from_text(scene);
  w.settle();
  const Outcome o =
      run(w,
          "(an action (type pouring) (object (an object (name cup-2))) (source (an object "
          "(name cup-1))))");
  ASSERT_TRUE(o.success) << o.detail;
  const PourOutcome& p = *o.checks.pour_outcome;
  EXPECT_NEAR(p.liquid_ml, 371.3, 1.0);
  ASSERT_TRUE(o.checks.pour && o.checks.pour->onset_deg);
  EXPECT_LT(*o.checks.pour->onset_deg, 35);
  EXPECT_GE(p.poured_ml, 0.95 * (p.liquid_ml - p.remaining_ml));
  // 0.5 % at the spacing 0.0094, 0.6 to 1.0 % at 0.007 (as the last digits fall).
  EXPECT_LE(p.spilled_ml, 0.015 * p.liquid_ml);
  expect_liquid_conserved(w);
}

// The glass and the bowl of the knowledge, poured from and into with no size in the scene.
TEST(PhysicalPour, TheGlassPoursIntoTheBowlAndTheCupIntoTheGlass) {
  const std::string robot =
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n";
  const struct {
    std::string objects, designator;
  } pours[] = {
      {"  - {name: glass-1, type: glass, position: [1.40, 0.40]}\n"
       "  - {name: bowl-1, type: bowl, position: [1.45, 0.65]}\n",
       "(an action (type pouring) (object (an object (type bowl))) (source (an object (type "
       "glass))))"},
      {"  - {name: cup-1, type: cup, position: [1.40, 0.40]}\n"
       "  - {name: glass-1, type: glass, position: [1.40, 0.60], fill: 0}\n",
       "(an action (type pouring) (object (an object (type glass))) (source (an object (type "
       "cup))))"},
  };
  for (const auto& pour : pours) {
    SCOPED_TRACE(pour.designator);
    World w = test::scene_from_text(robot + pour.objects);
    w.settle();
    const Outcome o = run(w, pour.designator);
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    const PourOutcome& p = *o.checks.pour_outcome;
    EXPECT_GT(p.liquid_ml, 200);
    expect_the_pour_targets_met(p);
    expect_liquid_conserved(w);
  }
}

// Containers with handles are taken by them: the mug into the glass, the pitcher (too wide for
// the gripper across its body) into the bowl and into the pot; the designators name no grasp.
// Into the pot the tilt is not a wrist roll from the handle (the roll's side is out of reach).
TEST(PhysicalPour, TheMugAndThePitcherPourTakenByTheirHandles) {
  const std::string robot =
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n";
  const struct {
    std::string objects, target;
  } pours[] = {
      {"  - {name: mug-1, type: mug, position: [1.40, 0.38], fill: 0.5}\n"
       "  - {name: glass-1, type: glass, position: [1.42, 0.62], fill: 0}\n",
       "glass"},
      {"  - {name: pitcher-1, type: pitcher, position: [1.40, 0.36], fill: 0.15}\n"
       "  - {name: bowl-1, type: bowl, position: [1.42, 0.66]}\n",
       "bowl"},
      {"  - {name: pitcher-1, type: pitcher, position: [1.40, 0.34], fill: 0.15}\n"
       "  - {name: pot-1, type: pot, position: [1.45, 0.68]}\n",
       "pot"},
  };
  for (const auto& pour : pours) {
    SCOPED_TRACE(pour.objects);
    World w = test::scene_from_text(robot + pour.objects);
    w.settle();
    const Outcome o = run(
        w, fmt::format("(an action (type pouring) (object (an object (type {}))))", pour.target));
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    ASSERT_TRUE(o.action);
    EXPECT_EQ(o.action->grasp, "handle");
    const PourOutcome& p = *o.checks.pour_outcome;
    EXPECT_GT(p.liquid_ml, 200);
    expect_the_pour_targets_met(p);
    expect_liquid_conserved(w);
  }
}

// The pitcher pours by its spout (turned toward the target) into a cup and into a mug: 200 ml
// of its 660, what left it in the target, at most 2 % spilled. Without the spout the same pours
// spilled 3.4 and 3.7 % (docs/results.md).
TEST(PhysicalPour, ThePitcherPoursByItsSpoutIntoACupAndAMug) {
  for (const std::string target : {"cup", "mug"}) {
    SCOPED_TRACE(target);
    World w = test::scene_from_text(
        fmt::format("robot:\n  base: {{x: 0.73, y: 0.60, yaw: 0.0}}\n  torso: 0.3\nobjects:\n"
                    "  - {{name: pitcher-1, type: pitcher, position: [1.40, 0.36], fill: 0.35}}\n"
                    "  - {{name: {0}-1, type: {0}, position: [1.42, 0.66], fill: 0}}\n",
                    target));
    w.settle();
    const Outcome o =
        run(w, fmt::format("(an action (type pouring) (object (an object (type {}))) (source (an "
                           "object (type pitcher))) (amount 200))",
                           target));
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    const PourOutcome& p = *o.checks.pour_outcome;
    EXPECT_NEAR(p.poured_ml, 200, 10);
    expect_the_pour_targets_met(p);
    expect_liquid_conserved(w);
  }
}

// The pot, by both handles: each hand goes to its own handle, both close on it, and the arms
// lift, carry, tilt and set it down together, the base still. 300 of its 600 ml reach the bowl
// through its pouring lip, nothing spilled; the pot is back where it stood.
TEST(PhysicalPour, ThePotIsPouredWithBothHandsIntoABowl) {
  World w = test::scene_from_text(
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n"
      "  - {name: pot-1, type: pot, position: [1.40, 0.80]}\n"
      "  - {name: bowl-1, type: bowl, position: [1.60, 0.45], fill: 0}\n");
  w.settle();
  const Pose before = w.object_pose("pot-1");
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  const Outcome o = perform(
      parse_sexpr("(an action (type pouring) (object (an object (type bowl))) (amount 300))"),
      robot, log);
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  const PourOutcome& p = *o.checks.pour_outcome;
  EXPECT_NEAR(p.poured_ml, 300, 15);
  expect_the_pour_targets_met(p);
  expect_liquid_conserved(w);
  std::set<std::string> closed;
  for (const nlohmann::json& e : log.of_kind("motion"))
    if (e.value("motion", "") == "close-gripper" && e.value("object", "") == "pot-1")
      closed.insert(e.value("arm", ""));
  EXPECT_EQ(closed, (std::set<std::string>{"left", "right"}));
  const Pose after = w.object_pose("pot-1");
  EXPECT_LT(translation_distance(before, after), 0.01);
  EXPECT_LT(rotation_distance(before, after), 0.05);
  EXPECT_TRUE(w.object("pot-1").attached_to.empty());
}

// A short glass (a test's own type: 224 ml to its brim) takes less than the full cup holds: the
// pour stops when it is full (the plans' full_fraction of its cavity), from every side, nothing
// spilled, the rest left in the source. Asked for more than it holds (300 ml of a fuller cup),
// the pour runs over and the verdict sees the spill.
TEST(PhysicalPour, ASmallTargetIsFilledToItsBrimAndTheRestStaysInTheSource) {
  const Knowledge k = test::objects().extended(
      "types:\n"
      "  short-glass:\n"
      "    is-a: container\n"
      "    size: [0.075, 0.075, 0.050]\n"
      "    wall-thickness: 0.003\n"
      "    mass: 0.15\n"
      "    manipulation:\n"
      "      pour:\n"
      "        lip: {front: [-0.0175, 0, 0.05], back: [0.0175, 0, 0.05], left: [0, 0.0175, 0.05],"
      " right: [0, -0.0175, 0.05]}\n",
      "short-glass.yaml");
  const std::string scene =
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n"
      "  - {name: cup-1, type: cup, position: [1.40, 0.40]}\n"
      "  - {name: short-glass-1, type: short-glass, position: [1.40, 0.60], fill: 0}\n";
  const std::string pour =
      "(an action (type pouring) (object (an object (type short-glass))) (source (an object "
      "(type cup)))";
  for (const std::string side : {"front", "left"}) {
    SCOPED_TRACE(side);
    World w = test::scene_from_text(scene, test::model_with(k));
    w.settle();
    const double brim = inner_volume_ml(w.model(), w.object("short-glass-1"));
    const double full = PlanParams{}.full_fraction * brim;
    const Outcome o = run(w, pour + " (side " + side + "))");
    ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
    const PourOutcome& p = *o.checks.pour_outcome;
    ASSERT_LT(brim, p.liquid_ml);  // the target cannot take it all
    EXPECT_NEAR(p.poured_ml, full, 0.05 * full);
    EXPECT_LE(p.poured_ml, brim);
    EXPECT_LE(p.spilled_ml, 1.0);
    EXPECT_NEAR(p.remaining_ml, p.liquid_ml - p.poured_ml - p.spilled_ml, 1e-6);
    expect_liquid_conserved(w);
  }
  std::string fuller = scene;  // 371 ml in the cup, 300 of them asked for
  fuller.replace(fuller.find("position: [1.40, 0.40]}"), 23, "position: [1.40, 0.40], fill: 0.9}");
  World w = test::scene_from_text(fuller, test::model_with(k));
  w.settle();
  const Outcome over = run(w, pour + " (side front) (amount 300))");
  EXPECT_FALSE(over.success);
  EXPECT_EQ(over.failure, "outcome-not-met");
  EXPECT_GT(over.checks.pour_outcome->spilled_ml, 5.0);
  EXPECT_NE(over.detail.find("spilled"), std::string::npos) << over.detail;
}

TEST(PhysicalPour, ALipMisplacedOffTheTargetSpillsAndFails) {
  // A target whose knowledge puts the lip 12 cm from its centre, 8 cm outside its rim.
  const Knowledge k = test::objects().extended(
      "types:\n"
      "  offset-cup:\n"
      "    is-a: cup\n"
      "    manipulation:\n"
      "      pour:\n"
      "        into: true\n"
      "        lip: {front: [-0.12, 0, 0.05], back: [0.12, 0, 0.05], left: [0, 0.12, 0.05],"
      " right: [0, -0.12, 0.05]}\n",
      "offset.yaml");
  std::string scene = test::scene_text("pour-sink");
  scene.replace(scene.find("{name: cup-2, type: cup,"), 24, "{name: cup-2, type: offset-cup,");
  World w = test::scene_from_text(scene, test::model_with(k));
  w.settle();
  const Outcome o = run(w, std::string(kCupPour) + ")");
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.failure, "outcome-not-met");
  const PourOutcome& p = *o.checks.pour_outcome;
  EXPECT_LT(p.poured_ml, 0.05 * p.liquid_ml);
  EXPECT_GT(p.spilled_ml, 0.5 * p.liquid_ml);
  EXPECT_NE(o.detail.find("spilled"), std::string::npos) << o.detail;
  expect_liquid_conserved(w);
}

}  // namespace
}  // namespace cutpour
