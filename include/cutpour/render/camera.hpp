#pragma once
/// Pinhole cameras in the ROS optical convention: z forward, x right, y down. Pixel
/// coordinates are OpenCV's (u right, v down, the centre of pixel (i, j) at (i, j)).
#include <optional>

#include <Eigen/Geometry>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

/// Pinhole intrinsics in pixels.
struct Intrinsics {
  double fx = 500, fy = 500, cx = 319.5, cy = 239.5;
  int width = 640, height = 480;
};

struct Camera {
  Intrinsics intrinsics;
  Pose map_T_camera = Pose::Identity();  ///< the optical frame in map
  double near = 0.02;                    ///< clipping distances along z (metres)
  double far = 30.0;

  /// The pixel (u, v) of a point in map; nullopt when it is behind the near plane.
  std::optional<Eigen::Vector2d> project(const Vec3& p_map) const;
};

/// Intrinsics of a width x height image with horizontal and vertical fields of view
/// (radians), the principal point at the image centre.
Intrinsics intrinsics_from_fov(int width, int height, double hfov, double vfov);
/// The same with square pixels: the vertical field of view follows from the horizontal.
Intrinsics intrinsics_from_hfov(int width, int height, double hfov);
/// The intrinsics of the PR2's head camera as perception models it (58 x 45 degrees).
Intrinsics head_camera_intrinsics(int width = 640, int height = 480);

/// A camera at `eye` looking at `target`; `up` (map) points up in the image. Throws
/// InputError when eye == target or up is parallel to the viewing direction.
Camera look_at(const Intrinsics& k, const Vec3& eye, const Vec3& target,
               const Vec3& up = Vec3::UnitZ());

/// A camera that frames `box` whole (with `margin`, a fraction of the image on each side),
/// looking at its centre from `azimuth` (radians about map z, 0 = from +x) and `elevation`
/// (radians above the horizontal). The defaults look from the front-left (-x, +y: behind the
/// left shoulder of a robot facing +x), 34 degrees down.
Camera framing_camera(const Eigen::AlignedBox3d& box, const Intrinsics& k = {},
                      double azimuth = 2.0, double elevation = 0.6, double margin = 0.05);

}  // namespace cutpour
