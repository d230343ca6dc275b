// The simulated robot's routes: collision tests of an arm, straight and free moves planned in
// joint space (OMPL), parking.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/planning/arm_planner.hpp"
#include "cutpour/planning/base_planner.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "simulated_motion.hpp"

namespace cutpour {

using namespace simulated;

std::optional<CollisionPair> arm_collision(World& world, Arm arm, CollisionMode mode,
                                           const CollisionOptions& options) {
  if (mode == CollisionMode::AllowAll) return std::nullopt;
  CollisionOptions only_this_arm = options;
  only_this_arm.only_arm = true;
  const CollisionReport report = world.check_collisions(mode, arm, only_this_arm);
  if (report.pairs.empty()) return std::nullopt;
  return report.pairs.front();
}

std::function<bool(const JointPositions&)> collision_free(World& world, Arm arm, CollisionMode mode,
                                                          const CollisionOptions& options,
                                                          AfterTest after) {
  if (mode == CollisionMode::AllowAll) return {};
  CollisionOptions any_pair = options;
  any_pair.only_arm = true;
  any_pair.first_only = true;
  const auto free_at = [&world, arm, mode, any_pair](const JointPositions& q) {
    world.set_joints(q);
    return world.check_collisions(mode, arm, any_pair).pairs.empty();
  };
  if (after == AfterTest::LeaveThere) return free_at;
  return [&world, free_at](const JointPositions& q) {
    const JointPositions before = world.robot_state().joints;
    const bool free = free_at(q);
    world.set_joints(before);
    return free;
  };
}

ArmMotionOptions look_ahead_options(World& world, Arm arm) {
  ArmMotionOptions o = plan_motion_options();
  std::vector<std::string> held;  // what the hands hold does not change while the IK searches
  for (const Attachment& a : world.attachments()) held.push_back(a.object);
  o.ik.accept = [&world, arm, held](const JointPositions& q) {
    const JointPositions before = world.robot_state().joints;
    world.set_joints(q);
    const auto is_held = [&](const std::string& n) {
      return std::find(held.begin(), held.end(), n) != held.end();
    };
    CollisionOptions only_this_arm;
    only_this_arm.only_arm = true;
    bool clear = true;
    for (const CollisionPair& p :
         world.check_collisions(CollisionMode::AllowHand, arm, only_this_arm).pairs)
      if (!is_held(p.a) && !is_held(p.b)) {
        clear = false;
        break;
      }
    world.set_joints(before);
    return clear;
  };
  return o;
}

std::optional<CollisionPair> SimulatedRobot::first_collision(
    const std::vector<JointPositions>& path, Arm arm, CollisionMode mode,
    const CollisionOptions& options) {
  const JointPositions before = world_.robot_state().joints;
  std::optional<CollisionPair> hit;
  for (const JointPositions& q : path) {
    world_.set_joints(q);
    if ((hit = arm_collision(world_, arm, mode, options))) break;
  }
  world_.set_joints(before);
  return hit;
}

std::vector<JointPositions> SimulatedRobot::plan_route(Arm arm,
                                                       const std::vector<Pose>& root_T_tips,
                                                       const ArmMoveRequest& request) {
  const JointPositions start = world_.robot_state().joints;
  CollisionOptions allowed;
  allowed.may_touch = request.may_touch;
  ArmMotionOptions straight_legs = plan_motion_options();
  straight_legs.ik.accept = collision_free(world_, arm, request.collision, allowed);
  if (request.straight) {
    try {
      return plan_arm_motion(ik_, arm, start, root_T_tips, straight_legs).path;
    } catch (const Failure& f) {
      if (!request.free_if_jump || !dynamic_cast<const JointJump*>(&f)) {
        // Say what blocks it when the pose is reachable but only through a collision.
        ArmMotionOptions plain;
        std::optional<CollisionPair> hit;
        try {
          hit = first_collision(plan_arm_motion(ik_, arm, start, root_T_tips, plain).path, arm,
                                request.collision, allowed);
        } catch (const Failure&) {
        }
        if (!hit) throw;
        throw Failure(f.kind(),
                      fmt::format("{} ({} arm): {}; the way there collides: {} vs {} ({} mode)",
                                  request.label, arm_name(arm), f.what(), hit->a, hit->b,
                                  collision_mode_name(request.collision)));
      }
      events::write(log_, time(),
                    events::Recovery{.recovery = "a free move instead of the straight line",
                                     .motion = request.label,
                                     .after = f.what()});
    }
  }
  // Free-space move: a collision-free joint-space path to an IK solution of the first pose
  // (solutions near the current, the parked and the mid-limit postures) from which this move's
  // straight legs and the request's `then` can be followed, then straight legs.
  std::vector<JointPositions> seeds;
  const JointPositions park = world_.model().with_posture(start, "park");
  for (const JointPositions& model : {start, park, world_.robot_model().mid_limit_positions()}) {
    seeds.push_back(start);
    ik_.arm(arm).insert(ik_.arm(arm).extract(model), &seeds.back());
  }
  const Pose base_inv = base().inverse();
  std::vector<Pose> legs(root_T_tips.begin() + 1, root_T_tips.end());
  for (const Pose& p : request.then) legs.push_back(base_inv * p);
  const std::vector<JointPositions> goals =
      free_move_goals(ik_, arm, seeds, root_T_tips.front(), legs, straight_legs.ik,
                      look_ahead_options(world_, arm));
  if (goals.empty())
    throw Failure(FailureKind::ManipulationPoseUnreachable,
                  fmt::format("{} ({} arm): no collision-free IK solution for {}", request.label,
                              arm_name(arm), to_string(root_T_tips.front())));
  std::vector<JointPositions> path =
      joint_path(arm, goals, request.collision, allowed, request.label);
  if (root_T_tips.size() > 1) {
    const std::vector<Pose> rest(root_T_tips.begin() + 1, root_T_tips.end());
    for (const JointPositions& q : plan_arm_motion(ik_, arm, path.back(), rest, straight_legs).path)
      path.push_back(q);
  }
  return path;
}

std::vector<JointPositions> SimulatedRobot::joint_path(Arm arm,
                                                       const std::vector<JointPositions>& goals,
                                                       CollisionMode mode,
                                                       const CollisionOptions& options,
                                                       const std::string& label) {
  const ArmIk& arm_ik = ik_.arm(arm);
  const JointPositions start = world_.robot_state().joints;
  // Containers with liquid in this hand stay upright enough not to spill on the way: no more
  // tilted than kCarryTilt, or than they are at the start or at a goal.
  std::vector<std::string> carried;
  double max_tilt = kCarryTilt;
  auto tilt_of = [&](const std::string& name) {
    return std::acos(std::clamp(world_.object_pose(name).linear()(2, 2), -1.0, 1.0));
  };
  for (const ObjectState& held : world_.objects())
    if (held.held_by == arm && held.liquid_ml > 0) carried.push_back(held.name);
  for (const std::string& name : carried) {
    max_tilt = std::max(max_tilt, tilt_of(name));
    for (const JointPositions& g : goals) {
      world_.set_joints(g);
      max_tilt = std::max(max_tilt, tilt_of(name));
    }
  }
  world_.set_joints(start);
  // A start nearer than the margin to something, yet apart (a knife held 0.5 mm over the board
  // after a motion stopped there), would be no start at all: the route keeps half the distance it
  // starts with instead of the margin, and still touches nothing.
  CollisionOptions route = options;
  if (const std::optional<CollisionPair> near = arm_collision(world_, arm, mode, options);
      near && near->distance > 0)
    route.margin = std::min(route.margin, near->distance / 2);
  ArmPlannerOptions o;
  o.step = 0.05;
  o.budget.max_iterations = 3000;
  o.budget.max_checks = 30000;
  const ArmPlanner planner(
      joint_bounds(arm_ik.lower(), arm_ik.upper()),
      [&](const Eigen::VectorXd& arm_q) {
        JointPositions q = start;
        arm_ik.insert(arm_q, &q);
        world_.set_joints(q);
        for (const std::string& name : carried)
          if (tilt_of(name) > max_tilt + 1e-6) return false;
        return !arm_collision(world_, arm, mode, route);
      },
      o);
  std::vector<Eigen::VectorXd> arm_goals;
  for (const JointPositions& g : goals) arm_goals.push_back(arm_ik.extract(g));
  const PlanResult<Eigen::VectorXd> r = planner.plan_to_any(arm_ik.extract(start), arm_goals);
  if (!r) {
    // Name what blocks the start or the first goal itself: a route cannot begin or end there.
    std::string blocked;
    for (const auto& [where, q] : {std::pair{"start", start}, std::pair{"goal", goals.front()}}) {
      world_.set_joints(q);
      if (const std::optional<CollisionPair> hit = arm_collision(world_, arm, mode, route))
        blocked += fmt::format("; at the {} {} touches {} ({:.1f} mm)", where, hit->a, hit->b,
                               hit->distance * 1000);
      for (const std::string& name : carried)
        if (tilt_of(name) > max_tilt + 1e-6)
          blocked += fmt::format("; at the {} {} tilts {:.0f} deg", where, name,
                                 tilt_of(name) * 180 / std::numbers::pi);
    }
    world_.set_joints(start);
    throw Failure(FailureKind::ManipulationLowLevelFailure,
                  fmt::format("{} ({} arm): no collision-free route ({} mode): {}{}", label,
                              arm_name(arm), collision_mode_name(mode), r.reason, blocked));
  }
  world_.set_joints(start);
  std::vector<JointPositions> path;
  for (size_t i = 1; i < r.path->waypoints.size(); ++i) {
    JointPositions q = goals[r.goal];
    arm_ik.insert(r.path->waypoints[i], &q);
    path.push_back(q);
  }
  if (path.empty()) path.push_back(start);
  return path;
}

std::vector<JointPositions> SimulatedRobot::park_route(Arm arm, const JointPositions& park) {
  CollisionOptions tucked;
  tucked.held_may_touch_robot = true;
  const JointPositions start = world_.robot_state().joints;
  JointPositions goal = start;
  ik_.arm(arm).insert(ik_.arm(arm).extract(park), &goal);
  try {
    return joint_path(arm, {goal}, CollisionMode::AvoidAll, tucked, "park-arms");
  } catch (const Failure& search_failed) {
    // A joint-space search rarely samples the thin set of postures that keep a carried liquid
    // upright; a straight line of the tool frame to its parked pose stays within the tilt of
    // its two ends (a lifted bottle parks this way).
    if (carried_liquid({arm}).empty()) throw;
    ArmMotionOptions straight = plan_motion_options();
    straight.ik.accept = collision_free(world_, arm, CollisionMode::AvoidAll, tucked);
    const Pose root_T_parked =
        world_.robot_model().link_pose(goal, world_.model().config().arm(arm).tool_frame);
    try {
      return plan_arm_motion(ik_, arm, start, {root_T_parked}, straight).path;
    } catch (const Failure&) {
      throw search_failed;
    }
  }
}

void SimulatedRobot::park_arms(std::optional<Arm> only) {
  check_watchdog("park-arms");
  const JointPositions park = world_.model().with_posture(world_.robot_state().joints, "park");
  CollisionOptions tucked;
  tucked.held_may_touch_robot = true;
  int steps = 0;
  try {
    for (Arm arm : {Arm::Right, Arm::Left}) {
      if (only && *only != arm) continue;
      const JointPositions now = world_.robot_state().joints;
      if ((ik_.arm(arm).extract(now) - ik_.arm(arm).extract(park)).cwiseAbs().maxCoeff() < 1e-9)
        continue;
      const std::vector<JointPositions> path = park_route(arm, park);
      follow(path, {arm}, CollisionMode::AvoidAll, "park-arms", tucked);
      steps += static_cast<int>(path.size());
    }
  } catch (const Failure&) {
    end_motion("park-arms");
    throw;
  }
  events::write(log_, time(),
                events::ParkArms{std::string(only ? arm_name(*only) : "both"), steps});
  end_motion("park-arms");
}

}  // namespace cutpour
