#include "cutpour/trajectories/trajectories.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

const Vec3 kBread(0.262, 0.097, 0.065);
const Pose kSinkBase = planar_pose(0.73, 0.60, 0.0);  // facing +x
const Pose kIslandBase = planar_pose(-0.30, 0.90, M_PI);

TEST(Trajectories, ThePhaseAndSideNames) {
  EXPECT_EQ(parse_pour_side("front"), PourSide::Front);
  EXPECT_THROW(parse_pour_side("up"), InputError);
  EXPECT_EQ(phase_name(Phase::SliceDown), "slice-down");
}

TEST(WorkFrame, ElongatedFoodRunsAcrossTheRobotWhateverItsYaw) {
  for (double yaw_deg : {0.0, 30.0, 90.0, 180.0, -150.0}) {
    const Pose bread = make_pose(Vec3(1.4, 0.6, 0.88), Vec3(0, 0, yaw_deg * M_PI / 180));
    const Pose w = work_frame(bread, kBread, kSinkBase);
    // y along the loaf, toward the robot's left (map +y at the sink)
    EXPECT_NEAR(std::abs(w.linear().col(1).dot(bread.linear().col(0))), 1.0, 1e-12) << yaw_deg;
    EXPECT_GE(w.linear().col(1).dot(kSinkBase.linear().col(1)), 0.0) << yaw_deg;
    EXPECT_TRUE(w.linear().col(2).isApprox(Vec3::UnitZ()));
    EXPECT_TRUE(w.translation().isApprox(bread.translation()));
    const Vec3 extents = work_size(bread, kBread, w);
    EXPECT_NEAR(extents.y(), 0.262, 1e-12);
    EXPECT_NEAR(extents.x(), 0.097, 1e-12);
  }
}

TEST(WorkFrame, YawThirtyIsTurnedThirty) {
  const Pose bread = make_pose(Vec3(1.4, 0.6, 0.88), Vec3(0, 0, M_PI / 2 + M_PI / 6));
  const Pose w = work_frame(bread, kBread, kSinkBase);
  // The loaf's long axis is 30 degrees past the robot's left: work x is 30 degrees off forward.
  EXPECT_NEAR(yaw_of(w), M_PI / 6, 1e-12);
}

TEST(WorkFrame, CompactObjectsFaceTheRobotWithTheirNearestSide) {
  const Pose cup = make_pose(Vec3(-0.85, 0.6, 0.9), Vec3(0, 0, 1.0));
  const Pose w = work_frame(cup, Vec3(0.08, 0.081, 0.088), kIslandBase);
  const Vec3 away = (Vec3(-0.85, 0.6, 0) - Vec3(-0.30, 0.90, 0)).normalized();
  // One of the cup's own side axes, the one nearest the view direction (within 45 degrees).
  const Vec3 x = w.linear().col(0);
  EXPECT_NEAR(std::max(std::abs(x.dot(cup.linear().col(0))), std::abs(x.dot(cup.linear().col(1)))),
              1.0, 1e-12);
  EXPECT_GT(x.dot(away), std::cos(M_PI / 4) - 1e-12);
  EXPECT_TRUE(w.linear().col(2).isApprox(Vec3::UnitZ()));
}

TEST(PlanCuts, BreadIsCutInSlicesOfTheThicknessAskedWithAClearanceRule) {
  CutRequest r;
  r.length = 0.262;
  r.thickness = 0.02;
  r.hold_offset = 0.1;
  r.clearance = 0.05;
  const CutPlan left_holds = plan_cuts(r, Arm::Left);
  EXPECT_EQ(left_holds.thesis_n, 13);  // round(0.262 / 0.02), for the explanation
  EXPECT_DOUBLE_EQ(left_holds.thickness, 0.02);
  ASSERT_FALSE(left_holds.planes_y.empty());
  // First cut one slice in from the right (free) end, then toward the holder on the left.
  EXPECT_NEAR(left_holds.planes_y.front(), -0.131 + 0.02, 1e-12);
  for (size_t i = 1; i < left_holds.planes_y.size(); ++i)
    EXPECT_NEAR(left_holds.planes_y[i] - left_holds.planes_y[i - 1], 0.02, 1e-12);
  EXPECT_LE(left_holds.planes_y.back(), 0.1 - 0.05 + 1e-12);
  // 13 planes fit in 0.262 m (the last 2 mm from the held end); those near the holder are
  // dropped.
  EXPECT_EQ(static_cast<int>(left_holds.planes_y.size()) + left_holds.dropped_near_holder, 13);
  // Mirrored for the right hand holding.
  const CutPlan right_holds = plan_cuts(r, Arm::Right);
  ASSERT_EQ(right_holds.planes_y.size(), left_holds.planes_y.size());
  EXPECT_NEAR(right_holds.planes_y.front(), -left_holds.planes_y.front(), 1e-12);
  // A requested count is honoured when it fits.
  r.count = 3;
  EXPECT_EQ(plan_cuts(r, Arm::Left).planes_y.size(), 3u);
}

TEST(PlanCuts, FiveCentimetreSlicesOfALoafAreFiveCentimetresAndTheHeelIsTheRest) {
  CutRequest r;
  r.length = 0.26;
  r.thickness = 0.05;
  r.hold_offset = 0.0;  // held at its middle: room for two slices from the free end
  r.clearance = 0.025;
  const CutPlan plan = plan_cuts(r, Arm::Left);
  ASSERT_EQ(plan.planes_y.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.thickness, 0.05);
  EXPECT_NEAR(plan.planes_y[0], -0.13 + 0.05, 1e-12);
  EXPECT_NEAR(plan.planes_y[1], -0.13 + 0.10, 1e-12);
  // The heel: 0.26 - 2 * 0.05 m beyond the last cut.
  EXPECT_NEAR(0.13 - plan.planes_y.back(), 0.16, 1e-12);
}

TEST(PlanCuts, TheThesisRuleDividesTheLengthEqually) {
  CutRequest r;
  r.length = 0.262;
  r.thickness = 0.02;
  r.hold_offset = 0.1;
  r.thesis_rule = true;
  const CutPlan plan = plan_cuts(r, Arm::Left);
  EXPECT_NEAR(plan.thickness, 0.262 / 13, 1e-12);
  EXPECT_EQ(plan.planes_y.size(), 11u);  // N - 2
  EXPECT_EQ(plan.dropped_near_holder, 1);
}

TEST(PlanCuts, NothingFitsOnAShortFood) {
  CutRequest r;
  r.length = 0.05;
  r.thickness = 0.02;
  r.hold_offset = 0.015;
  r.clearance = 0.05;
  EXPECT_TRUE(plan_cuts(r, Arm::Left).planes_y.empty());
}

TEST(Slicing, TheEdgeGoesFromAboveTheTopToJustOverTheBottom) {
  SliceGeometry g;
  g.map_T_work = make_pose(Vec3(1.4, 0.6, 0.8835), Vec3(0, 0, 0.4));
  g.work_size = Vec3(0.097, 0.262, 0.065);
  g.gripper_T_edge = make_pose(Vec3(0.05, 0.0, -0.1), Vec3(0.3, 0.2, 0.1));
  CutPlan plan;
  plan.planes_y = {-0.1, -0.08};
  const auto segments = slicing_trajectory(g, plan, Arm::Right);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].label, "slice-up");
  EXPECT_EQ(segments[1].label, "slice-down");
  for (size_t i = 0; i < 2; ++i) {
    const Pose up_edge = g.map_T_work.inverse() * segments[0].poses[i] * g.gripper_T_edge;
    const Pose down_edge = g.map_T_work.inverse() * segments[1].poses[i] * g.gripper_T_edge;
    EXPECT_TRUE(up_edge.translation().isApprox(Vec3(0, plan.planes_y[i], 0.0325 + 0.03), 1e-12));
    EXPECT_TRUE(
        down_edge.translation().isApprox(Vec3(0, plan.planes_y[i], -0.0325 + 0.003), 1e-12));
    EXPECT_TRUE(up_edge.linear().col(2).isApprox(Vec3::UnitZ(), 1e-12));  // spine up, edge down
    EXPECT_TRUE(up_edge.linear().col(0).isApprox(Vec3::UnitX(), 1e-12));  // tip away
  }
}

TEST(Pouring, TheLipStaysOverTheTargetWhileTilting) {
  PourGeometry g;
  g.map_T_target_work = make_pose(Vec3(1.4, 0.6, 0.894), Vec3(0, 0, 0.2));
  g.gripper_T_source = make_pose(Vec3(0.02, 0, -0.01));  // side grasp, source upright
  g.source_size = Vec3(0.08, 0.081, 0.088);
  g.tilt_angle = 100 * M_PI / 180;
  for (PourSide side : {PourSide::Left, PourSide::Right, PourSide::Front, PourSide::Back}) {
    g.lip_offset = 0.02 * side_direction(side) + Vec3(0, 0, 0.065);
    const auto segs = pouring_trajectory(g, side, Arm::Left);
    ASSERT_EQ(segs.size(), 4u);
    EXPECT_EQ(segs[1].label, "tilt");
    const Vec3 lip_target = g.map_T_target_work * g.lip_offset;
    const Vec3 toward = -(g.map_T_target_work.linear() * side_direction(side));
    const Pose approach = segs[0].poses.back();
    EXPECT_TRUE(source_lip(approach, g.gripper_T_source, g.source_size, toward)
                    .isApprox(lip_target, 1e-12));
    // At full tilt the lip point of the turned source is where it was, and the source's top
    // (its z axis) points past horizontal toward the target.
    const Pose tilted = segs[1].poses.back() * g.gripper_T_source;
    const Pose upright = approach * g.gripper_T_source;
    const Vec3 lip_in_source = upright.inverse() * lip_target;
    EXPECT_TRUE((tilted * lip_in_source).isApprox(lip_target, 1e-9)) << pour_side_name(side);
    const Vec3 top = tilted.linear().col(2);
    EXPECT_NEAR(std::acos(top.z()), g.tilt_angle, 1e-9);
    EXPECT_GT(top.dot(toward), 0.9);
    // Tilting back ends at the approach pose.
    EXPECT_TRUE(segs[2].poses.back().isApprox(approach, 1e-12));
  }
}

TEST(Pouring, TheLipComesDownAsTheSourceLeansButItsWallStaysClearOfTheRim) {
  PourGeometry g;
  g.map_T_target_work = make_pose(Vec3(1.4, 0.6, 0.894), Vec3(0, 0, 0.3));
  g.gripper_T_source = make_pose(Vec3(0.02, 0, -0.01));
  g.source_size = Vec3(0.08, 0.081, 0.088);
  g.tilt_angle = 100 * M_PI / 180;
  g.pre_tilt = 10 * M_PI / 180;  // a nearly full source comes in high
  const Vec3 target_half(0.04, 0.0405, 0.044);
  const PourSide side = PourSide::Front;
  g.clearance = {.rim_z = target_half.z(),
                 .to_rim = 0.02,
                 .above_edge = 0.005,
                 .from_wall = 0.0024,
                 .least_z = 0.05};
  g.lip_offset = 0.02 * side_direction(side);
  g.lip_offset.z() = g.clearance.lip_z(g.pre_tilt) + 0.01;  // 1 cm raised over something
  const PourPivot pivot = pour_pivot(g, side);
  const Pose work_T_map = g.map_T_target_work.inverse();
  double previous = std::numeric_limits<double>::infinity();
  for (double deg = 10; deg <= 100; deg += 5) {
    const double a = deg * M_PI / 180;
    const Pose gripper = pivot.tilted(a);
    const Pose source = gripper * g.gripper_T_source;
    // The lip point of the source: at the same horizontal place, coming down at most 0.5 m per
    // radian, and from 30 degrees on as low as the clearance lets it, plus the 1 cm it was
    // raised.
    const Pose upright = pivot.approach * g.gripper_T_source;
    const Vec3 lip = work_T_map * (source * (upright.inverse() * pivot.lip));
    EXPECT_NEAR(lip.x(), g.lip_offset.x(), 1e-9) << deg;
    EXPECT_NEAR(lip.y(), g.lip_offset.y(), 1e-9) << deg;
    EXPECT_GE(lip.z(), g.clearance.lip_z(a) + 0.01 - 1e-9) << deg;
    if (deg >= 30) {
      EXPECT_NEAR(lip.z(), g.clearance.lip_z(a) + 0.01, 1e-9) << deg;
    }
    EXPECT_LE(lip.z(), previous + 1e-12) << deg;
    EXPECT_LE(pivot.descent(a), 0.5 * (a - g.pre_tilt) + 1e-12) << deg;
    previous = lip.z();
    // No point of the source over the target comes within 1.5 cm of its rim's height (5 mm of
    // clearance and the 1 cm raise).
    for (double u : {-0.5, 0.0, 0.5}) {
      for (double v : {-0.5, 0.0, 0.5}) {
        for (double w = -0.5; w <= 0.5; w += 0.05) {
          const Vec3 p = work_T_map * (source * Vec3(u * g.source_size.x(), v * g.source_size.y(),
                                                     w * g.source_size.z()));
          if (std::abs(p.x()) <= target_half.x() && std::abs(p.y()) <= target_half.y()) {
            EXPECT_GE(p.z(), target_half.z() + 0.015 - 1e-9) << deg << " " << u << v << w;
          }
        }
      }
    }
  }
  EXPECT_NEAR(previous, 0.05 + 0.01, 1e-9);  // past upright, at the knowledge's height
  EXPECT_DOUBLE_EQ(pivot.descent(g.pre_tilt), 0);
  EXPECT_DOUBLE_EQ(pivot.descent(0), 0);
}

TEST(Grasp, PreGraspIsBackAlongTheApproach) {
  const Pose grasp =
      make_pose(Vec3(1.5, 0.6, 0.9), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY())));
  const auto segs = grasp_trajectory(grasp, 0.18, 0.15, Arm::Right);
  EXPECT_TRUE(segs[0].poses[0].translation().isApprox(Vec3(1.5, 0.6, 1.08), 1e-12));  // from above
  EXPECT_TRUE(segs[2].poses[0].translation().isApprox(Vec3(1.5, 0.6, 1.05), 1e-12));
}

TEST(Grasp, OrientationNeedsOrthogonalAxes) {
  const Mat3 r = gripper_orientation(Vec3(0, 0, -1), Vec3(1, 0, 0));
  EXPECT_TRUE(r.col(1).isApprox(Vec3(0, 1, 0)));  // y = z x x
  EXPECT_THROW(gripper_orientation(Vec3(0, 0, -1), Vec3(0, 0.5, 1)), InputError);
  EXPECT_THROW(gripper_orientation(Vec3(NAN, 0, 0), Vec3(0, 0, 1)), InputError);
  EXPECT_EQ(parse_pour_side("back"), PourSide::Back);
  EXPECT_THROW(parse_pour_side("up"), InputError);
}

}  // namespace
}  // namespace cutpour
