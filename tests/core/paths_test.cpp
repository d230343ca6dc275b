#include "cutpour/paths.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace cutpour {
namespace {

namespace fs = std::filesystem;

/// An install tree (prefix/bin, prefix/share/cutpour/data), a build tree and a source tree's
/// data/, in a fresh temporary folder of the test's own (ctest runs the tests in parallel).
struct Trees : ::testing::Test {
  fs::path root = fs::temp_directory_path() /
                  (std::string("cutpour_paths_test_") +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  DataDirLookup l;
  void SetUp() override {
    fs::remove_all(root);
    for (const char* d : {"prefix/bin", "prefix/share/cutpour/data", "build", "source/data"})
      fs::create_directories(root / d);
    l.from_bin = "../share/cutpour/data";
    l.build_dir = (root / "build").string();
    l.source_data = (root / "source/data").string();
    l.installed_data = (root / "configured-prefix/share/cutpour/data").string();
  }
  void TearDown() override { fs::remove_all(root); }
};

TEST_F(Trees, TheEnvironmentComesFirst) {
  l.environment = "/somewhere";
  l.executable = (root / "prefix/bin/cutpour").string();
  EXPECT_EQ(find_data_dir(l), "/somewhere");
}

TEST_F(Trees, AnInstalledProgramUsesTheDataNextToIt) {
  l.executable = (root / "prefix/bin/cutpour").string();
  EXPECT_EQ(find_data_dir(l), (root / "prefix/share/cutpour/data").string());
}

TEST_F(Trees, TheBuildTreesProgramsUseTheSourceTree) {
  l.executable = (root / "build/tests/cutpour_tests").string();
  fs::create_directories(root / "configured-prefix/share/cutpour/data");  // an older install
  EXPECT_EQ(find_data_dir(l), l.source_data);
}

TEST_F(Trees, OtherProgramsUseTheConfiguredInstallElseTheSourceTree) {
  l.executable = (root / "elsewhere/program").string();
  EXPECT_EQ(find_data_dir(l), l.source_data);
  fs::create_directories(root / "configured-prefix/share/cutpour/data");
  EXPECT_EQ(find_data_dir(l), l.installed_data);
  fs::remove_all(root / "source");
  fs::remove_all(root / "configured-prefix");
  EXPECT_EQ(find_data_dir(l), l.installed_data);  // named in the messages of what is missing
}

TEST(DataDir, TheTestsUseTheSourceTree) {
  if (std::getenv("CUTPOUR_DATA_DIR")) GTEST_SKIP() << "CUTPOUR_DATA_DIR is set";
  EXPECT_EQ(fs::path(data_dir()), fs::path(CUTPOUR_SOURCE_DIR) / "data");
}

}  // namespace
}  // namespace cutpour
