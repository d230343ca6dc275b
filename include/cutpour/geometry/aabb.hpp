#pragma once
/// Axis-aligned bounding box.
#include <algorithm>
#include <cmath>
#include <utility>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

struct AABB {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();

  static AABB from_center_size(const Vec3& center, const Vec3& size) {
    return {center - size / 2, center + size / 2};
  }
  Vec3 size() const { return max - min; }
  Vec3 center() const { return (min + max) / 2; }
  Vec3 half_extents() const { return size() / 2; }
  bool contains(const Vec3& p, double tolerance = 0.0) const {
    return (p.array() >= min.array() - tolerance).all() &&
           (p.array() <= max.array() + tolerance).all();
  }
  bool intersects(const AABB& o) const {
    return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all();
  }
  /// The segment from `a` to `b` passes through the box (slab test; touching counts).
  bool intersects_segment(const Vec3& a, const Vec3& b) const {
    double enter = 0, leave = 1;
    for (int i = 0; i < 3; ++i) {
      const double d = b[i] - a[i];
      if (std::abs(d) < 1e-12) {
        if (a[i] < min[i] || a[i] > max[i]) return false;
        continue;
      }
      double t0 = (min[i] - a[i]) / d, t1 = (max[i] - a[i]) / d;
      if (t0 > t1) std::swap(t0, t1);
      enter = std::max(enter, t0), leave = std::min(leave, t1);
      if (enter > leave) return false;
    }
    return true;
  }
  AABB merged(const AABB& o) const { return {min.cwiseMin(o.min), max.cwiseMax(o.max)}; }
  /// The box that bounds this box after moving it by `pose`.
  AABB transformed(const Pose& pose) const {
    const Vec3 c = pose * center();
    const Vec3 h = pose.linear().cwiseAbs() * half_extents();
    return {c - h, c + h};
  }
};

}  // namespace cutpour
