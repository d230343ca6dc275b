#include "cutpour/enum_names.hpp"

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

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

// The tables of the modules above core are tested with their modules (Knowledge.TheShapeNames,
// Trajectories.ThePhaseAndSideNames).
TEST(EnumNames, TheFailureKinds) {
  EXPECT_EQ(failure_name(FailureKind::EpisodeTimeout), "episode-timeout");
  EXPECT_EQ(failure_name(FailureKind::PerceptionObjectNotFound), "perception-object-not-found");
}

}  // namespace
}  // namespace cutpour
