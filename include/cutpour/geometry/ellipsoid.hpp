#pragma once
/// Pieces of an ellipsoid cut square to its x axis and to its z axis: a whole round food, its
/// halves, its slices and its end caps, and the wedges of a half turned cut face up and cut
/// again (docs/world.md, "Round foods"). A piece's frame is the centre of its bounding box, its
/// axes the whole's.
#include <cmath>
#include <vector>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

struct EllipsoidPiece {
  Vec3 whole = Vec3::Zero();  ///< the whole ellipsoid's diameters (m)
  double lo = 0, hi = 0;      ///< the piece's span along x, from the whole's centre (m)
  /// Its span along z (m): the whole's (infinite bounds) unless a cut square to z made it.
  double zlo = -INFINITY, zhi = INFINITY;

  /// The whole ellipsoid of `diameters`.
  static EllipsoidPiece of_whole(const Vec3& diameters);
  /// The size of its bounding box.
  Vec3 box() const;
  /// Its volume (m^3): pi b c [(hi - lo) - (hi^3 - lo^3) / (3 a^2)] for semi-axes a, b, c.
  double volume() const;
  /// A whole of round footprint (x and y diameters equal): any horizontal axis can be its x.
  bool turns_freely() const {
    return std::abs(whole.x() - whole.y()) < 1e-9 && lo == -whole.x() / 2 && hi == whole.x() / 2 &&
           !cut_in_z();
  }
  /// Whether a cut square to z bounds it.
  bool cut_in_z() const { return std::isfinite(zlo) || std::isfinite(zhi); }
  /// Its bounds in z as numbers that a file can hold: an open side at the whole's surface.
  Eigen::Vector2d z_bounds() const {
    return {std::max(zlo, -whole.z() / 2), std::min(zhi, whole.z() / 2)};
  }
  /// Where along x the piece's frame is, from the whole's centre.
  double middle() const { return (lo + hi) / 2; }
  /// Where the piece's frame is in the whole's: (middle(), 0, the middle of its span in z).
  Vec3 centre() const;
  /// The semi-axes (y, z) of the whole's cross-section at whole-frame x (0 beyond the ends).
  Eigen::Vector2d radii_at(double x) const;
  /// Its span along z at the widest of its x (whole frame): the cross-section's, within the
  /// cut's bounds.
  Eigen::Vector2d z_span() const;
  /// The height of its top over x in [x0, x1] of its own frame, from its centre: where pads
  /// lying across it there first touch.
  double top_over(double x0, double x1) const;
  /// Cross-sections of `segments` points each, in its own frame, from lo to hi: its rims and
  /// those of the whole's `count` rings (evenly spaced in angle) that lie within it; a pole is
  /// one point. Their convex hull is the piece.
  std::vector<std::vector<Vec3>> rings(int count, int segments) const;
  /// The outward unit normal at `p`, a point of the surface in the piece's own frame: the
  /// whole's, or on a face of a cut square to z, that face's.
  Vec3 normal_at(const Vec3& p) const;
  /// The points of its collision hull (16 of the whole's rings, 20 points round each), moved in
  /// by `inset` (off the curved surface along its normal, off a cut face): a hull that a
  /// physics engine grows by `inset` all round is the piece.
  std::vector<Vec3> hull(double inset = 0) const;
  /// A point inside the piece for `u` in [-0.5, 0.5]^3 (its box's unit cube): at u's place
  /// along x, the square of y and z shrunk into the cross-section there.
  Vec3 inside(const Vec3& u) const;
  /// The two pieces of a cut at whole-frame x (the part below it first).
  std::pair<EllipsoidPiece, EllipsoidPiece> split_at(double x) const;
  /// The two pieces of a cut square to z at whole-frame z (the part below it first).
  std::pair<EllipsoidPiece, EllipsoidPiece> split_at_z(double z) const;
  bool operator==(const EllipsoidPiece&) const = default;
};

}  // namespace cutpour
