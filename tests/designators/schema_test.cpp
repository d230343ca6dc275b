#include "cutpour/designators/schema.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cutpour/designators/json.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string validation_error(std::string_view text) {
  try {
    validate(text.front() == '{' ? parse_json(text) : parse_sexpr(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Schema, EveryActionTypeValidates) {
  const char* const valid[] = {
      "(an action (type cutting) (object (an object (type bread))) (tool (an object (type "
      "big-knife))) (arm right) (holding-arm left) (grasp left-top) (slice-thickness 0.03))",
      "(an action (type cutting) (object (an object (type weisswurst))) (slice-count 5))",
      "(an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object "
      "(type bottle))) (arm left) (side front) (tilt-angle 100) (duration 2))",
      "(an action (type pouring) (object (an object (type bowl))))",
      "(an action (type picking-up) (object (an object (type knife))) (arm left) (grasp front))",
      "(an action (type placing) (object (an object (type cup))) (location (a location (on (an "
      "object (type counter))))))",
      "(an action (type holding) (object (an object (type bread))) (arm left))",
      "(an action (type detecting) (object (an object (type big-knife))))",
      "(an action (type navigating) (pose (1 2 0)))",
      "(an action (type navigating) (location (a location (pose (1 2 0)))))",
      "(an action (type parking))",
      "(an action (type looking) (pose (1 2 0.9 0 0 0 1)))",
      "(an action (type approaching) (left-poses ((1 2 0.9) (1 2 0.8))))",
      "(an action (type slicing) (right-poses ((1 2 0.9))) (collision-mode allow-all))",
      "(an action (type tilting) (left-poses ()) (right-poses ((1 2 0.9 0 0 0.7071068 "
      "0.7071068))))",
      "(an action (type tilting-back) (right-poses ((1 2 0.9))))",
      "(an action (type retracting) (left-poses ((1 2 0.9))))",
      "(an object (type cup) (name \"the red cup\") (colour red) (pose (1 2 0.9)))",
      "(a location (on (an object (type counter))))",
      "(a motion (type moving-tcp) (left-pose (1 2 3)))",
  };
  for (const char* text : valid) {
    EXPECT_EQ(validation_error(text), "no error") << text;
  }
  for (const ActionSpec& a : action_specs()) {
    bool covered = false;
    for (const char* text : valid) covered |= parse_sexpr(text).type() == a.type;
    EXPECT_TRUE(covered) << a.type;
  }
}

TEST(Schema, SlicingWithAnObjectIsCutting) {
  const Designator d = validate(parse_sexpr(
      "(an action (type slicing) (object (an object (type bread))) (arm right) (grasp left-top))"));
  EXPECT_EQ(d.type(), "cutting");
  EXPECT_EQ(d.properties().size(), 4u);
  EXPECT_EQ(validate(parse_sexpr("(an action (type slicing) (left-poses ((1 2 3))))")).type(),
            "slicing");
  EXPECT_EQ(validation_error("(an action (type slicing) (object (an object (type bread)))\n"
                             "  (left-poses ((1 2 3))))"),
            "designator:1:1: slicing with an object is the cutting action, slicing with "
            "left-poses or right-poses is the atomic motion: give one or the other");
  EXPECT_EQ(validation_error("(an action (type slicing) (arm left))"),
            "designator:1:27: slicing takes no property 'arm' (it takes left-poses, right-poses, "
            "collision-mode)");
}

TEST(Schema, PouringTargetIsObject) {
  const Designator d = validate(parse_sexpr(
      "(an action (type pouring) (target (an object (type cup))) (source (an object (type "
      "bottle))))"));
  EXPECT_EQ(d.designator("object").type(), "cup");
  EXPECT_FALSE(d.has("target"));
  EXPECT_EQ(validation_error("(an action (type pouring) (object (an object (type cup)))\n"
                             " (target (an object (type bowl))))"),
            "designator:2:2: pouring takes object or its other name target, not both");
  EXPECT_EQ(validation_error("(an action (type pouring) (object (an object (type cup)))\n"
                             " (source (an object (type cup))))"),
            "designator:2:2: source and object (the target) are the same object");
}

TEST(Schema, ErrorsPointAtTheOffendingValue) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"(an action (type frying))",
       "designator:1:18: unknown action type 'frying' (known: cutting, pouring, picking-up, "
       "placing, holding, detecting, navigating, parking, looking, approaching, slicing, tilting, "
       "tilting-back, retracting)"},
      {"(an action (type cutting) (object (an object (type bread))) (colour red))",
       "designator:1:61: cutting takes no property 'colour' (it takes object, tool, arm, "
       "holding-arm, grasp, technique, slice-thickness, slice-count, hold-offset)"},
      {"(an action (type cutting) (object (an object (type bread)))\n (arm 3))",
       "designator:2:7: arm must be one of left, right, both, got the number 3"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-thickness left))",
       "designator:1:78: slice-thickness must be a number, got the symbol left"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-thickness 5))",
       "designator:1:78: slice-thickness must be in [0.002, 0.2] m, got 5"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-thickness 0))",
       "designator:1:78: slice-thickness must be in [0.002, 0.2] m, got 0"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-thickness 1e-6))",
       "designator:1:78: slice-thickness must be in [0.002, 0.2] m, got 1e-06"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-count 2.5))",
       "designator:1:74: slice-count must be an integer, got 2.5"},
      {"(an action (type cutting) (object (an object (type bread))) (hold-offset -0.1))",
       "designator:1:74: hold-offset must be in [0, 0.5] m, got -0.1"},
      {"(an action (type holding) (object (an object (type bread))) (hold-offset 0.6))",
       "designator:1:74: hold-offset must be in [0, 0.5] m, got 0.6"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-count 0))",
       "designator:1:74: slice-count must be in [1, 100], got 0"},
      {"(an action (type cutting) (object (an object (type bread))) (slice-count 101))",
       "designator:1:74: slice-count must be in [1, 100], got 101"},
      {"(an action (type cutting) (object (an object (type bread))) (arm left) (holding-arm left))",
       "designator:1:72: arm and holding-arm are both left: the tool and the object need "
       "different arms"},
      {"(an action (type cutting) (object (an object (type bread))) (arm both))",
       "designator:1:61: cutting takes one arm, got both (both arms pour from a two-handled "
       "source)"},
      {"(an action (type cutting) (arm left))", "designator:1:1: cutting needs (object ...)"},
      {"(an action (type cutting) (object bread))",
       "designator:1:35: object must be an object designator, got the symbol bread"},
      {"(an action (type cutting) (object (a location (on x))))",
       "designator:1:35: object must be an object designator, got a location designator"},
      {"(an action (type cutting) (object (an object (type bread) (name 3))))",
       "designator:1:65: name must be a symbol or a string, got the number 3"},
      {"(an action (type pouring) (object (an object (type cup))) (tilt-angle 181))",
       "designator:1:71: tilt-angle must be in (0, 180] deg, got 181"},
      {"(an action (type pouring) (object (an object (type cup))) (side top))",
       "designator:1:65: side must be one of left, right, front, back, got the symbol top"},
      {"(an action (type picking-up) (object (an object (type cup))) (grasp sideways))",
       "designator:1:69: grasp must be one of top, front, left, right, back, handle, blade, tip, "
       "left-top, right-top, got the symbol sideways"},
      {"(an action (type navigating))", "designator:1:1: navigating needs one of location, pose"},
      {"(an action (type navigating) (pose (1 2)))",
       "designator:1:36: pose must be a pose (x y z) or (x y z qx qy qz qw), got (1 2)"},
      {"(an action (type looking) (pose (1 2 3 0 0 0 2)))",
       "designator:1:33: pose: the quaternion (0 0 0 2) must have unit length, has 2"},
      {"(an action (type looking) (pose (1 2 3)) (object (an object (type cup))))",
       "designator:1:42: looking takes at most one of object, location, pose, got pose and "
       "object"},
      {"(an action (type approaching))",
       "designator:1:1: approaching needs one of left-poses, right-poses"},
      {"(an action (type approaching) (left-poses ((1 2 3) (1 x 3))))",
       "designator:1:52: left-poses must be a pose (x y z) or (x y z qx qy qz qw), got (1 x 3)"},
      {"(an action (type approaching) (left-poses ((1 2 3))) (collision-mode maybe))",
       "designator:1:70: collision-mode must be one of avoid-all, allow-hand, allow-attached, "
       "allow-all, got the symbol maybe"},
      {"(an object (type cup) (in (an action (type parking))))",
       "designator:1:23: object designators take type, name, pose, location, colour, not 'in'"},
      {"(an object (type cup) (size (1 2 3)))",
       "designator:1:23: object designators take type, name, pose, location, colour, not 'size'"},
      {"(an object (type cup) (colour mauve))",
       "designator:1:31: colour must be one of white, grey, black, red, orange, yellow, brown, "
       "beige, green, blue, purple, pink, got the symbol mauve"},
      {"(an object (type cup) (pose (1 2 3 0 0 0 1)))",
       "designator:1:29: an object's pose is matched by its position: give (x y z)"},
      {"(an action (type navigating) (pose (1000 0 0)))",
       "designator:1:36: pose: coordinate 1000 must be within +-100 m of the map origin"},
      {"(an action (type navigating) (location (a location (in-front-of pr2))))",
       "designator:1:52: location designators take type, pose, on, near, distance, object, "
       "reachable-for, visible-for, not 'in-front-of'"},
      {R"({"an": "action", "type": "cutting", "object": {"an": "object", "type": "bread"},)"
       R"( "arm": 3})",
       "designator: $.arm: arm must be one of left, right, both, got the number 3"},
      {R"({"an": "action", "type": "pouring", "object": {"an": "object", "type": 3}})",
       "designator: $.object.type: type must be a symbol"},
      {R"({"an": "action", "type": "approaching", "left-poses": [[1, 2, 3], [1, 2]]})",
       "designator: $.left-poses[1]: left-poses must be a pose (x y z) or (x y z qx qy qz qw), got "
       "(1 2)"},
  };
  for (const Case& c : cases) EXPECT_EQ(validation_error(c.text), c.message) << c.text;
}

TEST(Schema, NonFiniteNumbersAreRejected) {
  const Designator bread = DesignatorBuilder(Kind::Object).type("bread").build();
  const Designator d = DesignatorBuilder(Kind::Action)
                           .type("cutting")
                           .set("object", bread)
                           .set("slice-thickness", std::numeric_limits<double>::quiet_NaN())
                           .build();
  try {
    validate(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "designator: $.slice-thickness: slice-thickness must be a finite "
                 "number, got nan");
  }
  const Designator obj = DesignatorBuilder(Kind::Object)
                             .type("cup")
                             .set("size", ValueList{1.0, std::numeric_limits<double>::infinity()})
                             .build();
  EXPECT_THROW(validate(obj), InputError);
}

TEST(Schema, DefaultsFromTheThesis) {
  const Designator cut =
      with_defaults(parse_sexpr("(an action (type slicing) (object (an object (type bread))))"));
  EXPECT_EQ(cut.type(), "cutting");
  EXPECT_DOUBLE_EQ(cut.number("slice-thickness"), 0.02);
  const Designator counted = with_defaults(
      parse_sexpr("(an action (type cutting) (object (an object (type bread))) (slice-count 4))"));
  EXPECT_DOUBLE_EQ(counted.number("slice-thickness"), 0.02);  // 4 slices of 0.02 m
  const Designator pour =
      with_defaults(parse_sexpr("(an action (type pouring) (object (an object (type cup))))"));
  EXPECT_DOUBLE_EQ(pour.number("tilt-angle"), 100);
  EXPECT_DOUBLE_EQ(pour.number("duration"), 2);
  const Designator approach =
      with_defaults(parse_sexpr("(an action (type approaching) (left-poses ((1 2 3))))"));
  EXPECT_EQ(approach.symbol("collision-mode"), "allow-all");
}

TEST(Schema, EveryActionPropertyIsSpecified) {
  for (const ActionSpec& a : action_specs()) {
    for (const PropertyUse& u : a.properties) {
      EXPECT_NE(find_property_spec(u.key), nullptr) << a.type << " " << u.key;
    }
  }
}

std::string read_docs() {
  std::ifstream in(std::string(CUTPOUR_SOURCE_DIR) + "/docs/designators.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Schema, DocsDescribeEveryActionAndProperty) {
  const std::string docs = read_docs();
  ASSERT_FALSE(docs.empty());
  for (const ActionSpec& a : action_specs()) {
    EXPECT_NE(docs.find(fmt::format("`{}`", a.type)), std::string::npos) << a.type;
  }
  for (const PropertySpec& p : property_specs()) {
    EXPECT_NE(docs.find(fmt::format("`{}`", p.key)), std::string::npos) << p.key;
  }
}

TEST(Schema, DocsEmbedTheGeneratedTables) {
  const std::string docs = read_docs();
  const std::string begin = "<!-- schema:begin (generated by schema_markdown()) -->\n";
  const std::string end = "<!-- schema:end -->";
  const auto b = docs.find(begin);
  const auto e = docs.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(docs.substr(b + begin.size(), e - b - begin.size()), schema_markdown())
      << "paste the expected text between the markers in docs/designators.md";
}

}  // namespace
}  // namespace cutpour
