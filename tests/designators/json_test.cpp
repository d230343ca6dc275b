#include "cutpour/designators/json.hpp"

#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_json(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Json, ThesisExampleBothWays) {
  const Designator from_text = parse_sexpr(
      "(an action (type pouring) (object (an object (type cup) (name cup-2)))"
      " (source (an object (type bottle))) (arm left) (tilt-angle 100) (duration 2.5))");
  const std::string json =
      R"({"an":"action","type":"pouring","object":{"an":"object","type":"cup","name":"cup-2"},)"
      R"("source":{"an":"object","type":"bottle"},"arm":"left","tilt-angle":100,"duration":2.5})";
  EXPECT_EQ(to_json_text(from_text), json);
  EXPECT_EQ(parse_json(json), from_text);
}

TEST(Json, ListsStringsAndArticles) {
  const Designator d = parse_sexpr(
      "(a location (on (an object (type counter))) (label \"Left\\nside\") (pose (1 -2.5 0.9)) "
      "(empty ()))");
  const std::string json = to_json_text(d);
  EXPECT_EQ(json, R"({"a":"location","on":{"an":"object","type":"counter"},)"
                  R"("label":{"string":"Left\nside"},"pose":[1,-2.5,0.9],"empty":[]})");
  EXPECT_EQ(parse_json(json), d);
  EXPECT_EQ(parse_json(R"({"an": "location", "on": {"a": "object", "type": "counter"}})"),
            parse_sexpr("(a location (on (an object (type counter))))"));
  EXPECT_EQ(parse_json(to_json_text(d, 2)), d);
}

TEST(Json, RoundTripThroughSexpr) {
  const char* const texts[] = {
      "(an action (type cutting) (object (an object (type bread))) (slice-count 12))",
      "(an action (type approaching) (left-poses ((1 2 0.9 0 0 0.7071 0.7071))))",
      "(a motion (type x) (v -0) (w 1e+300) (s \"\\\"quoted\\\" \\\\\"))",
  };
  for (const char* text : texts) {
    const Designator d = parse_sexpr(text);
    EXPECT_EQ(parse_json(to_json_text(d)), d) << text;
    EXPECT_EQ(to_sexpr(parse_json(to_json_text(d))), text);
  }
}

TEST(Json, ErrorsNameThePath) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"",
       "designator:1:1: syntax error while parsing value - unexpected end of input; expected "
       "'[', '{', or a literal"},
      {"{\"an\": \"action\",\n \"type\": tru}",
       "designator:2:13: syntax error while parsing value - invalid literal; last read: "
       "'\"type\": tru}'"},
      {"[1]", "designator: $: expected a designator object such as {\"an\": \"object\", ...}"},
      {R"({"type": "cup"})",
       "designator: $: a designator needs an \"an\" or \"a\" key naming its kind"},
      {R"({"an": "object", "a": "object", "type": "cup"})",
       "designator: $: give either \"an\" or \"a\", not both"},
      {R"({"an": "thing", "type": "cup"})",
       "designator: $.an: expected a kind (object, action, location or motion), got \"thing\""},
      {R"({"an": "action", "object": {"an": "object", "colour": "b"}, "type": "cutting"})",
       "designator: $.object: object designator has no \"type\" and no \"name\""},
      {R"({"an": "action", "type": 3})", "designator: $.type: type must be a symbol"},
      {R"({"an": "object", "type": "cup", "name": "Cup 2"})",
       "designator: $.name: \"Cup 2\" is not a symbol (a lowercase letter, then lowercase letters, "
       "digits, '-', '_' or '.'); write {\"string\": ...} for text"},
      {R"({"an": "object", "type": "cup", "Size": 1})",
       "designator: $.Size: property key 'Size' is not a symbol (a lowercase letter, then "
       "lowercase letters, digits, '-', '_' or '.')"},
      {R"({"an": "object", "type": "cup", "full": true})",
       "designator: $.full: a boolean is not a designator value (use a symbol, number, string, "
       "list or designator)"},
      {R"({"an": "object", "type": "cup", "pose": [1, null]})",
       "designator: $.pose[1]: null is not a designator value (use a symbol, number, string, list "
       "or designator)"},
      {R"({"an": "object", "type": "cup", "x": {"text": "y"}})",
       "designator: $.x: an object must be a designator (with an \"an\" or \"a\" key) or a string "
       "{\"string\": \"text\"}"},
      {R"({"an": "object", "type": "cup", "x": [1e999]})",
       "designator:1:39: number overflow parsing '1e999'"},
  };
  for (const Case& c : cases) EXPECT_EQ(error_of(c.text), c.message) << c.text;
}

TEST(Json, DepthIsLimited) {
  std::string deep = R"({"an": "object", "type": "x", "in": )";
  for (int i = 0; i < 70; ++i) deep += "[";
  for (int i = 0; i < 70; ++i) deep += "]";
  deep += "}";
  std::string path = "$.in";
  for (int i = 0; i < 63; ++i) path += "[0]";
  EXPECT_EQ(error_of(deep),
            "designator: " + path + ": nesting deeper than 64 designators and lists");
  EXPECT_EQ(error_of(std::string(1000000, '[')),
            "designator:1:131: nesting deeper than 64 designators and lists");
}

}  // namespace
}  // namespace cutpour
