#include "cutpour/designators/sexpr.hpp"

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_sexpr(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* const kThesisExamples[] = {
    "(an action (type cutting) (object (an object (type bread))))",
    "(a location (on (an object (type counter))))",
    "(an action (type pouring) (object (an object (type cup) (name cup-2)))"
    " (source (an object (type bottle))) (arm left))",
    "(an action (type slicing) (object (an object (type bread))) (arm right) (grasp left-top))",
    "(an action (type approaching) (left-poses ((1 2 0.9) (1 2 0.8 0 0 0 1))) (right-poses ()))",
    "(a motion (type moving-tcp) (note \"say \\\"hi\\\"\\n\\ttab \\\\\") (x -1.5e-07))",
};

TEST(Sexpr, RoundTripIsCanonical) {
  for (const char* text : kThesisExamples) {
    const Designator d = parse_sexpr(text);
    const std::string printed = to_sexpr(d);
    EXPECT_EQ(printed, text);
    EXPECT_EQ(parse_sexpr(printed), d);
    EXPECT_EQ(parse_sexpr(to_sexpr(d, {.pretty = true, .width = 30})), d);
  }
}

TEST(Sexpr, CommentsWhitespaceArticlesAndNumbers) {
  const Designator d = parse_sexpr(
      "; cut the bread\n"
      "  ( a   action\t(type cutting) ; the action\r\n"
      "   (object (a object (type bread)))\n"
      "   (slice-thickness +2e-2) (slice-count 3))  ; done\n");
  EXPECT_EQ(to_sexpr(d),
            "(an action (type cutting) (object (an object (type bread)))"
            " (slice-thickness 0.02) (slice-count 3))");
  EXPECT_EQ(to_sexpr(parse_sexpr("(an location (on -.5))")), "(a location (on -0.5))");
}

TEST(Sexpr, PrettyBreaksLongDesignators) {
  const Designator d = parse_sexpr(
      "(an action (type pouring) (object (an object (type cup) (name cup-2)))"
      " (source (an object (type bottle))) (arm left))");
  EXPECT_EQ(to_sexpr(d, {.pretty = true, .width = 40}),
            "(an action\n"
            "  (type pouring)\n"
            "  (object (an object\n"
            "    (type cup)\n"
            "    (name cup-2)))\n"
            "  (source (an object (type bottle)))\n"
            "  (arm left))");
  const Designator short_one = parse_sexpr("(an object (type cup))");
  EXPECT_EQ(to_sexpr(short_one, {.pretty = true}), to_sexpr(short_one));
}

TEST(Sexpr, ValuesRememberPositions) {
  const Designator d = parse_sexpr("(an action\n  (type cutting)\n  (arm  left))");
  EXPECT_EQ(d.pos().line, 1);
  EXPECT_EQ(d.find_property("arm")->pos.line, 3);
  EXPECT_EQ(d.find_property("arm")->pos.column, 3);
  EXPECT_EQ(d.find("arm")->pos().column, 9);
}

struct ErrorCase {
  const char* text;
  const char* message;
};

TEST(Sexpr, ErrorsNameLineColumnAndText) {
  const ErrorCase cases[] = {
      {"", "designator:1:1: empty input: expected a designator"},
      {"  ; only a comment\n", "designator:2:1: empty input: expected a designator"},
      {"cutting", "designator:1:1: expected '(' to start a designator, got 'cutting'"},
      {"(action (type cutting))", "designator:1:2: expected the article 'a' or 'an', got 'action'"},
      {"(an thing (type x))",
       "designator:1:5: expected a kind (object, action, location or motion), got 'thing'"},
      {"(an action (type cutting)",
       "designator:1:26: unexpected end of input: missing ')' to close the designator opened at "
       "1:1"},
      {"(an action (type cutting)\n  (object (an object (type bread))",
       "designator:2:35: unexpected end of input: missing ')' to close the property opened at "
       "2:3"},
      {"(an action (type cutting)))",
       "designator:1:27: unexpected ')' after the end of the designator"},
      {"(an object (type cup)) (an object (type bowl))",
       "designator:1:24: unexpected '(' after the end of the designator"},
      {"(an object (type cup)) garbage",
       "designator:1:24: unexpected 'garbage' after the end of the designator"},
      {"(an object (type cup) (size 1.2.3))", "designator:1:29: bad number '1.2.3'"},
      {"(an object (type cup) (size 1e999))", "designator:1:29: number '1e999' is out of range"},
      {"(an object (type cup) (size 12abc))", "designator:1:29: bad number '12abc'"},
      {"(an action (type Cutting))", "designator:1:18: symbols are lowercase: 'Cutting'"},
      {"(an object (type cup) (size #3))",
       "designator:1:29: unexpected token '#3' (a symbol is a lowercase letter, then lowercase "
       "letters, digits, '-', '_' or '.')"},
      {"(an object (type cup) cup)",
       "designator:1:23: expected '(' to start a property or ')' to end the designator, got 'cup'"},
      {"(an object (type cup) (3 x))",
       "designator:1:24: expected a property key (a lowercase letter, then lowercase letters, "
       "digits, '-', '_' or '.'), got '3'"},
      {"(an object (type cup) (name))", "designator:1:28: property 'name' has no value"},
      {"(an object (type cup) (pose 1 2 3))",
       "designator:1:31: property 'pose' has more than one value; write several values as a list, "
       "e.g. (pose (1 2 3))"},
      {"(an object (type cup)\n (type bowl))",
       "designator:2:3: duplicate property 'type' (first given at 1:12)"},
      {"(an object (colour c))",
       "designator:1:1: object designator has no (type ...) property and no (name ...)"},
      {"(an action (name c))", "designator:1:1: action designator has no (type ...) property"},
      {"(an object (type \"cup\"))",
       "designator:1:18: type must be a symbol, got the string \"cup\""},
      {"(an object (type cup) (name \"cup", "designator:1:29: unterminated string"},
      {"(an object (type cup) (name \"a\\qb\"))",
       "designator:1:31: unknown escape '\\q' in string (use \\\" \\\\ \\n or \\t)"},
      {"(an object (type cup) (name \"\x01\"))",
       "designator:1:29: string has the control character \\x01 at byte 0"},
      {"(an object (type cup) (on (a b)))",
       "designator:1:30: expected a kind (object, action, location or motion), got 'b'"},
      {"(an object (type cup) (x an))",
       "designator:1:26: the article 'an' can only start a designator: (an object ...)"},
      {"(an object (type cup) (x (1 2 )))",  // fine: shows that a list may end after a space
       "no error"},
      {"(an object (type cup) (x (1 2)",
       "designator:1:31: unexpected end of input: missing ')' "
       "to close the property opened at 1:23"},
      {"(an object (type cup) (x (1 2",
       "designator:1:30: unexpected end of input: missing ')' "
       "to close the list opened at 1:26"},
      {"(an object (type cup) (x ))", "designator:1:26: property 'x' has no value"},
      {"(an",
       "designator:1:4: unexpected end of input: missing ')' to close the designator "
       "opened at 1:1"},
  };
  for (const ErrorCase& c : cases) EXPECT_EQ(error_of(c.text), c.message) << c.text;
}

TEST(Sexpr, DepthIsLimited) {
  std::string ok = "(an object (type x)";
  for (int i = 1; i < 64; ++i) ok += " (in (an object (type x)";
  ok += std::string(2 * 63, ')') + ")";
  EXPECT_NO_THROW(parse_sexpr(ok));

  std::string deep = "(an object (type x) (in ";
  for (int i = 0; i < 100000; ++i) deep += "(";
  EXPECT_EQ(error_of(deep), "designator:1:88: nesting deeper than 64 designators and lists");
}

TEST(Sexpr, HugeInputIsRefusedOrParsed) {
  std::string wide = "(an object (type x) (xs (";
  for (int i = 0; i < 200000; ++i) wide += "1 ";
  wide += ")))";
  EXPECT_EQ(parse_sexpr(wide).list("xs").size(), 200000u);
  EXPECT_EQ(error_of(std::string((1 << 24) + 1, ' ')),
            "designator: input is 16777217 bytes; the limit is 16777216");
}

}  // namespace
}  // namespace cutpour
