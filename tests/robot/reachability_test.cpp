#include "cutpour/robot/reachability.hpp"

#include <random>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/robot/robot_model.hpp"

namespace cutpour {
namespace {

const RobotModel& pr2() {
  static const RobotModel model = RobotModel::from_urdf_file(default_urdf_path());
  return model;
}

const ReachabilityMaps& shipped() {
  static const auto maps =
      ReachabilityMaps::shared_from_file(data_dir() + "/robots/pr2-reachability.txt");
  return *maps;
}

std::string error_of(const std::string& text) {
  try {
    ReachabilityMaps::from_text(text, "map.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The shipped map is what the IK gives now: cells drawn at random, within the arm's reach, are
// solved again and must carry the same mask (a map left stale by a changed arm fails here).
TEST(Reachability, TheShippedMapIsWhatTheIkReaches) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmIk ik(pr2(), arm, arm == Arm::Left ? "l_gripper_tool_frame" : "r_gripper_tool_frame");
    const ReachabilityMap& m = shipped().arm(arm);
    const int half = (m.dims.x() - 1) / 2;
    EXPECT_TRUE(m.origin.isApprox(ik.shoulder() - m.cell * Vec3::Constant(half), 1e-12));
    std::mt19937_64 rng(11);
    int reached = 0, checked = 0;
    while (checked < 120) {
      const int i = std::uniform_int_distribution<int>(0, m.dims.x() - 1)(rng);
      const int j = std::uniform_int_distribution<int>(0, m.dims.y() - 1)(rng);
      const int k = std::uniform_int_distribution<int>(0, m.dims.z() - 1)(rng);
      const Vec3 c = m.centre(i, j, k);
      if ((c - ik.shoulder()).norm() > ik.reach()) continue;
      ++checked;
      const std::uint16_t mask = ReachabilityMap::solve_cell(ik, c);
      EXPECT_EQ(m.mask_at(c), mask) << arm_name(arm) << " cell " << i << " " << j << " " << k;
      reached += mask != 0;
    }
    EXPECT_GT(reached, 10);  // the sample is not all out of reach
  }
}

TEST(Reachability, TheArmsReachTheirOwnSideBest) {
  // 0.6 m ahead and 0.3 m to the side of the torso, at the torso's height: inside the workspace
  // of the arm on that side, with most orientations.
  EXPECT_GE(shipped().left.fraction_at(Vec3(0.6, 0.3, 0)), 0.5);
  EXPECT_GE(shipped().right.fraction_at(Vec3(0.6, -0.3, 0)), 0.5);
  EXPECT_GT(shipped().right.fraction_at(Vec3(0.6, -0.3, 0)),
            shipped().right.fraction_at(Vec3(0.6, 0.7, 0)));
  EXPECT_EQ(shipped().right.fraction_at(Vec3(3, 0, 0)), 0);  // outside the grid
  EXPECT_EQ(shipped().right.mask_at(Vec3(NAN, 0, 0)), 0);
}

TEST(Reachability, ReadsBackWhatItWrites) {
  const ReachabilityMaps again = ReachabilityMaps::from_text(shipped().to_text(), "again");
  for (Arm arm : {Arm::Left, Arm::Right}) {
    EXPECT_EQ(again.arm(arm).masks, shipped().arm(arm).masks);
    EXPECT_EQ(again.arm(arm).dims, shipped().arm(arm).dims);
    EXPECT_TRUE(again.arm(arm).origin.isApprox(shipped().arm(arm).origin, 0));
  }
}

TEST(Reachability, AComputedMapDoesNotDependOnTheThreads) {
  const ArmIk ik(pr2(), Arm::Right, "r_gripper_tool_frame");
  const ReachabilityMap one = ReachabilityMap::compute(ik, 0.25, ik.reach(), 1);
  const ReachabilityMap two = ReachabilityMap::compute(ik, 0.25, ik.reach(), 2);
  EXPECT_EQ(one.masks, two.masks);
  EXPECT_THROW(ReachabilityMap::compute(ik, 0, 1), InputError);
  EXPECT_THROW(ReachabilityMap::compute(ik, 0.1, NAN), InputError);
}

TEST(Reachability, BadFilesAreRefusedWithTheirLine) {
  const std::string head = "cutpour-reachability 1\norientations 14\n";
  const std::string arm = "arm left\ncell 0.05\norigin 0 0 0\ndims 2 2 2\n";
  const std::string right = "arm right\ncell 0.05\norigin 0 0 0\ndims 2 2 2\nend\n";
  EXPECT_EQ(error_of(head + arm + "row 0 0 0 0001\nend\n" + right), "");
  EXPECT_EQ(error_of("something else\n"), "map.txt:1: not a reachability map: 'something else'");
  EXPECT_EQ(error_of(head), "map.txt:2: the file ends where an arm was expected");
  EXPECT_EQ(error_of("cutpour-reachability 1\norientations 9\n"),
            "map.txt:2: 'orientations 9': this build samples 14 orientations");
  EXPECT_EQ(error_of(head + "arm left\ncell nan\n"), "map.txt:4: bad number in 'cell nan'");
  EXPECT_EQ(error_of(head + "arm left\ncell 0.05\norigin 0 0 0\ndims 2 0 2\n"),
            "map.txt:6: dims 'dims 2 0 2': each must be a whole number in [1, 200]");
  EXPECT_EQ(error_of(head + arm + "row 0 0 1 00010001\n"),
            "map.txt:7: row 'row 0 0 1 00010001' lies outside the grid 2 x 2 x 2");
  EXPECT_EQ(error_of(head + arm + "row 0 0 0 4000\n"),
            "map.txt:7: mask '4000' names orientations beyond 14");
  EXPECT_EQ(error_of(head + arm + "row 0 0 0 00g0\n"),
            "map.txt:7: mask '00g0' is not 4 hexadecimal digits");
  EXPECT_EQ(error_of(head + arm + "end\n" + right + "more\n"),
            "map.txt:13: unexpected 'more' after both arms");
  EXPECT_THROW(ReachabilityMaps::shared_from_file("/nonexistent/map.txt"), InputError);
}

}  // namespace
}  // namespace cutpour
