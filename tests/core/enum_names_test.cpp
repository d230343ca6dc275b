#include "cutpour/enum_names.hpp"

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/trajectories/trajectories.hpp"

namespace cutpour {
namespace {

enum class Colour { Red, Green, Blue };

constexpr auto kColours = enum_names<Colour::Blue>({
    {Colour::Red, "red"},
    {Colour::Green, "green"},
    {Colour::Blue, "blue"},
});
static_assert(kColours.complete());

// Out of order, or a value twice: not complete (a table static_asserts this, so it would not
// build).
static_assert(!enum_names<Colour::Blue>({
                                            {Colour::Green, "green"},
                                            {Colour::Red, "red"},
                                            {Colour::Blue, "blue"},
                                        })
                   .complete());
static_assert(!enum_names<Colour::Blue>({
                                            {Colour::Red, "red"},
                                            {Colour::Red, "rot"},
                                            {Colour::Blue, "blue"},
                                        })
                   .complete());

TEST(EnumNames, BothWays) {
  EXPECT_EQ(kColours.name(Colour::Green), "green");
  EXPECT_EQ(kColours.value("blue"), Colour::Blue);
  EXPECT_EQ(kColours.value("Blue"), std::nullopt);
  EXPECT_EQ(kColours.value(""), std::nullopt);
  EXPECT_EQ(kColours.list(), "red, green or blue");
}

TEST(EnumNames, TheProjectsTables) {
  EXPECT_EQ(failure_name(FailureKind::EpisodeTimeout), "episode-timeout");
  EXPECT_EQ(failure_name(FailureKind::PerceptionObjectNotFound), "perception-object-not-found");
  EXPECT_EQ(kShapeNames.list(), "box, cylinder or container");
  EXPECT_EQ(parse_pour_side("front"), PourSide::Front);
  EXPECT_THROW(parse_pour_side("up"), InputError);
  EXPECT_EQ(phase_name(Phase::SliceDown), "slice-down");
}

}  // namespace
}  // namespace cutpour
