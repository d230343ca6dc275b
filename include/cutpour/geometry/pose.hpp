#pragma once
/// Rigid transforms. A Pose is the transform parent_T_child: it maps coordinates in the child
/// frame to the parent frame (metres, radians). Compose with `*`, invert with .inverse().
#include <array>
#include <string>

#include <Eigen/Geometry>

namespace cutpour {

using Pose = Eigen::Isometry3d;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

/// Pose from a translation and roll-pitch-yaw (fixed axes x, y, z as in URDF).
Pose make_pose(const Vec3& xyz, const Vec3& rpy = Vec3::Zero());
/// Pose from a translation and a quaternion (normalised here).
Pose make_pose(const Vec3& xyz, const Quat& q);
/// Pose from x, y and yaw about z: a planar pose such as a robot base.
Pose planar_pose(double x, double y, double yaw);

/// The frame at `origin` whose x axis is along `x` and z along `z` (normalised; y = z x x).
/// The caller makes sure x and z are orthogonal and non-zero.
Pose frame_from_xz(const Vec3& origin, const Vec3& x, const Vec3& z);

/// Roll-pitch-yaw of a rotation (URDF convention), roll and yaw in (-pi, pi].
Vec3 rpy_of(const Mat3& r);
/// Yaw of a pose's x axis projected onto the xy plane.
double yaw_of(const Pose& p);

/// [x, y, z, qx, qy, qz, qw], the quaternion with qw >= 0.
std::array<double, 7> to_array(const Pose& p);

/// True when every entry of the pose is finite.
bool is_finite(const Pose& p);
/// Throws InputError naming `what` when the pose has a NaN or infinite entry.
void require_finite(const Pose& p, const std::string& what);

/// Translation distance and rotation angle (radians) between two poses.
double translation_distance(const Pose& a, const Pose& b);
double rotation_distance(const Pose& a, const Pose& b);

/// Wraps an angle into (-pi, pi].
double wrap_angle(double a);

/// "(x, y, z | r, p, y)" for messages.
std::string to_string(const Pose& p);

}  // namespace cutpour
