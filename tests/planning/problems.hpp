#pragma once
// Planning problems shared by the planning tests and benchmark: the PR2 base in the IAI
// kitchen (data/kitchens/iai_kitchen.yaml, FACTS.md sections 1 and 2) and a 7-joint arm in a
// synthetic joint space with a wall.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "cutpour/planning/arm_planner.hpp"
#include "cutpour/planning/base_planner.hpp"

namespace cutpour::problems {

struct Box2 {
  Eigen::Vector2d min, max;
};

/// The kitchen bodies standing on the floor, from data/kitchens/iai_kitchen.yaml.
inline std::vector<Box2> kitchen_furniture() {
  return {{{-1.47, 0.52}, {-0.67, 2.97}},  // kitchen-island
          {{1.28, -0.28}, {1.85, 1.33}},   // sink-counter
          {{1.85, -0.28}, {1.95, 1.33}}};  // sink-wall
}
inline const Eigen::Vector2d kFloorMin{-4.0, -3.0}, kFloorMax{4.0, 5.0};
constexpr double kFootprint = 0.668;  // PR2 base, square, m
constexpr double kMargin = 0.05;      // safety margin around it, m
constexpr double kHalf = kFootprint / 2 + kMargin;

/// True when a square of half-side `half` centred at (x, y), turned by yaw, overlaps the box
/// (separating axes: the two world axes and the square's two).
inline bool overlaps(const Box2& b, double x, double y, double yaw, double half) {
  const Eigen::Vector2d c = (b.min + b.max) / 2, e = (b.max - b.min) / 2;
  const Eigen::Vector2d d(x - c.x(), y - c.y());
  const double co = std::cos(yaw), si = std::sin(yaw), ac = std::abs(co), as = std::abs(si);
  if (std::abs(d.x()) >= e.x() + half * (ac + as)) return false;
  if (std::abs(d.y()) >= e.y() + half * (ac + as)) return false;
  if (std::abs(d.x() * co + d.y() * si) >= half + e.x() * ac + e.y() * as) return false;
  if (std::abs(-d.x() * si + d.y() * co) >= half + e.x() * as + e.y() * ac) return false;
  return true;
}

/// The base may stand where its footprint plus margin overlaps no box.
inline BaseValidity footprint_free(std::vector<Box2> boxes, double half = kHalf) {
  return [boxes = std::move(boxes), half](double x, double y, double yaw) {
    for (const Box2& b : boxes)
      if (overlaps(b, x, y, yaw, half)) return false;
    return true;
  };
}

/// From behind the island (its far side from the sink) to the demo's pose at the sink.
inline const Se2 kBehindIsland{-2.2, 1.7, 0.0};
inline const Se2 kAtSink{0.73, 0.60, 0.0};

/// True when the open segment a-b passes through the interior of the box (slab test).
inline bool crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Box2& box) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] <= box.min[i] || a[i] >= box.max[i]) return false;
      continue;
    }
    double lo = (box.min[i] - a[i]) / d[i], hi = (box.max[i] - a[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t1 - t0 > 1e-9;
}

/// Length of the shortest xy path for a base that keeps yaw 0: the visibility graph of the
/// boxes grown by the half-side (Dijkstra over their corners). A base that turns can cut
/// corners a little, so a planned path may be slightly shorter.
inline double shortest_xy(const Se2& from, const Se2& to, const std::vector<Box2>& boxes,
                          double half = kHalf) {
  std::vector<Box2> grown;
  std::vector<Eigen::Vector2d> nodes{{from.x, from.y}, {to.x, to.y}};
  const double e = 1e-6;  // corners just outside, so that edges along a side are free
  for (const Box2& b : boxes) {
    grown.push_back({b.min.array() - half, b.max.array() + half});
    const Box2& g = grown.back();
    for (double x : {g.min.x() - e, g.max.x() + e})
      for (double y : {g.min.y() - e, g.max.y() + e}) nodes.emplace_back(x, y);
  }
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  dist[0] = 0;
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && (u == n || dist[i] < dist[u])) u = i;
    if (u == n || std::isinf(dist[u])) break;
    done[u] = true;
    for (std::size_t v = 0; v < n; ++v) {
      bool free = true;
      for (const Box2& g : grown) free = free && !crosses(nodes[u], nodes[v], g);
      if (free) dist[v] = std::min(dist[v], dist[u] + (nodes[v] - nodes[u]).norm());
    }
  }
  return dist[1];
}

/// xy length of a base path.
inline double xy_length(const std::vector<Se2>& path) {
  double sum = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    sum += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return sum;
}

// The arm: 7 joints in [-2, 2]; a wall across joint 0 (|q0| < 0.25) with a window where
// q1 >= 1.0 and q2 >= 0.5.
constexpr int kArmDof = 7;

inline std::vector<JointBounds> arm_bounds() {
  return std::vector<JointBounds>(kArmDof, JointBounds{-2.0, 2.0, false});
}

inline bool in_wall(const Eigen::VectorXd& q) {
  return std::abs(q[0]) < 0.25 && !(q[1] >= 1.0 && q[2] >= 0.5);
}

inline ArmValidity wall_free() {
  return [](const Eigen::VectorXd& q) { return !in_wall(q); };
}

inline Eigen::VectorXd arm_start() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kArmDof);
  q << -1.0, 0.0, 0.0, 0.3, -0.3, 0.5, 0.0;
  return q;
}

inline Eigen::VectorXd arm_goal() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kArmDof);
  q << 1.0, 0.2, -0.2, -0.3, 0.3, -0.5, 1.0;
  return q;
}

}  // namespace cutpour::problems
