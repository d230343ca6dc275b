#include "cutpour/plans/plans.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr double kFoodMoveTolerance = 0.005;  // m: the food may not move more while cut

ArmMoveRequest free_move(const std::string& label, CollisionMode mode = CollisionMode::AvoidAll) {
  return {label, mode, false};
}
ArmMoveRequest straight(const std::string& label, CollisionMode mode) { return {label, mode, true}; }

const std::vector<Pose>& poses(const ResolvedAction& a, const std::string& label) {
  const TrajectorySegment* s = a.segment(label);
  CUTPOUR_ASSERT(s != nullptr);
  return s->poses;
}

std::string tool_frame(Arm arm) { return std::string(arm_prefix(arm)) + "_gripper_tool_frame"; }

bool attached_to(const World& w, const std::string& object, Arm arm) {
  for (const Attachment& a : w.attachments())
    if (a.object == object && a.link == tool_frame(arm)) return true;
  return false;
}

/// A key telling alternatives apart, so that none is tried twice.
std::string alternative_key(const ResolvedAction& a) {
  return fmt::format("{}|{}|{}|{}|{}|{}|{}|{}", a.type, a.object, a.tool, a.arm ? arm_name(*a.arm) : "-",
                     a.grasp, a.grasp_turned, a.tip_away, a.side ? pour_side_name(*a.side) : "-");
}

/// Every pose of the alternative has an IK solution at this torso height, each seeded with the
/// arm's previous one (a cheap projection before acting).
bool reachable(const ResolvedAction& a, const BodyIk& ik, JointPositions q, double torso) {
  q[ik.torso_index()] = torso;
  const Pose base_inv = a.map_T_base.inverse();
  for (const TrajectorySegment& s : a.segments) {
    for (const Pose& p : s.poses) {
      const std::optional<JointPositions> solved = ik.solve(s.arm, base_inv * p, q);
      if (!solved) return false;
      q = *solved;
    }
  }
  return true;
}

struct Placement {
  Pose base;
  double torso = 0;
  std::vector<ResolvedAction> alternatives;  ///< resolved from `base`, the reachable one first
};

/// The base pose (the current one, else nearby ones) and torso height from which an
/// alternative's every pose is reachable. @throws Failure object-unreachable.
Placement choose_placement(const Designator& d, SimulatedRobot& robot, EpisodeLog& log, const PerformOptions& options) {
  World& world = robot.world();
  const RobotState start = world.robot_state();
  const Pose here = robot.base();
  std::vector<Pose> bases{here};
  if (options.choose_base) {
    for (double r : {0.1, 0.2})
      for (double dx : {0.0, r, -r})
        for (double dy : {0.0, r, -r})
          if (std::max(std::abs(dx), std::abs(dy)) == r) bases.push_back(here * make_pose(Vec3(dx, dy, 0)));
  }
  const Joint& torso = world.robot_model().actuated_joint(robot.ik().torso_index());
  std::vector<double> torsos{start.joints[robot.ik().torso_index()]};
  for (double t = torso.upper; t >= torso.lower - 1e-9; t -= 0.05) torsos.push_back(std::max(t, torso.lower));
  std::optional<Failure> first_failure;
  int probed = 0;
  for (const Pose& base : bases) {
    ResolveOptions ro;
    ro.base = base;
    std::vector<ResolvedAction> alternatives;
    try {
      alternatives = resolve(d, world, ro);
    } catch (const Failure& f) {
      if (!first_failure) first_failure = f;
      continue;
    }
    if (!base.isApprox(here)) {  // the base must fit there
      world.set_base({base.translation().x(), base.translation().y(), yaw_of(base)});
      const CollisionReport r = world.check_collisions(CollisionMode::AvoidAll, Arm::Right);
      world.set_robot_state(start);
      bool blocked = false;
      for (const CollisionPair& p : r.pairs) blocked |= p.a == "base_link" || p.a == "torso_lift_link";
      if (blocked) continue;
    }
    for (size_t i = 0; i < alternatives.size() && static_cast<int>(i) < options.max_alternatives; ++i) {
      for (double t : torsos) {
        ++probed;
        if (!reachable(alternatives[i], robot.ik(), start.joints, t)) continue;
        std::rotate(alternatives.begin(), alternatives.begin() + i, alternatives.begin() + i + 1);
        log.record("event", robot.time(), {{"event", "placement"}, {"base", to_array(base)}, {"torso", t},
                                           {"alternative", static_cast<int>(i)}, {"probed", probed}});
        return {base, t, alternatives};
      }
    }
  }
  if (first_failure && probed == 0) throw *first_failure;
  throw Failure(FailureKind::ObjectUnreachable,
                fmt::format("no base pose within 0.2 m and no torso height reaches every pose of {} ({} tried)", to_sexpr(d), probed));
}

std::vector<Detection> detect_with_retries(SimulatedRobot& robot, EpisodeLog& log, const PerceptionQuery& q,
                                           const Vec3& look, int attempts, int* retries) {
  for (int i = 1;; ++i) {
    robot.look_at(look);
    try {
      return robot.detect(q);
    } catch (const Failure& f) {
      log.record("failure", robot.time(), {{"failure", f.name()}, {"detail", f.what()}, {"attempt", i}});
      if (i >= attempts) throw;
      ++*retries;
      log.record("recovery", robot.time(), {{"recovery", "detect again"}, {"attempt", i + 1}});
    }
  }
}

void pick_up(SimulatedRobot& robot, const ResolvedAction& a, const std::string& object, const std::string& prefix, Arm arm) {
  robot.open_gripper(arm, a.gripper_opening);
  robot.move_arm(arm, poses(a, prefix + "pre-grasp"), free_move(prefix + "pre-grasp"));
  robot.move_arm(arm, poses(a, prefix + "grasp"), straight(prefix + "grasp", CollisionMode::AllowHand));
  const std::string got = robot.close_gripper(arm, a.effort);
  if (got != object)
    throw Failure(FailureKind::ManipulationLowLevelFailure, fmt::format("the {} hand took {} instead of {}", arm_name(arm), got, object));
  robot.move_arm(arm, poses(a, prefix + "lift"), straight(prefix + "lift", CollisionMode::AllowAttached));
}

void put_down(SimulatedRobot& robot, const ResolvedAction& a, const std::string& prefix, Arm arm, double opening) {
  robot.move_arm(arm, poses(a, prefix + "pre-place"), free_move(prefix + "pre-place", CollisionMode::AllowAttached));
  robot.move_arm(arm, poses(a, prefix + "place"), straight(prefix + "place", CollisionMode::AllowAttached));
  robot.open_gripper(arm, opening);
  robot.move_arm(arm, poses(a, prefix + "retreat"), straight(prefix + "retreat", CollisionMode::AllowHand));
}

void hold_food(SimulatedRobot& robot, const ResolvedAction& a, Arm holder) {
  robot.open_gripper(holder, a.hold == "press" ? 0.0 : a.hold_opening);
  robot.move_arm(holder, poses(a, "pre-hold"), free_move("pre-hold"));
  robot.move_arm(holder, poses(a, "hold"), straight("hold", CollisionMode::AllowHand));
  if (a.hold == "grasp") {
    const std::string got = robot.close_gripper(holder, a.effort);
    if (got != a.object)
      throw Failure(FailureKind::ManipulationLowLevelFailure, fmt::format("the {} hand held {} instead of {}", arm_name(holder), got, a.object));
  }
}

/// Carries out a cutting alternative; returns the world-derived checks.
nlohmann::json cut(SimulatedRobot& robot, EpisodeLog& log, const ResolvedAction& a, const PerformOptions& o, int* retries) {
  World& w = robot.world();
  const Arm arm = *a.arm, holder = *a.holding_arm;
  if (!a.tool_held) {
    detect_with_retries(robot, log, {std::nullopt, a.tool}, w.object_pose(a.tool).translation(), o.detect_attempts, retries);
    pick_up(robot, a, a.tool, "tool-", arm);
    robot.park_arms();
  }
  detect_with_retries(robot, log, {std::nullopt, a.object}, w.object_pose(a.object).translation(), o.detect_attempts, retries);
  hold_food(robot, a, holder);
  // The cut itself is not simulated yet: the blade passes through the food without pushing it.
  w.set_contacts_enabled(a.tool, a.object, false);
  const Pose food_start = w.object_pose(a.object);
  const std::vector<Pose>& up = poses(a, "slice-up");
  const std::vector<Pose>& down = poses(a, "slice-down");
  int reached = 0;
  double food_moved = 0;
  for (size_t k = 0; k < up.size(); ++k) {
    const std::string n = fmt::format("slice {}/{}", k + 1, up.size());
    robot.move_arm(arm, {up[k]}, k == 0 ? free_move("approaching " + n, CollisionMode::AllowAttached)
                                          : straight("approaching " + n, CollisionMode::AllowAll));
    robot.move_arm(arm, {down[k]}, straight("slicing " + n, CollisionMode::AllowAll));
    const bool knife_in_hand = attached_to(w, a.tool, arm);
    const bool at_pose = translation_distance(w.link_pose(tool_frame(arm)), down[k]) < 1e-3;
    if (knife_in_hand && at_pose) ++reached;
    food_moved = std::max(food_moved, translation_distance(w.object_pose(a.object), food_start));
    log.record("event", robot.time(), {{"event", "slice"}, {"slice", k + 1}, {"knife_in_hand", knife_in_hand},
                                       {"at_pose", at_pose}, {"food_moved_m", std::round(food_moved * 1e6) / 1e6}});
    robot.move_arm(arm, {up[k]}, straight("retracting " + n, CollisionMode::AllowAll));
  }
  w.set_contacts_enabled(a.tool, a.object, true);
  if (!a.tool_held) put_down(robot, a, "tool-", arm, a.gripper_opening);
  robot.open_gripper(holder, std::max(a.hold_opening, 0.05));
  robot.move_arm(holder, poses(a, "release"), straight("release", CollisionMode::AllowHand));
  robot.park_arms();
  robot.wait(0.5);
  const ObjectState knife = w.object(a.tool);
  return {{"slices_planned", up.size()},
          {"slices_reached", reached},
          {"food_moved_m", std::round(food_moved * 1e6) / 1e6},
          {"knife_put_down", knife.attached_to.empty() && !knife.supported_by.empty()},
          {"ok", reached == static_cast<int>(up.size()) && food_moved <= kFoodMoveTolerance &&
                     (a.tool_held || (knife.attached_to.empty() && !knife.supported_by.empty()))}};
}

/// The source's tilt from upright (rad) and whether its lip is over the target's opening.
std::pair<double, bool> pour_state(const World& w, const ResolvedAction& a, Arm arm) {
  const ObjectState source = w.object(a.tool), target = w.object(a.object);
  const double tilt = std::acos(std::clamp(source.pose.linear().col(2).z(), -1.0, 1.0));
  const Vec3 toward = target.pose.translation() - source.pose.translation();
  const Vec3 lip = source_lip(w.link_pose(tool_frame(arm)), w.link_pose(tool_frame(arm)).inverse() * source.pose, source.size,
                              Vec3(toward.x(), toward.y(), 0));
  // The lowest rim point when tilted is the lip; it must be inside the target's opening.
  const Vec3 local = target.pose.inverse() * lip;
  const double inner = std::min(target.size.x(), target.size.y()) / 2;
  const bool over = std::hypot(local.x(), local.y()) < inner && local.z() > target.size.z() / 2 - 0.005;
  return {tilt, over};
}

nlohmann::json pour(SimulatedRobot& robot, EpisodeLog& log, const ResolvedAction& a, const PerformOptions& o, int* retries) {
  World& w = robot.world();
  const Arm arm = *a.arm;
  if (!a.tool_held) {
    detect_with_retries(robot, log, {std::nullopt, a.tool}, w.object_pose(a.tool).translation(), o.detect_attempts, retries);
    pick_up(robot, a, a.tool, "source-", arm);
  }
  detect_with_retries(robot, log, {std::nullopt, a.object}, w.object_pose(a.object).translation(), o.detect_attempts, retries);
  const std::vector<Pose>& approach = poses(a, "approach");
  robot.move_arm(arm, {approach.front()}, free_move("approaching", CollisionMode::AllowAttached));
  robot.move_arm(arm, {approach.back()}, straight("approaching", CollisionMode::AllowAttached));
  robot.move_arm(arm, poses(a, "tilt"), straight("tilting", CollisionMode::AllowAll));
  const auto [tilt, over] = pour_state(w, a, arm);
  log.record("event", robot.time(), {{"event", "tilted"}, {"angle_deg", std::round(tilt / kDeg * 1e3) / 1e3}, {"lip_over_target", over}});
  robot.wait(a.duration);
  robot.move_arm(arm, poses(a, "tilt-back"), straight("tilting-back", CollisionMode::AllowAll));
  robot.move_arm(arm, poses(a, "retract"), straight("retracting", CollisionMode::AllowAttached));
  if (!a.tool_held) put_down(robot, a, "source-", arm, a.gripper_opening);
  robot.park_arms();
  robot.wait(0.5);
  const ObjectState source = w.object(a.tool);
  const bool upright = source.pose.linear().col(2).z() > std::cos(5 * kDeg);
  const bool reached_angle = tilt >= a.tilt_angle_deg * kDeg - 2 * kDeg;
  return {{"tilt_reached_deg", std::round(tilt / kDeg * 1e3) / 1e3},
          {"lip_over_target", over},
          {"source_upright_after", upright},
          {"ok", reached_angle && over && (a.tool_held || (upright && source.attached_to.empty()))}};
}

nlohmann::json carry_out(SimulatedRobot& robot, EpisodeLog& log, const ResolvedAction& a, const PerformOptions& o, int* retries) {
  World& w = robot.world();
  if (a.type == "cutting") return cut(robot, log, a, o, retries);
  if (a.type == "pouring") return pour(robot, log, a, o, retries);
  if (a.type == "picking-up") {
    pick_up(robot, a, a.object, "", *a.arm);
    return {{"ok", attached_to(w, a.object, *a.arm)}};
  }
  if (a.type == "placing") {
    put_down(robot, a, "", *a.arm, a.gripper_opening);
    robot.wait(0.5);
    const ObjectState obj = w.object(a.object);
    return {{"ok", obj.attached_to.empty() && !obj.supported_by.empty()}, {"supported_by", obj.supported_by}};
  }
  if (a.type == "holding") {
    hold_food(robot, a, *a.arm);
    return {{"ok", a.hold == "press" || attached_to(w, a.object, *a.arm)}};
  }
  if (a.type == "detecting") {
    const auto found = detect_with_retries(robot, log, {a.object_type, std::nullopt}, *a.look_point, o.detect_attempts, retries);
    nlohmann::json names = nlohmann::json::array();
    for (const Detection& d : found) names.push_back(d.name);
    return {{"ok", true}, {"detected", names}};
  }
  if (a.type == "looking") {
    robot.look_at(*a.look_point);
    return {{"ok", true}};
  }
  if (a.type == "navigating") {
    robot.move_base(*a.target_pose);
    return {{"ok", translation_distance(robot.base(), *a.target_pose) < 1e-6}};
  }
  if (a.type == "parking") {
    robot.park_arms();
    return {{"ok", true}};
  }
  for (const TrajectorySegment& s : a.segments)  // atomic: move-arms-in-sequence
    robot.move_arm(s.arm, s.poses, straight(a.type, parse_collision_mode(a.collision_mode.value_or("allow-all"))));
  return {{"ok", true}};
}

bool needs_placement(const std::string& type) {
  return type == "cutting" || type == "pouring" || type == "picking-up" || type == "placing" || type == "holding";
}

}  // namespace

Outcome perform(const Designator& action, SimulatedRobot& robot, EpisodeLog& log, const PerformOptions& options) {
  Outcome out;
  const double start = robot.time();
  log.record("action", start, {{"event", "start"}, {"designator", to_sexpr(action)}});
  std::set<std::string> tried;
  try {
    std::vector<ResolvedAction> alternatives;
    const Designator d = validate(action);
    if (needs_placement(std::string(d.type()))) {
      Placement p = choose_placement(d, robot, log, options);
      if (!p.base.isApprox(robot.base())) {
        robot.move_base(p.base);
        log.record("recovery", robot.time(), {{"recovery", "navigated to a base pose that reaches every pose"}});
      }
      robot.move_torso(p.torso);
      alternatives = resolve(d, robot.world());  // from where the robot now stands
    } else {
      alternatives = resolve(d, robot.world());
    }
    for (int attempt = 0; attempt < options.max_alternatives; ++attempt) {
      const ResolvedAction* next = nullptr;
      for (const ResolvedAction& a : alternatives)
        if (!tried.count(alternative_key(a)) && (!needs_placement(a.type) || reachable(a, robot.ik(), robot.world().robot_state().joints,
                                                                                      robot.world().robot_state().joints[robot.ik().torso_index()]))) {
          next = &a;
          break;
        }
      if (!next) break;
      tried.insert(alternative_key(*next));
      out.action = *next;
      ++out.alternatives_tried;
      log.record("action", robot.time(), {{"event", "alternative"}, {"index", attempt}, {"resolved", next->to_json(false)}});
      try {
        out.checks = carry_out(robot, log, *next, options, &out.retries);
        out.success = out.checks.value("ok", false);
        if (!out.success) {
          out.failure = std::string(failure_name(FailureKind::ManipulationGoalNotReached));
          out.detail = fmt::format("the world does not show the {} done: {}", next->type, out.checks.dump());
        }
        break;
      } catch (const Failure& f) {
        out.failure = std::string(f.name());
        out.detail = f.what();
        log.record("failure", robot.time(), {{"failure", f.name()}, {"detail", f.what()}});
        if (attempt + 1 >= options.max_alternatives) break;
        ++out.retries;
        log.record("recovery", robot.time(), {{"recovery", "next designator solution"}});
        robot.park_arms();
        alternatives = resolve(d, robot.world());  // the world changed: resolve again
      }
    }
    if (!out.action) {
      out.failure = std::string(failure_name(FailureKind::ObjectUnreachable));
      out.detail = "no alternative is reachable from here";
    }
  } catch (const Failure& f) {
    out.failure = std::string(f.name());
    out.detail = f.what();
    log.record("failure", robot.time(), {{"failure", f.name()}, {"detail", f.what()}});
  }
  if (out.success) out.failure.clear(), out.detail.clear();
  out.sim_time = robot.time() - start;
  log.record("action", robot.time(), {{"event", "end"}, {"success", out.success}, {"failure", out.failure},
                                      {"checks", out.checks}});
  return out;
}

nlohmann::json Outcome::to_json() const {
  nlohmann::json j;
  j["action"] = action ? nlohmann::json(action->type) : nlohmann::json();
  j["object"] = action ? nlohmann::json(action->object) : nlohmann::json();
  j["tool"] = action && !action->tool.empty() ? nlohmann::json(action->tool) : nlohmann::json();
  j["arm"] = action && action->arm ? nlohmann::json(arm_name(*action->arm)) : nlohmann::json();
  j["side"] = action && action->side ? nlohmann::json(pour_side_name(*action->side)) : nlohmann::json();
  j["success"] = success;
  j["failure"] = failure.empty() ? nlohmann::json() : nlohmann::json(failure);
  j["detail"] = detail.empty() ? nlohmann::json() : nlohmann::json(detail);
  j["slices_planned"] = action && action->type == "cutting" ? nlohmann::json(action->slice_count) : nlohmann::json();
  j["alternatives_tried"] = alternatives_tried;
  j["retries"] = retries;
  j["checks"] = checks;
  j["sim_time_s"] = std::round(sim_time * 1e3) / 1e3;
  return j;
}

}  // namespace cutpour
