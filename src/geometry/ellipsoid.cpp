#include "cutpour/geometry/ellipsoid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cutpour {

EllipsoidPiece EllipsoidPiece::of_whole(const Vec3& diameters) {
  return {diameters, -diameters.x() / 2, diameters.x() / 2};
}

Eigen::Vector2d EllipsoidPiece::radii_at(double x) const {
  const double a = whole.x() / 2, f = 1 - (x * x) / (a * a);
  if (f <= 0) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(whole.y() / 2, whole.z() / 2) * std::sqrt(f);
}

namespace {

/// Where along x a piece spanning [lo, hi] is widest: nearest the whole's middle.
double widest_x(double lo, double hi) {
  return lo <= 0 && hi >= 0 ? 0.0 : std::min(std::abs(lo), std::abs(hi));
}

}  // namespace

Eigen::Vector2d EllipsoidPiece::z_span() const {
  const double r = radii_at(widest_x(lo, hi)).y();
  return {std::max(zlo, -r), std::min(zhi, r)};
}

Vec3 EllipsoidPiece::centre() const {
  if (!cut_in_z()) return {middle(), 0, 0};
  const Eigen::Vector2d span = z_span();
  return {middle(), 0, (span.x() + span.y()) / 2};
}

Vec3 EllipsoidPiece::box() const {
  const Eigen::Vector2d r = radii_at(widest_x(lo, hi));
  if (!cut_in_z()) return {hi - lo, 2 * r.x(), 2 * r.y()};
  // As wide as the cross-section where z is nearest its middle.
  const Eigen::Vector2d span = z_span();
  const double near = std::clamp(0.0, zlo, zhi) / r.y();
  return {hi - lo, 2 * r.x() * std::sqrt(std::max(0.0, 1 - near * near)), span.y() - span.x()};
}

double EllipsoidPiece::volume() const {
  const double a = whole.x() / 2, b = whole.y() / 2, c = whole.z() / 2;
  if (!cut_in_z())
    return std::numbers::pi * b * c * ((hi - lo) - (hi * hi * hi - lo * lo * lo) / (3 * a * a));
  // The cross-section's area within [zlo, zhi] (a circle's strip, stretched by ry / rz), summed
  // along x by Simpson's rule: exact for a cut through the axis, where the area is quadratic in
  // x, and the same points for both parts of a cut, so that their volumes add up to the whole's.
  const auto area = [&](double x) {
    const Eigen::Vector2d r = radii_at(x);
    const double R = r.y();
    if (R <= 0) return 0.0;
    const auto strip = [R](double z) {
      z = std::clamp(z, -R, R);
      return z * std::sqrt(std::max(0.0, R * R - z * z)) + R * R * std::asin(z / R);
    };
    return r.x() / R * (strip(zhi) - strip(zlo));
  };
  constexpr int kIntervals = 256;
  const double h = (hi - lo) / kIntervals;
  double sum = area(lo) + area(hi);
  for (int i = 1; i < kIntervals; ++i) sum += (i % 2 ? 4 : 2) * area(lo + i * h);
  return sum * h / 3;
}

double EllipsoidPiece::top_over(double x0, double x1) const {
  const double from = std::clamp(std::min(x0, x1) + middle(), lo, hi),
               to = std::clamp(std::max(x0, x1) + middle(), lo, hi);
  const double nearest = from <= 0 && to >= 0 ? 0.0 : (from > 0 ? from : to);
  return std::min(radii_at(nearest).y(), zhi) - centre().z();
}

std::vector<std::vector<Vec3>> EllipsoidPiece::rings(int count, int segments) const {
  // The whole's rings, evenly spaced in the angle about its centre (finer near the poles, where
  // the surface turns fastest), those within the piece and its rims: the pieces of one whole
  // share their facets, so that a cut does not change what a piece rests on. An even count puts
  // a flat facet, not an edge, under the middle; the points sit half a step off the bottom for
  // the same reason around x.
  const double a = whole.x() / 2;
  std::vector<double> xs{lo};
  for (int k = count - 1; k >= 0; --k) {
    const double x = a * std::cos(std::numbers::pi * k / (count - 1));
    if (x > lo + 1e-9 && x < hi - 1e-9) xs.push_back(x);
  }
  xs.push_back(hi);
  // A cut square to z moves the points beyond it onto its face, straight down or up.
  const double cz = centre().z();
  const auto at_z = [&](double z) { return std::clamp(z, zlo, zhi) - cz; };
  std::vector<std::vector<Vec3>> out;
  for (const double x : xs) {
    const Eigen::Vector2d r = radii_at(x);
    std::vector<Vec3> ring;
    if (r.maxCoeff() < 1e-9) {
      ring.push_back({x - middle(), 0, at_z(0)});
    } else {
      for (int i = 0; i < segments; ++i) {
        const double phi = 2 * std::numbers::pi * (i + 0.5) / segments;
        ring.push_back({x - middle(), r.x() * std::cos(phi), at_z(r.y() * std::sin(phi))});
      }
    }
    out.push_back(std::move(ring));
  }
  return out;
}

namespace {

/// The whole's outward unit normal at `q` (its own frame): the gradient of its
/// (x/a)^2 + (y/b)^2 + (z/c)^2.
Vec3 surface_normal(const Vec3& whole, const Vec3& q) {
  const Vec3 axes = whole / 2;
  return q.cwiseQuotient(axes.cwiseProduct(axes)).normalized();
}

}  // namespace

Vec3 EllipsoidPiece::normal_at(const Vec3& p) const {
  const Vec3 q = p + centre();
  if (std::abs(q.z() - zhi) < 1e-12) return Vec3::UnitZ();
  if (std::abs(q.z() - zlo) < 1e-12) return -Vec3::UnitZ();
  return surface_normal(whole, q);
}

std::vector<Vec3> EllipsoidPiece::hull(double inset) const {
  const auto all = rings(16, 20);
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < all.size(); ++k)
    for (const Vec3& p : all[k]) {
      Vec3 in = p - inset * normal_at(p);
      // Where the face of a cut square to z meets the surface, off the surface as well.
      const Vec3 q = p + centre();
      if (std::abs(normal_at(p).z()) == 1 && q.cwiseQuotient(whole / 2).squaredNorm() > 1 - 1e-9)
        in -= inset * surface_normal(whole, q);
      if (all[k].size() > 1 && k == 0) in.x() += inset;               // on the cut face at lo
      if (all[k].size() > 1 && k + 1 == all.size()) in.x() -= inset;  // at hi
      out.push_back(in);
    }
  return out;
}

Vec3 EllipsoidPiece::inside(const Vec3& u) const {
  const double x = u.x() * (hi - lo);
  const Eigen::Vector2d r = radii_at(x + middle()) * std::numbers::sqrt2;  // 2 / sqrt(2)
  if (!cut_in_z()) return {x, u.y() * r.x(), u.z() * r.y()};
  // z within the square's span that the cut leaves (where the square is as wide as at 0).
  const double z0 = std::max(zlo, -r.y() / 2), z1 = std::min(zhi, r.y() / 2);
  return {x, u.y() * r.x(), z0 + (u.z() + 0.5) * (z1 - z0) - centre().z()};
}

std::pair<EllipsoidPiece, EllipsoidPiece> EllipsoidPiece::split_at(double x) const {
  EllipsoidPiece below = *this, above = *this;
  below.hi = above.lo = x;
  return {below, above};
}

std::pair<EllipsoidPiece, EllipsoidPiece> EllipsoidPiece::split_at_z(double z) const {
  EllipsoidPiece below = *this, above = *this;
  below.zhi = above.zlo = z;
  return {below, above};
}

}  // namespace cutpour
