// Filling a container's cavity, counting where the liquid is, and the ideal pouring onset.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/fluid/fluid.hpp"

namespace cutpour::fluid {

double fill_spacing(const Container& c, int count, double fraction) {
  c.validate();
  if (count < 1) throw InputError(fmt::format("fill: particle count {} is below 1", count));
  if (!std::isfinite(fraction) || fraction <= 0 || fraction > 1)
    throw InputError(fmt::format("fill: fraction {} is not in (0, 1]", fraction));
  return std::cbrt(fraction * c.inner_size().prod() / count);
}

Fluid fill(const Container& c, const Pose& pose, int count, double fraction,
           const FluidParams& params, double settle_time, const std::vector<Collider>& others) {
  const double d = fill_spacing(c, count, fraction);
  if (!pose.matrix().allFinite()) throw InputError("fill: container pose is not finite");
  if (!std::isfinite(settle_time) || settle_time < 0 || settle_time > 600)
    throw InputError(fmt::format("fill: settle time {} s is not in [0, 600]", settle_time));
  Fluid fluid(d, params);
  // A lattice of nx * ny columns filling the cavity's floor, its layer height chosen so that
  // every particle has the volume d^3: the filled lattice has the nominal height. A nearly full
  // cavity may not hold the last, partial layer under its rim: then one column more each way
  // (fewer, taller layers; the settling evens them out).
  const Vec3 inner = c.inner_size();
  const double r = fluid.particle_radius();
  int nx = 0, ny = 0, layer = 0, layers = 0;
  double dx = 0, dy = 0, dz = 0, z0 = 0;
  for (int more = 0;; ++more) {
    nx = std::max(1, static_cast<int>(std::floor(inner.x() / d))) + more;
    ny = std::max(1, static_cast<int>(std::floor(inner.y() / d))) + more;
    dx = inner.x() / nx, dy = inner.y() / ny, dz = d * d * d / (dx * dy);
    layer = nx * ny;
    layers = (count + layer - 1) / layer;
    z0 = -c.size.z() / 2 + c.wall + std::max(r, dz / 2);
    if (z0 + (layers - 1) * dz <= c.size.z() / 2 - r) break;
    if (more == 1)
      throw InputError(fmt::format("fill: {} particles of {} m do not fit the cavity", count, d));
  }
  std::vector<Vec3> points;
  points.reserve(count);
  uint32_t seed = 12345;
  const auto jitter = [&] {  // a tiny deterministic offset that breaks the lattice's symmetry
    seed = seed * 1664525u + 1013904223u;
    return 0.02 * d * ((seed >> 8) / 16777216.0 - 0.5);
  };
  for (int k = 0; k < layers; ++k) {
    const int here = std::min(layer, count - k * layer);
    for (int m = 0; m < here; ++m) {
      const int cell = here == layer ? m : static_cast<int>((m + 0.5) * layer / here);
      const int i = cell % nx, j = cell / nx;
      const Vec3 local(-inner.x() / 2 + (i + 0.5) * dx + jitter(),
                       -inner.y() / 2 + (j + 0.5) * dy + jitter(), z0 + k * dz);
      points.push_back(pose * local);
    }
  }
  fluid.add_particles(points);
  std::vector<Collider> colliders = others;
  colliders.push_back(Collider::container(c, pose));
  // Equal steps of at most 1/60 s: a sliver of a last step would turn the solver's position
  // corrections into huge velocities.
  const int steps = static_cast<int>(std::ceil(settle_time * 60 - 1e-9));
  for (int k = 0; k < steps; ++k) fluid.step(settle_time / steps, colliders);
  return fluid;
}

namespace {

bool in_local_cavity(const Container& c, const Vec3& q, double tolerance) {
  const Vec3 half = c.inner_size() / 2;
  return std::abs(q.x()) <= half.x() + tolerance && std::abs(q.y()) <= half.y() + tolerance &&
         q.z() >= -c.size.z() / 2 + c.wall - tolerance && q.z() <= c.size.z() / 2 + tolerance;
}

}  // namespace

bool in_cavity(const Container& c, const Pose& pose, const Vec3& point, double tolerance) {
  return in_local_cavity(c, pose.inverse() * point, tolerance);
}

FluidCount count(const std::vector<Vec3>& positions, double ml_per_particle,
                 const std::vector<PlacedContainer>& containers, double tolerance) {
  if (!std::isfinite(tolerance) || tolerance < 0)
    throw InputError(fmt::format("count: tolerance {} m is negative", tolerance));
  std::vector<Pose> inverse;
  for (const PlacedContainer& pc : containers) {
    pc.shape.validate();
    inverse.push_back(pc.pose.inverse());
  }
  FluidCount out;
  out.in.assign(containers.size(), 0);
  out.total = static_cast<int>(positions.size());
  out.ml_per_particle = ml_per_particle;
  for (const Vec3& x : positions) {
    size_t k = 0;
    while (k < containers.size() &&
           !in_local_cavity(containers[k].shape, inverse[k] * x, tolerance))
      ++k;
    if (k < containers.size())
      ++out.in[k];
    else
      ++out.elsewhere;
  }
  return out;
}

double ideal_onset_angle(double length, double height, double fraction) {
  if (!std::isfinite(length) || !std::isfinite(height) || length <= 0 || height <= 0)
    throw InputError(fmt::format("onset: cavity {} x {} m is not positive", length, height));
  if (!std::isfinite(fraction) || fraction <= 0 || fraction > 1)
    throw InputError(fmt::format("onset: fill fraction {} is not in (0, 1]", fraction));
  // Cross-section L x H, tilted by a about the lower rim edge; the surface is horizontal and
  // passes through that edge at the onset. f >= 1/2: a trapezoid of mean height H - L tan(a)/2
  // equals f H; f < 1/2: a triangle with legs H and H / tan(a) of area f H L.
  if (fraction >= 0.5) return std::atan(2 * (1 - fraction) * height / length);
  return std::atan(height / (2 * fraction * length));
}

double ideal_onset_of(const Container& c, double ml, double length) {
  c.validate();
  const Vec3 inner = c.inner_size();
  const double height = inner.z() - c.spout.depth;
  const double fill = std::clamp(ml * 1e-6 / (inner.x() * inner.y() * height), 1e-3, 1.0);
  return ideal_onset_angle(length, height, fill);
}

double particle_onset_angle(double length, double height, double fraction, double spacing,
                            double radius) {
  const double ideal = ideal_onset_angle(length, height, fraction);
  if (!std::isfinite(spacing) || !std::isfinite(radius) || spacing < 0 || radius < 0)
    throw InputError(fmt::format("onset: spacing {} m, radius {} m", spacing, radius));
  // The ideal surface's height at the lower wall, in the cavity's frame, at tilt a (the walls
  // continued above the rim): a trapezoid while it covers the bottom, then a triangle of the
  // same area f H L.
  const double h0 = fraction * height;
  const auto margin = [&](double a) {
    const double t = std::tan(a);
    const double lip = t <= 2 * h0 / length ? h0 + length / 2 * t : std::sqrt(2 * h0 * length * t);
    return lip - height - radius * t - spacing / (2 * std::cos(a));
  };
  constexpr double kRight = 1.5707963267948966;
  const double step = 0.001;
  double lo = ideal;
  if (margin(lo) >= 0) return lo;
  for (double hi = ideal + step; hi < kRight; lo = hi, hi += step) {
    if (margin(hi) < 0) continue;
    for (int k = 0; k < 60; ++k) {
      const double mid = (lo + hi) / 2;
      (margin(mid) >= 0 ? hi : lo) = mid;
    }
    return hi;
  }
  return -1;
}

double pour_onset(std::vector<double> departures, int count, double window) {
  if (count < 1 || !std::isfinite(window) || window < 0)
    throw InputError(fmt::format("pour onset: count {}, window {} rad", count, window));
  std::sort(departures.begin(), departures.end());
  for (size_t i = 0; i + count - 1 < departures.size(); ++i)
    if (departures[i + count - 1] - departures[i] <= window) return departures[i];
  return -1;
}

}  // namespace cutpour::fluid
