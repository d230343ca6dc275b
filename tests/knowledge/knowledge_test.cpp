#include "cutpour/knowledge/knowledge.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/shapes.hpp"

namespace cutpour {
namespace {

const Knowledge& objects() {
  static const Knowledge k = Knowledge::from_yaml_file(default_knowledge_path());
  return k;
}

std::string error_of(const std::string& text) {
  try {
    Knowledge::from_yaml_string(text, "k.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Knowledge, TheShapeNames) {
  EXPECT_EQ(kShapeNames.list(), "box, cylinder, container, slotted or ellipsoid");
}

TEST(Knowledge, ThesisObjectsHaveTheirSizesAndShapes) {
  const ObjectType& bread = objects().type("bread");
  ASSERT_TRUE(bread.size);
  EXPECT_DOUBLE_EQ(bread.size->x(), 0.262);
  EXPECT_DOUBLE_EQ(bread.size->y(), 0.097);
  EXPECT_DOUBLE_EQ(bread.size->z(), 0.065);
  EXPECT_EQ(bread.shape, ShapeKind::Box);
  EXPECT_DOUBLE_EQ(bread.mass, 0.2);
  EXPECT_DOUBLE_EQ(objects().type("big-knife").size->x(), 0.372);  // lying flat, x along it
  EXPECT_EQ(objects().type("cup").shape, ShapeKind::Container);    // inherited from container
  EXPECT_EQ(objects().type("bottle").shape, ShapeKind::Container);
  EXPECT_DOUBLE_EQ(objects().type("cup").wall_thickness, 0.005);
  EXPECT_FALSE(objects().type("food").size);  // abstract
  EXPECT_TRUE(objects().type("cup").colour);
}

TEST(Knowledge, HierarchyMatchesAncestors) {
  EXPECT_TRUE(objects().is_a("bread", "food"));
  EXPECT_TRUE(objects().is_a("bread", "thing"));
  EXPECT_TRUE(objects().is_a("bread", "bread"));
  EXPECT_TRUE(objects().is_a("cup", "container"));
  EXPECT_TRUE(objects().is_a("bottle", "container"));
  EXPECT_TRUE(objects().is_a("knife", "cutlery"));
  EXPECT_TRUE(objects().is_a("big-knife", "cutlery"));
  EXPECT_FALSE(objects().is_a("big-knife", "knife"));
  EXPECT_FALSE(objects().is_a("bread", "container"));
  EXPECT_FALSE(objects().is_a("food", "bread"));
  EXPECT_EQ(objects().lineage("weisswurst"),
            (std::vector<std::string>{"weisswurst", "food", "thing"}));
  EXPECT_THROW(objects().is_a("bread", "spaceship"), InputError);
}

TEST(Knowledge, ExtendedAddsTypesAndKeepsTheOriginal) {
  const Knowledge more = objects().extended(
      "types:\n  zucchini: {is-a: food, size: [0.2, 0.04, 0.04], mass: 0.3}\n", "more.yaml");
  EXPECT_TRUE(more.is_a("zucchini", "food"));
  EXPECT_DOUBLE_EQ(more.type("zucchini").mass, 0.3);
  EXPECT_FALSE(objects().has("zucchini"));
  try {
    objects().extended("types:\n  bread: {is-a: food}\n", "more.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'bread' is already defined"), std::string::npos);
  }
}

TEST(Knowledge, ParentsMayComeLaterAndManipulationIsInherited) {
  const Knowledge k = Knowledge::from_yaml_string(
      "types:\n"
      "  pot: {is-a: container, size: [0.3, 0.2, 0.15], manipulation: {effort: 30}}\n"
      "  container:\n"
      "    shape: container\n"
      "    manipulation:\n"
      "      opening: 0.08\n"
      "      grasps: {front: {position: [-0.01, 0, 0], approach: [1, 0, 0], up: [0, 0, 1]}}\n",
      "k.yaml");
  EXPECT_EQ(k.type("pot").shape, ShapeKind::Container);
  EXPECT_DOUBLE_EQ(k.type("pot").manipulation.effort, 30);
  EXPECT_DOUBLE_EQ(k.type("pot").manipulation.opening, 0.08);  // from container
  ASSERT_NE(k.type("pot").manipulation.grasp("front"), nullptr);
  EXPECT_TRUE(
      k.type("pot").manipulation.grasp("front")->pose().translation().isApprox(Vec3(-0.01, 0, 0)));
  EXPECT_DOUBLE_EQ(k.type("container").manipulation.effort, 50);  // the default
}

TEST(Knowledge, TheShippedManipulationKnowledge) {
  const Knowledge k = objects();
  EXPECT_EQ(k.type("bread").manipulation.cut->tools, std::vector<std::string>{"big-knife"});
  EXPECT_TRUE(k.type("bread").manipulation.hold->press);
  EXPECT_FALSE(k.type("weisswurst").manipulation.hold->press);
  EXPECT_TRUE(k.type("knife").manipulation.grasp_in_object_frame);  // from cutlery
  EXPECT_TRUE(k.type("big-knife").manipulation.edge.has_value());
  ASSERT_TRUE(k.type("cup").manipulation.pour.has_value());
  EXPECT_EQ(k.type("cup").manipulation.pour->lip.size(), 4u);
  EXPECT_DOUBLE_EQ(k.type("bottle").manipulation.pour->tilt_angle_deg, 100);
  EXPECT_TRUE(k.type("bottle").manipulation.pour->from);
}

TEST(Knowledge, BadManipulationEntriesNameFileLineAndValue) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string m = error_of("types:\n  a:\n    manipulation: {frobnicate: 1}\n");
  EXPECT_TRUE(has(m, "k.yaml:3:") && has(m, "frobnicate")) << m;
  m = error_of("types:\n  a:\n    manipulation:\n      hold: {offset: 0.1, mode: squeeze}\n");
  EXPECT_TRUE(has(m, "k.yaml:4:") && has(m, "squeeze")) << m;
  m = error_of(
      "types:\n  a:\n    manipulation:\n      grasps: {g: {position: [0, 0, 0], approach: [1, 0, "
      "0], up: [1, 0, 0]}}\n");
  EXPECT_TRUE(has(m, "orthogonal")) << m;
  m = error_of("types:\n  a:\n    manipulation:\n      cut: {tools: [], thickness: 0.02}\n");
  EXPECT_TRUE(has(m, "at least one tool")) << m;
  m = error_of("types:\n  a:\n    manipulation:\n      cut: {tools: [knife], technique: dicing}\n");
  EXPECT_TRUE(has(m, "k.yaml:4:") && has(m, "slicing, halving or quartering, got 'dicing'")) << m;
  m = error_of("types:\n  a:\n    manipulation:\n      cut: {tools: [knife], stroke: hack}\n");
  EXPECT_TRUE(has(m, "k.yaml:4:") && has(m, "press or sawing, got 'hack'")) << m;
  m = error_of("types:\n  a:\n    manipulation:\n      cut: {tools: [knife], saw-passes: 2.5}\n");
  EXPECT_TRUE(has(m, "k.yaml:4:") && has(m, "saw-passes")) << m;
  m = error_of(
      "types:\n  a:\n    manipulation:\n      pour: {into: true, lip: {up: [0, 0.02, 0.06]}}\n");
  EXPECT_TRUE(has(m, "k.yaml:4:") && has(m, "up")) << m;
  m = error_of("types:\n  a:\n    manipulation: {opening: .nan}\n");
  EXPECT_TRUE(has(m, "k.yaml:3:")) << m;
}

TEST(Knowledge, BadFilesNameFileLineAndValue) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string m = error_of("types:\n  a: {is-a: nothing}\n");
  EXPECT_TRUE(has(m, "k.yaml:2:") && has(m, "'nothing'")) << m;
  m = error_of("types:\n  a: {is-a: b}\n  b: {is-a: a}\n");
  EXPECT_TRUE(has(m, "cycle")) << m;
  m = error_of("types:\n  a: {size: [0.1, 0.0, 0.1]}\n");
  EXPECT_TRUE(has(m, "k.yaml:2:") && has(m, "size 0.0")) << m;
  m = error_of("types:\n  a:\n    size: [0.1, 6, 0.1]\n");
  EXPECT_TRUE(has(m, "k.yaml:3:") && has(m, "size 6")) << m;
  m = error_of("types:\n  a: {size: [.nan, 0.1, 0.1]}\n");
  EXPECT_TRUE(has(m, "k.yaml:2:") && has(m, ".nan")) << m;
  m = error_of("types:\n  a: {colour: red}\n");
  EXPECT_TRUE(has(m, "k.yaml:2:") && has(m, "colour")) << m;
  m = error_of("types:\n  a: {weight: 3}\n");
  EXPECT_TRUE(has(m, "k.yaml:2:") && has(m, "unknown key 'weight'")) << m;
  m = error_of("types:\n  a: {shape: sphere}\n");
  EXPECT_TRUE(has(m, "'sphere'")) << m;
  m = error_of("types:\n  a: {size: [0.1, 0.1, 0.1]\n");
  EXPECT_TRUE(has(m, "k.yaml:") && has(m, "malformed YAML")) << m;
  m = error_of("types:\n  a: {mass: -1}\n");
  EXPECT_TRUE(has(m, "mass = -1")) << m;
  m = error_of("things: {}\n");
  EXPECT_TRUE(has(m, "k.yaml:1:") && has(m, "'things'")) << m;
  m = error_of("types:\n  a: {shape: container, size: [0.01, 0.1, 0.1], wall-thickness: 0.01}\n");
  EXPECT_TRUE(has(m, "wall-thickness")) << m;
  EXPECT_THROW(Knowledge::from_yaml_file("/nonexistent/k.yaml"), InputError);
}

// The mug and the pitcher have one handle, the pot two (named); each handle is a box against
// its wall, and bad handles name their file, line and value.
TEST(Knowledge, HandlesStandOutOfTheirWallsAndBadOnesAreNamed) {
  const ObjectType& mug = objects().type("mug");
  ASSERT_EQ(mug.handles.size(), 1u);
  EXPECT_EQ(mug.handles[0].name, "handle");
  const std::vector<BoxPart> parts = handle_parts(*mug.size, mug.handles);
  ASSERT_EQ(parts.size(), 1u);
  // On the -y side: from the wall at y = -0.041 out to -0.076; 1.2 cm along x, 6.5 cm tall.
  EXPECT_TRUE(parts[0].centre.isApprox(Vec3(0, -0.041 - 0.0175, 0.005), 1e-9))
      << parts[0].centre.transpose();
  EXPECT_TRUE(parts[0].extent.isApprox(Vec3(0.012, 0.035, 0.065), 1e-9))
      << parts[0].extent.transpose();
  EXPECT_EQ(objects().type("pitcher").handles.size(), 1u);
  const ObjectType& pot = objects().type("pot");
  ASSERT_EQ(pot.handles.size(), 2u);
  EXPECT_EQ(pot.handles[0].name, "left-handle");
  EXPECT_EQ(pot.handles[1].name, "right-handle");
  EXPECT_TRUE(pot.manipulation.pour->from);
  EXPECT_EQ(pot.manipulation.pour->hands, 2);  // one hand on each handle
  const std::string two_hands =
      "types:\n  a:\n    shape: container\n    size: [0.2, 0.2, 0.1]\n"
      "    manipulation: {pour: {from: true, hands: 2}}\n";
  EXPECT_EQ(error_of(two_hands + "    handles: [{side: +y, size: [0.04, 0.06, 0.015]}]\n"),
            "k.yaml:5: type 'a' is poured with 2 hands but has not two handles on opposite sides "
            "(it has 1)");
  EXPECT_EQ(error_of("types:\n  a:\n    shape: container\n    size: [0.2, 0.2, 0.1]\n"
                     "    manipulation: {pour: {from: true, hands: 1.5}}\n"),
            "k.yaml:5: pour hands must be 1 or 2, got 1.5");

  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  const std::string container = "types:\n  a:\n    shape: container\n    size: [0.1, 0.1, 0.1]\n";
  std::string m = error_of(container + "    handles: [{side: up, size: [0.03, 0.01, 0.05]}]\n");
  EXPECT_TRUE(has(m, "k.yaml:5:") && has(m, "handle side 'up'")) << m;
  m = error_of(container + "    handles: [{side: +x, size: [0.03, 0.001, 0.05]}]\n");
  EXPECT_TRUE(has(m, "k.yaml:5:") && has(m, "0.001")) << m;
  m = error_of(container + "    handles: [{side: +x, size: [0.03, 0.01, 0.08], z: 0.02}]\n");
  EXPECT_TRUE(has(m, "reaches past the body's 0.1 m height")) << m;
  m = error_of(container +
               "    handles: [{side: +x, size: [0.03, 0.01, 0.05]}, {side: -x, "
               "size: [0.03, 0.01, 0.05]}]\n");
  EXPECT_TRUE(has(m, "two handles named 'handle'")) << m;
  m = error_of(
      "types:\n  a:\n    size: [0.1, 0.1, 0.1]\n    handles: [{side: +x, size: [0.03, "
      "0.01, 0.05]}]\n");
  EXPECT_TRUE(has(m, "handles go with shape container")) << m;
  m = error_of(container + "    handles: [{side: +x}]\n");
  EXPECT_TRUE(has(m, "k.yaml:5:") && has(m, "size")) << m;
}

TEST(Knowledge, ASpoutIsANotchInOneWallAndBadOnesAreNamed) {
  const ObjectType& pitcher = objects().type("pitcher");
  ASSERT_TRUE(pitcher.spout.present());
  EXPECT_EQ(pitcher.spout.side, Vec3::UnitY());  // opposite the handle
  // The +y wall below the notch and its two pieces either side: 5 + 2 boxes, and a point in the
  // notch is in none of them, one under it in the wall.
  const std::vector<BoxPart> parts =
      container_parts(*pitcher.size, pitcher.wall_thickness, pitcher.spout);
  ASSERT_EQ(parts.size(), 7u);
  const Vec3 wall_top(0, pitcher.size->y() / 2 - pitcher.wall_thickness / 2,
                      pitcher.size->z() / 2 - 0.001);
  const auto in_any = [&](const Vec3& p) {
    return std::any_of(parts.begin(), parts.end(),
                       [&](const BoxPart& b) { return outside_of(b, p) < 0; });
  };
  EXPECT_FALSE(in_any(wall_top));
  EXPECT_TRUE(in_any(wall_top - Vec3(0, 0, pitcher.spout.depth + 0.002)));
  EXPECT_TRUE(in_any(wall_top + Vec3(pitcher.spout.width / 2 + 0.002, 0, 0)));
  EXPECT_FALSE(objects().type("mug").spout.present());

  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  const std::string container = "types:\n  a:\n    shape: container\n    size: [0.1, 0.1, 0.1]\n";
  std::string m = error_of(container + "    spout: {side: up, width: 0.03, depth: 0.02}\n");
  EXPECT_TRUE(has(m, "k.yaml:5:") && has(m, "spout side 'up'")) << m;
  m = error_of(container + "    spout: {side: +x, width: 0.2, depth: 0.02}\n");
  EXPECT_TRUE(has(m, "k.yaml:5:") && has(m, "0.2 m wide")) << m;
  m = error_of(container + "    spout: {side: +x, width: 0.03, depth: 0.099}\n");
  EXPECT_TRUE(has(m, "0.099 m deep")) << m;
  m = error_of(container + "    spout: {side: +x, width: 0.03}\n");
  EXPECT_TRUE(has(m, "k.yaml:5:") && has(m, "depth")) << m;
  m = error_of(container +
               "    handles: [{side: +x, size: [0.03, 0.01, 0.05]}]\n"
               "    spout: {side: +x, width: 0.03, depth: 0.02}\n");
  EXPECT_TRUE(has(m, "same side")) << m;
  m = error_of(
      "types:\n  a:\n    size: [0.1, 0.1, 0.1]\n    spout: {side: +x, width: 0.03, depth: 0.02}\n");
  EXPECT_TRUE(has(m, "a spout goes with shape container")) << m;
}

}  // namespace
}  // namespace cutpour
