#include "cutpour/render/camera.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(Camera, IntrinsicsFromFieldOfView) {
  const Intrinsics k = intrinsics_from_fov(640, 480, 90 * kDeg, 60 * kDeg);
  EXPECT_NEAR(k.fx, 320, 1e-9);
  EXPECT_NEAR(k.fy, 240 / std::tan(30 * kDeg), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  const Intrinsics h = head_camera_intrinsics();
  EXPECT_NEAR(2 * std::atan(h.width / (2 * h.fx)), 58 * kDeg, 1e-12);
  EXPECT_NEAR(2 * std::atan(h.height / (2 * h.fy)), 45 * kDeg, 1e-12);
  const Intrinsics square = intrinsics_from_hfov(640, 480, 1.0);
  EXPECT_NEAR(square.fx, square.fy, 1e-9);
  EXPECT_THROW(intrinsics_from_fov(0, 480, 1, 1), InputError);
  EXPECT_THROW(intrinsics_from_fov(640, 480, 4, 1), InputError);
}

TEST(Camera, ProjectsAKnownPointThroughItsIntrinsics) {
  Camera c;
  c.intrinsics = {500, 400, 320, 240, 640, 480};
  c.map_T_camera.translation() = Vec3(1, 2, 3);  // optical axes along map's
  // A point 2 m ahead, 0.2 m right and 0.1 m down of the camera.
  const auto uv = c.project(Vec3(1.2, 2.1, 5));
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 320 + 500 * 0.1, 1e-9);
  EXPECT_NEAR(uv->y(), 240 + 400 * 0.05, 1e-9);
  EXPECT_FALSE(c.project(Vec3(1, 2, 2)));  // behind
}

TEST(Camera, LookAtPutsTheTargetOnTheOpticalAxis) {
  const Intrinsics k = head_camera_intrinsics();
  const Camera c = look_at(k, {0, 0, 1.5}, {2, 0, 0.5});
  const auto centre = c.project({2, 0, 0.5});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), k.cx, 1e-9);
  EXPECT_NEAR(centre->y(), k.cy, 1e-9);
  // Up in the world is up in the image, left (+y seen from -x looking +x) is left.
  EXPECT_LT(c.project({2, 0, 1.0})->y(), k.cy);
  EXPECT_LT(c.project({2, 0.3, 0.5})->x(), k.cx);
  // A proper rotation with z toward the target and y down.
  const Mat3 r = c.map_T_camera.linear();
  EXPECT_NEAR(r.determinant(), 1, 1e-12);
  EXPECT_NEAR(r.col(2).dot(Vec3(2, 0, -1).normalized()), 1, 1e-12);
  EXPECT_LT(r.col(1).z(), 0);
  EXPECT_THROW(look_at(k, {0, 0, 1}, {0, 0, 1}), InputError);
  EXPECT_THROW(look_at(k, {0, 0, 1}, {0, 0, 0}), InputError);  // up along the view
}

TEST(Camera, FramingCameraShowsTheWholeBoxFromAboveFront) {
  const Eigen::AlignedBox3d box(Vec3(0.3, 0.1, 0), Vec3(1.95, 1.3, 1.55));
  const Camera c = framing_camera(box, intrinsics_from_hfov(640, 480, 1.0));
  EXPECT_GT(c.map_T_camera.translation().z(), box.max().z());  // above
  EXPECT_LT(c.map_T_camera.translation().x(), box.min().x());  // in front (-x)
  double closest = 1e9;  // the closest a corner comes to the image's border
  for (int i = 0; i < 8; ++i) {
    const auto uv = c.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    ASSERT_TRUE(uv);
    EXPECT_GE(uv->x(), 0.05 * 640 - 1);
    EXPECT_LE(uv->x(), 0.95 * 640);
    EXPECT_GE(uv->y(), 0.05 * 480 - 1);
    EXPECT_LE(uv->y(), 0.95 * 480);
    closest = std::min({closest, uv->x(), 639 - uv->x(), uv->y(), 479 - uv->y()});
  }
  EXPECT_LT(closest, 0.05 * 480 + 2);  // tight: one corner touches the margin
  EXPECT_THROW(framing_camera(Eigen::AlignedBox3d()), InputError);
}

}  // namespace
}  // namespace cutpour
