#include "cutpour/geometry/transform_tree.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/geometry/aabb.hpp"

namespace cutpour {
namespace {

TEST(Pose, RpyRoundTrip) {
  const Vec3 rpy(0.3, -0.7, 2.5);
  const Pose p = make_pose(Vec3(1, 2, 3), rpy);
  EXPECT_TRUE(rpy_of(p.linear()).isApprox(rpy, 1e-12));
  EXPECT_NEAR(yaw_of(planar_pose(0, 0, -1.2)), -1.2, 1e-12);
}

TEST(Pose, ToArrayHasPositiveW) {
  const Pose p = make_pose(Vec3(1, 2, 3), Quat(-0.5, 0.5, -0.5, 0.5));
  const auto a = to_array(p);
  EXPECT_DOUBLE_EQ(a[0], 1);
  EXPECT_GE(a[6], 0);
  EXPECT_NEAR(std::hypot(std::hypot(a[3], a[4]), std::hypot(a[5], a[6])), 1.0, 1e-12);
}

TEST(Pose, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

TEST(Pose, NonFiniteIsRejected) {
  Pose p = Pose::Identity();
  p.translation().x() = NAN;
  EXPECT_FALSE(is_finite(p));
  EXPECT_THROW(require_finite(p, "target"), InputError);
}

class TreeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tree.set("base_footprint", "map", planar_pose(1.0, 2.0, M_PI / 2));
    tree.set("base_link", "base_footprint", make_pose(Vec3(0, 0, 0.051)));
    tree.set("cup-1", "map", make_pose(Vec3(1.4, 0.4, 0.9)));
  }
  TransformTree tree;
};

TEST_F(TreeTest, LookupAcrossBranches) {
  // The cup in the base frame: base at (1, 2) facing +y, cup at (1.4, 0.4) in map.
  const Pose base_T_cup = tree.lookup("base_link", "cup-1");
  EXPECT_NEAR(base_T_cup.translation().x(), -1.6, 1e-12);  // 1.6 m behind (map -y)
  EXPECT_NEAR(base_T_cup.translation().y(), -0.4, 1e-12);  // map +x is the base's right
  EXPECT_NEAR(base_T_cup.translation().z(), 0.9 - 0.051, 1e-12);
  EXPECT_TRUE((tree.lookup("cup-1", "base_link") * base_T_cup).isApprox(Pose::Identity(), 1e-12));
  EXPECT_TRUE(tree.lookup("map", "map").isApprox(Pose::Identity()));
}

TEST_F(TreeTest, MovingAFrameMovesItsChildren) {
  tree.set("base_footprint", "map", planar_pose(0, 0, 0));
  EXPECT_NEAR(tree.lookup("map", "base_link").translation().x(), 0.0, 1e-12);
}

TEST_F(TreeTest, UnknownAndUnconnectedFramesAreErrors) {
  try {
    tree.lookup("map", "no_such_frame");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_frame"), std::string::npos);
  }
  tree.set("island_top", "kitchen", Pose::Identity());
  EXPECT_THROW(tree.lookup("map", "island_top"), InputError);
}

TEST_F(TreeTest, CyclesAndBadPosesAreRejected) {
  EXPECT_THROW(tree.set("map", "base_link", Pose::Identity()), InputError);
  Pose bad = Pose::Identity();
  bad.translation().z() = INFINITY;
  EXPECT_THROW(tree.set("x", "map", bad), InputError);
  EXPECT_THROW(tree.set("", "map", Pose::Identity()), InputError);
}

TEST_F(TreeTest, RemoveMakesChildrenRoots) {
  tree.remove("base_footprint");
  EXPECT_FALSE(tree.has("base_footprint"));
  EXPECT_EQ(tree.parent("base_link"), "");
  EXPECT_THROW(tree.lookup("map", "base_link"), InputError);
}

TEST(AABB, TransformedBoundsTheRotatedBox) {
  const AABB box = AABB::from_center_size(Vec3::Zero(), Vec3(0.262, 0.097, 0.065));
  const AABB turned = box.transformed(make_pose(Vec3(1, 0, 0), Vec3(0, 0, M_PI / 2)));
  EXPECT_NEAR(turned.size().x(), 0.097, 1e-12);
  EXPECT_NEAR(turned.size().y(), 0.262, 1e-12);
  EXPECT_NEAR(turned.center().x(), 1.0, 1e-12);
  EXPECT_TRUE(turned.contains(Vec3(1, 0.13, 0)));
  EXPECT_FALSE(turned.contains(Vec3(1.06, 0, 0)));
  EXPECT_TRUE(box.intersects(AABB::from_center_size(Vec3(0.2, 0, 0), Vec3(0.2, 0.2, 0.2))));
  EXPECT_FALSE(box.intersects(AABB::from_center_size(Vec3(0.3, 0, 0), Vec3(0.1, 0.1, 0.1))));
}

}  // namespace
}  // namespace cutpour
