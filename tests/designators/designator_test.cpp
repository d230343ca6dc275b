#include "cutpour/designators/designator.hpp"

#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

Designator bread() {
  return DesignatorBuilder(Kind::Object).type("bread").build();
}

TEST(Designator, BuilderEqualsParsed) {
  const Designator built = DesignatorBuilder(Kind::Action)
                               .type("cutting")
                               .set("object", bread())
                               .set("arm", "right")
                               .set("slice-thickness", 0.02)
                               .set("slice-count", 3)
                               .set("note", Value::string("thin, please"))
                               .set("pose", ValueList{1.0, 2, 0.9})
                               .build();
  const Designator parsed = parse_sexpr(
      "(an action (type cutting) (object (an object (type bread))) (arm right)"
      " (slice-thickness 0.02) (slice-count 3) (note \"thin, please\") (pose (1 2.0 0.9)))");
  EXPECT_EQ(built, parsed);
}

TEST(Designator, Accessors) {
  const Designator d = parse_sexpr(
      "(an action (type pouring) (object (an object (type cup) (name cup-2))) (tilt-angle 90))");
  EXPECT_EQ(d.kind(), Kind::Action);
  EXPECT_EQ(d.type(), "pouring");
  EXPECT_TRUE(d.has("object"));
  EXPECT_FALSE(d.has("arm"));
  EXPECT_EQ(d.designator("object").symbol("name"), "cup-2");
  EXPECT_DOUBLE_EQ(d.number("tilt-angle"), 90);
  EXPECT_EQ(d.find_symbol("arm"), std::nullopt);
  EXPECT_EQ(d.find_number("tilt-angle"), 90.0);
  EXPECT_EQ(d.find_designator("object")->type(), "cup");
  std::vector<std::string> keys;
  for (const Property& p : d) keys.push_back(p.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"type", "object", "tilt-angle"}));
}

TEST(Designator, AccessorErrorsNameTheKey) {
  const Designator d = parse_sexpr("(an action (type pouring)\n (arm 3))");
  try {
    d.symbol("arm");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "designator:2:7: arm: expected a symbol, got the number 3");
  }
  EXPECT_THROW(d.number("tilt-angle"), InputError);
  EXPECT_THROW(d.find_symbol("arm"), InputError);
}

TEST(Designator, EqualityIgnoresOrderAndPositions) {
  EXPECT_EQ(parse_sexpr("(an object (type cup) (name c))"),
            parse_sexpr("(a object\n (name c) (type cup))"));
  EXPECT_NE(parse_sexpr("(an object (type cup))"), parse_sexpr("(a location (type cup))"));
  EXPECT_NE(parse_sexpr("(an object (type cup) (name c))"),
            parse_sexpr("(an object (type cup) (name \"c\"))"));
}

TEST(Designator, WithAndWithout) {
  const Designator d = parse_sexpr("(an action (type cutting) (arm left))");
  const Designator d2 = d.with("arm", Symbol{"right"}).with("object", bread());
  EXPECT_EQ(d.symbol("arm"), "left");
  EXPECT_EQ(d2.symbol("arm"), "right");
  EXPECT_EQ(d2.properties()[1].key, "arm");
  EXPECT_EQ(d2.without("object"), d.with("arm", Symbol{"right"}));
  EXPECT_THROW(d.without("type"), InputError);
}

TEST(Designator, StructuralRules) {
  EXPECT_THROW(DesignatorBuilder(Kind::Action).build(), InputError);
  EXPECT_NO_THROW(DesignatorBuilder(Kind::Location).set("on", bread()).build());
  EXPECT_THROW(DesignatorBuilder(Kind::Object).type("x").set("k", 1).set("k", 2), InputError);
  EXPECT_THROW(DesignatorBuilder(Kind::Object).set("type", 3).build(), InputError);
  EXPECT_THROW(DesignatorBuilder(Kind::Object).type("Bread").build(), InputError);
  EXPECT_THROW(DesignatorBuilder(Kind::Object).type("x").set("Key", 1).build(), InputError);
  EXPECT_THROW(Value::symbol("an"), InputError);
  EXPECT_THROW(Value::string("bell\x07"), InputError);
  EXPECT_THROW(Value::string("\xff"), InputError);
  EXPECT_NO_THROW(Value::string("tab\tand\nnewline, Grüße"));
}

TEST(Designator, CopiesShareNodes) {
  const Designator a = parse_sexpr("(an object (type cup))");
  const Designator b = a;
  EXPECT_EQ(&a.properties(), &b.properties());
}

}  // namespace
}  // namespace cutpour
