#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/plans/plans.hpp"

namespace cutpour {
namespace {

TEST(PerformOptions, APlansFileSetsWhatItNamesAndLeavesTheRest) {
  const PerformOptions o = PerformOptions::from_yaml_string(
      "max-alternatives: 3\nchoose-base: false\nmotion-retries: 0\nslow-before-onset: 8\n"
      "verdict:\n  food-tolerance: 0.02\n",
      "plans.yaml");
  const PerformOptions defaults;
  EXPECT_EQ(o.max_alternatives, 3);
  EXPECT_FALSE(o.choose_base);
  EXPECT_EQ(o.plan.motion_retries, 0);
  EXPECT_DOUBLE_EQ(o.plan.slow_before_onset_deg, 8);
  EXPECT_DOUBLE_EQ(o.rules.food_tolerance, 0.02);
  // Everything else as the defaults.
  EXPECT_EQ(o.detect_attempts, defaults.detect_attempts);
  EXPECT_EQ(o.plan.tilt_tries, defaults.plan.tilt_tries);
  EXPECT_DOUBLE_EQ(o.plan.pour_step, defaults.plan.pour_step);
  EXPECT_DOUBLE_EQ(o.rules.move_tolerance, defaults.rules.move_tolerance);
  EXPECT_DOUBLE_EQ(o.max_wall_time, defaults.max_wall_time);
}

TEST(PerformOptions, AnEmptyFileIsTheDefaults) {
  const PerformOptions o = PerformOptions::from_yaml_string("{}\n", "plans.yaml");
  EXPECT_EQ(o.plan.motion_retries, PlanParams{}.motion_retries);
  EXPECT_THROW(PerformOptions::from_yaml_string("tilt-tries: 0\n", "plans.yaml"), InputError);
}

}  // namespace
}  // namespace cutpour
