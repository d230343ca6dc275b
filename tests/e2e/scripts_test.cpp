#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace cutpour {
namespace {

// The README's demo command: build what is missing and run the demo (one setup here). Runs
// only where this test binary was built by the scripts themselves (build/ in the source tree),
// so that it never starts a second full build.
TEST(Scripts, TheDemoCommandBuildsAndRuns) {
  const std::filesystem::path source(CUTPOUR_SOURCE_DIR);
  if (std::filesystem::path(CUTPOUR_BINARY).parent_path() != source / "build")
    GTEST_SKIP() << "built outside " << (source / "build");
  const std::string cmd =
      (source / "scripts/demo").string() + " --only cut-weisswurst-sink-right > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

}  // namespace
}  // namespace cutpour
