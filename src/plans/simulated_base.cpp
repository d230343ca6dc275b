// The simulated robot's base: straight or around the furniture, in checked steps, gently when
// it carries liquid.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/planning/base_planner.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "simulated_motion.hpp"

namespace cutpour {

using namespace simulated;

namespace {

constexpr double kRouteClearance = 0.025;  // m: a route planned again keeps this clear
constexpr double kRouteEnds = 0.1;         // m around the start and the goal that need not

/// The steps of one leg of `distance` m and `turn` rad: each step's progress f in (0, 1] along
/// the leg and its seconds. At the base's speeds when it carries no liquid; else from rest to
/// rest in a trapezoid in f within the carried containers' speed and acceleration limits, the
/// farthest of them `lever` m from the base's centre.
std::vector<std::pair<double, double>> leg_steps(double distance, double turn, bool carrying,
                                                 double lever) {
  std::vector<std::pair<double, double>> steps;
  if (!carrying) {
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::max(distance / 0.02, std::abs(turn) / 0.05))));
    for (int k = 1; k <= n; ++k)
      steps.push_back(
          {double(k) / n, (distance / kBaseSpeed + std::abs(turn) / kBaseTurnSpeed) / n});
    return steps;
  }
  if (distance == 0 && turn == 0) return {{1.0, 0.0}};  // a leg of no length
  // The containers move at most `moved` m and turn `turned` rad.
  const double moved = distance + std::abs(turn) * lever, turned = std::abs(turn);
  const double inf = std::numeric_limits<double>::infinity();
  const double v =
      std::min({moved > 0 ? kCarrySpeed / moved : inf, turned > 0 ? kCarryTurnSpeed / turned : inf,
                distance > 0 ? kBaseSpeed / distance : inf});
  const double acc =
      std::min(moved > 0 ? kCarryAccel / moved : inf, turned > 0 ? kCarryTurnAccel / turned : inf);
  const double ramp = std::min(v / acc, std::sqrt(1 / acc));  // s to full speed
  const double top = acc * ramp, total = 2 * ramp + (1 - acc * ramp * ramp) / top;
  const auto progress = [&](double t) {
    if (t < ramp) return 0.5 * acc * t * t;
    if (t > total - ramp) return 1 - 0.5 * acc * (total - t) * (total - t);
    return 0.5 * acc * ramp * ramp + top * (t - ramp);
  };
  const int n = std::max(1, static_cast<int>(std::ceil(total / kBaseCarryTick)));
  for (int k = 1; k <= n; ++k) steps.push_back({k == n ? 1.0 : progress(total * k / n), total / n});
  return steps;
}

}  // namespace

BasePose base_on_floor(const World& world, const Pose& map_T_base) {
  const BasePose at{map_T_base.translation().x(), map_T_base.translation().y(), yaw_of(map_T_base)};
  if (!world.kitchen().on_floor(at.x, at.y))
    throw Failure(
        FailureKind::NavigationPoseUnreachable,
        fmt::format("no floor under ({:.2f}, {:.2f}): the base cannot go there", at.x, at.y));
  return at;
}

std::optional<CollisionPair> SimulatedRobot::base_collision(const BasePose& at, double margin) {
  world_.set_base(at);
  CollisionOptions options;
  options.margin = margin;
  for (const CollisionPair& p :
       world_.check_collisions(CollisionMode::AvoidAll, Arm::Right, options).pairs)
    if (!world_.robot_model().find_link(p.b)) return p;
  return std::nullopt;
}

SimulatedRobot::BaseRoute SimulatedRobot::base_route(const BasePose& from, const BasePose& target,
                                                     double clearance) {
  const AABB floor = world_.kitchen().floor_bounds();
  // The ends stand where they stand (at a counter, within millimetres of it).
  const auto near_an_end = [&](double x, double y) {
    return std::hypot(x - from.x, y - from.y) < kRouteEnds ||
           std::hypot(x - target.x, y - target.y) < kRouteEnds;
  };
  const BasePlanner planner(
      floor.min.head<2>(), floor.max.head<2>(), [&](double x, double y, double yaw) {
        const double margin = near_an_end(x, y) ? CollisionOptions{}.margin : clearance;
        return world_.kitchen().on_floor(x, y) && !base_collision({x, y, yaw}, margin);
      });
  const Se2 start{from.x, from.y, from.yaw}, goal{target.x, target.y, target.yaw};
  if (planner.straight_line_valid(start, goal)) {
    world_.set_base(from);
    return {{target}, false};
  }
  const PlanResult<Se2> r = planner.plan(start, goal);
  world_.set_base(from);
  if (!r)
    throw Failure(FailureKind::NavigationPoseUnreachable,
                  fmt::format("no collision-free way for the base from ({:.2f}, {:.2f}) to "
                              "({:.2f}, {:.2f}, {:.2f}): {}",
                              from.x, from.y, target.x, target.y, target.yaw, r.reason));
  BaseRoute route{{}, true};
  for (const Se2& c : r.path->corners) route.corners.push_back({c.x, c.y, c.yaw});
  route.corners.erase(route.corners.begin());  // the start
  return route;
}

std::vector<std::pair<BasePose, double>> SimulatedRobot::route_steps(const BasePose& from,
                                                                     const BaseRoute& route) {
  // Carrying liquid, each leg goes from rest to rest within the carried containers' speed and
  // acceleration limits (as an arm's motion does), so that the liquid stays in.
  const std::vector<std::string> carried = carried_liquid({Arm::Left, Arm::Right});
  double lever = 0;  // m: the farthest carried container from the base's centre
  for (const std::string& name : carried)
    lever = std::max(
        lever, (world_.object_pose(name).translation().head<2>() - Eigen::Vector2d(from.x, from.y))
                   .norm());
  std::vector<std::pair<BasePose, double>> steps;
  BasePose leg_start = from;
  for (const BasePose& to : route.corners) {
    const double distance = std::hypot(to.x - leg_start.x, to.y - leg_start.y);
    const double turn = wrap_angle(to.yaw - leg_start.yaw);
    for (const auto& [f, seconds] : leg_steps(distance, turn, !carried.empty(), lever))
      steps.push_back({f >= 1 ? to  // exactly, as the placement projected it
                              : BasePose{leg_start.x + f * (to.x - leg_start.x),
                                         leg_start.y + f * (to.y - leg_start.y),
                                         wrap_angle(leg_start.yaw + f * turn)},
                       seconds});
    leg_start = to;
  }
  return steps;
}

void SimulatedRobot::move_base(const Pose& map_T_base) {
  check_watchdog("move-base");
  const BasePose from = world_.robot_state().base;
  const BasePose target = base_on_floor(world_, map_T_base);
  // The robot and what it holds touch nothing there (self-collision is not the base's); the
  // goal must be free, else nothing moves.
  if (const auto hit = base_collision(target)) {
    world_.set_base(from);
    throw Failure(FailureKind::NavigationPoseUnreachable,
                  fmt::format("base at ({:.2f}, {:.2f}, {:.2f}) collides: {} vs {}", target.x,
                              target.y, target.yaw, hit->a, hit->b));
  }
  // Straight there when that is free, else around the furniture on a path planned with OMPL
  // over the floor (docs/planning.md); the same world and seed give the same path. The plan
  // checks its motions every 2 cm, the execution at its own steps: where those graze what the
  // plan passed, planned again clear of everything by the plan's resolution.
  BaseRoute route = base_route(from, target, CollisionOptions{}.margin);
  std::vector<std::pair<BasePose, double>> steps = route_steps(from, route);
  if (std::any_of(steps.begin(), steps.end(),
                  [&](const auto& step) { return base_collision(step.first).has_value(); })) {
    route = base_route(from, target, kRouteClearance);
    steps = route_steps(from, route);
  }
  world_.set_base(from);
  // Along the route in those steps, each checked (the execution's own monitor).
  for (const auto& [at, seconds] : steps) {
    const BasePose last = world_.robot_state().base;
    if (const auto hit = base_collision(at)) {
      world_.set_base(last);
      end_motion("move-base");
      throw Failure(FailureKind::NavigationPoseUnreachable,
                    fmt::format("base on the way to ({:.2f}, {:.2f}, {:.2f}) collides at ({:.2f}, "
                                "{:.2f}): {} vs {}",
                                target.x, target.y, target.yaw, at.x, at.y, hit->a, hit->b));
    }
    advance(seconds);
  }
  events::MoveBase record{target.x, target.y, target.yaw};
  if (route.planned) {  // the planned corners after the start, the goal last
    record.route.emplace();
    for (const BasePose& c : route.corners)
      record.route->push_back({std::round(c.x * 1e3) / 1e3, std::round(c.y * 1e3) / 1e3});
  }
  events::write(log_, time(), record);
  end_motion("move-base");
}

}  // namespace cutpour
