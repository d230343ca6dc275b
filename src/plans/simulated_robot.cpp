#include "cutpour/plans/simulated_robot.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string tool_frame(Arm arm) { return std::string(arm_prefix(arm)) + "_gripper_tool_frame"; }
std::string gripper_joint(Arm arm) { return std::string(arm_prefix(arm)) + "_gripper_joint"; }

constexpr double kBaseSpeed = 0.5;      // m/s
constexpr double kBaseTurnSpeed = 1.0;  // rad/s
constexpr double kGripperSpeed = 0.05;  // m/s
constexpr double kReachTolerance = 1e-3;  // metres / radians between commanded and reached tool pose

}  // namespace

ArmJoints park_posture(Arm arm) {
  ArmJoints q;
  q << -1.2, 1.1, -1.6, -1.9, 0.0, -0.6, 0.0;  // right arm
  if (arm == Arm::Left) q[0] = -q[0], q[2] = -q[2], q[4] = -q[4], q[6] = -q[6];
  return q;
}

SimulatedRobot::SimulatedRobot(World& world, EpisodeLog& log)
    : world_(world), log_(log), ik_(world.robot_model(), "l_gripper_tool_frame", "r_gripper_tool_frame") {}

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

void SimulatedRobot::follow(const std::vector<JointPositions>& path, Arm arm, CollisionMode mode, const std::string& label) {
  for (const JointPositions& q : path) {
    const JointPositions before = world_.robot_state().joints;
    world_.set_joints(q);
    if (mode != CollisionMode::AllowAll) {
      const CollisionReport report = world_.check_collisions(mode, arm);
      if (report.colliding()) {
        world_.set_joints(before);  // stop before the collision
        throw Failure(FailureKind::ManipulationLowLevelFailure,
                      fmt::format("{} ({} arm): collision {} ({} mode)", label, arm_name(arm), report.first(), collision_mode_name(mode)));
      }
    }
    world_.step(duration(before, q));
  }
}

void SimulatedRobot::move_arm(Arm arm, const std::vector<Pose>& map_T_tools, const ArmMoveRequest& request) {
  const Pose base_inv = base().inverse();
  std::vector<Pose> targets;
  for (const Pose& p : map_T_tools) targets.push_back(base_inv * p);
  ArmMotionOptions options;
  options.first_leg_straight = request.straight;
  const double start = time();
  const ArmMotion motion = plan_arm_motion(ik_, arm, world_.robot_state().joints, targets, options);
  follow(motion.path, arm, request.collision, request.label);
  const Pose reached = world_.link_pose(tool_frame(arm));
  if (translation_distance(reached, map_T_tools.back()) > kReachTolerance ||
      rotation_distance(reached, map_T_tools.back()) > kReachTolerance) {
    throw Failure(FailureKind::ManipulationGoalNotReached, fmt::format("{} ({} arm): tool frame at {} instead of {}", request.label,
                                                                       arm_name(arm), to_string(reached), to_string(map_T_tools.back())));
  }
  log_.record("motion", time(), {{"motion", "move-arm"}, {"label", request.label}, {"arm", arm_name(arm)},
                                 {"waypoints", map_T_tools.size()}, {"steps", motion.path.size()},
                                 {"collision_mode", collision_mode_name(request.collision)},
                                 {"duration", std::round((time() - start) * 1e6) / 1e6}});
}

void SimulatedRobot::park_arms() {
  JointPositions goal = world_.robot_state().joints;
  for (Arm arm : {Arm::Left, Arm::Right}) ik_.arm(arm).insert(park_posture(arm), &goal);
  const JointPositions start = world_.robot_state().joints;
  const double span = (goal - start).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / 0.1)));
  std::vector<JointPositions> path;
  for (int s = 1; s <= steps; ++s) path.push_back(start + (goal - start) * (double(s) / steps));
  // What the hands hold may brush the robot while it is tucked away.
  follow(path, Arm::Right, CollisionMode::AllowAll, "park-arms");
  log_.record("motion", time(), {{"motion", "park-arms"}, {"steps", steps}});
}

void SimulatedRobot::open_gripper(Arm arm, double opening) {
  const std::string joint = gripper_joint(arm);
  const double before = world_.robot_state().joints[world_.robot_model().position_index(joint)];
  for (const Attachment& a : world_.attachments()) {
    if (a.link == tool_frame(arm)) {
      world_.detach(a.object);
      log_.record("event", time(), {{"event", "released"}, {"arm", arm_name(arm)}, {"object", a.object}});
    }
  }
  world_.set_joint(joint, opening);
  world_.step(std::abs(opening - before) / kGripperSpeed);
  log_.record("motion", time(), {{"motion", "open-gripper"}, {"arm", arm_name(arm)}, {"opening", opening}});
}

std::string SimulatedRobot::close_gripper(Arm arm, double effort) {
  const Pose tool = world_.link_pose(tool_frame(arm));
  const Vec3 across = tool.linear().col(1);  // the fingers close along the tool frame's y
  const double opening = world_.robot_state().joints[world_.robot_model().position_index(gripper_joint(arm))];
  for (const ObjectState& o : world_.objects()) {
    if (!o.attached_to.empty()) continue;
    // Between the fingers: the tool frame's point lies in the object's box, and the object's
    // width across the fingers fits the current opening.
    const Vec3 local = o.pose.inverse() * tool.translation();
    if ((local.cwiseAbs() - o.size / 2).maxCoeff() > 0.005) continue;
    const double width = (o.pose.linear().transpose() * across).cwiseAbs().dot(o.size);
    if (width > opening + 1e-6) continue;
    world_.set_joint(gripper_joint(arm), width);
    world_.step((opening - width) / kGripperSpeed);
    world_.attach(o.name, tool_frame(arm));
    log_.record("motion", time(), {{"motion", "close-gripper"}, {"arm", arm_name(arm)}, {"object", o.name},
                                   {"opening", std::round(width * 1e6) / 1e6}, {"effort", effort}});
    return o.name;
  }
  world_.set_joint(gripper_joint(arm), 0.0);
  world_.step(opening / kGripperSpeed);
  throw Failure(FailureKind::GripperClosedCompletely, fmt::format("the {} gripper closed on nothing", arm_name(arm)));
}

void SimulatedRobot::move_torso(double height) {
  const Joint& torso = world_.robot_model().actuated_joint(ik_.torso_index());
  if (!(height >= torso.lower && height <= torso.upper))
    throw Failure(FailureKind::TorsoGoalNotReached, fmt::format("torso height {} m is outside [{}, {}]", height, torso.lower, torso.upper));
  JointPositions q = world_.robot_state().joints;
  q[ik_.torso_index()] = height;
  follow({q}, Arm::Right, CollisionMode::AllowAll, "torso");
  log_.record("motion", time(), {{"motion", "move-torso"}, {"height", height}});
}

void SimulatedRobot::look_at(const Vec3& point) {
  const JointPositions before = world_.robot_state().joints;
  const HeadAngles head = world_.point_head_at(point);
  world_.step(duration(before, world_.robot_state().joints));
  log_.record("motion", time(), {{"motion", "look-at"}, {"point", {point.x(), point.y(), point.z()}}, {"within_limits", head.within_limits}});
}

void SimulatedRobot::move_base(const Pose& map_T_base) {
  const RobotState before = world_.robot_state();
  const BasePose target{map_T_base.translation().x(), map_T_base.translation().y(), yaw_of(map_T_base)};
  world_.set_base(target);
  const CollisionReport report = world_.check_collisions(CollisionMode::AvoidAll, Arm::Right);
  for (const CollisionPair& p : report.pairs) {
    if (p.a.find("base") != std::string::npos || p.a.find("torso") != std::string::npos) {
      world_.set_robot_state(before);
      throw Failure(FailureKind::NavigationPoseUnreachable,
                    fmt::format("base at ({:.2f}, {:.2f}, {:.2f}) collides: {} vs {}", target.x, target.y, target.yaw, p.a, p.b));
    }
  }
  const double t = std::hypot(target.x - before.base.x, target.y - before.base.y) / kBaseSpeed +
                   std::abs(wrap_angle(target.yaw - before.base.yaw)) / kBaseTurnSpeed;
  world_.step(t);
  log_.record("motion", time(), {{"motion", "move-base"}, {"x", target.x}, {"y", target.y}, {"yaw", target.yaw}});
}

std::vector<Detection> SimulatedRobot::detect(const PerceptionQuery& query) {
  std::vector<Detection> found = world_.detect(query);
  nlohmann::json names = nlohmann::json::array();
  for (const Detection& d : found) names.push_back(d.name);
  log_.record("event", time(), {{"event", "detected"}, {"objects", names}});
  return found;
}

void SimulatedRobot::wait(double seconds) { world_.step(seconds); }

}  // namespace cutpour
