#include "cutpour/plans/simulated_robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/planning/arm_planner.hpp"
#include "cutpour/planning/base_planner.hpp"

namespace cutpour {
namespace {

const std::string& tool_frame(const World& w, Arm arm) {
  return w.model().config().arm(arm).tool_frame;
}
const std::string& gripper_joint(const World& w, Arm arm) {
  return w.model().config().arm(arm).gripper_joint;
}

constexpr double kBaseSpeed = 0.5;           // m/s
constexpr double kBaseTurnSpeed = 1.0;       // rad/s
constexpr double kBaseCarryTick = 1.0 / 60;  // s between the base's steps while carrying liquid
constexpr double kGripperSpeed = 0.05;       // m/s
constexpr double kCarryTilt = 0.35;          // rad (20 deg): liquid in a held container stays in
// A held container with liquid moves gently: a liquid's surface tilts by atan(a / g) under an
// acceleration a (8.7 deg at 1.5 m/s^2), and a container stopped dead at speed v throws its
// liquid v^2 / 2g high (8 cm at 1.25 m/s, more than a cup's headroom).
constexpr double kCarrySpeed = 0.25;      // m/s
constexpr double kCarryAccel = 1.5;       // m/s^2
constexpr double kCarryTurnSpeed = 0.8;   // rad/s
constexpr double kCarryTurnAccel = 2.5;   // rad/s^2
constexpr double kCarryStep = 0.002;      // m a fine step moves the container at most
constexpr double kCarryTurnStep = 0.015;  // rad a fine step turns it at most
constexpr double kReachTolerance =
    1e-3;  // metres / radians between commanded and reached tool pose

/// A floor (a kitchen body whose top is at height 0) under the point.

}  // namespace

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
      recording_(recording) {
  if (!std::isfinite(recording.sample_rate_hz) || recording.sample_rate_hz < 0 ||
      recording.sample_rate_hz > 1000)
    throw InputError(
        fmt::format("sample rate {} Hz is out of range [0, 1000]", recording.sample_rate_hz));
  if (recording_.sample_rate_hz > 0) {
    world_.set_step_observer([this](const World& w) {
      if (w.sim_time() + 1e-9 >= next_sample_) record_sample();
    });
  }
}

SimulatedRobot::~SimulatedRobot() {
  world_.set_step_observer({});
}

namespace {

double rounded(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}

nlohmann::json rounded_array(const auto& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(rounded(v));
  return out;
}

}  // namespace

void SimulatedRobot::record_bodies() {
  const RobotModel& m = world_.robot_model();
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < m.dof(); ++i) joints.push_back(m.actuated_joint(i).name);
  nlohmann::json objects = nlohmann::json::array();
  recorded_objects_.clear();
  for (const ObjectState& o : world_.objects()) {
    recorded_objects_.push_back(o.name);
    objects.push_back({{"name", o.name},
                       {"type", o.type},
                       {"shape", shape_name(o.shape)},
                       {"size", rounded_array(o.size)}});
  }
  log_.record("bodies", time(), {{"joints", joints}, {"objects", objects}});
}

void SimulatedRobot::record_sample() {
  const double t = time();
  if (recording_.sample_rate_hz > 0)
    next_sample_ =
        (std::floor(t * recording_.sample_rate_hz + 1e-6) + 1) / recording_.sample_rate_hz;
  if (t <= last_sample_ + 1e-9) return;
  last_sample_ = t;
  const std::vector<ObjectState> objects = world_.state().objects;  // poses only: no supports
  bool same = objects.size() == recorded_objects_.size();
  for (size_t i = 0; same && i < objects.size(); ++i)
    same = objects[i].name == recorded_objects_[i];
  if (!same) record_bodies();
  const RobotState& r = world_.robot_state();
  nlohmann::json poses = nlohmann::json::array();
  for (const ObjectState& o : objects) poses.push_back(rounded_array(to_array(o.pose)));
  log_.record("sample", t,
              {{"base", rounded_array(std::array<double, 3>{r.base.x, r.base.y, r.base.yaw})},
               {"q", rounded_array(r.joints)},
               {"poses", poses}});
}

void SimulatedRobot::begin_episode() {
  episode_t0_ = time();
  episode_wall0_ = std::chrono::steady_clock::now();
  world_.drain_contacts();
  episode_start_.clear();
  disturbed_.clear();
  for (const ObjectState& o : world_.objects()) episode_start_[o.name] = o.pose;
  record_bodies();
  last_sample_ = -1;
  record_sample();
}

void SimulatedRobot::advance(double seconds) {
  world_.step(seconds);
}

void SimulatedRobot::end_motion(const std::string& label) {
  record_sample();
  std::map<std::string, std::vector<std::string>> touched;  // object -> parts
  for (const RobotContact& c : world_.drain_contacts()) {
    log_.record("contact", time(), {{"motion", label}, {"part", c.part}, {"object", c.object}});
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
      log_.record("recovery", time(),
                  {{"recovery", "a free move instead of the straight line"},
                   {"motion", request.label},
                   {"after", f.what()}});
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
        return !arm_collision(world_, arm, mode, options);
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
      if (const std::optional<CollisionPair> hit = arm_collision(world_, arm, mode, options))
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
    log_.record("motion", time(),
                {{"motion", "move-arm"},
                 {"label", request.label},
                 {"arm", arm_name(arm)},
                 {"waypoints", map_T_tools.size()},
                 {"steps", path.size()},
                 {"collision_mode", collision_mode_name(request.collision)},
                 {"duration", rounded(time() - start)}});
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
    log_.record("motion", time(),
                {{"motion", "move-arms"},
                 {"label", request.label},
                 {"waypoints", {left.size(), right.size()}},
                 {"steps", steps},
                 {"collision_mode", collision_mode_name(request.collision)},
                 {"duration", rounded(time() - start)}});
  } catch (const Failure&) {
    end_motion(request.label);
    throw;
  }
  end_motion(request.label);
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
  log_.record(
      "motion", time(),
      {{"motion", "park-arms"}, {"arm", only ? arm_name(*only) : "both"}, {"steps", steps}});
  end_motion("park-arms");
}

void SimulatedRobot::open_gripper(Arm arm, double opening) {
  slipping_.erase(arm);  // what would have slipped is let go of anyway
  const std::string joint = gripper_joint(world_, arm);
  const double before = world_.robot_state().joints[world_.robot_model().position_index(joint)];
  for (const ObjectState& o : world_.objects()) {
    if (o.held_by == arm) {
      world_.detach(o.name);
      log_.record("event", time(),
                  {{"event", "released"}, {"arm", arm_name(arm)}, {"object", o.name}});
    }
  }
  world_.set_joint(joint, opening);
  advance(std::abs(opening - before) / kGripperSpeed);
  log_.record("motion", time(),
              {{"motion", "open-gripper"}, {"arm", arm_name(arm)}, {"opening", opening}});
  end_motion("open-gripper");
}

std::string SimulatedRobot::close_gripper(Arm arm, double effort) {
  const Pose tool = world_.link_pose(tool_frame(world_, arm));
  const Vec3 across = tool.linear().col(1);  // the fingers close along the tool frame's y
  const double opening =
      world_.robot_state().joints[world_.robot_model().position_index(gripper_joint(world_, arm))];
  std::string nearest = "nothing near";
  double nearest_distance = INFINITY;
  for (const ObjectState& o : world_.objects()) {
    if (!o.attached_to.empty()) continue;
    // How far the object's box is from the line between the finger pads (0: it crosses it), and
    // its width across the fingers, which must fit the current opening.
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
    world_.set_joint(gripper_joint(world_, arm), width);
    advance((opening - width) / kGripperSpeed);
    world_.attach(o.name, tool_frame(world_, arm));
    if (fault(Fault::GraspSlip, "close-gripper", arm_name(arm), o.name)) slipping_[arm] = o.name;
    log_.record("motion", time(),
                {{"motion", "close-gripper"},
                 {"arm", arm_name(arm)},
                 {"object", o.name},
                 {"opening", rounded(width)},
                 {"effort", effort}});
    end_motion("close-gripper");
    return o.name;
  }
  world_.set_joint(gripper_joint(world_, arm), 0.0);
  advance(opening / kGripperSpeed);
  end_motion("close-gripper");
  throw Failure(FailureKind::GripperClosedCompletely,
                fmt::format("the {} gripper (open {:.3f} m) closed on nothing: {}", arm_name(arm),
                            opening, nearest));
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
  log_.record("motion", time(), {{"motion", "move-torso"}, {"height", height}});
  end_motion("move-torso");
}

void SimulatedRobot::look_at(const Vec3& point) {
  const JointPositions before = world_.robot_state().joints;
  const HeadAngles head = world_.point_head_at(point);
  advance(duration(before, world_.robot_state().joints));
  log_.record("motion", time(),
              {{"motion", "look-at"},
               {"point", {point.x(), point.y(), point.z()}},
               {"within_limits", head.within_limits}});
  end_motion("look-at");
}

void SimulatedRobot::move_base(const Pose& map_T_base) {
  check_watchdog("move-base");
  const BasePose from = world_.robot_state().base;
  const BasePose target{map_T_base.translation().x(), map_T_base.translation().y(),
                        yaw_of(map_T_base)};
  if (!world_.kitchen().on_floor(target.x, target.y))
    throw Failure(FailureKind::NavigationPoseUnreachable,
                  fmt::format("no floor under ({:.2f}, {:.2f}): the base cannot go there", target.x,
                              target.y));
  // The robot and what it holds touch nothing there (self-collision is not the base's).
  auto base_collision = [&](const BasePose& at) -> std::optional<CollisionPair> {
    world_.set_base(at);
    for (const CollisionPair& p :
         world_.check_collisions(CollisionMode::AvoidAll, Arm::Right).pairs)
      if (!world_.robot_model().find_link(p.b)) return p;
    return std::nullopt;
  };
  // The goal must be free, else nothing moves.
  if (const auto hit = base_collision(target)) {
    world_.set_base(from);
    throw Failure(FailureKind::NavigationPoseUnreachable,
                  fmt::format("base at ({:.2f}, {:.2f}, {:.2f}) collides: {} vs {}", target.x,
                              target.y, target.yaw, hit->a, hit->b));
  }
  // Straight there when that is free, else around the furniture on a path planned with OMPL
  // over the floor (docs/planning.md); the same world and seed give the same path.
  const AABB floor = world_.kitchen().floor_bounds();
  const BasePlanner planner(
      floor.min.head<2>(), floor.max.head<2>(), [&](double x, double y, double yaw) {
        return world_.kitchen().on_floor(x, y) && !base_collision({x, y, yaw});
      });
  const Se2 start{from.x, from.y, from.yaw}, goal{target.x, target.y, target.yaw};
  std::vector<BasePose> route{target};
  bool planned = false;
  if (!planner.straight_line_valid(start, goal)) {
    const PlanResult<Se2> r = planner.plan(start, goal);
    if (!r) {
      world_.set_base(from);
      throw Failure(FailureKind::NavigationPoseUnreachable,
                    fmt::format("no collision-free way for the base from ({:.2f}, {:.2f}) to "
                                "({:.2f}, {:.2f}, {:.2f}): {}",
                                from.x, from.y, target.x, target.y, target.yaw, r.reason));
    }
    route.clear();
    for (const Se2& c : r.path->corners) route.push_back({c.x, c.y, c.yaw});
    route.erase(route.begin());  // the start
    planned = true;
  }
  world_.set_base(from);
  // Along the route in small steps, each checked (the execution's own monitor). Carrying
  // liquid, each leg goes from rest to rest within the carried containers' speed and
  // acceleration limits (as an arm's motion does), so that the liquid stays in.
  const std::vector<std::string> carried = carried_liquid({Arm::Left, Arm::Right});
  double lever = 0;  // m: the farthest carried container from the base's centre
  for (const std::string& name : carried)
    lever = std::max(
        lever, (world_.object_pose(name).translation().head<2>() - Eigen::Vector2d(from.x, from.y))
                   .norm());
  for (const BasePose& to : route) {
    const BasePose leg_start = world_.robot_state().base;
    const double distance = std::hypot(to.x - leg_start.x, to.y - leg_start.y);
    const double turn = wrap_angle(to.yaw - leg_start.yaw);
    // Progress f in (0, 1] of each step along the leg, and the step's seconds.
    std::vector<std::pair<double, double>> steps;
    if (carried.empty()) {
      const int n = std::max(
          1, static_cast<int>(std::ceil(std::max(distance / 0.02, std::abs(turn) / 0.05))));
      for (int k = 1; k <= n; ++k)
        steps.push_back(
            {double(k) / n, (distance / kBaseSpeed + std::abs(turn) / kBaseTurnSpeed) / n});
    } else if (distance > 0 || turn != 0) {
      // A trapezoid in f: the containers move at most `moved` m and turn `turned` rad.
      const double moved = distance + std::abs(turn) * lever, turned = std::abs(turn);
      const double inf = std::numeric_limits<double>::infinity();
      const double v = std::min({moved > 0 ? kCarrySpeed / moved : inf,
                                 turned > 0 ? kCarryTurnSpeed / turned : inf,
                                 distance > 0 ? kBaseSpeed / distance : inf});
      const double acc = std::min(moved > 0 ? kCarryAccel / moved : inf,
                                  turned > 0 ? kCarryTurnAccel / turned : inf);
      const double ramp = std::min(v / acc, std::sqrt(1 / acc));  // s to full speed
      const double top = acc * ramp, total = 2 * ramp + (1 - acc * ramp * ramp) / top;
      const auto progress = [&](double t) {
        if (t < ramp) return 0.5 * acc * t * t;
        if (t > total - ramp) return 1 - 0.5 * acc * (total - t) * (total - t);
        return 0.5 * acc * ramp * ramp + top * (t - ramp);
      };
      const int n = std::max(1, static_cast<int>(std::ceil(total / kBaseCarryTick)));
      for (int k = 1; k <= n; ++k)
        steps.push_back({k == n ? 1.0 : progress(total * k / n), total / n});
    } else {
      steps.push_back({1.0, 0.0});  // a leg of no length
    }
    for (const auto& [f, seconds] : steps) {
      const BasePose at = f >= 1 ? to  // exactly, as the placement projected it
                                 : BasePose{leg_start.x + f * (to.x - leg_start.x),
                                            leg_start.y + f * (to.y - leg_start.y),
                                            wrap_angle(leg_start.yaw + f * turn)};
      const BasePose last = world_.robot_state().base;
      if (const auto hit = base_collision(at)) {
        world_.set_base(last);
        end_motion("move-base");
        throw Failure(
            FailureKind::NavigationPoseUnreachable,
            fmt::format("base on the way to ({:.2f}, {:.2f}, {:.2f}) collides at ({:.2f}, "
                        "{:.2f}): {} vs {}",
                        target.x, target.y, target.yaw, at.x, at.y, hit->a, hit->b));
      }
      advance(seconds);
    }
  }
  nlohmann::json record = {
      {"motion", "move-base"}, {"x", target.x}, {"y", target.y}, {"yaw", target.yaw}};
  if (planned) {
    nlohmann::json corners = nlohmann::json::array();
    for (const BasePose& c : route)
      corners.push_back({std::round(c.x * 1e3) / 1e3, std::round(c.y * 1e3) / 1e3});
    record["route"] = corners;  // the planned corners after the start, the goal last
  }
  log_.record("motion", time(), record);
  end_motion("move-base");
}

std::vector<Detection> SimulatedRobot::detect(const PerceptionQuery& query) {
  check_watchdog("detect");
  std::vector<Detection> found = world_.detect(query);
  if (fault(Fault::PerceptionMiss, "detect")) {
    log_.record("event", time(), {{"event", "detected"}, {"objects", nlohmann::json::array()}});
    throw Failure(FailureKind::PerceptionObjectNotFound,
                  fmt::format("{} object(s) in view, none seen (injected)", found.size()));
  }
  nlohmann::json names = nlohmann::json::array();
  for (const Detection& d : found) names.push_back(d.name);
  log_.record("event", time(), {{"event", "detected"}, {"objects", names}});
  return found;
}

void SimulatedRobot::inject_faults(const FaultSettings& settings, std::uint64_t episode_seed) {
  faults_ = FaultInjector(settings, episode_seed);
}

bool SimulatedRobot::fault(Fault f, std::string_view during, std::string_view arm,
                           std::string_view object) {
  if (!faults_.happens(f)) return false;  // the record is built only when a fault happens
  nlohmann::json fields = {{"fault", fault_name(f)}, {"during", during}};
  if (!arm.empty()) fields["arm"] = arm;
  if (!object.empty()) fields["object"] = object;
  log_.record("fault", time(), fields);
  return true;
}

double SimulatedRobot::sensed_liquid_ml(const std::string& container) {
  const double ml = world_.object(container).liquid_ml;
  const double noise = faults_.settings().flow_noise;
  return noise > 0 ? ml + noise * faults_.normal() : ml;
}

void SimulatedRobot::set_watchdog(double sim_seconds, double wall_seconds) {
  if (!(sim_seconds > 0) || !(wall_seconds > 0))
    throw InputError(
        fmt::format("watchdog: limits must be positive, got {} s simulated and {} s "
                    "wall time",
                    sim_seconds, wall_seconds));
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

}  // namespace cutpour
