#include "cutpour/world/world.hpp"

#include <algorithm>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "world_fixture.hpp"

namespace cutpour {
namespace {

using test::bottom_of;
using test::load_scene;

const char* kSetups[] = {"cut-bread-island",    "cut-bread-sink", "cut-weisswurst-island",
                         "cut-weisswurst-sink", "pour-island",    "pour-sink"};

TEST(World, KitchenSurfacesFromTheDataFile) {
  const World w(test::model());
  ASSERT_EQ(w.surfaces().size(), 2u);
  const auto island = w.surface_below({-1.0, 1.0, 2.0});
  ASSERT_TRUE(island);
  EXPECT_EQ(island->name, "kitchen-island");
  EXPECT_DOUBLE_EQ(island->top, 0.851);
  const auto sink = w.surface_below({1.5, 0.0, 0.9});
  ASSERT_TRUE(sink);
  EXPECT_EQ(sink->name, "sink-counter");
  EXPECT_DOUBLE_EQ(sink->top, 0.85);
  EXPECT_FALSE(w.surface_below({1.5, 0.0, 0.5}));  // below the top
  EXPECT_FALSE(w.surface_below({0.0, 0.0, 2.0}));  // the floor is no work surface
}

// The food and the knife lie on a cutting board (0.025 m thick) on the work surface.
constexpr double kBoardThickness = 0.025;

TEST(World, BreadSettlesOnItsBoardOnTheIslandTop) {
  World w = load_scene("cut-bread-island");
  const Vec3 placed = w.object_pose("bread-1").translation();
  const double t = w.settle();
  EXPECT_LT(t, 1.5);
  const ObjectState bread = w.object("bread-1");
  EXPECT_NEAR(bottom_of(bread), 0.851 + kBoardThickness, 0.003);
  EXPECT_NEAR(bread.pose.translation().x(), placed.x(), 0.005);
  EXPECT_NEAR(bread.pose.translation().y(), placed.y(), 0.005);
  EXPECT_EQ(bread.supported_by, "board-1");
  EXPECT_EQ(w.object("board-1").supported_by, "kitchen-island");
  EXPECT_NEAR(w.sim_time(), t, 1e-12);
}

TEST(World, BreadAndKnifeSettleOnTheBoardAtTheSink) {
  World w = load_scene("cut-bread-sink");
  const double knife_yaw = yaw_of(w.object_pose("big-knife-1"));
  w.settle();
  const ObjectState bread = w.object("bread-1");
  EXPECT_NEAR(bottom_of(bread), 0.85 + kBoardThickness, 0.003);
  EXPECT_EQ(bread.supported_by, "board-1");
  EXPECT_EQ(w.object("board-1").supported_by, "sink-counter");
  const ObjectState knife = w.object("big-knife-1");
  EXPECT_NEAR(bottom_of(knife), 0.85 + kBoardThickness, 0.003);
  EXPECT_EQ(knife.supported_by, "board-1");
  EXPECT_NEAR(yaw_of(knife.pose), knife_yaw, 0.01);  // its handle stays over the board's edge
}

TEST(World, AllSixSetupsLoadSettleAndRestOnTheirSurface) {
  for (const char* name : kSetups) {
    SCOPED_TRACE(name);
    World w = load_scene(name);
    const double t = w.settle();
    EXPECT_LT(t, 2.0);
    const std::string surface =
        std::string(name).find("island") != std::string::npos ? "kitchen-island" : "sink-counter";
    const double top = surface == "kitchen-island" ? 0.851 : 0.85;
    for (const ObjectState& s : w.objects()) {
      SCOPED_TRACE(s.name);
      const bool on_board = s.supported_by == "board-1";
      if (!on_board) {
        EXPECT_EQ(s.supported_by, surface);
      }
      EXPECT_NEAR(bottom_of(s), top + (on_board ? kBoardThickness : 0), 0.003);
      EXPECT_GT(s.pose.linear()(2, 2), 0.999);  // still upright
    }
    // The parked robot at the demo pose touches nothing.
    EXPECT_FALSE(w.check_collisions(CollisionMode::AvoidAll, Arm::Right).colliding())
        << w.check_collisions(CollisionMode::AvoidAll, Arm::Right).first();
  }
}

/// Every object of `w` has its size in `sizes` and stands still and upright on the sink counter.
void expect_upright_on_the_counter_at(const World& w, const std::map<std::string, Vec3>& sizes) {
  for (const ObjectState& s : w.objects()) {
    SCOPED_TRACE(s.name);
    EXPECT_TRUE(s.size.isApprox(sizes.at(s.name), 1e-9)) << s.size.transpose();
    EXPECT_EQ(s.supported_by, "sink-counter");
    EXPECT_NEAR(bottom_of(s), 0.85, 0.003);
    EXPECT_GT(s.pose.linear()(2, 2), 0.999);
    EXPECT_LT(s.linear_velocity.norm(), 0.01);
  }
}

TEST(World, TheCucumberCarrotBaguetteGlassAndBowlLoadAtTheirKnowledgeSizeAndSettle) {
  World w = test::scene_from_text(
      "objects:\n"
      "  - {name: cucumber-1, type: cucumber, position: [1.45, 0.0], yaw: 0.3}\n"
      "  - {name: carrot-1, type: carrot, position: [1.45, 0.3], yaw: -1.2}\n"
      "  - {name: glass-1, type: glass, position: [1.45, 0.6]}\n"
      "  - {name: bowl-1, type: bowl, position: [1.45, 0.9]}\n"
      "  - {name: baguette-1, type: baguette, position: [1.50, 1.25], yaw: 0.0}\n");
  EXPECT_LT(w.settle(), 2.0);
  const std::map<std::string, Vec3> sizes{{"cucumber-1", {0.210, 0.044, 0.044}},
                                          {"carrot-1", {0.180, 0.028, 0.028}},
                                          {"glass-1", {0.075, 0.075, 0.115}},
                                          {"bowl-1", {0.150, 0.150, 0.065}},
                                          {"baguette-1", {0.600, 0.060, 0.055}}};
  expect_upright_on_the_counter_at(w, sizes);
  EXPECT_GT(w.object("glass-1").liquid_ml, 0);  // a source, filled by default
  EXPECT_EQ(w.object("bowl-1").liquid_ml, 0);   // poured into only
}

// The mug, the pitcher and the pot stand upright at their knowledge size; their handles are
// part of their bodies (what is set where a handle is overlaps it).
TEST(World, TheMugPitcherAndPotLoadWithTheirHandlesAndSettle) {
  const std::string objects =
      "objects:\n"
      "  - {name: mug-1, type: mug, position: [1.45, 0.0]}\n"
      "  - {name: pitcher-1, type: pitcher, position: [1.45, 0.35], yaw: 1.2}\n"
      "  - {name: pot-1, type: pot, position: [1.50, 0.80]}\n";
  World w = test::scene_from_text(objects);
  EXPECT_LT(w.settle(), 2.0);
  const std::map<std::string, Vec3> sizes{{"mug-1", {0.082, 0.082, 0.095}},
                                          {"pitcher-1", {0.105, 0.105, 0.195}},
                                          {"pot-1", {0.20, 0.20, 0.11}}};
  expect_upright_on_the_counter_at(w, sizes);
  EXPECT_GT(w.object("mug-1").liquid_ml, 0);  // sources are filled by default
  EXPECT_GT(w.object("pitcher-1").liquid_ml, 0);
  EXPECT_NEAR(w.object("pot-1").liquid_ml, 0.15 * 0.194 * 0.194 * 0.107 * 1e6, 30);
  // The mug's handle reaches from y = -0.041 to -0.076: a box at y -0.06 overlaps it, one at
  // -0.09 does not.
  auto with_box_at = [&](double y) {
    try {
      test::scene_from_text(objects + fmt::format("  - {{name: box-1, type: thing, size: [0.02, "
                                                  "0.02, 0.06], position: [1.45, {}]}}\n",
                                                  y));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(with_box_at(-0.06).find("overlaps"), std::string::npos) << with_box_at(-0.06);
  EXPECT_EQ(with_box_at(-0.09), "no error");
}

// Round foods are ellipsoids (a convex hull of the whole's rings): they stand on the counter at
// their knowledge size, do not roll, weigh their knowledge's mass, and split into pieces whose
// masses are the geometry's share of the whole's.
TEST(World, TheRoundFoodsStandStillAndSplitIntoPiecesOfTheirGeometricMass) {
  World w = test::scene_from_text(
      "objects:\n"
      "  - {name: apple-1, type: apple, position: [1.45, 0.0]}\n"
      "  - {name: tomato-1, type: tomato, position: [1.45, 0.3], yaw: 0.4}\n"
      "  - {name: onion-1, type: onion, position: [1.45, 0.6], yaw: -1.0}\n");
  EXPECT_LT(w.settle(), 2.0);
  const std::map<std::string, std::pair<Vec3, double>> known{
      {"apple-1", {{0.076, 0.076, 0.070}, 0.182}},
      {"tomato-1", {{0.066, 0.066, 0.054}, 0.123}},
      {"onion-1", {{0.064, 0.064, 0.058}, 0.110}}};
  const std::vector<ObjectState> before = w.objects();
  w.step(2.0);
  for (const ObjectState& s : w.objects()) {
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.shape, ShapeKind::Ellipsoid);
    ASSERT_TRUE(s.piece.has_value());
    EXPECT_TRUE(s.piece->turns_freely());
    EXPECT_TRUE(s.size.isApprox(known.at(s.name).first, 1e-9)) << s.size.transpose();
    EXPECT_NEAR(s.mass, known.at(s.name).second, 1e-12);
    EXPECT_EQ(s.supported_by, "sink-counter");
    EXPECT_NEAR(bottom_of(s), 0.85, 0.002);
    const ObjectState& then = *std::find_if(before.begin(), before.end(),
                                            [&](const ObjectState& b) { return b.name == s.name; });
    EXPECT_LT((s.pose.translation() - then.pose.translation()).norm(), 1e-4);  // no roll
    EXPECT_LT(s.angular_velocity.norm(), 0.01);
  }
  // Halved across its y (its footprint is round: it turns to the cut), then a cap off one half.
  const Pose apple = w.object_pose("apple-1");
  w.split_object("apple-1", apple.translation(), apple.linear().col(1), "apple-1-slice-1");
  const ObjectState half = w.object("apple-1"), other = w.object("apple-1-slice-1");
  EXPECT_NEAR(half.mass, 0.091, 1e-9);
  EXPECT_NEAR(other.mass, 0.091, 1e-9);
  EXPECT_NEAR(half.size.x(), 0.038, 1e-9);
  EXPECT_NEAR(std::abs(half.pose.linear().col(0).dot(apple.linear().col(1))), 1, 1e-9);
  EXPECT_GT(other.pose.translation().dot(apple.linear().col(1)),
            half.pose.translation().dot(apple.linear().col(1)));  // the part the normal points to
  ASSERT_NEAR(other.piece->lo, 0, 1e-12);  // [0, a] along the normal, the whole's x
  const Vec3 axis = other.pose.linear().col(0);
  w.split_object("apple-1-slice-1", apple.translation() + 0.028 * axis, axis, "apple-1-slice-2");
  const ObjectState cap = w.object("apple-1-slice-2");
  const double cap_volume =
      std::numbers::pi * 0.038 * 0.035 * 0.01 * 0.01 * (3 * 0.038 - 0.01) / (3 * 0.038 * 0.038);
  EXPECT_NEAR(cap.mass, 0.182 * cap_volume / (4.0 / 3 * std::numbers::pi * 0.038 * 0.038 * 0.035),
              1e-9);
  EXPECT_NEAR(w.object("apple-1-slice-1").mass + cap.mass, 0.091, 1e-9);
  // A scene holds whole objects: a piece is refused by name.
  try {
    to_scene(w.state(), w.model());
    ADD_FAILURE() << "a piece written as a scene";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("piece of a cut apple"), std::string::npos) << e.what();
  }
}

// Halved, an apple's halves roll onto their backs, cut face up; a knife through one of them
// square to the board splits it square to its own z: two wedges of a quarter of the apple each
// (their masses the geometry's), either side of the cut, at rest on the counter.
TEST(World, AHalfLyingCutFaceUpSplitsIntoTwoQuarterWedges) {
  World w =
      test::scene_from_text("objects:\n  - {name: apple-1, type: apple, position: [1.45, 0.0]}\n");
  w.settle();
  const Pose apple = w.object_pose("apple-1");
  w.split_object("apple-1", apple.translation(), apple.linear().col(1), "apple-1-slice-1");
  // The half beyond the cut laid on its back: its x up, its cut face at the top.
  Pose back = apple;
  back.linear() = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix() *
                  w.object_pose("apple-1-slice-1").linear();
  back.translation() = apple.translation() + Vec3(0, 0.12, 0);
  w.set_object_pose("apple-1-slice-1", back);
  w.settle();
  const ObjectState half = w.object("apple-1-slice-1");
  ASSERT_GT(std::abs(half.pose.linear().col(0).z()), 0.99);
  const Vec3 across = half.pose.linear().col(2);  // horizontal, square to its cut face's width
  EXPECT_TRUE(cuts_square_to_z(half, across));
  EXPECT_FALSE(cuts_square_to_z(w.object("apple-1"), w.object_pose("apple-1").linear().col(0)));
  w.split_object("apple-1-slice-1", half.pose.translation(), across, "apple-1-slice-2");
  const ObjectState a = w.object("apple-1-slice-1"), b = w.object("apple-1-slice-2");
  for (const ObjectState* q : {&a, &b}) {
    SCOPED_TRACE(q->name);
    EXPECT_NEAR(q->mass, 0.182 / 4, 1e-9);
    EXPECT_TRUE(q->piece->cut_in_z());
    EXPECT_TRUE(q->pose.linear().isApprox(half.pose.linear(), 1e-12));
    EXPECT_NEAR(q->size.z(), 0.035, 1e-9);  // half the apple's height, now across
  }
  EXPECT_GT(b.pose.translation().dot(across), a.pose.translation().dot(across));
  EXPECT_NEAR((b.pose.translation() - a.pose.translation()).dot(across), 0.035, 1e-9);
  // Cut square to its z again at its far side: refused, a part would be thinner than 1 mm.
  EXPECT_THROW(w.split_object("apple-1-slice-2", b.pose.translation() + 0.0172 * across, across,
                              "apple-1-slice-3"),
               InputError);
  w.step(1.0);
  for (const std::string name : {"apple-1-slice-1", "apple-1-slice-2"}) {
    const ObjectState q = w.object(name);
    EXPECT_EQ(q.supported_by, "sink-counter") << name;
    EXPECT_LT(q.linear_velocity.norm(), 0.01) << name;
  }
}

TEST(World, SettlingIsDeterministicBitForBit) {
  World a = load_scene("pour-sink");
  World b = load_scene("pour-sink");
  a.settle();
  b.settle();
  a.step(0.5);
  b.step(0.5);
  ASSERT_EQ(a.sim_time(), b.sim_time());
  const auto oa = a.objects(), ob = b.objects();
  ASSERT_EQ(oa.size(), ob.size());
  for (size_t i = 0; i < oa.size(); ++i)
    EXPECT_TRUE(oa[i].pose.matrix() == ob[i].pose.matrix()) << oa[i].name;
}

TEST(World, StepUsesWholeFixedStepsAndCarriesTheRest) {
  World w(test::model());
  w.step(0.5 * w.time_step());
  EXPECT_EQ(w.sim_time(), 0.0);
  w.step(0.5 * w.time_step());
  EXPECT_NEAR(w.sim_time(), w.time_step(), 1e-15);
  w.step(1.0);
  EXPECT_NEAR(w.sim_time(), 1.0 + w.time_step(), 1e-9);
  EXPECT_THROW(w.step(std::nan("")), InputError);
  EXPECT_THROW(w.step(-1.0), InputError);
}

TEST(World, RobotStateAndFrames) {
  World w = load_scene("cut-bread-sink");
  const RobotState& s = w.robot_state();
  EXPECT_DOUBLE_EQ(s.base.x, 0.73);
  EXPECT_DOUBLE_EQ(s.joints[w.robot_model().position_index("torso_lift_joint")], 0.3);
  const Pose base = w.link_pose("base_footprint");
  EXPECT_NEAR(base.translation().x(), 0.73, 1e-12);
  EXPECT_NEAR(w.link_pose("base_link").translation().z(), 0.051, 1e-12);

  w.set_base({-0.30, 0.90, M_PI});
  EXPECT_NEAR(w.link_pose("base_footprint").translation().x(), -0.30, 1e-12);
  EXPECT_NEAR(yaw_of(w.link_pose("base_footprint")), M_PI, 1e-9);
  w.set_joint("torso_lift_joint", 0.1);
  EXPECT_DOUBLE_EQ(w.robot_state().joints[w.robot_model().position_index("torso_lift_joint")], 0.1);
  w.set_joint("torso_lift_joint", 5.0);  // clamped into the limits
  EXPECT_DOUBLE_EQ(w.robot_state().joints[w.robot_model().position_index("torso_lift_joint")],
                   0.33);

  const TransformTree tree = w.transform_tree();
  EXPECT_TRUE(tree.lookup("map", "bread-1").isApprox(w.object_pose("bread-1"), 1e-12));
  EXPECT_TRUE(tree.lookup("map", "r_gripper_tool_frame")
                  .isApprox(w.link_pose("r_gripper_tool_frame"), 1e-9));
  EXPECT_TRUE(tree.has("base_footprint"));
  EXPECT_TRUE(tree.has("head_camera_optical_frame"));
  EXPECT_THROW(w.object_pose("nope"), InputError);
  EXPECT_THROW(w.link_pose("nope"), InputError);
  EXPECT_THROW(w.set_joints(JointPositions::Zero(3)), InputError);
  EXPECT_THROW(w.set_base({std::nan(""), 0, 0}), InputError);
}

TEST(World, AddAndRemoveObjects) {
  World w(test::model());
  w.add_object({"cup-9", "cup", make_pose({1.6, 0.0, 0.85 + 0.044}), std::nullopt});
  EXPECT_TRUE(w.has_object("cup-9"));
  EXPECT_THROW(w.add_object({"cup-9", "cup", make_pose({1.6, 0.5, 0.9}), std::nullopt}),
               InputError);
  EXPECT_THROW(w.add_object({"x", "food", make_pose({1.6, 0.5, 0.9}), std::nullopt}),
               InputError);  // abstract
  EXPECT_THROW(w.add_object({"y", "cup", make_pose({1.6, 0.02, 0.9}), std::nullopt}),
               InputError);  // overlap
  w.remove_object("cup-9");
  EXPECT_FALSE(w.has_object("cup-9"));
  EXPECT_THROW(w.remove_object("cup-9"), InputError);
}

TEST(World, ASleepingObjectIsWokenByTheRobotTouchingIt) {
  // A cup on the floor beside the base, left alone until it sleeps; then the base is set over
  // it. Moving the robot no longer wakes every object: the contact must.
  World w(test::model());
  const double height = test::objects().type("cup").size->z();
  w.add_object({"cup-9", "cup", make_pose({0.73, 0.2, height / 2 + 0.001}), std::nullopt});
  w.step(3.0);
  const Pose rested = w.object_pose("cup-9");
  w.step(0.5);
  EXPECT_EQ(w.object_pose("cup-9").matrix(), rested.matrix()) << "asleep: not moved at all";
  w.set_base({0.73, 0.48, 0.0});
  ASSERT_TRUE(w.check_collisions(CollisionMode::AvoidAll, Arm::Right).colliding());
  w.step(0.5);
  EXPECT_GT(translation_distance(w.object_pose("cup-9"), rested), 0.01)
      << "the base pushed the cup";
}

TEST(World, LiquidStandingBySleepsWhileAnotherContainerMoves) {
  // The bottle's liquid is 40 cm from cup-1's: lifting cup-1 steps its liquid only.
  World w = load_scene("pour-sink");
  w.settle(2.0);
  w.step(1.0);  // until the rigid bodies sleep (Bullet: 2 s at rest) and the liquid with them
  const auto inside = [&](const std::string& name) {
    const ObjectState o = w.object(name);
    std::vector<size_t> at;
    const LiquidState s = w.liquid();
    for (size_t i = 0; i < s.positions.size(); ++i)
      if (translation_distance(o.pose, make_pose(s.positions[i])) < 0.1) at.push_back(i);
    return at;
  };
  const std::vector<size_t> bottle = inside("bottle-1"), cup = inside("cup-1");
  ASSERT_FALSE(bottle.empty());
  ASSERT_FALSE(cup.empty());
  const LiquidState before = w.liquid();
  const double cup_ml = w.object("cup-1").liquid_ml;
  for (int k = 0; k < 30; ++k) {
    w.set_object_pose("cup-1", w.object_pose("cup-1") * make_pose(Vec3(0, 0, 0.002)));
    w.step(1.0 / 60);
  }
  const LiquidState after = w.liquid();
  for (const size_t i : bottle) EXPECT_EQ(after.positions[i], before.positions[i]) << i;
  size_t moved = 0;
  for (const size_t i : cup) moved += after.positions[i] != before.positions[i];
  EXPECT_EQ(moved, cup.size());
  EXPECT_EQ(w.object("cup-1").liquid_ml, cup_ml);  // carried along, nothing lost
}

TEST(World, LiquidStandingBySleepsWhileACarriedContainerPassesClose) {
  // cup-1 is lifted 10 cm and carried until its side is 12 cm from the bottle: near enough to
  // be one of the bottle liquid's colliders, too far to touch the liquid within a step, and its
  // liquid too far to join the bottle's island (islands may join up to 14 cm apart). The bottle's
  // liquid sleeps through it (it did not when any moving body within 15 cm woke it).
  World w = load_scene("pour-sink");
  w.settle(2.0);
  w.step(1.0);
  std::vector<size_t> bottle;
  const LiquidState before = w.liquid();
  for (size_t i = 0; i < before.positions.size(); ++i)
    if (translation_distance(w.object("bottle-1").pose, make_pose(before.positions[i])) < 0.1)
      bottle.push_back(i);
  ASSERT_FALSE(bottle.empty());
  // Set along a path from where it stood (it falls a little within each step: never more).
  const Pose start = w.object_pose("cup-1");
  Vec3 at = Vec3::Zero();
  const auto carry = [&](const Vec3& by, int steps) {
    for (int k = 0; k < steps; ++k) {
      at += by / steps;
      w.set_object_pose("cup-1", make_pose(at) * start);
      w.step(1.0 / 60);
    }
  };
  carry(Vec3(0, 0, 0.12), 60);
  const double side_gap = 0.12, cup_half = w.object("cup-1").size.y() / 2;
  const double bottle_side =
      w.object("bottle-1").pose.translation().y() - w.object("bottle-1").size.y() / 2;
  carry(Vec3(0, bottle_side - side_gap - cup_half - start.translation().y(), 0), 135);
  const LiquidState after = w.liquid();
  for (const size_t i : bottle) EXPECT_EQ(after.positions[i], before.positions[i]) << i;
  EXPECT_NEAR(
      w.object("cup-1").liquid_ml,
      before.ml_per_particle() * static_cast<double>(before.positions.size() - bottle.size()), 1e-6)
      << "cup-1's liquid carried along, nothing spilled";
}

}  // namespace
}  // namespace cutpour
