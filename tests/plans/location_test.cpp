// The location designators reachable-for and visible-for (issue 12): navigating to where the
// robot reaches or sees an object, and objects within reach from where it stands.
#include <numbers>

#include <gtest/gtest.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

Outcome run(World& w, const std::string& designator) {
  EpisodeLog log([](const std::string&) {});
  SimulatedRobot robot(w, log);
  return perform(parse_sexpr(designator), robot, log);
}

std::vector<std::string> names_of(const World& w, const std::string& object) {
  const WorldState s = w.state();
  std::vector<std::string> out;
  for (const ObjectState& o : matching_objects(parse_sexpr(object), WorldView(w.model(), s)))
    out.push_back(o.name);
  return out;
}

TEST(Locations, NavigatingReachableForStandsWhereThePickingUpNeedsNoOtherPlace) {
  // From the sink to the cup on the island, 2.3 m away.
  World w = test::load_scene("across-the-kitchen");
  w.settle();
  const Outcome o = run(w,
                        "(an action (type navigating) (location (a location (reachable-for pr2) "
                        "(object (an object (name cup-2))))))");
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  ASSERT_TRUE(o.action->navigate().torso);
  EXPECT_NE(o.action->explanations.at("target").find("reachability map"), std::string::npos);
  const BasePose& at = w.robot_state().base;
  EXPECT_LT(translation_distance(planar_pose(at.x, at.y, at.yaw), o.action->navigate().target),
            1e-6);
  // The picking-up, chosen from there, needs no other place.
  EpisodeLog log([](const std::string&) {});
  SimulatedRobot robot(w, log);
  const Placement p = choose_placement(
      validate(parse_sexpr("(an action (type picking-up) (object (an object (name cup-2))))")),
      robot, log);
  EXPECT_TRUE(p.base.isApprox(robot.base(), 1e-9));
}

TEST(Locations, EveryPlaceAroundTheObjectFitsTheBaseTurnedAsItStands) {
  // A campaign scene (seed 1, trial 102): the robot comes from the far side of the island to
  // the bottle at its corner. The places turned toward one arm were tested as if the base
  // were not turned, and the first ones put its corner into the island.
  World w = test::scene_from_text(R"(robot:
  base: {x: -2.2895, y: 4.1245, yaw: -3.0727}
  torso: 0.3
objects:
  - {name: bottle-1, type: bottle, position: [-0.8507, 0.6219], yaw: -0.1190}
  - {name: cup-2, type: cup, position: [-0.8774, 0.8448], yaw: 1.4044, fill: 0}
)");
  const WorldState s = w.state();
  const auto alternatives =
      resolve(validate(parse_sexpr("(an action (type navigating) (location (a location "
                                   "(reachable-for pr2) (object (an object (name bottle-1))))))")),
              WorldView(w.model(), s));
  ASSERT_GE(alternatives.size(), 10u);
  Projection p(w);
  int turned = 0;
  for (const ResolvedAction& a : alternatives) {
    EXPECT_TRUE(p.base_fits(a.navigate().target)) << a.explanations.at("target");
    turned += a.explanations.at("target").find("turned") != std::string::npos;
  }
  EXPECT_GT(turned, 0);
}

TEST(Locations, ReachableForAnArmUsesThatArm) {
  World w = test::load_scene("across-the-kitchen");
  const WorldState s = w.state();
  const auto alternatives =
      resolve(validate(parse_sexpr("(an action (type navigating) (location (a location "
                                   "(reachable-for left) (object (an object (name cup-2))))))")),
              WorldView(w.model(), s));
  ASSERT_FALSE(alternatives.empty());
  for (const ResolvedAction& a : alternatives)
    EXPECT_NE(a.explanations.at("target").find("the left arm reaches"), std::string::npos);
}

TEST(Locations, NavigatingVisibleForSkipsThePlacesFromWhichTheCupIsHidden) {
  // The bottle, cup-2 and cup-1 in a row along the island (campaign trial 648); the robot at
  // the island's end, where the bottle hides cup-2.
  World w = test::scene_from_text(R"(robot:
  base: {x: -0.797, y: 0.0, yaw: 1.5707963}
  torso: 0.3
objects:
  - {name: bottle-1, type: bottle, position: [-0.8532, 0.7779], yaw: -1.8949}
  - {name: cup-2, type: cup, position: [-0.8598, 0.9969], yaw: -2.0178, fill: 0}
  - {name: cup-1, type: cup, position: [-0.8559, 1.2381], yaw: -1.9703}
)");
  w.settle();
  const std::string go =
      "(an action (type navigating) (location (a location (visible-for pr2) "
      "(object (an object (name cup-2))))))";
  const WorldState s = w.state();
  const auto alternatives = resolve(validate(parse_sexpr(go)), WorldView(w.model(), s));
  ASSERT_FALSE(alternatives.empty());
  Projection p(w);
  const NavigateDetails& cheapest = alternatives.front().navigate();
  EXPECT_FALSE(p.sees(cheapest.target, 0.3, {"cup-2"}));  // the premise: hidden from the nearest
  const Outcome o = run(w, go);
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  EXPECT_FALSE(o.action->navigate().target.isApprox(cheapest.target, 1e-6));
  // The live world sees it from there.
  w.point_head_at(w.object_pose("cup-2").translation());
  EXPECT_EQ(w.detect({std::nullopt, std::string("cup-2")}).size(), 1u);
}

TEST(Locations, ObjectsWithinReachAreThoseTheMapReachesFromWhereTheRobotStands) {
  World w = test::load_scene("across-the-kitchen");  // cup-1 at the sink, cup-2 on the island
  const std::string reachable =
      "(an object (type cup) (location (a location (reachable-for pr2))))";
  EXPECT_EQ(names_of(w, reachable), std::vector<std::string>{"cup-1"});
  w.set_base({-0.3, 0.9, std::numbers::pi});  // at the island, facing cup-2
  EXPECT_EQ(names_of(w, reachable), std::vector<std::string>{"cup-2"});
  const Outcome o = run(w,
                        "(an action (type picking-up) (object (an object (type cup) (location "
                        "(a location (reachable-for right))))))");
  EXPECT_TRUE(o.success) << o.failure << ": " << o.detail;
  EXPECT_EQ(o.action->object, "cup-2");
}

/// Picks `object` up and then places it at `location`, in one world.
Outcome pick_and_place(World& w, const std::string& object, const std::string& location) {
  EpisodeLog log([](const std::string&) {});
  SimulatedRobot robot(w, log);
  const std::string it = "(an object (name " + object + "))";
  const Outcome picked =
      perform(parse_sexpr("(an action (type picking-up) (object " + it + "))"), robot, log);
  EXPECT_TRUE(picked.success) << picked.failure << ": " << picked.detail;
  return perform(
      parse_sexpr("(an action (type placing) (object " + it + ") (location " + location + "))"),
      robot, log);
}

AABB footprint_of(const ObjectState& o) {
  AABB f = AABB{-o.size / 2, o.size / 2}.transformed(o.pose);
  f.min.z() = f.max.z() = 0;
  return f;
}

bool upright(const ObjectState& o) {
  return o.pose.linear().col(2).z() > std::cos(2 * std::numbers::pi / 180);
}

TEST(Locations, PlacingOnACounterPutsTheCupUprightInAFreePlace) {
  World w = test::load_scene("pour-sink");  // cup-1, cup-2 and the bottle on the sink counter
  const double water = w.object("cup-1").liquid_ml;
  const Outcome o = pick_and_place(w, "cup-1", "(a location (on (an object (type counter-top))))");
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  const ObjectState cup = w.object("cup-1");
  EXPECT_TRUE(upright(cup));  // the parked hand held it 20 degrees tilted
  EXPECT_EQ(cup.supported_by, "sink-counter");
  EXPECT_NEAR(cup.liquid_ml, water, 1e-9);
  for (const char* other : {"cup-2", "bottle-1"}) {
    const AABB a = footprint_of(cup), b = footprint_of(w.object(other));
    EXPECT_FALSE(a.intersects(b)) << other;
  }
}

TEST(Locations, PlacingNearACupAcrossTheKitchen) {
  // From the sink counter to beside the cup on the island: the robot drives around.
  World w = test::load_scene("across-the-kitchen");
  const double water = w.object("cup-1").liquid_ml;
  const Outcome o = pick_and_place(w, "cup-1",
                                   "(a location (on (an object (name kitchen-island))) (near (an "
                                   "object (name cup-2))))");
  ASSERT_TRUE(o.success) << o.failure << ": " << o.detail;
  const ObjectState cup = w.object("cup-1");
  EXPECT_EQ(cup.supported_by, "kitchen-island");
  EXPECT_TRUE(upright(cup));
  EXPECT_NEAR(cup.liquid_ml, water, 1e-9);
  const Vec3 c2 = w.object("cup-2").pose.translation();
  const double apart =
      std::hypot(cup.pose.translation().x() - c2.x(), cup.pose.translation().y() - c2.y());
  EXPECT_LT(apart, 0.3 + 0.08);   // within the default 0.3 m of cup-2's footprint
  EXPECT_GT(apart, 0.08 + 0.02);  // and not on it
}

TEST(Locations, NoFreePlaceNearWhatIsElsewhereFailsByName) {
  World w = test::load_scene("across-the-kitchen");
  const Outcome o = pick_and_place(w, "cup-2",
                                   "(a location (on (an object (name kitchen-island))) (near (an "
                                   "object (name cup-1))))");  // cup-1 is at the sink
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.failure, "designator-unresolvable");
  EXPECT_NE(o.detail.find("no free place for cup-2"), std::string::npos) << o.detail;
}

TEST(Locations, BadReachableAndVisibleForAreRefusedByName) {
  World w = test::load_scene("across-the-kitchen");
  const WorldState s = w.state();
  const auto error = [&](const std::string& d) -> std::string {
    try {
      resolve(validate(parse_sexpr(d)), WorldView(w.model(), s));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("(an action (type navigating) (location (a location (reachable-for pr3) "
                  "(object (an object (name cup-2))))))"),
            "designator:1:67: reachable-for names the robot (pr2) or an arm (left, right), not "
            "'pr3'");
  EXPECT_EQ(error("(an action (type navigating) (location (a location (visible-for pr2))))"),
            "designator:1:40: a location reachable-for or visible-for needs (object ...): "
            "reachable or visible for what?");
  EXPECT_EQ(error("(an action (type navigating) (location (a location (visible-for pr2) (near "
                  "(an object (name cup-1))) (object (an object (name cup-2))))))"),
            "designator:1:40: a location reachable-for or visible-for is around its object; it "
            "cannot also have near");
  EXPECT_EQ(error("(an action (type detecting) (object (an object (type cup) (location (a "
                  "location (visible-for pr2))))))"),
            "designator:1:69: an object's location cannot take visible-for: it is for navigating "
            "(where the robot is to stand); detecting finds what the camera sees");
}

}  // namespace
}  // namespace cutpour
