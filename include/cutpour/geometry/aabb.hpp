#pragma once
/// Axis-aligned bounding box.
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
  AABB merged(const AABB& o) const { return {min.cwiseMin(o.min), max.cwiseMax(o.max)}; }
  /// The box that bounds this box after moving it by `pose`.
  AABB transformed(const Pose& pose) const {
    const Vec3 c = pose * center();
    const Vec3 h = pose.linear().cwiseAbs() * half_extents();
    return {c - h, c + h};
  }
};

}  // namespace cutpour
