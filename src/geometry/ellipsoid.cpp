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

Vec3 EllipsoidPiece::box() const {
  // Widest where it is nearest the whole's middle.
  const double widest = lo <= 0 && hi >= 0 ? 0.0 : std::min(std::abs(lo), std::abs(hi));
  const Eigen::Vector2d r = radii_at(widest);
  return {hi - lo, 2 * r.x(), 2 * r.y()};
}

double EllipsoidPiece::volume() const {
  const double a = whole.x() / 2, b = whole.y() / 2, c = whole.z() / 2;
  return std::numbers::pi * b * c * ((hi - lo) - (hi * hi * hi - lo * lo * lo) / (3 * a * a));
}

double EllipsoidPiece::top_over(double x0, double x1) const {
  const double from = std::clamp(std::min(x0, x1) + middle(), lo, hi),
               to = std::clamp(std::max(x0, x1) + middle(), lo, hi);
  const double nearest = from <= 0 && to >= 0 ? 0.0 : (from > 0 ? from : to);
  return radii_at(nearest).y();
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
  std::vector<std::vector<Vec3>> out;
  for (const double x : xs) {
    const Eigen::Vector2d r = radii_at(x);
    std::vector<Vec3> ring;
    if (r.maxCoeff() < 1e-9) {
      ring.push_back({x - middle(), 0, 0});
    } else {
      for (int i = 0; i < segments; ++i) {
        const double phi = 2 * std::numbers::pi * (i + 0.5) / segments;
        ring.push_back({x - middle(), r.x() * std::cos(phi), r.y() * std::sin(phi)});
      }
    }
    out.push_back(std::move(ring));
  }
  return out;
}

Vec3 EllipsoidPiece::normal_at(const Vec3& p) const {
  const Vec3 axes = whole / 2;  // the gradient of the whole's (x/a)^2 + (y/b)^2 + (z/c)^2
  return (p + Vec3(middle(), 0, 0)).cwiseQuotient(axes.cwiseProduct(axes)).normalized();
}

std::vector<Vec3> EllipsoidPiece::hull(double inset) const {
  const auto all = rings(16, 20);
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < all.size(); ++k)
    for (const Vec3& p : all[k]) {
      Vec3 in = p - inset * normal_at(p);
      if (all[k].size() > 1 && k == 0) in.x() += inset;               // on the cut face at lo
      if (all[k].size() > 1 && k + 1 == all.size()) in.x() -= inset;  // at hi
      out.push_back(in);
    }
  return out;
}

Vec3 EllipsoidPiece::inside(const Vec3& u) const {
  const double x = u.x() * (hi - lo);
  const Eigen::Vector2d r = radii_at(x + middle()) * std::numbers::sqrt2;  // 2 / sqrt(2)
  return {x, u.y() * r.x(), u.z() * r.y()};
}

std::pair<EllipsoidPiece, EllipsoidPiece> EllipsoidPiece::split_at(double x) const {
  return {{whole, lo, x}, {whole, x, hi}};
}

}  // namespace cutpour
