#include "cutpour/render/scene.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

namespace {

bool finite(const Rgba& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

// The half extents of the shape in its own frame.
Vec3 half_extents(const Drawable& d) {
  switch (d.shape) {
    case Shape::Cylinder: {
      double r = std::max(d.size.x(), d.size.y()) / 2;
      return {r, r, d.size.z() / 2};
    }
    case Shape::Sphere:
      return Vec3::Constant(d.size.maxCoeff() / 2);
    case Shape::Box:
    case Shape::Container:
    case Shape::Ellipsoid:
      break;
  }
  return d.size / 2;
}

}  // namespace

Eigen::AlignedBox3d bounds(const Drawable& d) {
  // The rotated box's extent along each map axis: |R| times the half extents.
  Vec3 half = d.map_T_shape.linear().cwiseAbs() * half_extents(d);
  Vec3 c = d.map_T_shape.translation();
  return Eigen::AlignedBox3d(c - half, c + half);
}

Eigen::AlignedBox3d bounds(const ParticleSet& p) {
  Eigen::AlignedBox3d box;
  for (const Vec3& c : p.centres) box.extend(c);
  if (!box.isEmpty()) {
    box.min().array() -= p.radius;
    box.max().array() += p.radius;
  }
  return box;
}

Eigen::AlignedBox3d bounds(const DrawList& list) {
  Eigen::AlignedBox3d box;
  for (const Drawable& d : list.drawables) box.extend(bounds(d));
  for (const ParticleSet& p : list.particles) box.extend(bounds(p));
  return box;
}

void validate(const DrawList& list) {
  for (const Drawable& d : list.drawables) {
    if (!d.map_T_shape.matrix().allFinite())
      throw InputError(fmt::format("drawable '{}': pose is not finite", d.name));
    if (!d.size.allFinite() || (d.size.array() < 0).any())
      throw InputError(fmt::format("drawable '{}': size ({}, {}, {}) is not finite and >= 0",
                                   d.name, d.size.x(), d.size.y(), d.size.z()));
    if (!finite(d.colour))
      throw InputError(fmt::format("drawable '{}': colour is not finite", d.name));
    if (d.shape == Shape::Container &&
        (!std::isfinite(d.wall) || d.wall <= 0 || 2 * d.wall >= d.size.head<2>().minCoeff() ||
         d.wall >= d.size.z()))
      throw InputError(
          fmt::format("drawable '{}': wall {} does not fit a container of ({}, {}, {})", d.name,
                      d.wall, d.size.x(), d.size.y(), d.size.z()));
    if (d.shape == Shape::Ellipsoid &&
        !(d.piece.whole.allFinite() && (d.piece.whole.array() > 0).all() &&
          std::isfinite(d.piece.lo) && std::isfinite(d.piece.hi) && d.piece.lo < d.piece.hi &&
          d.piece.zlo < d.piece.zhi))
      throw InputError(fmt::format(
          "drawable '{}': an ellipsoid piece [{}, {}] of ({}, {}, {}) "
          "has no volume",
          d.name, d.piece.lo, d.piece.hi, d.piece.whole.x(), d.piece.whole.y(), d.piece.whole.z()));
  }
  for (const ParticleSet& p : list.particles) {
    if (!std::isfinite(p.radius) || p.radius <= 0)
      throw InputError(fmt::format("particles '{}': radius {} is not > 0", p.name, p.radius));
    if (!finite(p.colour))
      throw InputError(fmt::format("particles '{}': colour is not finite", p.name));
    for (std::size_t i = 0; i < p.centres.size(); ++i)
      if (!p.centres[i].allFinite())
        throw InputError(fmt::format("particles '{}': centre {} is not finite", p.name, i));
  }
}

}  // namespace cutpour
