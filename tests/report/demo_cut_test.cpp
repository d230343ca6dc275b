// The demo's cuts on the board: run through the demo's own setups (report), checked on the
// world the outcome carries.
#include <gtest/gtest.h>

#include "cutpour/paths.hpp"
#include "cutpour/report/demo.hpp"
#include "world/cut_checks.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::expect_cut_where_it_lay;
using test::in;

TEST(WorldVerdict, TheLoafStaysOnTheCounterInTheDemoSetupsThatDroppedIt) {
  // The loaf now lies on the cutting board on the counter: the remainder and the slices stay on
  // it where the loaf lay (the remainder's centre moves as slices come off).
  for (const char* name : {"cut-bread-island-right", "cut-bread-sink-right"}) {
    const DemoSetup setup =
        select_demo_setups(load_demo_setups(data_dir() + "/demo/setups.yaml"), {name}).front();
    const DemoResult r = run_setup(setup, "", test::model());
    ASSERT_TRUE(r.outcome.success) << name << ": " << r.outcome.detail;
    const ObjectState& before = in(r.outcome.world_start, "bread-1");
    EXPECT_EQ(before.supported_by, "board-1") << name;
    expect_cut_where_it_lay(before, r.outcome.world_end, r.outcome.action->cut().slice_count, name);
    EXPECT_EQ(in(r.outcome.world_end, "board-1").supported_by,
              in(r.outcome.world_start, "board-1").supported_by)
        << name;
    EXPECT_TRUE(r.outcome.violations.empty());
  }
}

}  // namespace
}  // namespace cutpour
