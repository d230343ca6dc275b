// The position-based fluid solver: prediction, neighbour grid, density constraint with wall
// density, colliders, XSPH viscosity and vorticity confinement (docs/fluid.md).
#include "cutpour/fluid/fluid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour::fluid {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSkin = 1e-6;  // m a projected particle is kept off a collider's face
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const Vec3& v) {
  return v.allFinite();
}
bool finite(const Pose& p) {
  return p.matrix().allFinite();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

double ipow(double x, int n) {
  double r = 1;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

struct Box {
  Vec3 lo, hi;
};

inline bool inside(const Box& b, const Vec3& q) {
  return q.x() > b.lo.x() && q.y() > b.lo.y() && q.z() > b.lo.z() && q.x() < b.hi.x() &&
         q.y() < b.hi.y() && q.z() < b.hi.z();
}

Box grown(const Box& b, double by) {
  return Box{b.lo.array() - by, b.hi.array() + by};
}

struct Hit {
  double t = 2;
  int axis = -1;
  double face = 0;  // the entered face's coordinate on `axis`
  double sign = 0;  // its outward normal along `axis`
  int solid = -1;   // which of a collider's solids (set by the caller)
};

// Where the segment a + t (b - a), t in [0, 1], enters the box from outside; t = 2 if it does not.
inline Hit entry(const Box& box, const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)  // the common case first: both ends beyond one face
    if ((a[k] <= box.lo[k] && b[k] <= box.lo[k]) || (a[k] >= box.hi[k] && b[k] >= box.hi[k]))
      return Hit{};
  Hit hit;
  double t0 = -kInf, t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    const double d = b[k] - a[k];
    if (d == 0) {
      if (a[k] <= box.lo[k] || a[k] >= box.hi[k]) return Hit{};
      continue;
    }
    const double near = d > 0 ? box.lo[k] : box.hi[k];
    const double far = d > 0 ? box.hi[k] : box.lo[k];
    const double tn = (near - a[k]) / d;
    if (tn > t0) {
      t0 = tn;
      hit.axis = k;
      hit.face = near;
      hit.sign = d > 0 ? -1 : 1;
    }
    t1 = std::min(t1, (far - a[k]) / d);
  }
  if (hit.axis < 0 || t0 >= t1 || t0 < 0 || t0 > 1) return Hit{};
  hit.t = t0;
  return hit;
}

// Moves q out of the box through its nearest face.
void push_out(const Box& box, Vec3& q) {
  int axis = 0;
  double best = kInf, face = 0, sign = 0;
  for (int k = 0; k < 3; ++k) {
    if (q[k] - box.lo[k] < best) best = q[k] - box.lo[k], axis = k, face = box.lo[k], sign = -1;
    if (box.hi[k] - q[k] < best) best = box.hi[k] - q[k], axis = k, face = box.hi[k], sign = 1;
  }
  q[axis] = face + sign * kSkin;
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  if (s <= 0) return a;
  if (s >= 1) return b;
  Pose p = Pose::Identity();
  p.linear() = Quat(a.linear()).slerp(s, Quat(b.linear())).toRotationMatrix();
  p.translation() = (1 - s) * a.translation() + s * b.translation();
  return p;
}

// The poly6 kernel's mass below the plane z = u h (u in units of h) and its derivative in u.
double poly6_cdf(double u) {
  if (u <= -1) return 0;
  if (u >= 1) return 1;
  const double u2 = u * u;
  return 0.5 + 315.0 / 256 * u * (1 + u2 * (-4.0 / 3 + u2 * (6.0 / 5 + u2 * (-4.0 / 7 + u2 / 9))));
}
double poly6_pdf(double u) {
  return std::abs(u) >= 1 ? 0 : 315.0 / 256 * ipow(1 - u * u, 4);
}

}  // namespace

// ---- parameters and colliders ---------------------------------------------------------------

void Container::validate() const {
  require(finite(size) && (size.array() > 0).all(),
          fmt::format("container size ({}, {}, {}) is not positive", size.x(), size.y(), size.z()));
  require(std::isfinite(wall) && wall > 0, fmt::format("container wall {} is not positive", wall));
  require(2 * wall < std::min(size.x(), size.y()) && wall < size.z(),
          fmt::format("container wall {} leaves no cavity in ({}, {}, {})", wall, size.x(),
                      size.y(), size.z()));
  const std::string problem = spout_problem(size, wall, spout);
  require(problem.empty(), problem);
}

Collider Collider::box(const Vec3& size, const Pose& start, const Pose& end) {
  require(finite(size) && (size.array() > 0).all(), "collider box size is not positive");
  return Collider{Kind::Box, size, 0, start, end, {}};
}

Collider Collider::container(const Container& c, const Pose& start, const Pose& end) {
  c.validate();
  return Collider{Kind::Container, c.size, c.wall, start, end, c.spout};
}

void FluidParams::validate() const {
  const auto in = [](double v, double lo, double hi, const char* name) {
    require(std::isfinite(v) && v >= lo && v <= hi,
            fmt::format("fluid parameter {} = {} is not in [{}, {}]", name, v, lo, hi));
  };
  in(kernel_ratio, 1.01, 4, "kernel_ratio");
  in(radius_ratio, 0.05, 1, "radius_ratio");
  in(iterations, 1, 100, "iterations");
  in(max_substep, 1e-5, 0.1, "max_substep");
  in(max_substeps, 1, 1000, "max_substeps");
  in(max_column_sag, 0.01, 100, "max_column_sag");
  in(cfl, 0.01, 10, "cfl");
  in(relaxation, 1e-6, 100, "relaxation");
  in(omega, 0.05, 2, "omega");
  in(cohesion, 0, 1, "cohesion");
  in(wall_density, 0, 2, "wall_density");
  in(scorr_k, 0, 10, "scorr_k");
  in(scorr_n, 1, 8, "scorr_n");
  in(scorr_dq, 0.01, 0.99, "scorr_dq");
  in(xsph, 0, 1, "xsph");
  in(vorticity, 0, 1e3, "vorticity");
  in(friction, 0, 1, "friction");
  in(max_speed, 0.01, 1e3, "max_speed");
  require(finite(gravity), "fluid parameter gravity is not finite");
}

// A collider during one substep, in its own frame.
struct Fluid::Prepared {
  Pose inv_start, inv_end, end;  // collider_T_map at the substep's start and end; map_T_collider
  std::array<Box, 7> solids;     // the solid parts (container_walls: walls on the bottom)
  std::array<Box, 7> grown;      // the same grown by the particle radius, overlapping
  std::array<Box, 7> near;       // the same grown by the kernel radius: wall density within
  std::array<int, 7> across{};   // walls: the axis each is thin along (0 x, 1 y)
  int count = 0;
  Box bound;  // the outer box grown by the particle radius
  Box reach;  // the outer box grown by the kernel radius
  Box world;  // map-frame box around `reach` at the substep's start and end
  bool has_cavity = false;
  Box free_cavity;  // containers: segments between two points in here hit nothing
  Box deep_cavity;  // containers: points in here are farther than h from every wall
};

// ---- the solver ------------------------------------------------------------------------------

Fluid::Fluid(double spacing, const FluidParams& params) : params_(params) {
  require(std::isfinite(spacing) && spacing > 1e-4 && spacing < 1,
          fmt::format("fluid spacing {} m is not in (0.0001, 1)", spacing));
  params_.validate();
  spacing_ = spacing;
  h_ = params_.kernel_ratio * spacing;
  radius_ = params_.radius_ratio * spacing;
  poly6_ = 315 / (64 * kPi * ipow(h_, 9));
  spiky_ = -45 / (kPi * ipow(h_, 6));
  // Rest density and gradient sum of a particle inside a cubic lattice of the spacing.
  const double h2 = h_ * h_;
  const int reach = static_cast<int>(std::ceil(params_.kernel_ratio));
  double rho = 0, grad2 = 0, surface = 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k) {
        const double r2 = (i * i + j * j + k * k) * spacing * spacing;
        if (r2 >= h2) continue;
        rho += poly6_ * ipow(h2 - r2, 3);
        if (k <= 0) surface += poly6_ * ipow(h2 - r2, 3);
        if (r2 > 0) grad2 += ipow(spiky_ * ipow(h_ - std::sqrt(r2), 2), 2);
      }
  rest_density_ = rho;
  surface_density_ = surface / rho;
  rest_gradient_sum_ = grad2 / (rho * rho);
  epsilon_ = params_.relaxation * rest_gradient_sum_;
  scorr_scale_ = -params_.scorr_k / (rest_gradient_sum_ + epsilon_);
  const double dq = params_.scorr_dq * h_;
  scorr_w_ = poly6_ * ipow(h2 - dq * dq, 3);
}

void Fluid::add_particles(const std::vector<Vec3>& positions, const Vec3& velocity) {
  require(finite(velocity), "fluid: particle velocity is not finite");
  for (const Vec3& q : positions) require(finite(q), "fluid: particle position is not finite");
  x_.insert(x_.end(), positions.begin(), positions.end());
  v_.resize(x_.size(), velocity);
}

void Fluid::add_particles(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities) {
  require(positions.size() == velocities.size(), "fluid: one velocity per particle is needed");
  for (const Vec3& v : velocities) require(finite(v), "fluid: particle velocity is not finite");
  add_particles(positions);
  std::copy(velocities.begin(), velocities.end(), v_.end() - static_cast<long>(velocities.size()));
}

std::vector<double> Fluid::relative_densities() const {
  Grid grid;
  std::vector<std::array<int, 2>> pairs;
  find_pairs(x_, h_, grid, pairs);
  const double h2 = h_ * h_;
  std::vector<double> rho(x_.size(), poly6_ * ipow(h2, 3));
  for (const auto& [i, j] : pairs) {
    const double w = poly6_ * ipow(h2 - (x_[i] - x_[j]).squaredNorm(), 3);
    rho[i] += w;
    rho[j] += w;
  }
  for (double& r : rho) r /= rest_density_;
  return rho;
}

void Fluid::find_pairs(const std::vector<Vec3>& points, double radius, Grid& grid,
                       std::vector<std::array<int, 2>>& pairs) {
  // Cells of size `radius` keyed z | y | x (21 bits each), so that the three cells x-1..x+1 of
  // a row are adjacent in key order. Sorting (key, index) makes the pair order depend on the
  // positions only.
  constexpr int64_t kOffset = int64_t{1} << 20;
  const auto coord = [&](double v) {
    return static_cast<uint64_t>(
        std::clamp(static_cast<int64_t>(std::floor(std::clamp(v / radius, -1e7, 1e7))) + kOffset,
                   int64_t{1}, 2 * kOffset - 2));
  };
  const auto key = [](uint64_t x, uint64_t y, uint64_t z) { return (z << 42) | (y << 21) | x; };
  const size_t n = points.size();
  grid.order.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& q = points[i];
    grid.order[i] = {key(coord(q.x()), coord(q.y()), coord(q.z())), static_cast<int>(i)};
  }
  std::sort(grid.order.begin(), grid.order.end());
  grid.cell_key.clear();
  grid.cell_start.clear();
  for (size_t s = 0; s < n; ++s)
    if (s == 0 || grid.order[s].first != grid.order[s - 1].first) {
      grid.cell_key.push_back(grid.order[s].first);
      grid.cell_start.push_back(static_cast<int>(s));
    }
  grid.cell_start.push_back(static_cast<int>(n));

  grid.position.resize(n);
  for (size_t s = 0; s < n; ++s) grid.position[s] = points[grid.order[s].second];

  // Each pair once: the rest of the own cell and x+1 of its row, then the rows after it in key
  // order (y+1 in the own layer, y-1..y+1 in the layer z+1).
  const double r2max = radius * radius;
  const uint64_t mask = (uint64_t{1} << 21) - 1;
  constexpr int kRows[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};  // (dy, dz)
  pairs.clear();
  for (size_t c = 0; c + 1 < grid.cell_start.size(); ++c) {
    const uint64_t k = grid.cell_key[c];
    const uint64_t x = k & mask, y = (k >> 21) & mask, z = k >> 42;
    std::array<std::pair<int, int>, 5> runs;
    for (int r = 0; r < 5; ++r) {
      const uint64_t lo = key(x - 1, y + kRows[r][0], z + kRows[r][1]), hi = lo + 2;
      auto first = r == 0 ? grid.cell_key.begin() + c
                          : std::lower_bound(grid.cell_key.begin(), grid.cell_key.end(), lo);
      auto last = first;
      while (last != grid.cell_key.end() && *last <= hi) ++last;
      runs[r] = {grid.cell_start[first - grid.cell_key.begin()],
                 grid.cell_start[last - grid.cell_key.begin()]};
    }
    for (int s = grid.cell_start[c]; s < grid.cell_start[c + 1]; ++s) {
      const Vec3 pi = grid.position[s];
      const int i = grid.order[s].second;
      for (int r = 0; r < 5; ++r)
        for (int t = r == 0 ? s + 1 : runs[r].first; t < runs[r].second; ++t)
          if ((grid.position[t] - pi).squaredNorm() < r2max)
            pairs.push_back({i, grid.order[t].second});
    }
  }
}

double Fluid::column_layers(const std::vector<Collider>& colliders) const {
  const double g = params_.gravity.norm();
  if (g == 0) return 0;
  const Vec3 up = -params_.gravity / g;
  double most = 0;
  for (const Collider& c : colliders) {
    if (c.kind != Collider::Kind::Container) continue;
    const Container shape = c.shape();
    const Pose collider_T_map = c.start.inverse();
    double lo = kInf, hi = -kInf;
    for (const Vec3& x : x_) {
      if (!in_cavity(shape, Pose::Identity(), collider_T_map * x, 0)) continue;
      lo = std::min(lo, up.dot(x));
      hi = std::max(hi, up.dot(x));
    }
    if (hi >= lo) most = std::max(most, (hi - lo) / spacing_ + 1);
  }
  return most;
}

void Fluid::step(double dt, const std::vector<Collider>& colliders) {
  require(std::isfinite(dt) && dt > 0 && dt <= 1, fmt::format("fluid: step dt {} s", dt));
  for (const Collider& c : colliders) {
    require(finite(c.start) && finite(c.end), "fluid: collider pose is not finite");
    require(finite(c.size) && (c.size.array() > 0).all(), "fluid: collider size is not positive");
    if (c.kind == Collider::Kind::Container) c.shape().validate();
  }
  double vmax = 0;
  for (const Vec3& v : v_) vmax = std::max(vmax, v.norm());
  const double by_time = std::ceil(dt / params_.max_substep - 1e-9);
  const double by_speed = std::ceil(vmax * dt / (params_.cfl * spacing_));
  // Each substep gravity sinks every layer by g dt^2 and the iterations must push the column
  // back up: substeps such that layers * g dt^2 / spacing <= max_column_sag.
  const double layers = column_layers(colliders);
  const double by_column = std::ceil(
      dt * std::sqrt(layers * params_.gravity.norm() / (params_.max_column_sag * spacing_)) - 1e-9);
  const int n = static_cast<int>(std::clamp(std::max({by_time, by_speed, by_column}), 1.0,
                                            static_cast<double>(params_.max_substeps)));
  last_substeps_ = n;

  std::vector<Prepared> prepared(colliders.size());
  for (size_t k = 0; k < colliders.size(); ++k) {
    const Collider& c = colliders[k];
    Prepared& p = prepared[k];
    const Vec3 h = c.size / 2;
    const auto part = [&](const Vec3& centre, const Vec3& half) {
      return Box{centre - half, centre + half};
    };
    p.bound = grown(part(Vec3::Zero(), h), radius_);
    p.reach = grown(part(Vec3::Zero(), h), h_);
    if (c.kind == Collider::Kind::Box) {
      p.count = 1;
      p.solids[0] = part(Vec3::Zero(), h);
      p.grown[0] = p.bound;
      p.near[0] = p.reach;
      continue;
    }
    const std::vector<AABB> walls = container_walls(c.size, c.wall, c.spout);
    p.count = static_cast<int>(walls.size());
    for (int b = 0; b < p.count; ++b) {
      p.solids[b] = Box{walls[b].min, walls[b].max};
      p.grown[b] = grown(p.solids[b], radius_);
      p.near[b] = grown(p.solids[b], h_);
      p.across[b] = walls[b].size().x() < walls[b].size().y() ? 0 : 1;
    }
    const double w = c.wall;
    const Vec3 in = h - Vec3(w, w, 0);
    const Box cavity{Vec3(-in.x(), -in.y(), -h.z() + w), Vec3(in.x(), in.y(), kInf)};
    p.free_cavity = grown(cavity, -radius_);
    p.deep_cavity = grown(cavity, -h_);
    p.has_cavity = (p.free_cavity.hi.array() > p.free_cavity.lo.array()).all();
  }
  for (int s = 0; s < n; ++s) {
    for (size_t k = 0; k < colliders.size(); ++k) {
      const Collider& c = colliders[k];
      Prepared& p = prepared[k];
      const Pose start = interpolate(c.start, c.end, static_cast<double>(s) / n);
      p.inv_start = start.inverse();
      p.end = interpolate(c.start, c.end, static_cast<double>(s + 1) / n);
      p.inv_end = p.end.inverse();
      p.world = Box{Vec3::Constant(kInf), Vec3::Constant(-kInf)};
      for (const Pose* pose : {&start, static_cast<const Pose*>(&p.end)}) {
        const Vec3 centre = *pose * Vec3::Zero();
        const Vec3 half = pose->linear().cwiseAbs() * (c.size / 2 + Vec3::Constant(h_));
        p.world.lo = p.world.lo.cwiseMin(centre - half);
        p.world.hi = p.world.hi.cwiseMax(centre + half);
      }
    }
    substep(dt / n, prepared);
  }
  time_ += dt;
}

void Fluid::roll_off_rim(const Prepared& c, int wall, double dt, Vec3& b) const {
  // A rim is round: on a half-cylinder as wide as the wall's top (grown by the radius) the
  // gravity pressing a particle onto the top would move it sideways by g_n u / R, u its offset
  // from the wall's middle. On the flat top it would stay (5 of 225 particles did, counted
  // spilled); this moves it as the round top would, towards the nearer side.
  const int across = c.across[wall];
  const Box& s = c.solids[wall];
  const double reach = (s.hi[across] - s.lo[across]) / 2 + radius_;
  const double u = std::clamp(b[across] - (s.hi[across] + s.lo[across]) / 2, -reach, reach);
  const double pressing = -(c.inv_end.linear() * params_.gravity).z();
  if (pressing > 0) b[across] += dt * dt * pressing * u / reach;
}

void Fluid::collide(const std::vector<Prepared>& colliders, bool prediction, double dt) {
  const size_t n = x_.size();
  if (prediction) {
    wall_rho_.assign(n, 0);
    wall_grad_.assign(n, Vec3::Zero());
  }
  // A collider away from every particle's start and prediction touches none of them.
  Box cloud{Vec3::Constant(kInf), Vec3::Constant(-kInf)};
  for (size_t i = 0; i < n; ++i) {
    cloud.lo = cloud.lo.cwiseMin(x_[i]).cwiseMin(p_[i]);
    cloud.hi = cloud.hi.cwiseMax(x_[i]).cwiseMax(p_[i]);
  }
  for (const Prepared& c : colliders) {
    if ((cloud.hi.array() < c.world.lo.array()).any() ||
        (cloud.lo.array() > c.world.hi.array()).any())
      continue;
    for (size_t i = 0; i < n; ++i) {
      if (!inside(c.world, p_[i]) && !inside(c.world, x_[i]) &&
          entry(c.world, x_[i], p_[i]).axis < 0)
        continue;
      Vec3 b = c.inv_end * p_[i];
      const bool in_cavity = c.has_cavity && inside(c.free_cavity, b);
      if (!(in_cavity && inside(c.free_cavity, c.inv_start * x_[i]))) {
        Vec3 a = c.inv_start * x_[i];
        if (inside(c.bound, a) || inside(c.bound, b) || entry(c.bound, a, b).axis >= 0) {
          // A start inside a solid (spawned there, or pushed in by another collider) leaves it
          // through the nearest face first.
          for (int k = 0; k < c.count; ++k)
            if (inside(c.grown[k], a)) push_out(c.grown[k], a);
          int on_wall_top = -1;
          const bool moved = slide_out(c, a, b, on_wall_top);
          if (prediction && on_wall_top >= 0) roll_off_rim(c, on_wall_top, dt, b);
          if (moved) p_[i] = c.end * b;
        }
      }
      if (!prediction || !inside(c.reach, b) || (c.has_cavity && inside(c.deep_cavity, b)))
        continue;
      add_wall_density(c, i, b);
    }
  }
}

bool Fluid::slide_out(const Prepared& c, Vec3& a, Vec3& b, int& on_wall_top) const {
  const double keep = 1 - params_.friction;
  bool moved = false;
  for (int pass = 0;; ++pass) {
    Hit first;
    for (int k = 0; k < c.count; ++k) {
      const Hit hit = entry(c.grown[k], a, b);
      if (hit.t < first.t) {
        first = hit;
        first.solid = k;
      }
    }
    if (first.axis < 0) break;
    moved = true;
    const bool wall = c.count > 1 && first.solid >= 1;  // a container's, not its bottom
    on_wall_top = wall && first.axis == 2 && first.sign > 0 ? first.solid : -1;
    if (pass == 4) {  // still entering after four slides: stay at the last contact
      b = a;
      break;
    }
    const Vec3 contact = a + first.t * (b - a);
    Vec3 slide = b - contact;
    slide[first.axis] = 0;
    b = contact + keep * slide;
    b[first.axis] = first.face + first.sign * kSkin;
    a = contact;
    a[first.axis] = b[first.axis];
  }
  return moved;
}

void Fluid::add_wall_density(const Prepared& c, size_t i, const Vec3& b) {
  // A product of the kernel's marginals along the box axes.
  double frac = 0;
  Vec3 grad = Vec3::Zero();
  for (int k = 0; k < c.count; ++k) {
    const Box& s = c.solids[k];
    if (!inside(c.near[k], b)) continue;
    double f[3], g[3];
    for (int a = 0; a < 3; ++a) {
      const double hi = (s.hi[a] - b[a]) / h_, lo = (s.lo[a] - b[a]) / h_;
      f[a] = poly6_cdf(hi) - poly6_cdf(lo);
      g[a] = -(poly6_pdf(hi) - poly6_pdf(lo)) / h_;
    }
    frac += f[0] * f[1] * f[2];
    grad += Vec3(g[0] * f[1] * f[2], f[0] * g[1] * f[2], f[0] * f[1] * g[2]);
  }
  wall_rho_[i] += params_.wall_density * frac * rest_density_;
  wall_grad_[i] += params_.wall_density * (c.end.linear() * grad);
}

void Fluid::substep(double dt, const std::vector<Prepared>& colliders) {
  const size_t n = x_.size();
  if (n == 0) return;
  p_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    v_[i] += dt * params_.gravity;
    const double speed = v_[i].norm();
    if (speed > params_.max_speed) v_[i] *= params_.max_speed / speed;
    p_[i] = x_[i] + dt * v_[i];
  }
  collide(colliders, true, dt);
  find_pairs(p_, h_, grid_, pairs_);

  const double h2 = h_ * h_;
  const double inv_rho0 = 1 / rest_density_;
  const double w0 = poly6_ * ipow(h2, 3);
  const size_t np = pairs_.size();
  pair_grad_.resize(np);
  pair_w_.resize(np);
  lambda_.resize(n);
  for (int it = 0; it < params_.iterations; ++it) {
    // Densities and lambda_i = -C_i / (sum |grad C_i|^2 + epsilon), C_i = rho_i/rho0 - 1; below
    // rest density only the deficit beyond a flat free surface's counts, scaled by `cohesion`
    // (0: only compression is corrected).
    rho_.assign(n, w0);
    sum2_.assign(n, 0);
    grad_ = wall_grad_;
    for (size_t i = 0; i < n; ++i) rho_[i] += wall_rho_[i];
    for (size_t k = 0; k < np; ++k) {
      const auto [i, j] = pairs_[k];
      const Vec3 d = p_[i] - p_[j];
      const double r2 = d.squaredNorm();
      if (r2 >= h2) {
        pair_w_[k] = 0;
        pair_grad_[k].setZero();
        continue;
      }
      const double w = poly6_ * ipow(h2 - r2, 3);
      const double r = std::sqrt(r2);
      const Vec3 g =
          r > 1e-12 * h_ ? Vec3((spiky_ * (h_ - r) * (h_ - r) / r * inv_rho0) * d) : Vec3::Zero();
      pair_w_[k] = w;
      pair_grad_[k] = g;
      rho_[i] += w;
      rho_[j] += w;
      grad_[i] += g;
      grad_[j] -= g;
      const double g2 = g.squaredNorm();
      sum2_[i] += g2;
      sum2_[j] += g2;
    }
    for (size_t i = 0; i < n; ++i) {
      double c = rho_[i] * inv_rho0 - 1;
      if (c < 0) c = params_.cohesion * std::min(0.0, rho_[i] * inv_rho0 - surface_density_);
      lambda_[i] = -c / (sum2_[i] + grad_[i].squaredNorm() + epsilon_);
    }
    // dp_i = sum_j (lambda_i + lambda_j + s_corr) grad W_ij / rho0, plus the wall's share.
    dp_.resize(n);
    for (size_t i = 0; i < n; ++i) dp_[i] = std::min(0.0, lambda_[i]) * wall_grad_[i];
    for (size_t k = 0; k < np; ++k) {
      const auto [i, j] = pairs_[k];
      if (pair_w_[k] == 0) continue;
      const double s = scorr_scale_ * ipow(pair_w_[k] / scorr_w_, params_.scorr_n);
      const Vec3 f = (lambda_[i] + lambda_[j] + s) * pair_grad_[k];
      dp_[i] += f;
      dp_[j] -= f;
    }
    for (size_t i = 0; i < n; ++i) p_[i] += params_.omega * dp_[i];
    // The wall density stays as at the prediction: an iteration moves a particle by a small
    // fraction of the kernel radius, and recomputing it took a tenth of the pour's time.
    collide(colliders, false, dt);
  }
  for (size_t i = 0; i < n; ++i) v_[i] = (p_[i] - x_[i]) / dt;
  apply_viscosity_and_vorticity(dt);
  x_.swap(p_);
}

void Fluid::apply_viscosity_and_vorticity(double dt) {
  // p_ holds the new positions; the pairs' kernel values are those of the last iteration.
  const size_t n = x_.size();
  const double h2 = h_ * h_;
  const double inv_rho0 = 1 / rest_density_;
  if (params_.vorticity > 0) {
    // omega_i = sum_j (v_j - v_i) x grad_j W_ij; f_i = eps (N x omega_i), N = grad |omega| / norm.
    std::vector<Vec3> omega(n, Vec3::Zero());
    std::vector<Vec3> eta(n, Vec3::Zero());
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const auto [i, j] = pairs_[k];
      const Vec3 g = -pair_grad_[k];  // grad wrt p_j of W(p_i - p_j), over rho0
      const Vec3 w = (v_[j] - v_[i]).cross(g);
      omega[i] += w;
      omega[j] += w;  // (v_i - v_j) x (-g) for the pair seen from j
    }
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const auto [i, j] = pairs_[k];
      const Vec3 g = (omega[j].norm() - omega[i].norm()) * pair_grad_[k];
      eta[i] += g;
      eta[j] += g;
    }
    for (size_t i = 0; i < n; ++i) {
      const double len = eta[i].norm();
      if (len > 1e-12) v_[i] += dt * params_.vorticity * (eta[i] / len).cross(omega[i]);
    }
  }
  if (params_.xsph > 0) {
    dp_.assign(n, Vec3::Zero());
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const auto [i, j] = pairs_[k];
      const double r2 = (p_[i] - p_[j]).squaredNorm();
      if (r2 >= h2) continue;
      const Vec3 dv = (poly6_ * ipow(h2 - r2, 3) * inv_rho0) * (v_[j] - v_[i]);
      dp_[i] += dv;
      dp_[j] -= dv;
    }
    for (size_t i = 0; i < n; ++i) v_[i] += params_.xsph * dp_[i];
  }
}

std::vector<std::vector<int>> islands(const std::vector<Vec3>& positions, double gap) {
  require(std::isfinite(gap) && gap > 0, fmt::format("fluid islands: gap {} m", gap));
  // Cells of size `gap`: particles closer than the gap lie in the same or neighbouring cells.
  // Union-find over the occupied cells; the islands come out in the order of their first
  // particle, whatever the cells' order.
  constexpr int64_t kOffset = int64_t{1} << 20;  // 21 bits per axis, as in find_pairs
  const auto coord = [&](double v) {
    return std::clamp(static_cast<int64_t>(std::floor(std::clamp(v / gap, -1e7, 1e7))) + kOffset,
                      int64_t{1}, 2 * kOffset - 2);
  };
  const auto key = [](int64_t x, int64_t y, int64_t z) { return (z << 42) | (y << 21) | x; };
  std::vector<std::pair<int64_t, int>> cell_of;  // (cell, particle)
  cell_of.reserve(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const Vec3& q = positions[i];
    cell_of.push_back({key(coord(q.x()), coord(q.y()), coord(q.z())), static_cast<int>(i)});
  }
  std::sort(cell_of.begin(), cell_of.end());
  std::vector<int64_t> cells;
  std::vector<int> cell_index(positions.size());
  for (const auto& [cell, i] : cell_of) {
    if (cells.empty() || cells.back() != cell) cells.push_back(cell);
    cell_index[i] = static_cast<int>(cells.size()) - 1;
  }
  std::vector<int> parent(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) parent[c] = static_cast<int>(c);
  const auto root = [&](int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  const int64_t mask = (int64_t{1} << 21) - 1;
  for (size_t c = 0; c < cells.size(); ++c)
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const int64_t k = cells[c];
          const int64_t n = key((k & mask) + dx, ((k >> 21) & mask) + dy, (k >> 42) + dz);
          const auto it = std::lower_bound(cells.begin(), cells.end(), n);
          if (it == cells.end() || *it != n) continue;
          const int a = root(static_cast<int>(c)), b = root(static_cast<int>(it - cells.begin()));
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
  std::vector<std::vector<int>> out;
  std::vector<int> island_of_root(cells.size(), -1);
  for (size_t i = 0; i < positions.size(); ++i) {
    int& k = island_of_root[root(cell_index[i])];
    if (k < 0) {
      k = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[k].push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace cutpour::fluid
