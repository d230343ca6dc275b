#include "cutpour/plans/simulated_robot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string tool_frame(Arm arm) {
  return std::string(arm_prefix(arm)) + "_gripper_tool_frame";
}
std::string gripper_joint(Arm arm) {
  return std::string(arm_prefix(arm)) + "_gripper_joint";
}

constexpr double kBaseSpeed = 0.5;      // m/s
constexpr double kBaseTurnSpeed = 1.0;  // rad/s
constexpr double kGripperSpeed = 0.05;  // m/s
constexpr double kReachTolerance =
    1e-3;  // metres / radians between commanded and reached tool pose

/// A floor (a kitchen body whose top is at height 0) under the point.
bool on_floor(const Kitchen& kitchen, double x, double y) {
  for (const KitchenBody& b : kitchen.bodies)
    if (std::abs(b.box.max.z()) < 1e-3 && b.box.contains(Vec3(x, y, 0), 1e-9)) return true;
  return false;
}

}  // namespace

ArmMotionOptions plan_motion_options() {
  ArmMotionOptions o;
  o.ik.arm.timeout_s = 60.0;  // a bound, never reached: the pan samples bound the search
  return o;
}

SimulatedRobot::SimulatedRobot(World& world, EpisodeLog& log)
    : world_(world),
      log_(log),
      ik_(world.robot_model(), "l_gripper_tool_frame", "r_gripper_tool_frame") {}

Pose SimulatedRobot::base() const {
  const BasePose& b = world_.robot_state().base;
  return planar_pose(b.x, b.y, b.yaw);
}

double SimulatedRobot::duration(const JointPositions& from, const JointPositions& to) const {
  const RobotModel& m = world_.robot_model();
  double t = 0;
  for (int i = 0; i < m.dof(); ++i) {
    const double v = m.actuated_joint(i).velocity;
    if (v > 0) t = std::max(t, std::abs(to[i] - from[i]) / v);
  }
  return t;
}

std::optional<CollisionPair> SimulatedRobot::collision(Arm arm, CollisionMode mode) const {
  if (mode == CollisionMode::AllowAll) return std::nullopt;
  // Only what this arm's motion touches: its own links and what its hand holds. Contacts of the
  // other, resting arm (a hand holding the food) are not this motion's.
  const std::string prefix = std::string(arm_prefix(arm)) + "_";
  std::vector<std::string> held;
  for (const Attachment& a : world_.attachments())
    if (a.link.rfind(prefix, 0) == 0) held.push_back(a.object);
  auto mine = [&](const std::string& name) {
    return name.rfind(prefix, 0) == 0 || std::find(held.begin(), held.end(), name) != held.end();
  };
  for (const CollisionPair& p : world_.check_collisions(mode, arm).pairs)
    if (mine(p.a) || mine(p.b)) return p;
  return std::nullopt;
}

std::function<bool(const JointPositions&)> SimulatedRobot::collision_free(Arm arm,
                                                                          CollisionMode mode) {
  if (mode == CollisionMode::AllowAll) return {};
  return [this, arm, mode](const JointPositions& q) {
    const JointPositions before = world_.robot_state().joints;
    world_.set_joints(q);
    const bool free = !collision(arm, mode);
    world_.set_joints(before);
    return free;
  };
}

std::optional<CollisionPair> SimulatedRobot::first_collision(
    const std::vector<JointPositions>& path, Arm arm, CollisionMode mode) {
  const JointPositions before = world_.robot_state().joints;
  std::optional<CollisionPair> hit;
  for (const JointPositions& q : path) {
    world_.set_joints(q);
    if ((hit = collision(arm, mode))) break;
  }
  world_.set_joints(before);
  return hit;
}

void SimulatedRobot::follow(const std::vector<JointPositions>& path, Arm arm, CollisionMode mode,
                            const std::string& label) {
  for (const JointPositions& q : path) {
    const JointPositions before = world_.robot_state().joints;
    world_.set_joints(q);
    if (const std::optional<CollisionPair> hit = collision(arm, mode)) {
      world_.set_joints(before);  // stop before the collision
      throw Failure(FailureKind::ManipulationLowLevelFailure,
                    fmt::format("{} ({} arm): collision {} vs {} ({} mode)", label, arm_name(arm),
                                hit->a, hit->b, collision_mode_name(mode)));
    }
    world_.step(duration(before, q));
  }
}

std::vector<JointPositions> SimulatedRobot::plan_route(Arm arm,
                                                       const std::vector<Pose>& root_T_tips,
                                                       const ArmMoveRequest& request,
                                                       size_t* legs) {
  const JointPositions start = world_.robot_state().joints;
  ArmMotionOptions straight_legs = plan_motion_options();
  straight_legs.ik.accept = collision_free(arm, request.collision);
  if (request.straight) {
    *legs = root_T_tips.size();
    try {
      return plan_arm_motion(ik_, arm, start, root_T_tips, straight_legs).path;
    } catch (const Failure& f) {
      // Say what blocks it when the pose is reachable but only through a collision.
      ArmMotionOptions plain;
      std::optional<CollisionPair> hit;
      try {
        hit = first_collision(plan_arm_motion(ik_, arm, start, root_T_tips, plain).path, arm,
                              request.collision);
      } catch (const Failure&) {
      }
      if (!hit) throw;
      throw Failure(f.kind(),
                    fmt::format("{} ({} arm): {}; the way there collides: {} vs {} ({} mode)",
                                request.label, arm_name(arm), f.what(), hit->a, hit->b,
                                collision_mode_name(request.collision)));
    }
  }
  // Free-space move: straight in joint space, or, if that collides, up from here, across high
  // and straight down onto the first pose.
  ArmMotionOptions joint_first = straight_legs;
  joint_first.first_leg_straight = false;
  const Pose here = ik_.root_T_torso(start) * ik_.arm(arm).forward(ik_.arm(arm).extract(start));
  std::optional<Failure> failure;
  std::optional<CollisionPair> hit;
  for (double lift : {0.0, 0.15, 0.3}) {
    try {
      std::vector<JointPositions> path;
      JointPositions q = start;
      auto add = [&](const std::vector<Pose>& poses, const ArmMotionOptions& o) {
        for (const JointPositions& p : plan_arm_motion(ik_, arm, q, poses, o).path)
          path.push_back(p);
        q = path.back();
      };
      if (lift == 0.0) {
        add(root_T_tips, joint_first);
      } else {
        Pose up = here, above = root_T_tips.front();
        up.translation().z() = std::max(here.translation().z(), above.translation().z()) + lift;
        above.translation().z() = up.translation().z();
        add({up}, straight_legs);
        add({above}, joint_first);
        add(root_T_tips, straight_legs);
      }
      if (!(hit = first_collision(path, arm, request.collision))) {
        *legs = root_T_tips.size();
        return path;
      }
    } catch (const Failure& f) {
      if (!failure) failure = f;
    }
  }
  if (hit)
    throw Failure(
        FailureKind::ManipulationLowLevelFailure,
        fmt::format("{} ({} arm): every route collides, e.g. {} vs {} ({} mode)", request.label,
                    arm_name(arm), hit->a, hit->b, collision_mode_name(request.collision)));
  throw *failure;
}

void SimulatedRobot::move_arm(Arm arm, const std::vector<Pose>& map_T_tools,
                              const ArmMoveRequest& request) {
  const Pose base_inv = base().inverse();
  std::vector<Pose> targets;
  for (const Pose& p : map_T_tools) targets.push_back(base_inv * p);
  const double start = time();
  size_t legs = 0;
  const std::vector<JointPositions> path = plan_route(arm, targets, request, &legs);
  follow(path, arm, request.collision, request.label);
  const Pose reached = world_.link_pose(tool_frame(arm));
  if (translation_distance(reached, map_T_tools.back()) > kReachTolerance ||
      rotation_distance(reached, map_T_tools.back()) > kReachTolerance) {
    throw Failure(FailureKind::ManipulationGoalNotReached,
                  fmt::format("{} ({} arm): tool frame at {} instead of {}", request.label,
                              arm_name(arm), to_string(reached), to_string(map_T_tools.back())));
  }
  log_.record("motion", time(),
              {{"motion", "move-arm"},
               {"label", request.label},
               {"arm", arm_name(arm)},
               {"waypoints", map_T_tools.size()},
               {"steps", path.size()},
               {"collision_mode", collision_mode_name(request.collision)},
               {"duration", std::round((time() - start) * 1e6) / 1e6}});
}

void SimulatedRobot::park_arms(std::optional<Arm> only) {
  JointPositions goal = world_.robot_state().joints;
  const JointPositions park = world_.default_robot_state().joints;
  for (Arm arm : {Arm::Left, Arm::Right})
    if (!only || *only == arm) ik_.arm(arm).insert(ik_.arm(arm).extract(park), &goal);
  const JointPositions start = world_.robot_state().joints;
  const double span = (goal - start).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / 0.1)));
  std::vector<JointPositions> path;
  for (int s = 1; s <= steps; ++s) path.push_back(start + (goal - start) * (double(s) / steps));
  // What the hands hold may brush the robot while it is tucked away.
  follow(path, Arm::Right, CollisionMode::AllowAll, "park-arms");
  log_.record(
      "motion", time(),
      {{"motion", "park-arms"}, {"arm", only ? arm_name(*only) : "both"}, {"steps", steps}});
}

void SimulatedRobot::open_gripper(Arm arm, double opening) {
  const std::string joint = gripper_joint(arm);
  const double before = world_.robot_state().joints[world_.robot_model().position_index(joint)];
  for (const Attachment& a : world_.attachments()) {
    if (a.link == tool_frame(arm)) {
      world_.detach(a.object);
      log_.record("event", time(),
                  {{"event", "released"}, {"arm", arm_name(arm)}, {"object", a.object}});
    }
  }
  world_.set_joint(joint, opening);
  world_.step(std::abs(opening - before) / kGripperSpeed);
  log_.record("motion", time(),
              {{"motion", "open-gripper"}, {"arm", arm_name(arm)}, {"opening", opening}});
}

std::string SimulatedRobot::close_gripper(Arm arm, double effort) {
  const Pose tool = world_.link_pose(tool_frame(arm));
  const Vec3 across = tool.linear().col(1);  // the fingers close along the tool frame's y
  const double opening =
      world_.robot_state().joints[world_.robot_model().position_index(gripper_joint(arm))];
  std::string nearest = "nothing near";
  double nearest_distance = INFINITY;
  for (const ObjectState& o : world_.objects()) {
    if (!o.attached_to.empty()) continue;
    // Between the fingers: the tool frame's point lies in the object's box, and the object's
    // width across the fingers fits the current opening.
    // How far the object's box is from the line between the finger pads (0: it crosses it).
    double outside = INFINITY;
    for (int i = -4; i <= 4; ++i) {
      const Vec3 local = o.pose.inverse() * (tool.translation() + across * (opening / 2 * i / 4));
      outside = std::min(outside, (local.cwiseAbs() - o.size / 2).maxCoeff());
    }
    const double width = (o.pose.linear().transpose() * across).cwiseAbs().dot(o.size);
    if (outside < nearest_distance) {
      nearest_distance = outside;
      nearest = fmt::format("{} is {:.3f} m away, {:.3f} m across", o.name, std::max(outside, 0.0),
                            width);
    }
    if (outside > 0.005 || width > opening + 1e-6) continue;
    world_.set_joint(gripper_joint(arm), width);
    world_.step((opening - width) / kGripperSpeed);
    world_.attach(o.name, tool_frame(arm));
    log_.record("motion", time(),
                {{"motion", "close-gripper"},
                 {"arm", arm_name(arm)},
                 {"object", o.name},
                 {"opening", std::round(width * 1e6) / 1e6},
                 {"effort", effort}});
    return o.name;
  }
  world_.set_joint(gripper_joint(arm), 0.0);
  world_.step(opening / kGripperSpeed);
  throw Failure(FailureKind::GripperClosedCompletely,
                fmt::format("the {} gripper (open {:.3f} m) closed on nothing: {}", arm_name(arm),
                            opening, nearest));
}

void SimulatedRobot::move_torso(double height) {
  const Joint& torso = world_.robot_model().actuated_joint(ik_.torso_index());
  if (!(height >= torso.lower && height <= torso.upper))
    throw Failure(
        FailureKind::TorsoGoalNotReached,
        fmt::format("torso height {} m is outside [{}, {}]", height, torso.lower, torso.upper));
  JointPositions q = world_.robot_state().joints;
  q[ik_.torso_index()] = height;
  follow({q}, Arm::Right, CollisionMode::AllowAll, "torso");
  log_.record("motion", time(), {{"motion", "move-torso"}, {"height", height}});
}

void SimulatedRobot::look_at(const Vec3& point) {
  const JointPositions before = world_.robot_state().joints;
  const HeadAngles head = world_.point_head_at(point);
  world_.step(duration(before, world_.robot_state().joints));
  log_.record("motion", time(),
              {{"motion", "look-at"},
               {"point", {point.x(), point.y(), point.z()}},
               {"within_limits", head.within_limits}});
}

void SimulatedRobot::move_base(const Pose& map_T_base) {
  const RobotState before = world_.robot_state();
  const BasePose target{map_T_base.translation().x(), map_T_base.translation().y(),
                        yaw_of(map_T_base)};
  if (!on_floor(world_.kitchen(), target.x, target.y))
    throw Failure(FailureKind::NavigationPoseUnreachable,
                  fmt::format("no floor under ({:.2f}, {:.2f}): the base cannot go there", target.x,
                              target.y));
  world_.set_base(target);
  const CollisionReport report = world_.check_collisions(CollisionMode::AvoidAll, Arm::Right);
  for (const CollisionPair& p : report.pairs) {
    if (p.a.find("base") != std::string::npos || p.a.find("torso") != std::string::npos) {
      world_.set_robot_state(before);
      throw Failure(FailureKind::NavigationPoseUnreachable,
                    fmt::format("base at ({:.2f}, {:.2f}, {:.2f}) collides: {} vs {}", target.x,
                                target.y, target.yaw, p.a, p.b));
    }
  }
  const double t = std::hypot(target.x - before.base.x, target.y - before.base.y) / kBaseSpeed +
                   std::abs(wrap_angle(target.yaw - before.base.yaw)) / kBaseTurnSpeed;
  world_.step(t);
  log_.record("motion", time(),
              {{"motion", "move-base"}, {"x", target.x}, {"y", target.y}, {"yaw", target.yaw}});
}

std::vector<Detection> SimulatedRobot::detect(const PerceptionQuery& query) {
  std::vector<Detection> found = world_.detect(query);
  nlohmann::json names = nlohmann::json::array();
  for (const Detection& d : found) names.push_back(d.name);
  log_.record("event", time(), {{"event", "detected"}, {"objects", names}});
  return found;
}

void SimulatedRobot::wait(double seconds) {
  world_.step(seconds);
}

}  // namespace cutpour
