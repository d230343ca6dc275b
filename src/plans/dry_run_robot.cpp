#include "cutpour/plans/dry_run_robot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/robot/arm_motion.hpp"

namespace cutpour {

DryRunRobot::DryRunRobot(World& world, EpisodeLog& log)
    : world_(world),
      log_(log),
      ik_(world.robot_model(), world.model().config().left.tool_frame,
          world.model().config().right.tool_frame),
      recorder_(world, log, 0),
      time_(world.sim_time()) {}

template <class Motion>
void DryRunRobot::go_to(const JointPositions& q, const Motion& motion) {
  const JointPositions from = world_.robot_state().joints;
  const RobotModel& m = world_.robot_model();
  double seconds = 0;
  for (int i = 0; i < m.dof(); ++i)
    if (const double v = m.actuated_joint(i).velocity; v > 0)
      seconds = std::max(seconds, std::abs(q[i] - from[i]) / v);
  world_.set_joints(q);
  time_ += seconds;
  events::write(log_, time_, motion);
  recorder_.sample(time_);
}

void DryRunRobot::move_arm(Arm arm, const std::vector<Pose>& map_T_tools,
                           const ArmMoveRequest& request) {
  if (map_T_tools.empty()) return;
  const Pose base_inv = base().inverse();
  std::vector<Pose> targets;
  for (const Pose& p : map_T_tools) targets.push_back(base_inv * p);
  JointPositions q = world_.robot_state().joints;
  const ArmMotionOptions options = plan_motion_options();
  if (!request.straight) {  // into the first pose from anywhere: the IK solution nearest here
    const std::optional<JointPositions> solved = ik_.solve(arm, targets.front(), q, options.ik);
    if (!solved)
      throw Failure(FailureKind::ManipulationPoseUnreachable,
                    fmt::format("{} ({} arm): no IK solution for {}", request.label, arm_name(arm),
                                to_string(targets.front())));
    q = *solved;
    targets.erase(targets.begin());
  }
  if (!targets.empty()) q = plan_arm_motion(ik_, arm, q, targets, options).path.back();
  go_to(q, events::MoveArm{request.label, std::string(arm_name(arm)), map_T_tools.size()});
}

void DryRunRobot::move_arms(const std::vector<Pose>& left, const std::vector<Pose>& right,
                            const ArmMoveRequest& request) {
  ArmMoveRequest straight = request;
  straight.straight = true;
  for (size_t k = 0; k < std::max(left.size(), right.size()); ++k) {
    if (k < left.size()) move_arm(Arm::Left, {left[k]}, straight);
    if (k < right.size()) move_arm(Arm::Right, {right[k]}, straight);
  }
}

void DryRunRobot::park_arms(std::optional<Arm> only) {
  const JointPositions now = world_.robot_state().joints;
  const JointPositions park = world_.model().with_posture(now, "park");
  JointPositions q = now;
  for (Arm arm : {Arm::Right, Arm::Left})
    if (!only || *only == arm) ik_.arm(arm).insert(ik_.arm(arm).extract(park), &q);
  go_to(q, events::ParkArms{std::string(only ? arm_name(*only) : "both")});
}

void DryRunRobot::open_gripper(Arm arm, double opening) {
  for (const ObjectState& o : world_.objects())
    if (o.held_by == arm) world_.detach(o.name);
  JointPositions q = world_.robot_state().joints;
  q[world_.robot_model().position_index(world_.model().config().arm(arm).gripper_joint)] = opening;
  go_to(q, events::OpenGripper{std::string(arm_name(arm)), opening});
}

std::string DryRunRobot::close_gripper(Arm arm, double effort) {
  const Grip grip = grip_of(world_, arm);
  JointPositions q = world_.robot_state().joints;
  q[world_.robot_model().position_index(world_.model().config().arm(arm).gripper_joint)] =
      grip.width;
  go_to(q, events::CloseGripper{
               .arm = std::string(arm_name(arm)), .object = grip.object, .effort = effort});
  if (grip.object.empty())
    throw Failure(FailureKind::GripperClosedCompletely,
                  fmt::format("the {} gripper closed on nothing: {}", arm_name(arm), grip.nearest));
  if (world_.object(grip.object).attached_to.empty())  // else the other hand holds it too
    world_.attach(grip.object, world_.model().config().arm(arm).tool_frame);
  return grip.object;
}

void DryRunRobot::bear_down(Arm arm, const std::string& object) {
  world_.attach(object, world_.model().config().arm(arm).tool_frame);
}

void DryRunRobot::move_torso(double height) {
  const Joint& torso = world_.robot_model().actuated_joint(ik_.torso_index());
  if (!(height >= torso.lower && height <= torso.upper))
    throw Failure(
        FailureKind::TorsoGoalNotReached,
        fmt::format("torso height {} m is outside [{}, {}]", height, torso.lower, torso.upper));
  JointPositions q = world_.robot_state().joints;
  q[ik_.torso_index()] = height;
  go_to(q, events::MoveTorso{height});
}

void DryRunRobot::look_at(const Vec3& point) {
  const JointPositions before = world_.robot_state().joints;
  world_.point_head_at(point);
  const JointPositions q = world_.robot_state().joints;
  world_.set_joints(before);
  go_to(q, events::LookAt{{point.x(), point.y(), point.z()}});
}

void DryRunRobot::move_base(const Pose& map_T_base) {
  const BasePose from = world_.robot_state().base;
  const BasePose to = base_on_floor(world_, map_T_base);
  world_.set_base(to);
  time_ += std::hypot(to.x - from.x, to.y - from.y) / 0.5 + std::abs(wrap_angle(to.yaw - from.yaw));
  events::write(log_, time_, events::MoveBase{to.x, to.y, to.yaw});
  recorder_.sample(time_);
}

std::vector<Detection> DryRunRobot::detect(const PerceptionQuery& query) {
  std::vector<Detection> found = world_.detect(query);
  events::write(log_, time_, detected(found));
  return found;
}

void DryRunRobot::wait(double seconds) {
  time_ += seconds;
}

void DryRunRobot::begin_stroke(const std::string& knife, const std::string& food) {
  begin_stroke_in(world_, knife, food);
}

StrokeResult DryRunRobot::end_stroke(Arm arm, const std::string& knife, const std::string& food,
                                     Arm holder, double cut_through) {
  return end_stroke_in(world_, arm, knife, food, holder, cut_through);
}

void DryRunRobot::end_strokes(const std::string& knife, const std::string& food) {
  end_strokes_in(world_, knife, food);
}

double DryRunRobot::sensed_liquid_ml(const std::string& container) {
  const auto held = liquid_ml_.find(container);
  return held == liquid_ml_.end() ? world_.object(container).liquid_ml : held->second;
}

void DryRunRobot::begin_episode() {
  liquid_ml_.clear();
  for (const ObjectState& o : world_.objects()) liquid_ml_[o.name] = o.liquid_ml;
  recorder_.bodies(time_);
  recorder_.restart();
  recorder_.sample(time_);
}

void DryRunRobot::set_watchdog(double sim_seconds, double wall_seconds) {
  check_watchdog_limits(sim_seconds, wall_seconds);
}

}  // namespace cutpour
