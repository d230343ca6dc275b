#include "cutpour/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

std::optional<Eigen::Vector2d> Camera::project(const Vec3& p_map) const {
  const Vec3 p = map_T_camera.inverse() * p_map;
  if (p.z() < near) return std::nullopt;
  const Intrinsics& k = intrinsics;
  return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

Intrinsics intrinsics_from_fov(int width, int height, double hfov, double vfov) {
  if (width <= 0 || height <= 0 || !(hfov > 0 && hfov < std::numbers::pi) ||
      !(vfov > 0 && vfov < std::numbers::pi))
    throw InputError(fmt::format("camera: {} x {} pixels, field of view {} x {} rad is invalid",
                                 width, height, hfov, vfov));
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = width / (2 * std::tan(hfov / 2));
  k.fy = height / (2 * std::tan(vfov / 2));
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  return k;
}

Intrinsics intrinsics_from_hfov(int width, int height, double hfov) {
  if (width <= 0 || height <= 0 || !(hfov > 0 && hfov < std::numbers::pi))
    throw InputError(fmt::format(
        "camera: {} x {} pixels, horizontal field of view {} rad is invalid", width, height, hfov));
  const double vfov = 2 * std::atan(std::tan(hfov / 2) * height / width);
  return intrinsics_from_fov(width, height, hfov, vfov);
}

Intrinsics head_camera_intrinsics(int width, int height) {
  constexpr double deg = std::numbers::pi / 180;
  return intrinsics_from_fov(width, height, 58 * deg, 45 * deg);
}

Camera look_at(const Intrinsics& k, const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 forward = target - eye;
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite() || forward.norm() < 1e-9)
    throw InputError("look_at: eye and target must be finite and apart");
  const Vec3 z = forward.normalized();
  const Vec3 x = z.cross(up);  // right: the image's y (down) is then -up
  if (x.norm() < 1e-9 * up.norm() || up.norm() < 1e-12)
    throw InputError("look_at: up is parallel to the viewing direction");
  Camera c;
  c.intrinsics = k;
  c.map_T_camera.linear().col(0) = x.normalized();
  c.map_T_camera.linear().col(2) = z;
  c.map_T_camera.linear().col(1) = z.cross(x.normalized());
  c.map_T_camera.translation() = eye;
  return c;
}

Camera framing_camera(const Eigen::AlignedBox3d& box, const Intrinsics& k, double azimuth,
                      double elevation, double margin) {
  if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite())
    throw InputError("framing_camera: the box is empty or not finite");
  const Vec3 centre = box.center();
  const Vec3 back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                  std::sin(elevation));
  // Orientation first (looking along -back), then the distance along -back at which every
  // corner of the box lies inside the image less the margin.
  Camera c = look_at(k, centre + back, centre);
  const Mat3 r = c.map_T_camera.linear().transpose();
  const double kx = std::min(k.cx + 0.5, k.width - 0.5 - k.cx) / k.fx * (1 - 2 * margin);
  const double ky = std::min(k.cy + 0.5, k.height - 0.5 - k.cy) / k.fy * (1 - 2 * margin);
  double distance = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = r * (box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - centre);
    distance = std::max(
        {distance, std::abs(p.x()) / kx - p.z(), std::abs(p.y()) / ky - p.z(), c.near - p.z()});
  }
  c.map_T_camera.translation() = centre + distance * back;
  c.far = std::max(c.far, 2 * (distance + box.diagonal().norm()));
  return c;
}

}  // namespace cutpour
