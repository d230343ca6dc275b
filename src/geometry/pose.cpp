#include "cutpour/geometry/pose.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

Pose make_pose(const Vec3& xyz, const Vec3& rpy) {
  Pose p = Pose::Identity();
  p.translation() = xyz;
  p.linear() =
      (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
          .toRotationMatrix();
  return p;
}

Pose make_pose(const Vec3& xyz, const Quat& q) {
  Pose p = Pose::Identity();
  p.translation() = xyz;
  p.linear() = q.normalized().toRotationMatrix();
  return p;
}

Pose planar_pose(double x, double y, double yaw) {
  return make_pose(Vec3(x, y, 0), Vec3(0, 0, yaw));
}

Pose frame_from_xz(const Vec3& origin, const Vec3& x, const Vec3& z) {
  Pose p = Pose::Identity();
  p.linear().col(0) = x.normalized();
  p.linear().col(2) = z.normalized();
  p.linear().col(1) = p.linear().col(2).cross(p.linear().col(0));
  p.translation() = origin;
  return p;
}

Vec3 rpy_of(const Mat3& r) {
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(r(2, 0)) < 1.0 - 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {  // gimbal lock: put everything into yaw
    roll = 0.0;
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return {roll, pitch, yaw};
}

double yaw_of(const Pose& p) {
  const Vec3 x = p.linear().col(0);
  return std::atan2(x.y(), x.x());
}

std::array<double, 7> to_array(const Pose& p) {
  Quat q(p.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3& t = p.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

bool is_finite(const Pose& p) {
  return p.matrix().allFinite();
}

void require_finite(const Pose& p, const std::string& what) {
  if (!is_finite(p)) throw InputError(fmt::format("{}: pose has a non-finite value", what));
}

double translation_distance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

double rotation_distance(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double wrap_angle(double a) {
  constexpr double pi = std::numbers::pi;
  a = std::fmod(a + pi, 2 * pi);
  if (a <= 0) a += 2 * pi;
  return a - pi;
}

std::string to_string(const Pose& p) {
  const Vec3 t = p.translation();
  const Vec3 r = rpy_of(p.linear());
  return fmt::format("({:.4f}, {:.4f}, {:.4f} | {:.4f}, {:.4f}, {:.4f})", t.x(), t.y(), t.z(),
                     r.x(), r.y(), r.z());
}

}  // namespace cutpour
