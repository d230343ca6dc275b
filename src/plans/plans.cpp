#include "cutpour/plans/plans.hpp"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr double kFoodMoveTolerance = 0.005;  // m: the food may not move more while cut
constexpr double kNearby = 0.05;              // m: an atomic action starts straight this near
constexpr double kPlaceDrop = 0.005;          // m: objects are let go this far above their place

/// What one perform() call carries between its steps and alternatives.
struct Context {
  const PerformOptions& options;
  int retries = 0;
  std::map<std::string, Pose> picked_from;  ///< where each object the robot took up lay
};

ArmMoveRequest free_move(const std::string& label, CollisionMode mode = CollisionMode::AvoidAll) {
  return {label, mode, false};
}
ArmMoveRequest straight(const std::string& label, CollisionMode mode) {
  return {label, mode, true};
}

const std::vector<Pose>& poses(const ResolvedAction& a, const std::string& label) {
  const TrajectorySegment* s = a.segment(label);
  CUTPOUR_ASSERT(s != nullptr);
  return s->poses;
}

std::string tool_frame(Arm arm) {
  return std::string(arm_prefix(arm)) + "_gripper_tool_frame";
}

bool attached_to(const World& w, const std::string& object, Arm arm) {
  for (const Attachment& a : w.attachments())
    if (a.object == object && a.link == tool_frame(arm)) return true;
  return false;
}

/// A key telling alternatives apart, so that none is tried twice.
std::string alternative_key(const ResolvedAction& a) {
  return fmt::format("{}|{}|{}|{}|{}|{}|{}|{}", a.type, a.object, a.tool,
                     a.arm ? arm_name(*a.arm) : "-", a.grasp, a.grasp_turned, a.tip_away,
                     a.side ? pour_side_name(*a.side) : "-");
}

/// The collisions a segment's poses may have when projected: none before a grasp or hold,
/// the hand's at grasps and places, anything while slicing and tilting (as executed).
CollisionMode projection_mode(const std::string& label) {
  if (label.find("pre-") != std::string::npos) return CollisionMode::AvoidAll;
  if (label.find("slice") != std::string::npos) return CollisionMode::AllowAttached;
  if (label.find("tilt") != std::string::npos) return CollisionMode::AllowAll;
  return CollisionMode::AllowHand;
}

/// One arm motion as the plan makes it: the first pose reached by a free move or straight from
/// where the arm is, the rest in straight lines.
struct Move {
  Arm arm;
  std::string label;
  std::vector<Pose> poses;
  bool free_first = false;
};

/// The motions the plan makes for an alternative, in order: slices interleaved (up, down, up),
/// free moves into every "pre-" pose and into a pour's approach.
std::vector<Move> planned_moves(const ResolvedAction& a) {
  std::vector<Move> moves;
  const TrajectorySegment* down = a.segment("slice-down");
  for (const TrajectorySegment& s : a.segments) {
    if (s.label == "slice-down") continue;
    if (s.label == "slice-up" && down) {
      for (size_t k = 0; k < s.poses.size(); ++k) {
        moves.push_back({s.arm, "slice-up", {s.poses[k]}, k == 0});
        moves.push_back({s.arm, "slice-down", {down->poses[k], s.poses[k]}, false});
      }
      continue;
    }
    moves.push_back({s.arm, s.label, s.poses,
                     s.label.find("pre-") != std::string::npos || s.label == "approach"});
  }
  return moves;
}

/// Projection: the alternative's motions can be made at this torso height: IK for every pose,
/// straight legs without joint jumps, and the moving arm free of collisions its mode forbids
/// at every step. The robot is put back as it was.
bool reachable(const ResolvedAction& a, SimulatedRobot& robot, double torso) {
  World& w = robot.world();
  const RobotState start = w.robot_state();
  w.set_base(
      {a.map_T_base.translation().x(), a.map_T_base.translation().y(), yaw_of(a.map_T_base)});
  JointPositions q = start.joints;
  q[robot.ik().torso_index()] = torso;
  const Pose base_inv = a.map_T_base.inverse();
  const JointPositions park = w.default_robot_state().joints;
  bool ok = true;
  bool holding = false;  // the other hand holds the food (between "hold" and "release")
  for (const Move& m : planned_moves(a)) {
    holding = (holding || m.label == "hold") && m.label != "release";
    // As executed: an arm starts a free move into a "pre-" pose from its park posture, and so
    // does the other arm unless it holds the food.
    if (m.label.find("pre-") != std::string::npos) {
      for (Arm arm : {Arm::Left, Arm::Right})
        if (arm == m.arm || !holding)
          robot.ik().arm(arm).insert(robot.ik().arm(arm).extract(park), &q);
    }
    ArmMotionOptions options = plan_motion_options();
    options.ik.accept = robot.collision_free(m.arm, projection_mode(m.label));
    std::vector<Pose> straight_poses;
    for (const Pose& p : m.poses) straight_poses.push_back(base_inv * p);
    if (m.free_first) {
      const std::optional<JointPositions> solved =
          robot.ik().solve(m.arm, straight_poses.front(), q, options.ik);
      if (!solved) {
        ok = false;
        break;
      }
      q = *solved;
      straight_poses.erase(straight_poses.begin());
    }
    if (straight_poses.empty()) continue;
    try {
      q = plan_arm_motion(robot.ik(), m.arm, q, straight_poses, options).path.back();
    } catch (const Failure&) {
      ok = false;
      break;
    }
  }
  w.set_robot_state(start);
  return ok;
}

struct Placement {
  Pose base;
  double torso = 0;
  std::vector<ResolvedAction> alternatives;  ///< resolved from `base`, the reachable one first
};

/// The base pose (the current one, else nearby ones) and torso height from which an
/// alternative's every pose is reachable. @throws Failure object-unreachable.
Placement choose_placement(const Designator& d, SimulatedRobot& robot, EpisodeLog& log,
                           const PerformOptions& options) {
  World& world = robot.world();
  const RobotState start = world.robot_state();
  const Pose here = robot.base();
  std::vector<Pose> bases{here};
  if (options.choose_base) {
    for (double r : {0.1, 0.2})
      for (double dx : {0.0, r, -r})
        for (double dy : {0.0, r, -r})
          if (std::max(std::abs(dx), std::abs(dy)) == r)
            bases.push_back(here * make_pose(Vec3(dx, dy, 0)));
  }
  const Joint& torso = world.robot_model().actuated_joint(robot.ik().torso_index());
  std::vector<double> torsos{start.joints[robot.ik().torso_index()]};
  for (double t = torso.upper; t >= torso.lower - 1e-9; t -= 0.05)
    torsos.push_back(std::max(t, torso.lower));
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
      for (const CollisionPair& p : r.pairs)
        blocked |= p.a == "base_link" || p.a == "torso_lift_link";
      if (blocked) continue;
    }
    for (size_t i = 0; i < alternatives.size() && static_cast<int>(i) < options.max_alternatives;
         ++i) {
      for (double t : torsos) {
        ++probed;
        if (!reachable(alternatives[i], robot, t)) continue;
        std::rotate(alternatives.begin(), alternatives.begin() + i, alternatives.begin() + i + 1);
        log.record("event", robot.time(),
                   {{"event", "placement"},
                    {"base", to_array(base)},
                    {"torso", t},
                    {"alternative", static_cast<int>(i)},
                    {"probed", probed}});
        return {base, t, alternatives};
      }
    }
  }
  if (first_failure && probed == 0) throw *first_failure;
  throw Failure(
      FailureKind::ObjectUnreachable,
      fmt::format(
          "no base pose within 0.2 m and no torso height reaches every pose of {} ({} tried)",
          to_sexpr(d), probed));
}

/// Detects `q` looking at `look`; each retry first changes the torso height (another view
/// over what may hide the object), and the height is restored afterwards.
std::vector<Detection> detect_with_retries(SimulatedRobot& robot, EpisodeLog& log, Context& ctx,
                                           const PerceptionQuery& q, const Vec3& look) {
  const int torso = robot.ik().torso_index();
  const Joint& joint = robot.world().robot_model().actuated_joint(torso);
  const double height = robot.world().robot_state().joints[torso];
  const double views[] = {height, height + 0.1, height - 0.1, joint.upper, joint.lower};
  for (int i = 1;; ++i) {
    const double h = std::clamp(views[std::min(i - 1, 4)], joint.lower, joint.upper);
    if (std::abs(h - robot.world().robot_state().joints[torso]) > 1e-9) robot.move_torso(h);
    robot.look_at(look);
    try {
      std::vector<Detection> found = robot.detect(q);
      if (std::abs(height - robot.world().robot_state().joints[torso]) > 1e-9)
        robot.move_torso(height);
      return found;
    } catch (const Failure& f) {
      log.record("failure", robot.time(),
                 {{"failure", f.name()}, {"detail", f.what()}, {"attempt", i}});
      if (i >= ctx.options.detect_attempts) {
        if (std::abs(height - robot.world().robot_state().joints[torso]) > 1e-9)
          robot.move_torso(height);
        throw;
      }
      ++ctx.retries;
      log.record("recovery", robot.time(),
                 {{"recovery", "detect again from another torso height"}, {"attempt", i + 1}});
    }
  }
}

void pick_up(SimulatedRobot& robot, Context& ctx, const ResolvedAction& a,
             const std::string& object, const std::string& prefix, Arm arm) {
  ctx.picked_from[object] = robot.world().object_pose(object);
  robot.open_gripper(arm, a.gripper_opening);
  robot.move_arm(arm, poses(a, prefix + "pre-grasp"), free_move(prefix + "pre-grasp"));
  robot.move_arm(arm, poses(a, prefix + "grasp"),
                 straight(prefix + "grasp", CollisionMode::AllowHand));
  const std::string got = robot.close_gripper(arm, a.effort);
  if (got != object)
    throw Failure(FailureKind::ManipulationLowLevelFailure,
                  fmt::format("the {} hand took {} instead of {}", arm_name(arm), got, object));
  robot.move_arm(arm, poses(a, prefix + "lift"),
                 straight(prefix + "lift", CollisionMode::AllowAttached));
}

/// Puts a held object back where the robot took it up, holding it as it is held now.
/// Returns false when the robot never took it up (it was handed over): it stays in the hand.
bool put_back(SimulatedRobot& robot, Context& ctx, const std::string& object, Arm arm,
              const Manipulation& m) {
  const auto from = ctx.picked_from.find(object);
  if (from == ctx.picked_from.end()) return false;
  World& w = robot.world();
  const Pose gripper_T_object = w.link_pose(tool_frame(arm)).inverse() * w.object_pose(object);
  const Pose back_in_place = from->second * gripper_T_object.inverse();
  Pose place = back_in_place, above = back_in_place, retreat = back_in_place;
  place.translation().z() += kPlaceDrop;  // let it drop the last millimetres onto the surface
  above.translation().z() += m.lift;
  retreat.translation() -= back_in_place.linear().col(0) * m.pregrasp;  // as resolved
  robot.move_arm(arm, {above}, free_move("pre-place " + object, CollisionMode::AllowAttached));
  robot.move_arm(arm, {place}, straight("place " + object, CollisionMode::AllowAttached));
  robot.open_gripper(arm, std::min(m.opening, 0.09));
  robot.move_arm(arm, {retreat}, straight("retreat from " + object, CollisionMode::AllowHand));
  return true;
}

void hold_food(SimulatedRobot& robot, Context& ctx, const ResolvedAction& a, Arm holder) {
  robot.open_gripper(holder, a.hold == "press" ? 0.0 : a.hold_opening);
  robot.move_arm(holder, poses(a, "pre-hold"), free_move("pre-hold"));
  robot.move_arm(holder, poses(a, "hold"), straight("hold", CollisionMode::AllowHand));
  if (a.hold == "grasp") {
    ctx.picked_from[a.object] = robot.world().object_pose(a.object);
    const std::string got = robot.close_gripper(holder, a.effort);
    if (got != a.object)
      throw Failure(
          FailureKind::ManipulationLowLevelFailure,
          fmt::format("the {} hand held {} instead of {}", arm_name(holder), got, a.object));
  }
}

/// move-arms-in-sequence, the one plan behind every atomic action (thesis 5.6): each arm with
/// poses goes through them, the first reached by a free move (if `free_first`, or by default
/// unless the hand is within kNearby of it),
/// the rest in straight lines, in the designator's collision mode.
void move_arms_in_sequence(SimulatedRobot& robot, EpisodeLog& log, const ResolvedAction& atomic,
                           std::optional<bool> free_first = std::nullopt) {
  const CollisionMode mode = parse_collision_mode(atomic.collision_mode.value_or("allow-all"));
  for (const TrajectorySegment& s : atomic.segments) {
    const Pose now = robot.world().link_pose(tool_frame(s.arm));
    const bool near = translation_distance(now, s.poses.front()) < kNearby &&
                      rotation_distance(now, s.poses.front()) < 0.3;
    std::vector<Pose> rest = s.poses;
    if (free_first.value_or(!near)) {
      robot.move_arm(s.arm, {rest.front()}, free_move(atomic.type, mode));
      rest.erase(rest.begin());
    }
    if (!rest.empty()) robot.move_arm(s.arm, rest, straight(atomic.type, mode));
  }
  log.record("motion", robot.time(),
             {{"motion", "move-arms-in-sequence"}, {"action", atomic.type}});
}

/// Builds the atomic action designator `(an action (type TYPE) (ARM-poses (...)) (collision-mode
/// MODE))`, resolves it like any designator and carries it out.
void perform_atomic(SimulatedRobot& robot, EpisodeLog& log, const std::string& type, Arm arm,
                    const std::vector<Pose>& poses, CollisionMode mode, bool free_first = false) {
  ValueList list;
  for (const Pose& p : poses) {
    ValueList numbers;
    for (double v : to_array(p)) numbers.emplace_back(v);
    list.emplace_back(std::move(numbers));
  }
  const Designator d =
      DesignatorBuilder(Kind::Action)
          .type(type)
          .set(std::string(arm_name(arm)) + "-poses", Value(std::move(list)))
          .set("collision-mode", Value::symbol(std::string(collision_mode_name(mode))))
          .build();
  move_arms_in_sequence(robot, log, resolve(d, robot.world()).front(), free_first);
}

const Manipulation& manipulation_of(const World& w, const std::string& object) {
  return w.knowledge().type(w.object(object).type).manipulation;
}

/// Recovery before the next alternative: whatever the hands took up in this episode goes back
/// where it lay, then both arms park. A failure on the way is logged and the object stays held.
void put_everything_back(SimulatedRobot& robot, EpisodeLog& log, Context& ctx) {
  World& w = robot.world();
  robot.park_arms();
  for (const Attachment& held : w.attachments()) {
    const Arm arm = held.link.rfind("l_", 0) == 0 ? Arm::Left : Arm::Right;
    try {
      if (put_back(robot, ctx, held.object, arm, manipulation_of(w, held.object)))
        log.record("recovery", robot.time(), {{"recovery", "put back"}, {"object", held.object}});
    } catch (const Failure& f) {
      log.record("failure", robot.time(),
                 {{"failure", f.name()}, {"detail", f.what()}, {"during", "recovery"}});
    }
    robot.park_arms();
  }
}

/// Carries out a cutting alternative; returns the world-derived checks.
nlohmann::json cut(SimulatedRobot& robot, EpisodeLog& log, Context& ctx, const ResolvedAction& a) {
  World& w = robot.world();
  const Arm arm = *a.arm, holder = *a.holding_arm;
  if (!a.tool_held) {
    detect_with_retries(robot, log, ctx, {std::nullopt, a.tool},
                        w.object_pose(a.tool).translation());
    pick_up(robot, ctx, a, a.tool, "tool-", arm);
    robot.park_arms(arm);
  }
  detect_with_retries(robot, log, ctx, {std::nullopt, a.object},
                      w.object_pose(a.object).translation());
  hold_food(robot, ctx, a, holder);
  // The cut itself is not simulated yet: the blade passes through the food without pushing it.
  w.set_contacts_enabled(a.tool, a.object, false);
  const Pose food_start = w.object_pose(a.object);
  const std::vector<Pose>& up = poses(a, "slice-up");
  const std::vector<Pose>& down = poses(a, "slice-down");
  int reached = 0;
  double food_moved = 0;
  for (size_t k = 0; k < up.size(); ++k) {
    // Stricter than the thesis' allow-all: only the knife may touch (the food and the board).
    perform_atomic(robot, log, "approaching", arm, {up[k]}, CollisionMode::AllowAttached, k == 0);
    perform_atomic(robot, log, "slicing", arm, {down[k]}, CollisionMode::AllowAttached);
    const bool knife_in_hand = attached_to(w, a.tool, arm);
    const bool at_pose = translation_distance(w.link_pose(tool_frame(arm)), down[k]) < 1e-3;
    if (knife_in_hand && at_pose) ++reached;
    food_moved = std::max(food_moved, translation_distance(w.object_pose(a.object), food_start));
    log.record("event", robot.time(),
               {{"event", "slice"},
                {"slice", k + 1},
                {"knife_in_hand", knife_in_hand},
                {"at_pose", at_pose},
                {"food_moved_m", std::round(food_moved * 1e6) / 1e6}});
    perform_atomic(robot, log, "retracting", arm, {up[k]}, CollisionMode::AllowAttached);
  }
  // Let go of the food first, so that the knife can go back across the table.
  robot.open_gripper(holder, std::max(a.hold_opening, 0.05));
  robot.move_arm(holder, poses(a, "release"), straight("release", CollisionMode::AllowHand));
  robot.park_arms(holder);
  w.set_contacts_enabled(a.tool, a.object, true);
  robot.park_arms(arm);  // back the way the knife came, as the thesis' demo did
  const bool put = put_back(robot, ctx, a.tool, arm, manipulation_of(w, a.tool));
  robot.park_arms();
  robot.wait(0.5);
  const ObjectState knife = w.object(a.tool);
  const bool knife_down = knife.attached_to.empty() && !knife.supported_by.empty();
  return {{"slices_planned", up.size()},
          {"slices_reached", reached},
          {"food_moved_m", std::round(food_moved * 1e6) / 1e6},
          {"knife_put_down", knife_down},
          {"ok", reached == static_cast<int>(up.size()) && food_moved <= kFoodMoveTolerance &&
                     (!put || knife_down)}};
}

/// The source's tilt from upright (rad) and whether its lip is over the target's opening.
std::pair<double, bool> pour_state(const World& w, const ResolvedAction& a, Arm arm) {
  const ObjectState source = w.object(a.tool), target = w.object(a.object);
  const double tilt = std::acos(std::clamp(source.pose.linear().col(2).z(), -1.0, 1.0));
  const Vec3 toward = target.pose.translation() - source.pose.translation();
  const Pose gripper = w.link_pose(tool_frame(arm));
  const Vec3 lip = source_lip(gripper, gripper.inverse() * source.pose, source.size,
                              Vec3(toward.x(), toward.y(), 0));
  // Upright the lip is on the rim toward the target; tilted about it, it stays there. It must be
  // over the target's opening.
  const Vec3 local = target.pose.inverse() * lip;
  const double inner = std::min(target.size.x(), target.size.y()) / 2;
  const bool over =
      std::hypot(local.x(), local.y()) < inner && local.z() > target.size.z() / 2 - 0.005;
  return {tilt, over};
}

nlohmann::json pour(SimulatedRobot& robot, EpisodeLog& log, Context& ctx, const ResolvedAction& a) {
  World& w = robot.world();
  const Arm arm = *a.arm;
  if (!a.tool_held) {
    detect_with_retries(robot, log, ctx, {std::nullopt, a.tool},
                        w.object_pose(a.tool).translation());
    pick_up(robot, ctx, a, a.tool, "source-", arm);
  }
  detect_with_retries(robot, log, ctx, {std::nullopt, a.object},
                      w.object_pose(a.object).translation());
  perform_atomic(robot, log, "approaching", arm, poses(a, "approach"), CollisionMode::AllowAttached,
                 true);
  perform_atomic(robot, log, "tilting", arm, poses(a, "tilt"), CollisionMode::AllowAll);
  const auto [tilt, over] = pour_state(w, a, arm);
  log.record("event", robot.time(),
             {{"event", "tilted"},
              {"angle_deg", std::round(tilt / kDeg * 1e3) / 1e3},
              {"lip_over_target", over}});
  robot.wait(a.duration);
  perform_atomic(robot, log, "tilting-back", arm, poses(a, "tilt-back"), CollisionMode::AllowAll);
  perform_atomic(robot, log, "retracting", arm, poses(a, "retract"), CollisionMode::AllowAttached);
  const bool put = put_back(robot, ctx, a.tool, arm, manipulation_of(w, a.tool));
  robot.park_arms();
  robot.wait(0.5);
  const ObjectState source = w.object(a.tool);
  const bool upright = source.pose.linear().col(2).z() > std::cos(5 * kDeg);
  const bool reached_angle = tilt >= a.tilt_angle_deg * kDeg - 2 * kDeg;
  return {{"tilt_reached_deg", std::round(tilt / kDeg * 1e3) / 1e3},
          {"lip_over_target", over},
          {"source_upright_after", upright},
          {"source_put_down", put && source.attached_to.empty()},
          {"ok", reached_angle && over && (!put || (upright && source.attached_to.empty()))}};
}

nlohmann::json carry_out(SimulatedRobot& robot, EpisodeLog& log, Context& ctx,
                         const ResolvedAction& a) {
  World& w = robot.world();
  if (a.type == "cutting") return cut(robot, log, ctx, a);
  if (a.type == "pouring") return pour(robot, log, ctx, a);
  if (a.type == "picking-up") {
    pick_up(robot, ctx, a, a.object, "", *a.arm);
    return {{"ok", attached_to(w, a.object, *a.arm)}};
  }
  if (a.type == "placing") {
    robot.move_arm(*a.arm, poses(a, "pre-place"),
                   free_move("pre-place", CollisionMode::AllowAttached));
    robot.move_arm(*a.arm, poses(a, "place"), straight("place", CollisionMode::AllowAttached));
    robot.open_gripper(*a.arm, a.gripper_opening);
    robot.move_arm(*a.arm, poses(a, "retreat"), straight("retreat", CollisionMode::AllowHand));
    robot.wait(0.5);
    const ObjectState obj = w.object(a.object);
    return {{"ok", obj.attached_to.empty() && !obj.supported_by.empty()},
            {"supported_by", obj.supported_by}};
  }
  if (a.type == "holding") {
    hold_food(robot, ctx, a, *a.arm);
    return {{"ok", a.hold == "press" || attached_to(w, a.object, *a.arm)}};
  }
  if (a.type == "detecting") {
    const auto found =
        detect_with_retries(robot, log, ctx, {a.object_type, std::nullopt}, *a.look_point);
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
    robot.park_arms(a.arm);
    return {{"ok", true}};
  }
  move_arms_in_sequence(robot, log, a);  // an atomic action
  return {{"ok", true}};
}

bool needs_placement(const std::string& type) {
  return type == "cutting" || type == "pouring" || type == "picking-up" || type == "placing" ||
         type == "holding";
}

}  // namespace

Outcome perform(const Designator& action, SimulatedRobot& robot, EpisodeLog& log,
                const PerformOptions& options) {
  Outcome out;
  Context ctx{options, 0, {}};
  const double start = robot.time();
  log.record("action", start,
             {{"event", "start"}, {"designator", to_sexpr(action)}, {"seed", options.seed}});
  std::set<std::string> tried;
  try {
    std::vector<ResolvedAction> alternatives;
    const Designator d = validate(action);
    if (needs_placement(std::string(d.type()))) {
      Placement p = choose_placement(d, robot, log, options);
      if (!p.base.isApprox(robot.base())) {
        robot.move_base(p.base);
        log.record("recovery", robot.time(),
                   {{"recovery", "navigated to a base pose that reaches every pose"}});
      }
      robot.move_torso(p.torso);
      alternatives = resolve(d, robot.world());  // from where the robot now stands
    } else {
      alternatives = resolve(d, robot.world());
    }
    for (int attempt = 0; attempt < options.max_alternatives; ++attempt) {
      const ResolvedAction* next = nullptr;
      for (const ResolvedAction& a : alternatives)
        if (!tried.count(alternative_key(a)) &&
            (!needs_placement(a.type) ||
             reachable(a, robot, robot.world().robot_state().joints[robot.ik().torso_index()]))) {
          next = &a;
          break;
        }
      if (!next) break;
      tried.insert(alternative_key(*next));
      out.action = *next;
      ++out.alternatives_tried;
      log.record(
          "action", robot.time(),
          {{"event", "alternative"}, {"index", attempt}, {"resolved", next->to_json(false)}});
      try {
        out.checks = carry_out(robot, log, ctx, *next);
        out.success = out.checks.value("ok", false);
        if (!out.success) {
          out.failure = std::string(failure_name(FailureKind::ManipulationGoalNotReached));
          out.detail =
              fmt::format("the world does not show the {} done: {}", next->type, out.checks.dump());
        }
        break;
      } catch (const Failure& f) {
        out.failure = std::string(f.name());
        out.detail = f.what();
        log.record("failure", robot.time(), {{"failure", f.name()}, {"detail", f.what()}});
        if (attempt + 1 >= options.max_alternatives) break;
        ++ctx.retries;
        log.record("recovery", robot.time(), {{"recovery", "next designator solution"}});
        put_everything_back(robot, log, ctx);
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
  out.retries = ctx.retries;
  out.sim_time = robot.time() - start;
  log.record("action", robot.time(),
             {{"event", "end"},
              {"success", out.success},
              {"failure", out.failure},
              {"checks", out.checks}});
  return out;
}

nlohmann::json Outcome::to_json() const {
  nlohmann::json j;
  j["action"] = action ? nlohmann::json(action->type) : nlohmann::json();
  j["object"] = action ? nlohmann::json(action->object) : nlohmann::json();
  j["tool"] = action && !action->tool.empty() ? nlohmann::json(action->tool) : nlohmann::json();
  j["arm"] = action && action->arm ? nlohmann::json(arm_name(*action->arm)) : nlohmann::json();
  j["side"] =
      action && action->side ? nlohmann::json(pour_side_name(*action->side)) : nlohmann::json();
  j["success"] = success;
  j["failure"] = failure.empty() ? nlohmann::json() : nlohmann::json(failure);
  j["detail"] = detail.empty() ? nlohmann::json() : nlohmann::json(detail);
  j["slices_planned"] =
      action && action->type == "cutting" ? nlohmann::json(action->slice_count) : nlohmann::json();
  j["alternatives_tried"] = alternatives_tried;
  j["retries"] = retries;
  j["checks"] = checks;
  j["sim_time_s"] = std::round(sim_time * 1e3) / 1e3;
  return j;
}

}  // namespace cutpour
