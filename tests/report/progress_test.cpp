// The progress line's formatter (pure) and the reporter's silence off a terminal.
#include "cutpour/progress.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace cutpour {
namespace {

TEST(Progress, FormatsABarACountTheItemAndAnEta) {
  EXPECT_EQ(format_progress("demo", 6, 24, 3.0, "pour-cup-sink-left", 80),
            "demo [#######-----------------------]  6/24  pour-cup-sink-left  ETA 0:09");
  EXPECT_EQ(format_progress("demo", 0, 24, 0.0, "", 80),
            "demo [------------------------------]  0/24  ETA -");
  EXPECT_EQ(format_progress("bench ik", 10000, 10000, 17.2, "", 60),
            "bench ik [#########################] 10000/10000  ETA 0:00");
  // Narrow terminals: the item is cut, the line never exceeds the width.
  for (int width : {20, 40, 60, 100})
    EXPECT_LE(format_progress("demo", 3, 24, 1.0, "a-very-long-setup-name-indeed", width).size(),
              static_cast<size_t>(width));
  // Out of range counts are clamped.
  EXPECT_NE(format_progress("x", 30, 24, 1.0).find("24/24"), std::string::npos);
}

TEST(Progress, Durations) {
  EXPECT_EQ(format_duration(0), "0:00");
  EXPECT_EQ(format_duration(59.2), "1:00");
  EXPECT_EQ(format_duration(754), "12:34");
  EXPECT_EQ(format_duration(3600 * 2 + 61), "2:01:01");
  EXPECT_EQ(format_duration(-1), "-");
  EXPECT_EQ(format_duration(NAN), "-");
}

TEST(Progress, DisabledWritesNothing) {
  ::testing::internal::CaptureStderr();
  {
    Progress p("demo", 3, false);
    p.update(1, "a");
    p.advance("b");
    p.clear();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  ::testing::internal::CaptureStderr();
  {
    Progress p("demo", 3, true);
    p.update(1, "a");
  }
  const std::string shown = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(shown.find("demo ["), std::string::npos) << shown;
  EXPECT_NE(shown.find("1/3  a"), std::string::npos) << shown;
  EXPECT_EQ(shown.substr(shown.size() - 4), "\r\033[K");  // cleared at the end
}

}  // namespace
}  // namespace cutpour
