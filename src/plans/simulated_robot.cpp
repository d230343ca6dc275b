// The simulated robot: recording the episode, timing and following joint paths with every
// step collision-checked, the arms' motions, grippers, torso, head, perception, faults.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/shapes.hpp"
#include "cutpour/planning/arm_planner.hpp"
#include "cutpour/planning/base_planner.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/robot/finger_pads.hpp"
#include "simulated_motion.hpp"

namespace cutpour {

using namespace simulated;

ArmMotionOptions plan_motion_options() {
  ArmMotionOptions o;
  o.ik.arm.timeout_s = 60.0;  // a bound, never reached: the pan samples bound the search
  return o;
}

SimulatedRobot::SimulatedRobot(World& world, EpisodeLog& log, const RecordingOptions& recording)
    : world_(world),
      log_(log),
      ik_(world.robot_model(), world.model().config().left.tool_frame,
          world.model().config().right.tool_frame),
      recording_(recording),
      recorder_(world, log, recording.sample_rate_hz) {
  if (!std::isfinite(recording.sample_rate_hz) || recording.sample_rate_hz < 0 ||
      recording.sample_rate_hz > 1000)
    throw InputError(
        fmt::format("sample rate {} Hz is out of range [0, 1000]", recording.sample_rate_hz));
  if (recording_.sample_rate_hz > 0) {
    world_.set_step_observer([this](const World& w) {
      if (w.sim_time() + 1e-9 >= recorder_.next_sample()) recorder_.sample(w.sim_time());
    });
  }
}

SimulatedRobot::~SimulatedRobot() {
  world_.set_step_observer({});
}

namespace {

constexpr double kBearDownReach = 0.003;  // m: fingers this near an object's top rest on it

double rounded(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}

}  // namespace

void SimulatedRobot::begin_episode() {
  episode_t0_ = time();
  episode_wall0_ = std::chrono::steady_clock::now();
  world_.drain_contacts();
  episode_start_.clear();
  disturbed_.clear();
  for (const ObjectState& o : world_.objects()) episode_start_[o.name] = o.pose;
  recorder_.bodies(time());
  recorder_.restart();
  recorder_.sample(time());
}

void SimulatedRobot::advance(double seconds) {
  world_.step(seconds);
}

void SimulatedRobot::end_motion(const std::string& label) {
  recorder_.sample(time());
  std::map<std::string, std::vector<std::string>> touched;  // object -> parts
  for (const RobotContact& c : world_.drain_contacts()) {
    events::write(log_, time(), events::Contact{label, c.part, c.object});
    touched[c.object].push_back(c.part);
  }
  for (const ObjectState& o : world_.objects()) {
    const auto start = episode_start_.find(o.name);
    if (start == episode_start_.end() || disturbed_.count(o.name)) continue;
    const double moved = translation_distance(start->second, o.pose);
    const double turned = rotation_distance(start->second, o.pose) * 180 / std::numbers::pi;
    if (moved <= recording_.disturb_distance && turned <= recording_.disturb_angle_deg) continue;
    const auto parts = touched.find(o.name);
    disturbed_[o.name] = fmt::format(
        "during {}, {}", label,
        parts == touched.end() ? "with no robot contact"
                               : fmt::format("touched by {}", fmt::join(parts->second, ", ")));
  }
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

std::vector<std::string> SimulatedRobot::carried_liquid(const std::vector<Arm>& arms) const {
  std::vector<std::string> carried;
  for (const ObjectState& held : world_.objects())
    if (held.held_by && held.liquid_ml > 0 &&
        std::find(arms.begin(), arms.end(), *held.held_by) != arms.end())
      carried.push_back(held.name);
  return carried;
}

std::vector<SimulatedRobot::TimedStep> SimulatedRobot::timed_path(
    const std::vector<JointPositions>& path, const std::vector<Arm>& arms, double pace) {
  const JointPositions start = world_.robot_state().joints;
  const std::vector<std::string> carried = carried_liquid(arms);
  std::vector<TimedStep> steps;
  if (carried.empty() && pace <= 0) {
    JointPositions from = start;
    for (const JointPositions& q : path) steps.push_back({q, duration(from, q)}), from = q;
    return steps;
  }
  // Fine steps, each with how far the carried containers move and turn and the joints' time.
  auto poses_at = [&](const JointPositions& q) {
    world_.set_joints(q);
    std::vector<Pose> poses;
    for (const std::string& name : carried) poses.push_back(world_.object_pose(name));
    return poses;
  };
  std::vector<double> moved, turned;
  JointPositions from = start;
  std::vector<Pose> before = poses_at(from);
  for (const JointPositions& q : path) {
    const std::vector<Pose> after = poses_at(q);
    double d = 0, a = 0;
    for (size_t k = 0; k < carried.size(); ++k) {
      d = std::max(d, translation_distance(before[k], after[k]));
      a = std::max(a, rotation_distance(before[k], after[k]));
    }
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::max(d / kCarryStep, a / kCarryTurnStep))));
    for (int j = 1; j <= n; ++j) {
      steps.push_back({from + (q - from) * (double(j) / n), duration(from, q) / n});
      moved.push_back(d / n);
      turned.push_back(a / n);
    }
    from = q;
    before = after;
  }
  world_.set_joints(start);
  if (pace > 0) {  // even, no ramps: as fast as the limits allow, but no faster than `pace`
    double t = 0;
    for (size_t i = 0; i < steps.size(); ++i)
      t += std::max({steps[i].seconds, moved[i] / kCarrySpeed, turned[i] / kCarryTurnSpeed});
    const double scale = std::max(1.0, pace / std::max(t, 1e-12));
    for (size_t i = 0; i < steps.size(); ++i)
      steps[i].seconds =
          scale * std::max({steps[i].seconds, moved[i] / kCarrySpeed, turned[i] / kCarryTurnSpeed});
    if (t == 0) steps.back().seconds = pace;
    return steps;
  }
  // From rest to rest: the speed u (fine steps per second) at each step's end within each
  // step's speed cap, raised and lowered at most by the step's acceleration (a forward and a
  // backward pass), each step then at a constant acceleration between its ends' speeds.
  const size_t m = steps.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cap(m), accel(m);
  for (size_t i = 0; i < m; ++i) {
    cap[i] = std::min({steps[i].seconds > 0 ? 1 / steps[i].seconds : inf,
                       moved[i] > 0 ? kCarrySpeed / moved[i] : inf,
                       turned[i] > 0 ? kCarryTurnSpeed / turned[i] : inf});
    accel[i] = std::min(moved[i] > 0 ? kCarryAccel / moved[i] : inf,
                        turned[i] > 0 ? kCarryTurnAccel / turned[i] : inf);
  }
  std::vector<double> u(m + 1, 0);  // u[0] = u[m] = 0: at rest
  for (size_t i = 1; i < m; ++i) u[i] = std::min(cap[i - 1], cap[i]);
  for (size_t i = 0; i < m; ++i)
    u[i + 1] = std::min(u[i + 1], std::sqrt(u[i] * u[i] + 2 * accel[i]));
  for (size_t i = m; i-- > 0;) u[i] = std::min(u[i], std::sqrt(u[i + 1] * u[i + 1] + 2 * accel[i]));
  for (size_t i = 0; i < m; ++i) {
    if (!std::isfinite(cap[i])) continue;  // nothing moves: as the joints allow
    const double sum = u[i] + u[i + 1];
    steps[i].seconds = sum > 0 ? 2 / sum : 2 / std::sqrt(accel[i]);
  }
  return steps;
}

void SimulatedRobot::follow(const std::vector<JointPositions>& path, const std::vector<Arm>& arms,
                            CollisionMode mode, const std::string& label,
                            const CollisionOptions& options, double pace) {
  for (const TimedStep& step : timed_path(path, arms, pace)) {
    const JointPositions before = world_.robot_state().joints;
    world_.set_joints(step.q);
    for (Arm arm : arms) {
      if (const std::optional<CollisionPair> hit = arm_collision(world_, arm, mode, options)) {
        world_.set_joints(before);  // stop before the collision
        throw Failure(FailureKind::ManipulationLowLevelFailure,
                      fmt::format("{} ({} arm): collision {} vs {} ({} mode)", label, arm_name(arm),
                                  hit->a, hit->b, collision_mode_name(mode)));
      }
    }
    advance(step.seconds);
  }
}

namespace {

/// The tool poses reached along `path`, checked against the commanded one.
void check_reached(const World& w, Arm arm, const Pose& goal, const std::string& label) {
  const Pose reached = w.link_pose(tool_frame(w, arm));
  if (translation_distance(reached, goal) > kReachTolerance ||
      rotation_distance(reached, goal) > kReachTolerance) {
    throw Failure(FailureKind::ManipulationGoalNotReached,
                  fmt::format("{} ({} arm): tool frame at {} instead of {}", label, arm_name(arm),
                              to_string(reached), to_string(goal)));
  }
}

}  // namespace

void SimulatedRobot::move_arm(Arm arm, const std::vector<Pose>& map_T_tools,
                              const ArmMoveRequest& request) {
  if (map_T_tools.empty()) return;
  check_watchdog(request.label);
  const Pose base_inv = base().inverse();
  std::vector<Pose> targets;
  for (const Pose& p : map_T_tools) targets.push_back(base_inv * p);
  const double start = time();
  try {
    if (fault(Fault::IkFailure, request.label, arm_name(arm)))
      throw Failure(
          FailureKind::ManipulationPoseUnreachable,
          fmt::format("{} ({} arm): no IK solution (injected)", request.label, arm_name(arm)));
    std::vector<JointPositions> path = plan_route(arm, targets, request);
    CollisionOptions allowed;
    allowed.may_touch = request.may_touch;
    // An injected slip lets go of the object halfway; an injected short motion stops within
    // 30 to 90 % of the path (the check below then finds the goal not reached).
    const auto slip = slipping_.find(arm);
    if (slip != slipping_.end()) {
      const std::string object = slip->second;
      slipping_.erase(slip);
      path.resize(std::max<size_t>(1, path.size() / 2));
      follow(path, {arm}, request.collision, request.label, allowed, request.pace);
      world_.detach(object);
      world_.set_joint(gripper_joint(world_, arm), 0.0);
      throw Failure(FailureKind::GripperClosedCompletely,
                    fmt::format("{} slipped out of the {} gripper during {}", object, arm_name(arm),
                                request.label));
    }
    if (path.size() > 1 && fault(Fault::MotionShort, request.label, arm_name(arm)))
      path.resize(
          std::max<size_t>(1, static_cast<size_t>(path.size() * (0.3 + 0.6 * faults_.uniform()))));
    follow(path, {arm}, request.collision, request.label, allowed, request.pace);
    check_reached(world_, arm, map_T_tools.back(), request.label);
    events::write(log_, time(),
                  events::MoveArm{request.label, std::string(arm_name(arm)), map_T_tools.size(),
                                  path.size(), std::string(collision_mode_name(request.collision)),
                                  rounded(time() - start)});
  } catch (const Failure&) {
    end_motion(request.label);
    throw;
  }
  end_motion(request.label);
}

void SimulatedRobot::move_arms(const std::vector<Pose>& left, const std::vector<Pose>& right,
                               const ArmMoveRequest& request) {
  if (left.empty() || right.empty()) {
    move_arm(left.empty() ? Arm::Right : Arm::Left, left.empty() ? right : left, request);
    return;
  }
  check_watchdog(request.label);
  if (fault(Fault::IkFailure, request.label, "both"))
    throw Failure(FailureKind::ManipulationPoseUnreachable,
                  fmt::format("{} (both arms): no IK solution (injected)", request.label));
  const Pose base_inv = base().inverse();
  const double start = time();
  CollisionOptions allowed;
  allowed.may_touch = request.may_touch;
  size_t steps = 0;
  try {
    for (size_t k = 0; k < std::max(left.size(), right.size()); ++k) {
      // Leg k of each arm from where it is now, then both in lockstep (the shorter resampled).
      std::vector<std::vector<JointPositions>> legs;
      const JointPositions from = world_.robot_state().joints;
      for (Arm arm : {Arm::Left, Arm::Right}) {
        const std::vector<Pose>& poses = arm == Arm::Left ? left : right;
        if (k >= poses.size()) {
          legs.push_back({from});
          continue;
        }
        ArmMotionOptions o = plan_motion_options();
        o.ik.accept = collision_free(world_, arm, request.collision, allowed);
        legs.push_back(plan_arm_motion(ik_, arm, from, {base_inv * poses[k]}, o).path);
      }
      const size_t n = std::max(legs[0].size(), legs[1].size());
      std::vector<JointPositions> path;
      for (size_t i = 1; i <= n; ++i) {
        JointPositions q = from;
        for (Arm arm : {Arm::Left, Arm::Right}) {
          const auto& leg = legs[static_cast<int>(arm)];
          const JointPositions& at =
              leg[std::min(leg.size() - 1, (i * leg.size() + n - 1) / n - 1)];
          ik_.arm(arm).insert(ik_.arm(arm).extract(at), &q);
        }
        path.push_back(q);
      }
      follow(path, {Arm::Left, Arm::Right}, request.collision, request.label, allowed,
             request.pace);
      steps += path.size();
      if (k < left.size()) check_reached(world_, Arm::Left, left[k], request.label);
      if (k < right.size()) check_reached(world_, Arm::Right, right[k], request.label);
    }
    events::write(log_, time(),
                  events::MoveArms{request.label,
                                   {left.size(), right.size()},
                                   steps,
                                   std::string(collision_mode_name(request.collision)),
                                   rounded(time() - start)});
  } catch (const Failure&) {
    end_motion(request.label);
    throw;
  }
  end_motion(request.label);
}

void SimulatedRobot::open_gripper(Arm arm, double opening) {
  slipping_.erase(arm);  // what would have slipped is let go of anyway
  const std::string joint = gripper_joint(world_, arm);
  const double before = world_.robot_state().joints[world_.robot_model().position_index(joint)];
  for (const ObjectState& o : world_.objects()) {
    if (o.held_by == arm) {
      world_.detach(o.name);
      events::write(log_, time(), events::Released{std::string(arm_name(arm)), o.name});
    }
  }
  world_.set_joint(joint, opening);
  advance(std::abs(opening - before) / kGripperSpeed);
  events::write(log_, time(), events::OpenGripper{std::string(arm_name(arm)), opening});
  end_motion("open-gripper");
}

Grip grip_of(const World& world, Arm arm) {
  const Pose tool = world.link_pose(tool_frame(world, arm));
  const Vec3 across = tool.linear().col(1);  // the fingers close along the tool frame's y
  const double opening =
      world.robot_state().joints[world.robot_model().position_index(gripper_joint(world, arm))];
  Grip grip;
  grip.nearest = "nothing near";
  double nearest_distance = INFINITY;
  // What the other hand holds can be taken by this one too (a pot by both handles), but what
  // lies free comes first.
  std::vector<ObjectState> objects = world.objects();
  std::stable_partition(objects.begin(), objects.end(),
                        [](const ObjectState& o) { return o.attached_to.empty(); });
  for (const ObjectState& o : objects) {
    if (!o.attached_to.empty() && o.attached_to != tool_frame(world, other_arm(arm))) continue;
    // How far the object's box (or a handle's) is from the lines between the finger pads, from
    // the tool frame to the fingertips (0: it crosses one), and its width across the fingers,
    // which must fit the current opening.
    double outside = INFINITY, width = INFINITY;
    for (const BoxPart& part : grip_parts(o.size, world.knowledge().type(o.type).handles))
      for (double reach : {0.0, kPadReach / 2, kPadReach})
        for (int i = -4; i <= 4; ++i) {
          const Vec3 local = o.pose.inverse() * (tool.translation() + reach * tool.linear().col(0) +
                                                 across * (opening / 2 * i / 4));
          if (const double d = outside_of(part, local); d < outside)
            outside = d, width = width_along(part, o.pose.linear(), across);
        }
    if (outside < nearest_distance) {
      nearest_distance = outside;
      grip.nearest = fmt::format("{} is {:.3f} m away, {:.3f} m across", o.name,
                                 std::max(outside, 0.0), width);
    }
    if (outside > 0.005 || width > opening + 1e-6) continue;
    grip.object = o.name;
    grip.width = width;
    return grip;
  }
  return grip;
}

std::string SimulatedRobot::close_gripper(Arm arm, double effort) {
  const double opening =
      world_.robot_state().joints[world_.robot_model().position_index(gripper_joint(world_, arm))];
  const Grip grip = grip_of(world_, arm);
  if (!grip.object.empty()) {
    world_.set_joint(gripper_joint(world_, arm), grip.width);
    advance((opening - grip.width) / kGripperSpeed);
    // What both hands hold (a pot by its two handles) hangs from the hand that took it first.
    const bool first_hand = world_.object(grip.object).attached_to.empty();
    if (first_hand) world_.attach(grip.object, tool_frame(world_, arm));
    if (first_hand && fault(Fault::GraspSlip, "close-gripper", arm_name(arm), grip.object))
      slipping_[arm] = grip.object;
    events::write(
        log_, time(),
        events::CloseGripper{std::string(arm_name(arm)), grip.object, rounded(grip.width), effort});
    end_motion("close-gripper");
    return grip.object;
  }
  world_.set_joint(gripper_joint(world_, arm), 0.0);
  advance(opening / kGripperSpeed);
  end_motion("close-gripper");
  throw Failure(FailureKind::GripperClosedCompletely,
                fmt::format("the {} gripper (open {:.3f} m) closed on nothing: {}", arm_name(arm),
                            opening, grip.nearest));
}

void SimulatedRobot::bear_down(Arm arm, const std::string& object) {
  CollisionOptions touching;
  touching.margin = kBearDownReach;
  touching.only_arm = true;
  const CollisionReport r = world_.check_collisions(CollisionMode::AvoidAll, arm, touching);
  const bool touches = std::any_of(r.pairs.begin(), r.pairs.end(), [&](const CollisionPair& p) {
    return p.b == object && p.a.find("finger") != std::string::npos;
  });
  if (!touches)
    throw Failure(FailureKind::ManipulationLowLevelFailure,
                  fmt::format("the {} hand's fingers do not rest on {}", arm_name(arm), object));
  world_.attach(object, tool_frame(world_, arm));
  end_motion("bear-down");
}

void SimulatedRobot::move_torso(double height) {
  check_watchdog("move-torso");
  const Joint& torso = world_.robot_model().actuated_joint(ik_.torso_index());
  if (!(height >= torso.lower && height <= torso.upper))
    throw Failure(
        FailureKind::TorsoGoalNotReached,
        fmt::format("torso height {} m is outside [{}, {}]", height, torso.lower, torso.upper));
  const JointPositions start = world_.robot_state().joints;
  JointPositions goal = start;
  goal[ik_.torso_index()] = height;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::abs(height - start[ik_.torso_index()]) / 0.01)));
  std::vector<JointPositions> path;
  for (int s = 1; s <= steps; ++s) path.push_back(start + (goal - start) * (double(s) / steps));
  try {
    follow(path, {Arm::Left, Arm::Right}, CollisionMode::AvoidAll, "move-torso");
  } catch (const Failure& f) {
    end_motion("move-torso");
    throw Failure(FailureKind::TorsoGoalNotReached, f.what());
  }
  events::write(log_, time(), events::MoveTorso{height});
  end_motion("move-torso");
}

void SimulatedRobot::look_at(const Vec3& point) {
  const JointPositions before = world_.robot_state().joints;
  const HeadAngles head = world_.point_head_at(point);
  advance(duration(before, world_.robot_state().joints));
  events::write(log_, time(),
                events::LookAt{{point.x(), point.y(), point.z()}, head.within_limits});
  end_motion("look-at");
}

events::Detected detected(const std::vector<Detection>& found) {
  events::Detected d;
  for (const Detection& f : found) d.objects.push_back(f.name);
  return d;
}

std::vector<Detection> SimulatedRobot::detect(const PerceptionQuery& query) {
  check_watchdog("detect");
  std::vector<Detection> found = world_.detect(query);
  if (fault(Fault::PerceptionMiss, "detect")) {
    events::write(log_, time(), events::Detected{});
    throw Failure(FailureKind::PerceptionObjectNotFound,
                  fmt::format("{} object(s) in view, none seen (injected)", found.size()));
  }
  events::write(log_, time(), detected(found));
  return found;
}

void SimulatedRobot::inject_faults(const FaultSettings& settings, std::uint64_t episode_seed) {
  faults_ = FaultInjector(settings, episode_seed);
}

bool SimulatedRobot::fault(Fault f, std::string_view during, std::string_view arm,
                           std::string_view object) {
  if (!faults_.happens(f)) return false;  // the record is built only when a fault happens
  const auto given = [](std::string_view v) {
    return v.empty() ? std::nullopt : std::optional<std::string>(v);
  };
  events::write(log_, time(),
                events::FaultRecord{std::string(fault_name(f)), std::string(during), given(arm),
                                    given(object)});
  return true;
}

double SimulatedRobot::sensed_liquid_ml(const std::string& container) {
  const double ml = world_.object(container).liquid_ml;
  const double noise = faults_.settings().flow_noise;
  return noise > 0 ? ml + noise * faults_.normal() : ml;
}

void check_watchdog_limits(double sim_seconds, double wall_seconds) {
  if (!(sim_seconds > 0) || !(wall_seconds > 0))
    throw InputError(
        fmt::format("watchdog: limits must be positive, got {} s simulated and {} s "
                    "wall time",
                    sim_seconds, wall_seconds));
}

void SimulatedRobot::set_watchdog(double sim_seconds, double wall_seconds) {
  check_watchdog_limits(sim_seconds, wall_seconds);
  max_sim_ = sim_seconds, max_wall_ = wall_seconds;
}

void SimulatedRobot::check_watchdog(const std::string& label) const {
  const double sim = time() - episode_t0_;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - episode_wall0_).count();
  if (sim > max_sim_ || wall > max_wall_)
    throw Failure(FailureKind::EpisodeTimeout,
                  fmt::format("before {}: the episode has run {:.1f} s simulated and {:.1f} s wall "
                              "time (limits {} and {} s)",
                              label, sim, wall, max_sim_, max_wall_));
}

void SimulatedRobot::wait(double seconds) {
  advance(seconds);
  end_motion("wait");
}

void SimulatedRobot::begin_stroke(const std::string& knife, const std::string& food) {
  begin_stroke_in(world_, knife, food);
}

StrokeResult SimulatedRobot::end_stroke(Arm arm, const std::string& knife, const std::string& food,
                                        Arm holder, double cut_through) {
  return end_stroke_in(world_, arm, knife, food, holder, cut_through);
}

void SimulatedRobot::end_strokes(const std::string& knife, const std::string& food) {
  end_strokes_in(world_, knife, food);
}

}  // namespace cutpour
