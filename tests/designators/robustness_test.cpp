#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cutpour/designators/json.hpp"
#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

const std::vector<std::string> kSeeds = {
    "(an action (type cutting) (object (an object (type bread))) (slice-thickness 0.02))",
    "(an action (type pouring) (object (an object (type cup) (name cup-2)))"
    " (source (an object (type bottle))) (arm left) (tilt-angle 100))",
    "(an action (type approaching) (left-poses ((1 2 0.9) (1 2 0.8 0 0 0 1))) (right-poses ()))",
    "(a location (on (an object (type counter)))) ; comment\n",
    "(a motion (type x) (s \"a \\\"b\\\" \\n\") (n -1.5e-3))",
    R"({"an": "action", "type": "cutting", "object": {"an": "object", "type": "bread"}})",
    R"({"a": "location", "on": {"an": "object", "type": "counter"}, "p": [1, 2.5, [3]],)"
    R"( "s": {"string": "x\ny"}})",
};

const std::string kAlphabet = "()\"; \n\\{}[]:,.-+e0123456789anobjectypsl\x01\x7f\xc3\xa9\xff";

std::string mutate(std::string s, std::mt19937& rng) {
  std::uniform_int_distribution<int> op(0, 3);
  std::uniform_int_distribution<std::size_t> ch(0, kAlphabet.size() - 1);
  const int edits = std::uniform_int_distribution<int>(1, 8)(rng);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, s.size())(rng);
    switch (op(rng)) {
      case 0:
        s.insert(at, 1, kAlphabet[ch(rng)]);
        break;
      case 1:
        if (at < s.size()) s.erase(at, 1);
        break;
      case 2:
        if (at < s.size()) s[at] = kAlphabet[ch(rng)];
        break;
      default: {
        const std::size_t from = std::uniform_int_distribution<std::size_t>(0, s.size())(rng);
        const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 20)(rng);
        s.insert(at, s.substr(from, n));
      }
    }
  }
  return s;
}

std::string random_text(std::mt19937& rng) {
  std::uniform_int_distribution<std::size_t> ch(0, kAlphabet.size() - 1);
  std::string s(std::uniform_int_distribution<std::size_t>(0, 200)(rng), ' ');
  for (char& c : s) c = kAlphabet[ch(rng)];
  return s;
}

// Parses `text` and exercises everything downstream; only InputError may escape.
void exercise(const std::string& text, int& parsed) {
  try {
    const Designator d = text.find('{') == 0 ? parse_json(text) : parse_sexpr(text);
    ++parsed;
    ASSERT_EQ(parse_sexpr(to_sexpr(d)), d) << text;
    ASSERT_EQ(parse_sexpr(to_sexpr(d, {.pretty = true, .width = 20})), d) << text;
    ASSERT_EQ(parse_json(to_json_text(d)), d) << text;
    with_defaults(d);
  } catch (const InputError& e) {
    const std::string message = e.what();
    ASSERT_EQ(message.rfind("designator:", 0), 0u) << message;
    ASSERT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(Robustness, MutatedAndRandomInputsFailOnlyWithInputError) {
  std::mt19937 rng(20240601);
  int parsed = 0;
  for (int i = 0; i < 6000; ++i) {
    const std::string& seed = kSeeds[static_cast<std::size_t>(i) % kSeeds.size()];
    exercise(i % 5 == 4 ? random_text(rng) : mutate(seed, rng), parsed);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(parsed, 100);  // the mutations keep enough inputs valid to reach the printers
}

TEST(Robustness, DeepAndUnbalancedInputs) {
  int parsed = 0;
  for (const char* unit : {"(", ")", "(an object (type x) (k ", "[", "{\"an\":", "\"", ";"}) {
    std::string text;
    for (int i = 0; i < 50000; ++i) text += unit;
    exercise(text, parsed);
    exercise("{" + text, parsed);
  }
  EXPECT_EQ(parsed, 0);
}

}  // namespace
}  // namespace cutpour
