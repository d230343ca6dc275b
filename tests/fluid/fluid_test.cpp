#include "cutpour/fluid/fluid.hpp"

#include <gtest/gtest.h>

namespace cutpour::fluid {
namespace {

TEST(Onset, Placeholder) { EXPECT_GT(ideal_onset_angle(0.07, 0.083, 0.6), 0); }

}  // namespace
}  // namespace cutpour::fluid
