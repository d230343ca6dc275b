// Issue 8: every property of a designator means what it says, numbers are bounded, the
// thesis' examples and rules resolve as in the thesis, and what cannot be grasped is refused
// before any motion.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

// No physics: states from scenes (test::SceneState), as reasoning reads them.
using test::SceneState;

std::vector<std::string> names_matching(const SceneState& w, const std::string& object) {
  std::vector<std::string> names;
  for (const ObjectState& o : matching_objects(parse_sexpr(object), w.view()))
    names.push_back(o.name);
  return names;
}

std::vector<ResolvedAction> resolve(const Designator& d, const SceneState& w) {
  return cutpour::resolve(d, w.view());
}

std::string failure_text(const SceneState& w, const std::string& action) {
  try {
    resolve(parse_sexpr(action), w);
  } catch (const Failure& f) {
    return f.what();
  }
  return "no failure";
}

using Names = std::vector<std::string>;

TEST(DesignatorMeaning, EveryObjectPropertyConstrainsTheMatch) {
  SceneState w = test::scene_state("pour-sink");  // cup-1, cup-2 and bottle-1 at the sink
  EXPECT_EQ(names_matching(w, "(an object (name cup-2))"), Names{"cup-2"});  // no type needed
  EXPECT_EQ(names_matching(w, "(an object (type cup) (name \"cup-2\"))"), Names{"cup-2"});
  EXPECT_EQ(names_matching(w, "(an object (type container) (colour green))"), Names{"bottle-1"});
  EXPECT_TRUE(names_matching(w, "(an object (type cup) (colour green))").empty());
  EXPECT_EQ(names_matching(w, "(an object (type container) (pose (1.4 0.4 0.9)))"), Names{"cup-1"});
  EXPECT_TRUE(names_matching(w, "(an object (type container) (pose (5 5 5)))").empty());
  EXPECT_EQ(names_matching(w,
                           "(an object (type bottle) (location (a location (on (an object "
                           "(name sink-counter))))))"),
            Names{"bottle-1"});
  EXPECT_EQ(names_matching(w,
                           "(an object (type cup) (location (a location (on (an object (type "
                           "counter-top))))))")
                .size(),
            2u);
  EXPECT_TRUE(names_matching(w,
                             "(an object (type cup) (location (a location (on (an object "
                             "(name kitchen-island))))))")
                  .empty());
  EXPECT_EQ(names_matching(w,
                           "(an object (type container) (location (a location (pose (1.4 0.8 "
                           "0.95)))))"),
            Names{"bottle-1"});
}

TEST(DesignatorMeaning, ObjectsOnObjectsAreOnWhatTheyRestOn) {
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: bread-1, type: bread, position: [1.40, 0.60]}
  - {name: weisswurst-1, type: weisswurst, position: [1.40, 0.60, 0.932]}
  - {name: cup-1, type: cup, position: [1.40, 1.0]}
)");
  ASSERT_EQ(w.view().object("weisswurst-1").supported_by, "bread-1");
  EXPECT_EQ(names_matching(w,
                           "(an object (type food) (location (a location (on (an object "
                           "(type bread))))))"),
            Names{"weisswurst-1"});
  EXPECT_EQ(names_matching(w,
                           "(an object (type food) (location (a location (on (an object "
                           "(type counter-top))))))"),
            (Names{"bread-1", "weisswurst-1"}));
  EXPECT_TRUE(names_matching(w,
                             "(an object (type food) (location (a location (on (an object "
                             "(type cup))))))")
                  .empty());
}

TEST(DesignatorMeaning, NearIsWithinTheDistanceOfTheOthersFootprintNearestFirst) {
  // pour-sink: cup-1 at y 0.40, cup-2 at 0.60, bottle-1 at 0.80, all at x 1.40.
  SceneState w = test::scene_state("pour-sink");
  const auto near = [&](const std::string& what, const std::string& rest) {
    return names_matching(w, "(an object (type " + what +
                                 ") (location (a location (near (an object " + rest + ")))))");
  };
  EXPECT_EQ(near("cup", "(name bottle-1)"), Names{"cup-2"});  // 0.2 m apart, within 0.3
  EXPECT_EQ(names_matching(w,
                           "(an object (type cup) (location (a location (near (an object (name "
                           "bottle-1))) (distance 0.5))))"),
            (Names{"cup-2", "cup-1"}));  // nearest first
  EXPECT_TRUE(names_matching(w,
                             "(an object (type cup) (location (a location (near (an object (name "
                             "bottle-1))) (distance 0.05))))")
                  .empty());
  // Never near itself: the other cup only.
  EXPECT_EQ(near("cup", "(name cup-2)"), Names{"cup-1"});
  // Near a kitchen body: every container at the sink counter, none at the island.
  EXPECT_EQ(near("container", "(name sink-counter)").size(), 3u);
  EXPECT_TRUE(near("container", "(name kitchen-island)").empty());
  // A distance without near says so.
  EXPECT_THROW(names_matching(w, "(an object (type cup) (location (a location (distance 0.2))))"),
               InputError);
}

TEST(DesignatorMeaning, NavigatingNearSomethingFacesItFromAFreeSideNearestFirst) {
  SceneState w = test::scene_state("pour-sink");  // the robot at the sink, (0.73, 0.60)
  const std::vector<ResolvedAction> island = resolve(
      parse_sexpr("(an action (type navigating) (location (a location (near (an object (name "
                  "kitchen-island))))))"),
      w);
  ASSERT_EQ(island.size(), 4u);  // all four sides of the island are free
  // The nearest: its +x side, 0.55 m from its edge at x -0.67, facing -x.
  const Pose& first = island.front().navigate().target;
  EXPECT_NEAR(first.translation().x(), -0.67 + 0.55, 1e-9);
  EXPECT_NEAR(std::abs(yaw_of(first)), std::numbers::pi, 1e-9);
  // Near an object on the sink counter: only from the counter's free side, in front of it.
  const std::vector<ResolvedAction> cup = resolve(
      parse_sexpr("(an action (type navigating) (location (a location (near (an object (name "
                  "cup-2))))))"),
      w);
  ASSERT_EQ(cup.size(), 1u);
  EXPECT_NEAR(cup.front().navigate().target.translation().x(), 1.40 - 0.04 - 0.55, 1e-3);
  // No room on any side: refused by name before anything moves.
  EXPECT_NE(failure_text(w,
                         "(an action (type navigating) (location (a location (near (an object "
                         "(name sink-wall))) (distance 0))))")
                .find("navigation-pose-unreachable"),
            std::string::npos);
}

TEST(DesignatorMeaning, AThingThatIsNotThereIsNowhereToBeFound) {
  SceneState w = test::scene_state("cut-bread-sink");
  EXPECT_NE(failure_text(w,
                         "(an action (type cutting) (object (an object (type bread) (pose (5 5 "
                         "5)))))")
                .find("object-nowhere-to-be-found"),
            std::string::npos);
  EXPECT_NE(failure_text(w,
                         "(an action (type cutting) (object (an object (type bread) (location "
                         "(a location (on (an object (name kitchen-island))))))))")
                .find("object-nowhere-to-be-found"),
            std::string::npos);
}

TEST(DesignatorMeaning, TheThesisSlicingPositionResolvesAsInTheThesis) {
  SceneState w = test::scene_state("cut-bread-sink");
  const auto a = resolve(parse_sexpr("(an action (type slicing) (object (an object (type bread))) "
                                     "(arm right) (grasp left-top))"),
                         w);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.front().type, ActionType::Cutting);
  EXPECT_EQ(a.front().arm, Arm::Right);
  EXPECT_EQ(a.front().cut().holding_arm, Arm::Left);
  EXPECT_EQ(a.front().grasp, "handle");  // the knife's grasp comes from its knowledge
  EXPECT_TRUE(a.front().explanations.count("slice_position"));
  // right-top without an arm: the left hand cuts; with the right arm it is refused, with why.
  EXPECT_EQ(resolve(parse_sexpr("(an action (type slicing) (object (an object (type bread))) "
                                "(grasp right-top))"),
                    w)
                .front()
                .arm,
            Arm::Left);
  EXPECT_NE(failure_text(w,
                         "(an action (type slicing) (object (an object (type bread))) (arm "
                         "right) (grasp right-top))")
                .find("the right hand cannot cut there"),
            std::string::npos);
}

TEST(DesignatorMeaning, GraspsThatCannotBeMadeAreRefusedWithThePhysicalReason) {
  // A knife lying flat on the counter: the grasps it cuts in close the fingers across the
  // blade's thickness, so the lower finger would be in the counter.
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45], yaw: 0.0}
)");
  EXPECT_NE(failure_text(w,
                         "(an action (type picking-up) (object (an object (type big-knife))) "
                         "(grasp front))")
                .find("the front grasp of big-knife-1 would put a finger 0.01 m into sink-counter"),
            std::string::npos);
  // The pinch from above across the handle keeps the fingertips over the counter: it takes it.
  EXPECT_EQ(resolve(parse_sexpr("(an action (type picking-up) (object (an object (type "
                                "big-knife))))"),
                    w)
                .front()
                .grasp,
            "top");
  // Lying wholly on the cutting board, the lower finger would be in the board.
  SceneState on_board = test::scene_state_from_text(R"(
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.52, 0.50, 0.877], yaw: 0.0}
)");
  EXPECT_NE(
      failure_text(on_board,
                   "(an action (type picking-up) (object (an object (type big-knife))) (grasp "
                   "front))")
          .find("the front grasp of big-knife-1 would put a finger 0.01 m into board-1"),
      std::string::npos);
  // On the cutting board with its handle over the board's front edge, as the cutting scenes lay
  // it, the lower finger goes under the handle: the same grasp can be made.
  const auto front = resolve(parse_sexpr("(an action (type picking-up) (object (an object (type "
                                         "big-knife))) (grasp front))"),
                             test::scene_state("cut-bread-sink"));
  ASSERT_FALSE(front.empty());
  EXPECT_EQ(front.front().grasp, "front");
  SceneState cups = test::scene_state("pour-sink");
  // The thesis' cup-back grasp is known and can be made; reaching round the cup is the plan's
  // problem, not the grasp's.
  const auto back = resolve(
      parse_sexpr("(an action (type picking-up) (object (an object (name cup-2))) (grasp back))"),
      cups);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.front().grasp, "back");
}

TEST(DesignatorMeaning, AContainerWiderThanTheGripperOpensIsRefusedAtResolve) {
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: cup-1, type: cup, position: [1.40, 0.40], size: [0.12, 0.12, 0.088]}
  - {name: cup-2, type: cup, position: [1.40, 0.65]}
)");
  const std::string why = failure_text(
      w,
      "(an action (type pouring) (object (an object (name cup-2))) (source (an object (name "
      "cup-1))))");
  EXPECT_NE(why.find("designator-unresolvable"), std::string::npos) << why;
  EXPECT_NE(why.find("cup-1 is 0.12 m across the fingers"), std::string::npos) << why;
  EXPECT_NE(why.find("the gripper opens only 0.09 m"), std::string::npos) << why;
  EXPECT_NE(failure_text(w, "(an action (type picking-up) (object (an object (name cup-1))))")
                .find("across the fingers"),
            std::string::npos);
}

TEST(DesignatorMeaning, TheHoldScalesWithTheFoodAndLiesOnIt) {
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: -1.5707963, size: [0.12, 0.097, 0.065]}
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}
)");  // as cut-bread-sink, the loaf shorter
  const auto a =
      resolve(parse_sexpr("(an action (type cutting) (object (an object (type bread))))"), w);
  ASSERT_FALSE(a.empty());
  const Pose hold = a.front().segment(Phase::Hold)->poses.front();
  const Vec3 in_bread = w.view().object_pose("bread-1").inverse() * hold.translation();
  // 0.10 m for the 0.262 m loaf, scaled: 0.046 m; the pads (0.012 m) stay on the 0.06 m half.
  EXPECT_NEAR(std::abs(in_bread.x()), 0.10 * 0.12 / 0.262, 1e-6);
  EXPECT_LE(std::abs(in_bread.x()) + 0.012, 0.06);
  EXPECT_GT(a.front().cut().slice_count, 0);
}

TEST(DesignatorMeaning, AGivenHoldOffsetPutsTheHandThereAndLeavesFewerSlices) {
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: -1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}
)");  // cut-bread-sink
  const std::string cut = "(an action (type cutting) (object (an object (type bread)))";
  const auto usual = resolve(parse_sexpr(cut + ")"), w);
  const auto middle = resolve(parse_sexpr(cut + " (hold-offset 0))"), w);
  const auto beyond = resolve(parse_sexpr(cut + " (hold-offset 0.5))"), w);
  ASSERT_FALSE(usual.empty() || middle.empty() || beyond.empty());
  const auto hold_along = [&](const ResolvedAction& a) {
    return std::abs((w.view().object_pose("bread-1").inverse() *
                     a.segment(Phase::Hold)->poses.front().translation())
                        .x());
  };
  EXPECT_NEAR(hold_along(usual.front()), 0.10, 1e-6);
  EXPECT_NEAR(hold_along(middle.front()), 0.0, 1e-6);
  // Beyond the loaf's end it is kept on the loaf: its 0.131 m half less the pads' 0.012 m.
  EXPECT_NEAR(hold_along(beyond.front()), 0.262 / 2 - 0.012, 1e-6);
  // Held at the middle, the slices stop short of it: fewer, and none under the hand.
  EXPECT_GT(middle.front().cut().slice_count, 0);
  EXPECT_LT(middle.front().cut().slice_count, usual.front().cut().slice_count);
  EXPECT_NE(middle.front().explanations.at("hold_position").find("the designator gives"),
            std::string::npos);
}

TEST(DesignatorMeaning, TheThesisCutRuleReproducesTheThesisCounts) {
  const Knowledge k = test::objects().extended(R"(
types:
  thesis-bread: {is-a: bread, manipulation: {cut: {rule: thesis}}}
  thesis-weisswurst: {is-a: weisswurst, manipulation: {cut: {rule: thesis}}}
)",
                                               "thesis.yaml");
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: thesis-bread, position: [1.50, 0.64, 0.909], yaw: -1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}
  - {name: board-2, type: cutting-board, position: [1.50, 1.05], yaw: 1.5707963}
  - {name: weisswurst-1, type: thesis-weisswurst, position: [1.50, 1.05, 0.892], yaw: -1.5707963}
)",  // as cut-bread-sink, a second board with the weisswurst beside it
                                             test::model_with(k));
  const auto bread = resolve(parse_sexpr("(an action (type cutting) (object (an object (type "
                                         "thesis-bread))))"),
                             w);
  EXPECT_EQ(bread.front().cut().thesis_slices, 13);  // N = round(0.262 / 0.02)
  EXPECT_EQ(bread.front().cut().slice_count, 11);    // the first cut and N - 3 more
  const auto wurst = resolve(parse_sexpr("(an action (type cutting) (object (an object (type "
                                         "thesis-weisswurst))) (tool (an object (type "
                                         "big-knife))))"),
                             w);
  EXPECT_EQ(wurst.front().cut().thesis_slices, 6);  // round(0.110 / 0.02) = round(5.5)
  EXPECT_EQ(wurst.front().cut().slice_count, 4);
  // The default rule keeps the knife clear of the holding hand: fewer cuts, of 0.02 m.
  SceneState plain = test::scene_state("cut-bread-sink");
  EXPECT_EQ(
      resolve(parse_sexpr("(an action (type cutting) (object (an object (type bread))))"), plain)
          .front()
          .cut()
          .slice_count,
      9);
}

TEST(DesignatorMeaning, APlanWithTooManyCutsIsRefused) {
  SceneState w = test::scene_state_from_text(R"(
objects:
  - {name: bread-1, type: bread, position: [1.40, 0.60], yaw: -1.5707963, size: [0.6, 0.097, 0.065]}
  - {name: big-knife-1, type: big-knife, position: [1.55, 1.1], yaw: 1.5707963}
)");
  const std::string why = failure_text(
      w, "(an action (type cutting) (object (an object (type bread))) (slice-thickness 0.002))");
  EXPECT_NE(why.find("a plan has at most 100 cuts"), std::string::npos) << why;
}

}  // namespace
}  // namespace cutpour
