#include "cutpour/plans/plans.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/fluid/fluid.hpp"
#include "cutpour/world/world_entries.hpp"

namespace cutpour {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// What one perform() call carries between its steps and alternatives.
struct Context {
  const PerformOptions& options;
  EpisodeLog& log;
  int retries = 0;
  std::map<std::string, Pose> picked_from;  ///< where each object the robot took up lay
  /// Slices this episode made before its last cutting alternative began (an earlier one
  /// failed partway): the verdict expects them too.
  int slices_before_last = 0;
  std::optional<Pose> food_laid;  ///< where the plan laid the food down, turned, to cut it
};

const TrajectorySegment& segment(const ResolvedAction& a, const std::string& label) {
  const TrajectorySegment* s = a.segment(label);
  CUTPOUR_ASSERT(s != nullptr);
  return *s;
}

const std::string& tool_frame(const World& w, Arm arm) {
  return w.model().config().arm(arm).tool_frame;
}

bool held_in(const World& w, const std::string& object, Arm arm) {
  return w.has_object(object) && w.object(object).held_by == arm;
}

bool holds_something(const World& w, Arm arm) {
  const std::vector<ObjectState> objects = w.objects();
  return std::any_of(objects.begin(), objects.end(),
                     [&](const ObjectState& o) { return o.held_by == arm; });
}

/// A key telling alternatives apart, so that none is tried twice.
std::string alternative_key(const ResolvedAction& a) {
  const CutDetails* cut = std::get_if<CutDetails>(&a.details);
  const PourDetails* pour = std::get_if<PourDetails>(&a.details);
  return fmt::format("{}|{}|{}|{}|{}|{}|{}|{}", action_type_name(a.type), a.object, a.tool,
                     a.arm ? arm_name(*a.arm) : "-", a.grasp, a.grasp_turned,
                     cut ? cut->tip_away : false, pour ? pour_side_name(pour->side) : "-");
}

/// What an object rests on, or the surface under it while it is held.
/// What `object` rests on, held or not (a grasped weisswurst still lies on its board).
std::string support_of(const World& w, const std::string& object) {
  if (!w.has_object(object)) return "";
  std::vector<ObjectState> all = w.objects();
  for (ObjectState& o : all)
    if (o.name == object) o.attached_to.clear();
  fill_supports(w.model(), all);
  for (const ObjectState& o : all)
    if (o.name == object && !o.supported_by.empty()) return o.supported_by;
  const std::optional<Surface> below = w.surface_below(w.object_pose(object).translation());
  return below ? below->name : "";
}

/// How a phase's motion is made and what it may touch, the same when projected and when
/// executed: free moves into a pre-pose or a pour's approach touch nothing; a grasp and a lift
/// may touch the object and what it rests on, a hold and the knife's strokes the food and its
/// support, a placing and the retreat from it the object, the surface and any object below, the
/// pour's tilt and retract the target. Everything else is avoided (CollisionMode::AvoidAll).
ArmMoveRequest request_for(const World& w, const TrajectorySegment& s) {
  ArmMoveRequest r{s.label, CollisionMode::AvoidAll, true, {}};
  const std::string& o = s.object;
  auto surface_below = [&](const Pose& p) {
    const std::optional<Surface> below = w.surface_below(p.translation());
    return below ? below->name : std::string();
  };
  // The phase's own object is allowed wherever the hand meets it; when it is held, touching
  // it is the hand's by design anyway, and a projection (which carries nothing) finds it
  // where it was taken up.
  switch (s.phase) {
    case Phase::PreGrasp:
    case Phase::PreHold:
    case Phase::Approach:
      r.straight = false;
      break;
    case Phase::PrePlace:
      r.straight = false;
      r.may_touch = {o};
      break;
    case Phase::Grasp:
    case Phase::Lift:
    case Phase::Hold:
    case Phase::Release:
    case Phase::SliceUp:
    case Phase::SliceDown:
      r.may_touch = {o, support_of(w, o)};
      break;
    case Phase::Place:
    case Phase::Retreat:
      r.may_touch = {o, surface_below(s.poses.back())};
      if (const std::optional<ObjectState> board =
              object_below(w.objects(), s.poses.back().translation(), o))
        r.may_touch.push_back(board->name);
      break;
    case Phase::Tilt:
    case Phase::TiltBack:
    case Phase::Retract:
      r.may_touch = {o};
      break;
    case Phase::Atomic:
      break;
  }
  // Away from the work the straight line itself does not matter.
  r.free_if_jump = s.phase == Phase::Retract || s.phase == Phase::Retreat;
  return r;
}

/// Runs one arm motion; when it ends short of its goal (no IK solution found, the goal not
/// reached: what an IK service or a controller does now and then) it is tried again from where
/// the arm is, at most PlanParams::motion_retries times (the thesis' per-step retries), each retry
/// logged. A motion that fails the same way every time costs only its planning again.
void with_retries(SimulatedRobot& robot, Context& ctx, const std::string& label,
                  const std::function<void()>& motion) {
  for (int attempt = 1;; ++attempt) {
    try {
      motion();
      return;
    } catch (const Failure& f) {
      const bool short_of_goal = f.kind() == FailureKind::ManipulationPoseUnreachable ||
                                 f.kind() == FailureKind::ManipulationGoalNotReached;
      if (!short_of_goal || attempt > ctx.options.plan.motion_retries) throw;
      ++ctx.retries;
      ctx.log.record("recovery", robot.time(),
                     {{"recovery", "retry the motion"},
                      {"motion", label},
                      {"attempt", attempt + 1},
                      {"after", f.what()}});
    }
  }
}

void move_arm(SimulatedRobot& robot, Context& ctx, Arm arm, const std::vector<Pose>& poses,
              const ArmMoveRequest& r) {
  with_retries(robot, ctx, r.label, [&] { robot.move_arm(arm, poses, r); });
}

/// One arm motion as the plan makes it: the first pose reached by a free move or straight from
/// where the arm is, the rest in straight lines.
struct Move {
  Arm arm;
  Phase phase;
  ArmMoveRequest request;
  std::vector<Pose> poses;
  std::string object;  ///< what the segment acts on (grasped, placed, ...)
};

/// The motions the plan makes for an alternative, in order: slices interleaved (up, down, up).
std::vector<Move> planned_moves(const World& w, const ResolvedAction& a) {
  std::vector<Move> moves;
  const TrajectorySegment* down = a.segment("slice-down");
  for (const TrajectorySegment& s : a.segments) {
    if (s.phase == Phase::SliceDown) continue;
    ArmMoveRequest r = request_for(w, s);
    if (s.phase == Phase::SliceUp && down) {
      for (size_t k = 0; k < s.poses.size(); ++k) {
        r.straight = k > 0;
        moves.push_back({s.arm, Phase::SliceUp, r, {s.poses[k]}, s.object});
        r.straight = true;
        moves.push_back({s.arm, Phase::SliceDown, r, {down->poses[k], s.poses[k]}, s.object});
      }
      continue;
    }
    moves.push_back({s.arm, s.phase, r, s.poses, s.object});
  }
  return moves;
}

/// The poses the arm of moves[i] goes on to in straight legs after it, up to its next free move.
std::vector<Pose> straight_legs_after(const std::vector<Move>& moves, size_t i) {
  std::vector<Pose> legs;
  for (size_t j = i + 1; j < moves.size(); ++j) {
    if (moves[j].arm != moves[i].arm) continue;
    if (!moves[j].request.straight) break;
    legs.insert(legs.end(), moves[j].poses.begin(), moves[j].poses.end());
  }
  return legs;
}

/// Carries out a segment: a free move into its first pose (free phases), straight lines for
/// the rest. A free move ends where the segment's straight legs and `then` (the straight legs
/// that follow it) can be followed.
void run_segment(SimulatedRobot& robot, Context& ctx, const TrajectorySegment& s,
                 const std::vector<Pose>& then = {}) {
  ArmMoveRequest r = request_for(robot.world(), s);
  if (r.straight) {
    move_arm(robot, ctx, s.arm, s.poses, r);
    return;
  }
  r.then.assign(s.poses.begin() + 1, s.poses.end());
  r.then.insert(r.then.end(), then.begin(), then.end());
  move_arm(robot, ctx, s.arm, {s.poses.front()}, r);
  if (s.poses.size() == 1) return;
  r.straight = true;
  r.then.clear();
  move_arm(robot, ctx, s.arm, std::vector<Pose>(s.poses.begin() + 1, s.poses.end()), r);
}

void run_segment(SimulatedRobot& robot, Context& ctx, const ResolvedAction& a,
                 const std::string& label) {
  const TrajectorySegment& s = segment(a, label);
  std::vector<Pose> then;
  if (!request_for(robot.world(), s).straight) {
    const std::vector<Move> moves = planned_moves(robot.world(), a);
    for (size_t i = 0; i < moves.size(); ++i)
      if (moves[i].request.label == label) {
        then = straight_legs_after(moves, i);
        break;
      }
  }
  run_segment(robot, ctx, s, then);
}

}  // namespace

Projection::Projection(const World& live)
    : start_(live.robot_state()),
      scratch_(live.model_ptr(), live.state()),
      ik_(live.robot_model(), live.model().config().left.tool_frame,
          live.model().config().right.tool_frame) {}

bool Projection::reachable(const ResolvedAction& a, double torso) {
  World& scratch = stand_at(a.map_T_base);
  JointPositions q = start_.joints;
  q[ik_.torso_index()] = torso;
  const Pose base_inv = a.map_T_base.inverse();
  const JointPositions park = scratch.model().with_posture(q, "park");
  bool holding = false;  // the other hand holds the food (between "hold" and "release")
  // What a grasp takes up leaves its place until it is placed again: the hand that holds the
  // knife must not be blocked by the knife where it lay. The scratch world gets it back after.
  std::vector<std::pair<std::string, Pose>> taken;
  struct PutBack {
    World& world;
    std::vector<std::pair<std::string, Pose>>& taken;
    ~PutBack() {
      for (const auto& [name, pose] : taken) world.set_object_pose(name, pose);
    }
  } put_back{scratch, taken};
  const auto take = [&](const std::string& name) {
    if (name.empty() || !scratch.has_object(name)) return;
    taken.push_back({name, scratch.object_pose(name)});
    scratch.set_object_pose(name, make_pose(Vec3(0, 0, -100)));  // out of every check's way
  };
  const auto put = [&](const std::string& name) {
    for (auto it = taken.begin(); it != taken.end(); ++it)
      if (it->first == name) {
        scratch.set_object_pose(name, it->second);
        taken.erase(it);
        return;
      }
  };
  for (const Move& m : planned_moves(scratch, a)) {
    if (m.phase == Phase::Place) put(m.object);
    holding = (holding || m.phase == Phase::Hold) && m.phase != Phase::Release;
    // As executed: an arm starts a free move into a pre-pose from its park posture, and so
    // does the other arm unless it holds the food.
    if (m.phase == Phase::PreGrasp || m.phase == Phase::PreHold || m.phase == Phase::PrePlace) {
      for (Arm arm : {Arm::Left, Arm::Right})
        if (arm == m.arm || !holding) ik_.arm(arm).insert(ik_.arm(arm).extract(park), &q);
    }
    // The hand opens as the plan opens it before a grasp (a knife's lower finger goes just
    // under the handle: opened wider it would be in the counter).
    if (m.phase == Phase::PreGrasp)
      q[scratch.robot_model().position_index(scratch.model().config().arm(m.arm).gripper_joint)] =
          a.gripper_opening;
    CollisionOptions allowed;
    allowed.may_touch = m.request.may_touch;
    ArmMotionOptions options = plan_motion_options();
    options.ik.accept =
        collision_free(scratch, m.arm, m.request.collision, allowed, AfterTest::LeaveThere);
    std::vector<Pose> straight_poses;
    for (const Pose& p : m.poses) straight_poses.push_back(base_inv * p);
    if (!m.request.straight) {
      const std::optional<JointPositions> solved =
          ik_.solve(m.arm, straight_poses.front(), q, options.ik);
      if (!solved) return false;
      q = *solved;
      straight_poses.erase(straight_poses.begin());
    }
    if (!straight_poses.empty()) {
      try {
        q = plan_arm_motion(ik_, m.arm, q, straight_poses, options).path.back();
      } catch (const Failure&) {
        return false;
      }
    }
    if (m.phase == Phase::Grasp) take(m.object);
  }
  return true;
}

bool Projection::sees(const ResolvedAction& a, double torso) {
  return sees(a.map_T_base, torso, {a.object, a.tool_held ? std::string() : a.tool});
}

bool Projection::sees(const Pose& map_T_base, double torso,
                      const std::vector<std::string>& objects) {
  World& scratch = stand_at(map_T_base);
  JointPositions q = scratch.model().with_posture(start_.joints, "park");
  q[ik_.torso_index()] = torso;
  scratch.set_joints(q);
  const PerceptionOptions seen;
  for (const std::string& name : objects) {
    if (name.empty() || !scratch.has_object(name) || scratch.object(name).held_by) continue;
    scratch.point_head_at(scratch.object_pose(name).translation());
    if (scratch.visible_fraction(name, seen) + 1e-12 < seen.min_visible) return false;
  }
  return true;
}

World& Projection::stand_at(const Pose& map_T_base) {
  scratch_.set_robot_state(start_);
  scratch_.set_base(
      {map_T_base.translation().x(), map_T_base.translation().y(), yaw_of(map_T_base)});
  return scratch_;
}

bool Projection::base_fits(const Pose& map_T_base) {
  for (const CollisionPair& p :
       stand_at(map_T_base).check_collisions(CollisionMode::AvoidAll, Arm::Right).pairs)
    if (p.a == "base_link" || p.a == "torso_lift_link") return false;
  return true;
}

namespace {

/// Base poses farther away than the search around `here` from which the action's work (the
/// centre of the first alternative's gripper poses) is straight ahead, or 0.1 or 0.2 m to a
/// side, at the distance the robot stands from the food in the thesis' setups: first with
/// here's heading (the robot moves along a counter: the second board of a task, a place to put
/// something down), then facing the work along each of the kitchen's axes (the robot comes from
/// anywhere; the counters are axis-aligned, so one of these faces the counter's free side), and
/// for a cut also across the food's length.
/// None when the action does not resolve.
std::vector<Pose> bases_facing_the_work(const Designator& d, const WorldView& view,
                                        const Pose& here, double reach_ahead) {
  std::vector<ResolvedAction> alternatives;
  try {
    ResolveOptions ro;
    ro.base = here;
    alternatives = resolve(d, view, ro);
  } catch (const Failure&) {
    return {};
  }
  Vec3 sum = Vec3::Zero();
  int count = 0;
  if (!alternatives.empty())
    for (const TrajectorySegment& s : alternatives.front().segments)
      for (const Pose& p : s.poses) sum += p.translation(), ++count;
  if (count == 0) return {};
  const Vec3 work = sum / count;
  const double here_yaw = yaw_of(here);
  std::vector<double> yaws{here_yaw, 0.0, std::numbers::pi / 2, std::numbers::pi,
                           -std::numbers::pi / 2};
  // Long food is cut and held along its length, one hand at each end: facing it across its
  // length keeps both ends within reach, where facing it along its length puts one end far.
  const ResolvedAction& first = alternatives.front();
  if (first.type == ActionType::Cutting && view.has_object(first.object)) {
    const ObjectState& food = view.object(first.object);
    const Vec3 along = food.pose.linear().col(0);
    if (is_elongated(food.size) && std::hypot(along.x(), along.y()) > 1e-9) {
      const double across = std::atan2(along.y(), along.x()) + std::numbers::pi / 2;
      yaws.push_back(wrap_angle(across));
      yaws.push_back(wrap_angle(across + std::numbers::pi));
    }
  }
  std::vector<Pose> out;
  for (auto it = yaws.begin(); it != yaws.end(); ++it) {
    const double yaw = *it;
    if (std::any_of(yaws.begin(), it,
                    [&](double seen) { return std::abs(wrap_angle(yaw - seen)) < 1e-6; }))
      continue;
    const Pose heading = planar_pose(here.translation().x(), here.translation().y(), yaw);
    const Vec3 at = heading.inverse() * work;
    // From another heading the first alternative's poses (its arms chosen for `here`) may lie
    // farther in: stand back a little more when the nearest place collides.
    for (const double back : yaw == here_yaw ? std::vector{0.0} : std::vector{0.0, 0.1, 0.2})
      for (const double side : {0.0, 0.1, -0.1, 0.2, -0.2}) {
        const Vec3 shift(at.x() - reach_ahead - back, at.y() - side, 0);
        if (yaw != here_yaw || std::max(std::abs(shift.x()), std::abs(shift.y())) > 0.2 + 1e-9)
          out.push_back(heading * make_pose(shift));
      }
  }
  return out;
}

}  // namespace

Placement choose_placement(const Designator& d, SimulatedRobot& robot, EpisodeLog& log,
                           const PerformOptions& options) {
  const World& world = robot.world();
  const WorldState now = world.state();
  const WorldView view(world.model(), now);
  Projection projection(world);  // what-if: the live world never moves
  const Pose here = robot.base();
  std::vector<Pose> bases{here};
  if (options.choose_base) {
    const double step = options.plan.base_search_step;
    for (double r : {step, 2 * step})
      for (double dx : {0.0, r, -r})
        for (double dy : {0.0, r, -r})
          if (std::max(std::abs(dx), std::abs(dy)) == r)
            bases.push_back(here * make_pose(Vec3(dx, dy, 0)));
    for (const Pose& b : bases_facing_the_work(d, view, here, options.plan.reach_ahead))
      bases.push_back(b);
  }
  // Each is projected as the world will have it once the base is there, to the last bit: the
  // robot keeps x, y and yaw_of(base) and rebuilds its pose from them, and where it stands already
  // it keeps `here`. (A yaw one rounding apart, from planarising twice, turned a marginal pose's
  // IK from reachable in the projection to unreachable on arrival: campaign trial 937.)
  const auto as_reached = [&](const Pose& b) {
    return &b == &bases.front() ? here
                                : planar_pose(b.translation().x(), b.translation().y(), yaw_of(b));
  };
  const Joint& torso = world.robot_model().actuated_joint(robot.ik().torso_index());
  // The torso is the slowest joint (13 mm/s): the heights nearest the current one first.
  const double torso_now = now.robot.joints[robot.ik().torso_index()];
  std::vector<double> torsos;
  for (double t = torso.upper; t >= torso.lower - 1e-9; t -= options.plan.torso_step)
    torsos.push_back(std::max(t, torso.lower));
  std::stable_sort(torsos.begin(), torsos.end(), [&](double a, double b) {
    return std::abs(a - torso_now) < std::abs(b - torso_now);
  });
  torsos.insert(torsos.begin(), torso_now);
  std::optional<Failure> first_failure;
  int probed = 0;
  // The first place that reaches everything but from which the camera would not see what the
  // plan detects: taken when none of the next kSeeingSearch probes does both (the detection's
  // retries may still see it from there).
  constexpr int kSeeingSearch = 100;
  std::optional<Placement> unseen;
  size_t unseen_index = 0;
  int unseen_probed = 0;
  const auto chosen = [&](Placement p, size_t i, bool seen) {
    log.record("event", robot.time(),
               {{"event", "placement"},
                {"base", to_array(p.base)},
                {"torso", p.torso},
                {"alternative", static_cast<int>(i)},
                {"probed", probed},
                {"sees", seen}});
    return p;
  };
  for (const Pose& base : bases) {
    ResolveOptions ro;
    ro.base = as_reached(base);
    std::vector<ResolvedAction> alternatives;
    try {
      alternatives = resolve(d, view, ro);
    } catch (const Failure& f) {
      if (!first_failure) first_failure = f;
      continue;
    }
    if (!base.isApprox(here) && !projection.base_fits(*ro.base)) continue;
    for (size_t i = 0; i < alternatives.size() && static_cast<int>(i) < options.max_alternatives;
         ++i) {
      for (double t : torsos) {
        if (unseen && probed - unseen_probed >= kSeeingSearch)
          return chosen(*unseen, unseen_index, false);
        ++probed;
        if (!projection.reachable(alternatives[i], t)) continue;
        const bool seen = projection.sees(alternatives[i], t);
        if (!seen && unseen) continue;
        std::vector<ResolvedAction> first = alternatives;
        std::rotate(first.begin(), first.begin() + i, first.begin() + i + 1);
        if (seen) return chosen({base, t, first}, i, true);
        unseen = Placement{base, t, first};
        unseen_index = i, unseen_probed = probed;
      }
    }
  }
  if (unseen) return chosen(*unseen, unseen_index, false);
  if (first_failure && probed == 0) throw *first_failure;
  throw Failure(
      FailureKind::ObjectUnreachable,
      fmt::format("no base pose within 0.2 m or facing the work and no torso height reaches every "
                  "pose of {} ({} tried)",
                  to_sexpr(d), probed));
}

namespace {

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
  run_segment(robot, ctx, a, prefix + "pre-grasp");
  run_segment(robot, ctx, a, prefix + "grasp");
  const std::string got = robot.close_gripper(arm, a.effort);
  if (got != object)
    throw Failure(FailureKind::ManipulationLowLevelFailure,
                  fmt::format("the {} hand took {} instead of {}", arm_name(arm), got, object));
  run_segment(robot, ctx, a, prefix + "lift");
}

/// The gripper's widest opening, from the robot description.
double max_opening(const World& w, Arm arm) {
  return w.model().max_gripper_opening(arm);
}

/// Puts a held object back where the robot took it up, holding it as it is held now.
/// Returns false when the robot never took it up (it was handed over): it stays in the hand.
bool put_back(SimulatedRobot& robot, Context& ctx, const std::string& object, Arm arm,
              const Manipulation& m) {
  const auto from = ctx.picked_from.find(object);
  if (from == ctx.picked_from.end()) return false;
  World& w = robot.world();
  const Pose gripper_T_object = w.link_pose(tool_frame(w, arm)).inverse() * w.object_pose(object);
  const Pose back_in_place = from->second * gripper_T_object.inverse();
  Pose place = back_in_place, above = back_in_place, retreat = back_in_place;
  place.translation().z() +=
      ctx.options.plan.place_drop;  // let it drop the last millimetres onto the surface
  above.translation().z() += m.lift;
  retreat.translation() -= back_in_place.linear().col(0) * m.pregrasp;  // as resolved
  run_segment(robot, ctx, {"pre-place " + object, arm, {above}, Phase::PrePlace, object},
              {place, retreat});
  run_segment(robot, ctx, {"place " + object, arm, {place}, Phase::Place, object});
  robot.open_gripper(arm, std::min(m.opening, max_opening(w, arm)));
  run_segment(robot, ctx, {"retreat from " + object, arm, {retreat}, Phase::Retreat, object});
  return true;
}

void hold_food(SimulatedRobot& robot, Context& ctx, const ResolvedAction& a, Arm holder,
               HoldMode mode, double opening) {
  robot.open_gripper(holder, mode == HoldMode::Press ? 0.0 : opening);
  run_segment(robot, ctx, a, "pre-hold");
  run_segment(robot, ctx, a, "hold");
  if (mode == HoldMode::Grasp) {
    ctx.picked_from[a.object] = robot.world().object_pose(a.object);
    const std::string got = robot.close_gripper(holder, a.effort);
    if (got != a.object)
      throw Failure(
          FailureKind::ManipulationLowLevelFailure,
          fmt::format("the {} hand held {} instead of {}", arm_name(holder), got, a.object));
  }
}

/// move-arms-in-sequence, the one plan behind every atomic action (thesis 5.6): each arm with
/// poses goes through them, both arms together pose by pose when both have poses. An arm's first
/// pose is reached by a free move (if `free_first`, or by default unless the hand is within
/// PlanParams::nearby of it), the rest in straight lines, in the designator's collision mode.
void move_arms_in_sequence(SimulatedRobot& robot, Context& ctx, const ResolvedAction& atomic,
                           std::optional<bool> free_first = std::nullopt,
                           const std::vector<std::string>& may_touch = {},
                           const std::vector<Pose>& then = {}, bool free_if_jump = false) {
  const CollisionMode mode = atomic.atomic().collision;
  const std::string label(action_type_name(atomic.type));
  std::vector<Pose> rest[2];
  for (const TrajectorySegment& s : atomic.segments) {
    if (s.poses.empty()) continue;
    const Pose now = robot.world().link_pose(tool_frame(robot.world(), s.arm));
    const bool near = translation_distance(now, s.poses.front()) < ctx.options.plan.nearby &&
                      rotation_distance(now, s.poses.front()) < 0.3;
    std::vector<Pose>& poses = rest[static_cast<int>(s.arm)];
    poses = s.poses;
    if (free_first.value_or(!near)) {
      ArmMoveRequest free{label, mode, false, may_touch};
      free.then.assign(poses.begin() + 1, poses.end());
      free.then.insert(free.then.end(), then.begin(), then.end());
      move_arm(robot, ctx, s.arm, {poses.front()}, free);
      poses.erase(poses.begin());
    }
  }
  if (!rest[0].empty() || !rest[1].empty())
    with_retries(robot, ctx, label, [&] {
      ArmMoveRequest straight{label, mode, true, may_touch};
      straight.free_if_jump = free_if_jump;
      robot.move_arms(rest[0], rest[1], straight);
    });
  ctx.log.record("motion", robot.time(), {{"motion", "move-arms-in-sequence"}, {"action", label}});
}

/// Builds the atomic action designator `(an action (type TYPE) (ARM-poses (...)) (collision-mode
/// MODE))` for a phase's poses, resolves it like any designator and carries it out with the
/// phase's collision rule (request_for()).
void perform_atomic(SimulatedRobot& robot, Context& ctx, const std::string& type,
                    const TrajectorySegment& phase, bool free_first = false,
                    const std::vector<Pose>& then = {}) {
  const ArmMoveRequest rule = request_for(robot.world(), phase);
  ValueList list;
  for (const Pose& p : phase.poses) {
    ValueList numbers;
    for (double v : to_array(p)) numbers.emplace_back(v);
    list.emplace_back(std::move(numbers));
  }
  const Designator d =
      DesignatorBuilder(Kind::Action)
          .type(type)
          .set(std::string(arm_name(phase.arm)) + "-poses", Value(std::move(list)))
          .set("collision-mode", Value::symbol(std::string(collision_mode_name(rule.collision))))
          .build();
  move_arms_in_sequence(robot, ctx, resolve(d, robot.world()).front(), free_first, rule.may_touch,
                        then, rule.free_if_jump);
}

const Manipulation& manipulation_of(const World& w, const std::string& object) {
  return w.knowledge().type(w.object(object).type).manipulation;
}

/// Parks (one arm or both); a failure is logged and returned instead of thrown.
std::optional<Failure> try_park(SimulatedRobot& robot, EpisodeLog& log, const std::string& during,
                                std::optional<Arm> only = std::nullopt) {
  try {
    robot.park_arms(only);
    return std::nullopt;
  } catch (const Failure& f) {
    log.record("failure", robot.time(),
               {{"failure", f.name()}, {"detail", f.what()}, {"during", during}});
    return f;
  }
}

/// A hand that holds nothing backs away from where it is: open, then `back_off` back along its
/// approach (its tool frame's x) and up, its fingers free to brush what they are at (an object
/// that slipped out of them). Whether it could is logged.
void back_off_empty_hands(SimulatedRobot& robot, EpisodeLog& log, double back_off) {
  World& w = robot.world();
  for (Arm arm : {Arm::Left, Arm::Right}) {
    if (holds_something(w, arm)) continue;
    const Pose at = w.link_pose(tool_frame(w, arm));
    robot.open_gripper(arm, 0.05);
    // Back and up, else straight up, else straight back.
    for (const Vec3& away :
         {Vec3(-back_off, 0, back_off), Vec3(0, 0, back_off), Vec3(-back_off, 0, 0)}) {
      Pose to = at;
      to.translation() += at.linear().col(0) * away.x() + Vec3::UnitZ() * away.z();
      try {
        robot.move_arm(arm, {to}, {"back off", CollisionMode::AllowHand, true, {}});
        log.record("recovery", robot.time(), {{"recovery", "backed off"}, {"arm", arm_name(arm)}});
        break;
      } catch (const Failure& f) {
        log.record("failure", robot.time(),
                   {{"failure", f.name()}, {"detail", f.what()}, {"during", "backing off"}});
      }
    }
  }
}

/// Recovery before the next alternative: whatever the hands took up in this episode goes back
/// where it lay, then both arms park (an empty hand that cannot park backs off first). A failure
/// on the way is logged and the object stays held.
void put_everything_back(SimulatedRobot& robot, EpisodeLog& log, Context& ctx) {
  World& w = robot.world();
  if (try_park(robot, log, "recovery")) {
    back_off_empty_hands(robot, log, ctx.options.plan.back_off);
    try_park(robot, log, "recovery");
  }
  for (const ObjectState& held : w.objects()) {
    if (!held.held_by) continue;
    try {
      if (put_back(robot, ctx, held.name, *held.held_by, manipulation_of(w, held.name)))
        log.record("recovery", robot.time(), {{"recovery", "put back"}, {"object", held.name}});
    } catch (const Failure& f) {
      log.record("failure", robot.time(),
                 {{"failure", f.name()}, {"detail", f.what()}, {"during", "recovery"}});
    }
    try_park(robot, log, "recovery");
  }
}

/// Where the blade's edge is after a stroke, measured in the food piece it is in.
struct Stroke {
  std::string piece;            ///< the food piece the blade's plane crosses, "" if none
  double edge_over_bottom = 0;  ///< m, the highest point of the edge across the piece
  double uncovered = 0;         ///< m of the piece's width the edge does not span
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitX();  ///< the blade's plane (map)
};

/// The blade of `knife` against the pieces of `food` (the food and the slices cut from it).
Stroke measure_stroke(const World& w, const std::string& knife, const std::string& food) {
  const EdgeSpec& edge = *manipulation_of(w, knife).edge;
  const Pose map_T_edge = w.object_pose(knife) * edge.pose();
  Stroke s;
  s.point = map_T_edge.translation();
  s.normal = map_T_edge.linear().col(1);  // across the blade
  for (const ObjectState& o : w.objects()) {
    if (o.name != food && !o.name.starts_with(food + "-slice-")) continue;
    const Pose food_T_map = o.pose.inverse();
    const Vec3 a = food_T_map * map_T_edge * Vec3(-edge.length / 2, 0, 0);
    const Vec3 b = food_T_map * map_T_edge * Vec3(edge.length / 2, 0, 0);
    const Vec3 mid = (a + b) / 2;
    if (std::abs(mid.x()) >= o.size.x() / 2) continue;  // the blade is not in this piece
    // The edge's part within the piece's width (|y| <= width / 2), and its highest point.
    const double half = o.size.y() / 2, dy = b.y() - a.y();
    const double lo = std::min(a.y(), b.y()), hi = std::max(a.y(), b.y());
    s.uncovered = std::max(0.0, lo + half) + std::max(0.0, half - hi);
    auto z_at = [&](double y) {
      return std::abs(dy) < 1e-9 ? a.z() : a.z() + (y - a.y()) / dy * (b.z() - a.z());
    };
    const double y0 = std::clamp(-half, lo, hi), y1 = std::clamp(half, lo, hi);
    s.edge_over_bottom = std::max(z_at(y0), z_at(y1)) + o.size.z() / 2;
    s.piece = o.name;
    return s;
  }
  return s;
}

/// The name of the next slice cut from `food`.
std::string next_slice_name(const World& w, const std::string& food) {
  for (int k = 1;; ++k)
    if (std::string name = fmt::format("{}-slice-{}", food, k); !w.has_object(name)) return name;
}

/// Carries out a cutting alternative: each stroke that reaches through the food across its
/// width splits it at the blade's plane, the slice on the side away from the holding hand.
/// Returns the strokes' checks; the slices are counted in the world at the end (measure_cut).
Checks cut(SimulatedRobot& robot, EpisodeLog& log, Context& ctx, const ResolvedAction& a) {
  World& w = robot.world();
  const CutDetails& cd = a.cut();
  const Arm arm = *a.arm, holder = cd.holding_arm;
  TrajectorySegment up = segment(a, "slice-up"), down = segment(a, "slice-down");
  if (!a.tool_held) {
    detect_with_retries(robot, log, ctx, {std::nullopt, a.tool},
                        w.object_pose(a.tool).translation());
    pick_up(robot, ctx, a, a.tool, "tool-", arm);
    // The strokes were planned for the knife as the grasp knowledge holds it; the fingers
    // closing may have moved it in the hand. The gripper goes where the blade then reaches
    // the planned places.
    const Pose planned = segment(a, "tool-grasp").poses.back().inverse() * ctx.picked_from[a.tool];
    const Pose held = w.link_pose(tool_frame(w, arm)).inverse() * w.object_pose(a.tool);
    const Pose correction = planned * held.inverse();
    for (TrajectorySegment* s : {&up, &down})
      for (Pose& p : s->poses) p = p * correction;
    log.record("event", robot.time(),
               {{"event", "knife in hand"},
                {"off_plan_m", std::round(translation_distance(planned, held) * 1e5) / 1e5}});
    robot.park_arms(arm);
  }
  detect_with_retries(robot, log, ctx, {std::nullopt, a.object},
                      w.object_pose(a.object).translation());
  hold_food(robot, ctx, a, holder, cd.hold, cd.hold_opening);
  Checks checks;
  checks.cut = Checks::Cut{static_cast<int>(up.poses.size()), 0};
  // What the knife does after its first approach (down, up, over to the next cut), for that
  // free move to end where all of it can be followed: the plan's moves with the corrected strokes.
  ResolvedAction corrected = a;
  for (TrajectorySegment& s : corrected.segments)
    if (s.phase == Phase::SliceUp)
      s.poses = up.poses;
    else if (s.phase == Phase::SliceDown)
      s.poses = down.poses;
  const std::vector<Move> moves = planned_moves(w, corrected);
  const auto first_stroke = std::find_if(moves.begin(), moves.end(),
                                         [](const Move& m) { return m.phase == Phase::SliceUp; });
  const std::vector<Pose> strokes =
      straight_legs_after(moves, static_cast<size_t>(first_stroke - moves.begin()));
  for (size_t k = 0; k < up.poses.size(); ++k) {
    TrajectorySegment over = up, through = down;
    over.poses = {up.poses[k]};
    through.poses = {down.poses[k]};
    // The way to the pose over the cut touches nothing: the knife, let touch the food there,
    // could sweep through the loaf's end and push it along (campaign trial 850: 4.3 cm).
    TrajectorySegment to_over = over;
    to_over.phase = Phase::Approach;
    perform_atomic(robot, ctx, "approaching", to_over, k == 0,
                   k == 0 ? strokes : std::vector<Pose>{});
    // The blade passes through the piece it cuts (the food is not deformed); it touches the
    // slices already cut and everything else.
    const Stroke before = measure_stroke(w, a.tool, a.object);
    const std::string cutting = before.piece.empty() ? a.object : before.piece;
    w.set_contacts_enabled(a.tool, cutting, false);
    perform_atomic(robot, ctx, "slicing", through);
    const Stroke s = measure_stroke(w, a.tool, a.object);
    const bool knife_in_hand = held_in(w, a.tool, arm);
    // A piece that has turned (a slice rolled over) is not cut across its length: no slice.
    const bool across = !s.piece.empty() && cuts_across(w.object_pose(s.piece), s.normal);
    const bool through_food = knife_in_hand && across && s.uncovered < 1e-3 &&
                              s.edge_over_bottom <= ctx.options.plan.cut_through;
    nlohmann::json event = {{"event", "slice"},
                            {"stroke", k + 1},
                            {"knife_in_hand", knife_in_hand},
                            {"piece", s.piece},
                            {"edge_over_bottom_m", std::round(s.edge_over_bottom * 1e5) / 1e5},
                            {"uncovered_m", std::round(s.uncovered * 1e5) / 1e5}};
    if (through_food) {
      // The slice is the part away from the hand that holds the food.
      const Vec3 hold = w.link_pose(tool_frame(w, holder)).translation();
      const Vec3 away = s.normal.dot(s.point - hold) >= 0 ? s.normal : Vec3(-s.normal);
      const std::string slice = next_slice_name(w, a.object);
      w.split_object(s.piece, s.point, away, slice);
      ++checks.cut->strokes_through;
      event["slice"] = slice;
    }
    log.record("event", robot.time(), event);
    perform_atomic(robot, ctx, "retracting", over);
    for (const ObjectState& o : w.objects())
      if (o.name == a.object || o.name.starts_with(a.object + "-slice-"))
        w.set_contacts_enabled(a.tool, o.name, true);
  }
  // Let go of the food first, so that the knife can go back across the table.
  robot.open_gripper(holder, std::max(cd.hold_opening, 0.05));
  run_segment(robot, ctx, a, "release");
  robot.park_arms(holder);
  robot.park_arms(arm);  // up and away from the food first when the direct way touches it
  put_back(robot, ctx, a.tool, arm, manipulation_of(w, a.tool));
  robot.park_arms();
  checks.ok = checks.cut->strokes_through == checks.cut->slices_planned;
  return checks;
}

/// What a pour should achieve: the designator's amount, else until the source is empty or,
/// when the target cannot take all the source holds, until the target is full.
fluid::PourGoal pour_goal(const World& w, const ResolvedAction& a, double full_fraction) {
  if (a.pour().amount_ml) return fluid::PourGoal::amount(*a.pour().amount_ml);
  const ObjectState source = w.object(a.tool), target = w.object(a.object);
  const double capacity = full_fraction * inner_volume_ml(w.model(), target);
  if (capacity - target.liquid_ml < source.liquid_ml)
    return fluid::PourGoal::until_full(capacity, target.liquid_ml);
  return fluid::PourGoal::until_empty();
}

/// A container's cavity as the liquid sees it.
fluid::Container cavity_of(const World& w, const ObjectState& container) {
  return {container.size, w.knowledge().type(container.type).wall_thickness};
}

/// The pour's onset from the world's liquid, not from what the robot senses: each particle of
/// the source's liquid has the tilt at which its centre last left the cavity (across the rim
/// plane, no tolerance) while the pour tilted; one back in the source later has none. The onset
/// is fluid::pour_onset of those tilts, as the pour benchmark of docs/fluid.md measures it.
class Departures {
 public:
  Departures(const World& w, const std::string& source) : source_(source) {
    const std::vector<bool> in = in_source(w);
    for (size_t i = 0; i < in.size(); ++i)
      if (in[i]) left_.push_back({i, -1});
  }
  /// Where the source's particles are now; those that have just left it take `tilt` (radians)
  /// when the pour is tilting (set), else none.
  void update(const World& w, std::optional<double> tilt) {
    const std::vector<bool> in = in_source(w);
    for (auto& [i, at] : left_)
      if (in[i])
        at = -1;
      else if (at < 0 && tilt)
        at = *tilt;
  }
  /// The first departure that 1 % of the particles follow within 5 degrees (not a stray).
  std::optional<double> onset() const {
    std::vector<double> tilts;
    for (const auto& [i, at] : left_)
      if (at >= 0) tilts.push_back(at);
    const int follow = std::max(1, static_cast<int>(std::lround(0.01 * left_.size())));
    const double a = fluid::pour_onset(tilts, follow, 5 * kDeg);
    return a >= 0 ? std::optional(a) : std::nullopt;
  }

 private:
  /// Which of the world's particles are in the source's cavity (no tolerance).
  std::vector<bool> in_source(const World& w) const {
    const ObjectState s = w.object(source_);
    const fluid::Container cavity = cavity_of(w, s);
    const Pose source_T_map = s.pose.inverse();
    std::vector<bool> in;
    for (const Vec3& x : w.liquid().positions)
      in.push_back(fluid::in_cavity(cavity, Pose::Identity(), source_T_map * x, 0));
    return in;
  }

  std::string source_;
  std::vector<std::pair<size_t, double>> left_;  // particle, tilt at which it left (-1: inside)
};

/// The tilt at which an ideal liquid starts to leave the source as it is now (its fill of its
/// cavity, the cavity's extent along the pour; fluid::ideal_onset_angle).
double ideal_onset(const World& w, const ResolvedAction& a) {
  const ObjectState source = w.object(a.tool);
  const fluid::Container cavity = cavity_of(w, source);
  const Vec3 inner = cavity.inner_size();
  const Vec3 toward = a.pour().pivot.axis.cross(Vec3::UnitZ());
  const Vec3 along = (source.pose.linear().transpose() * toward).cwiseAbs();
  const double fill = std::clamp(source.liquid_ml / cavity.inner_volume_ml(), 1e-3, 1.0);
  return fluid::ideal_onset_angle(along.x() * inner.x() + along.y() * inner.y(), inner.z(), fill);
}

/// Puts the source back once the pour is done. From where the pour ended the way down can
/// collide (the elbow against the counter) or be out of reach; then the arm parks, still holding
/// the source, and puts it back from there, as the recovery between alternatives would, rather
/// than give up a pour that is done. What failed first is logged.
void put_source_back(SimulatedRobot& robot, EpisodeLog& log, Context& ctx,
                     const std::string& source, Arm arm) {
  const Manipulation m = manipulation_of(robot.world(), source);
  try {
    put_back(robot, ctx, source, arm, m);
    return;
  } catch (const Failure& f) {
    if (f.kind() == FailureKind::EpisodeTimeout || robot.world().object(source).held_by != arm)
      throw;
    log.record(
        "failure", robot.time(),
        {{"failure", f.name()}, {"detail", f.what()}, {"during", "putting the source back"}});
  }
  ++ctx.retries;
  robot.park_arms(arm);
  put_back(robot, ctx, source, arm, m);
  log.record("recovery", robot.time(),
             {{"recovery", "put back from the parked arm"}, {"object", source}});
}

/// Carries out a pouring alternative: the source's lip over the target, then the flow control
/// of Yamaguchi and Atkeson turns the source about its lip by the measured outflow (docs/plans.md,
/// "Pouring"), tilts it back and puts it back. What the liquid did is counted at the end
/// (measure_pour).
Checks pour(SimulatedRobot& robot, EpisodeLog& log, Context& ctx, const ResolvedAction& a) {
  World& w = robot.world();
  const Arm arm = *a.arm;
  const PourDetails& pd = a.pour();
  // The target first, while the hands are free: a source held up in front of the camera hides
  // what is behind it.
  detect_with_retries(robot, log, ctx, {std::nullopt, a.object},
                      w.object_pose(a.object).translation());
  if (!a.tool_held) {
    detect_with_retries(robot, log, ctx, {std::nullopt, a.tool},
                        w.object_pose(a.tool).translation());
    pick_up(robot, ctx, a, a.tool, "source-", arm);
  }
  perform_atomic(robot, ctx, "approaching", segment(a, "approach"), true);
  const PlanParams& plan = ctx.options.plan;
  const fluid::PourGoal goal = pour_goal(w, a, plan.full_fraction);
  fluid::FlowControllerParams params;
  params.max_tilt = pd.tilt_angle_deg * kDeg;
  const double pre_tilt = std::min(pd.pre_tilt_deg * kDeg, params.max_tilt);
  params.min_tilt = pre_tilt < params.max_tilt ? pre_tilt : 0;
  // Fast to a little before the ideal liquid would flow, then slowly until it does.
  params.slow_from =
      std::clamp(ideal_onset(w, a) - plan.slow_before_onset_deg * kDeg, pre_tilt, params.max_tilt);
  fluid::FlowController control(goal, params);
  fluid::FlowMeter meter;
  const double start_ml = w.object(a.tool).liquid_ml;
  double tilt = pre_tilt, flow = 0, max_tilt_since = -1, most = tilt;
  int failed_steps = 0;              // control steps in a row whose tilt could not be reached
  std::optional<double> flow_start;  // the tilt at which the robot sensed the flow start
  Departures departures(w, a.tool);
  const TrajectorySegment& tilt_segment = segment(a, "tilt");
  ArmMoveRequest request = request_for(w, tilt_segment);
  request.pace = plan.pour_step;  // the tilt goes on at the controller's rate, step after step
  for (int k = 0; !control.done() && k * plan.pour_step < plan.max_pour_time; ++k) {
    // What the robot senses of the liquid (noisy when faults say so), once per control step.
    const double source_ml = robot.sensed_liquid_ml(a.tool), poured = start_ml - source_ml;
    const double rate = control.tilt_rate({tilt, flow, poured, source_ml}, plan.pour_step);
    const double next =
        std::clamp(tilt + rate * plan.pour_step, params.min_tilt, control.max_tilt());
    const double t0 = robot.time();
    try {
      move_arm(robot, ctx, arm, {pd.pivot.tilted(next)}, request);
      tilt = next;
      failed_steps = 0;
    } catch (const Failure& f) {
      // The step's tilt is out of reach or collides: the pour holds the tilt it has for this
      // step. After PlanParams::tilt_tries such steps in a row, tilting further is limited to it
      // for good, and tilting back that cannot be done ends the pour.
      if (++failed_steps >= plan.tilt_tries) {
        if (next <= tilt) throw;
        control.limit_tilt(tilt);
        log.record("event", robot.time(),
                   {{"event", "tilt-limited"},
                    {"tilt_deg", std::round(tilt / kDeg * 10) / 10},
                    {"detail", f.what()}});
      }
    }
    most = std::max(most, tilt);
    robot.wait(std::max(0.0, plan.pour_step - (robot.time() - t0)));
    const double sensed = robot.sensed_liquid_ml(a.tool);
    flow = meter.update(robot.time(), start_ml - sensed);
    if (!flow_start && start_ml - sensed >= params.flow_start_ml) flow_start = tilt;
    departures.update(w, tilt);
    // The thesis' wait: at the most tilted angle for `duration`, then back however it flows.
    if (tilt >= control.max_tilt() - 1e-9 && max_tilt_since < 0) max_tilt_since = robot.time();
    if (max_tilt_since >= 0 && robot.time() - max_tilt_since >= pd.duration) break;
  }
  const auto degrees = [](std::optional<double> angle) {
    return angle ? nlohmann::json(std::round(*angle / kDeg * 10) / 10) : nlohmann::json();
  };
  log.record("event", robot.time(),
             {{"event", "poured"},
              {"most_tilt_deg", degrees(most)},
              {"flow_start_deg", degrees(flow_start)},
              {"left_source_ml", std::round((start_ml - w.object(a.tool).liquid_ml) * 10) / 10}});
  // Back the way it tilted, about the lip in small steps: in one straight line from the most
  // tilted pose the wrist can pass a posture where the arm's joints would jump.
  std::vector<Pose> back;
  for (double angle = tilt - plan.tilt_back_step_deg * kDeg; angle > pre_tilt;
       angle -= plan.tilt_back_step_deg * kDeg)
    back.push_back(pd.pivot.tilted(angle));
  back.push_back(pd.pivot.tilted(pre_tilt));
  perform_atomic(robot, ctx, "tilting-back", {"tilt-back", arm, back, Phase::TiltBack, a.object});
  robot.wait(plan.drip_time);
  departures.update(w, std::nullopt);  // what ran back into the source did not leave it
  const std::optional<double> onset = departures.onset();
  log.record("event", robot.time(), {{"event", "pour-onset"}, {"onset_deg", degrees(onset)}});
  perform_atomic(robot, ctx, "retracting", segment(a, "retract"));
  put_source_back(robot, log, ctx, a.tool, arm);
  robot.park_arms();
  Checks checks;
  checks.pour = Checks::Pour{std::round(most / kDeg * 1e3) / 1e3,
                             onset ? std::optional(*onset / kDeg) : std::nullopt};
  checks.ok = true;  // judged from the liquid at the end (measure_pour)
  return checks;
}

Checks ok_if(bool ok) {
  Checks c;
  c.ok = ok;
  return c;
}

Checks pick(SimulatedRobot& robot, EpisodeLog&, Context& ctx, const ResolvedAction& a) {
  pick_up(robot, ctx, a, a.object, "", *a.arm);
  return ok_if(held_in(robot.world(), a.object, *a.arm));
}

Checks place(SimulatedRobot& robot, EpisodeLog&, Context& ctx, const ResolvedAction& a) {
  run_segment(robot, ctx, a, "pre-place");
  run_segment(robot, ctx, a, "place");
  robot.open_gripper(*a.arm, a.gripper_opening);
  run_segment(robot, ctx, a, "retreat");
  return ok_if(!held_in(robot.world(), a.object, *a.arm));
}

Checks hold(SimulatedRobot& robot, EpisodeLog&, Context& ctx, const ResolvedAction& a) {
  hold_food(robot, ctx, a, *a.arm, a.holding().hold, a.holding().hold_opening);
  return ok_if(a.holding().hold == HoldMode::Press || held_in(robot.world(), a.object, *a.arm));
}

Checks detect(SimulatedRobot& robot, EpisodeLog& log, Context& ctx, const ResolvedAction& a) {
  Checks c = ok_if(true);
  for (const Detection& d :
       detect_with_retries(robot, log, ctx, {a.object_type, std::nullopt}, a.look().look_point))
    c.detected.push_back(d.name);
  return c;
}

Checks look(SimulatedRobot& robot, EpisodeLog&, Context&, const ResolvedAction& a) {
  robot.look_at(a.look().look_point);
  return ok_if(true);
}

/// Drives the base to the target (and sets the torso height it names). The world then shows the
/// base there, the torso at its height and, for visible-for, the camera seeing what it must
/// (pointed at each, as detection must see it).
Checks navigate(SimulatedRobot& robot, EpisodeLog&, Context&, const ResolvedAction& a) {
  const NavigateDetails& n = a.navigate();
  robot.move_base(n.target);
  if (n.torso) robot.move_torso(*n.torso);
  const double torso = robot.world().robot_state().joints[robot.ik().torso_index()];
  bool there = translation_distance(robot.base(), n.target) < 1e-6 &&
               (!n.torso || std::abs(torso - *n.torso) < 1e-6);
  const PerceptionOptions seen;
  for (const std::string& name : n.sees) {
    robot.look_at(robot.world().object_pose(name).translation());
    there = there && robot.world().visible_fraction(name, seen) + 1e-12 >= seen.min_visible;
  }
  return ok_if(there);
}

Checks park(SimulatedRobot& robot, EpisodeLog&, Context&, const ResolvedAction& a) {
  robot.park_arms(a.arm);
  return ok_if(true);
}

Checks atomic(SimulatedRobot& robot, EpisodeLog&, Context& ctx, const ResolvedAction& a) {
  move_arms_in_sequence(robot, ctx, a);
  return ok_if(true);
}

/// Which arms the end of an episode parks: all (what a hand holds stays in it), all but the
/// acting one (it goes on holding), or none (motions and perception leave the arms as they are).
enum class EndPark { All, AllButActing, None };

/// How each action type is carried out, and what the verdict must know of it.
struct Plan {
  ActionType type;
  Checks (*carry_out)(SimulatedRobot&, EpisodeLog&, Context&, const ResolvedAction&);
  bool needs_placement;  ///< choose a base pose and torso height from which it is reachable
  EndPark end_park;
};

const Plan& plan_of(ActionType type) {
  static const std::vector<Plan> plans{
      {ActionType::Cutting, cut, true, EndPark::All},
      {ActionType::Pouring, pour, true, EndPark::All},
      {ActionType::PickingUp, pick, true, EndPark::All},
      {ActionType::Placing, place, true, EndPark::All},
      {ActionType::Holding, hold, true, EndPark::AllButActing},
      {ActionType::Detecting, detect, false, EndPark::None},
      {ActionType::Looking, look, false, EndPark::None},
      {ActionType::Navigating, navigate, false, EndPark::None},
      {ActionType::Parking, park, false, EndPark::None},
      {ActionType::Approaching, atomic, false, EndPark::None},
      {ActionType::Slicing, atomic, false, EndPark::None},
      {ActionType::Tilting, atomic, false, EndPark::None},
      {ActionType::TiltingBack, atomic, false, EndPark::None},
      {ActionType::Retracting, atomic, false, EndPark::None},
  };
  for (const Plan& p : plans)
    if (p.type == type) return p;
  CUTPOUR_ASSERT(false);
}

/// How the action treated each object, for the verdict: objects held at the start stay held
/// unless the action puts them down.
ObjectRoles roles_of(const std::optional<ResolvedAction>& a,
                     const std::vector<ObjectState>& start) {
  ObjectRoles r;
  for (const ObjectState& o : start)
    if (o.held_by) r.held[o.name] = *o.held_by;
  if (!a) return r;
  // A tool held at the start stays in the hand; one taken up during the episode (before the
  // action, or by it) is laid down again.
  auto taken_up = [&](const std::string& name) {
    if (!r.held.count(name)) r.returned.push_back(name);
  };
  switch (a->type) {
    case ActionType::Cutting:
      r.food = a->object;
      taken_up(a->tool);
      break;
    case ActionType::Pouring:
      taken_up(a->tool);
      break;
    case ActionType::PickingUp:
      r.held[a->object] = *a->arm;
      break;
    case ActionType::Placing:
      r.held.erase(a->object);
      r.placed.push_back(a->object);
      break;
    case ActionType::Holding:
      if (a->holding().hold == HoldMode::Press)
        r.food = a->object;
      else
        r.held[a->object] = *a->arm;
      break;
    default:
      break;
  }
  return r;
}

/// Parks `arm` at the end of an episode. A hand that holds what it took up may swing it into
/// where it lay on the way to the park posture (a bottle into the counter, next to a cup): the
/// base then backs straight away by kParkBackOff, and the arm parks from there.
std::optional<Failure> park_at_the_end(SimulatedRobot& robot, EpisodeLog& log, Arm arm) {
  constexpr double kParkBackOff = 0.25;  // m
  const std::optional<Failure> f = try_park(robot, log, "the end of the episode", arm);
  if (!f || !holds_something(robot.world(), arm)) return f;
  try {
    robot.move_base(robot.base() * make_pose(Vec3(-kParkBackOff, 0, 0)));
  } catch (const Failure& g) {
    log.record("failure", robot.time(),
               {{"failure", g.name()}, {"detail", g.what()}, {"during", "backing away to park"}});
    return f;
  }
  log.record("recovery", robot.time(),
             {{"recovery", "backed the base away to park"}, {"arm", arm_name(arm)}});
  return try_park(robot, log, "the end of the episode", arm);
}

/// The arms the end of an episode parks.
std::vector<Arm> arms_to_park(ActionType type, const std::optional<ResolvedAction>& a) {
  switch (plan_of(type).end_park) {
    case EndPark::All:
      return {Arm::Right, Arm::Left};
    case EndPark::AllButActing:
      if (a && a->arm) return {other_arm(*a->arm)};
      return {Arm::Right, Arm::Left};
    case EndPark::None:
      return {};
  }
  return {};
}

/// The end of every episode: the free arms park (touching nothing), the world settles, and
/// the verdict is taken from the world as it is then.
void end_episode(SimulatedRobot& robot, EpisodeLog& log, Outcome& out, const Context& ctx,
                 std::optional<ActionType> type) {
  const PerformOptions& options = ctx.options;
  for (Arm arm : type ? arms_to_park(*type, out.action) : std::vector<Arm>{}) {
    const std::optional<Failure> f = park_at_the_end(robot, log, arm);
    if (f && out.success) {
      out.success = false;
      out.failure = std::string(f->name());
      out.detail = f->what();
    }
  }
  robot.wait(options.settle_time);
  World& w = robot.world();
  out.world_end = w.objects();
  ObjectRoles roles = roles_of(out.action, out.world_start);
  if (roles.food) roles.food_laid = ctx.food_laid;
  out.violations =
      judge_world(out.world_start, out.world_end, roles, robot.disturbances(), options.rules);
  nlohmann::json broken = nlohmann::json::array();
  for (const Violation& v : out.violations) broken.push_back(v.detail);
  std::string shortfall;
  if (out.action && out.action->type == ActionType::Cutting) {
    const CutDetails& cd = out.action->cut();
    out.checks.cut_outcome =
        measure_cut(out.world_start, out.world_end, out.action->object,
                    ctx.slices_before_last + cd.slice_count, cd.slice_thickness);
    shortfall = out.checks.cut_outcome->shortfall();
  }
  if (out.action && out.action->type == ActionType::Pouring) {
    out.checks.pour_outcome = measure_pour(out.world_start, out.world_end, out.action->tool,
                                           out.action->object, out.action->pour().amount_ml);
    shortfall = out.checks.pour_outcome->shortfall();
  }
  log.record("event", robot.time(),
             {{"event", "verdict"}, {"violations", broken}, {"outcome_shortfall", shortfall}});
  if (out.success && !shortfall.empty()) {
    out.success = false;
    out.failure = std::string(failure_name(FailureKind::OutcomeNotMet));
    out.detail = shortfall;
  }
  if (out.success && !out.violations.empty()) {
    out.success = false;
    out.failure = std::string(failure_name(FailureKind::WorldDisturbed));
    std::vector<std::string> details;
    for (const Violation& v : out.violations) details.push_back(v.detail);
    out.detail = fmt::format("{}", fmt::join(details, "; "));
  }
}

/// The failure `f` ends the outcome, and is logged.
void record_failure(Outcome& out, const Failure& f, EpisodeLog& log, double t) {
  out.failure = std::string(f.name());
  out.detail = f.what();
  log.record("failure", t, {{"failure", f.name()}, {"detail", f.what()}});
}

/// The first untried alternative that the projection finds reachable from where the robot
/// stands; nullptr if none.
const ResolvedAction* next_alternative(const std::vector<ResolvedAction>& alternatives,
                                       const std::set<std::string>& tried, SimulatedRobot& robot) {
  std::optional<Projection> projection;  // what-if, made only when an alternative needs it
  const double torso = robot.world().robot_state().joints[robot.ik().torso_index()];
  for (const ResolvedAction& a : alternatives) {
    if (tried.count(alternative_key(a))) continue;
    if (plan_of(a.type).needs_placement) {
      if (!projection) projection.emplace(robot.world());
      if (!projection->reachable(a, torso)) continue;
    }
    // A place around an object (reachable-for, visible-for) that the base does not fit
    // (a turned base's corner in a counter), or from which the camera would not see what it
    // must, is passed over for the next.
    if (a.type == ActionType::Navigating && !a.object.empty()) {
      if (!projection) projection.emplace(robot.world());
      const NavigateDetails& n = a.navigate();
      if (!projection->base_fits(n.target)) continue;
      if (!n.sees.empty() && !projection->sees(n.target, n.torso.value_or(torso), n.sees)) continue;
    }
    return &a;
  }
  return nullptr;
}

/// Drives to the placement's base pose (when it is elsewhere) and torso height.
void go_to_placement(const Designator& d, SimulatedRobot& robot, EpisodeLog& log,
                     const PerformOptions& options) {
  const Placement p = choose_placement(d, robot, log, options);
  if (!p.base.isApprox(robot.base())) {
    robot.park_arms();  // a hand left over the counter (something just put back) moves with it
    robot.move_base(p.base);
    log.record("recovery", robot.time(),
               {{"recovery", "navigated to a base pose that reaches every pose"}});
  }
  robot.move_torso(p.torso);
}

/// Carries out the designator's alternatives until one has been carried out (its checks then
/// say whether it did what it should) or none is left; after a failure the hands put back what
/// they took up and the designator is resolved again.
void try_alternatives(const Designator& d, SimulatedRobot& robot, EpisodeLog& log, Context& ctx,
                      Outcome& out) {
  std::vector<ResolvedAction> alternatives = resolve(d, robot.world());
  std::set<std::string> tried;
  for (int attempt = 0; attempt < ctx.options.max_alternatives; ++attempt) {
    const ResolvedAction* next = next_alternative(alternatives, tried, robot);
    if (!next && attempt == 0 && !alternatives.empty() &&
        plan_of(alternatives.front().type).needs_placement && ctx.options.choose_base) {
      // What was reachable where the robot chose its place is not, now that it stands there:
      // the world moved a little on the way (settling by fractions of a millimetre) and a
      // marginal pose went out of reach. Choose once more, from here.
      log.record("recovery", robot.time(), {{"recovery", "choose the place again on arrival"}});
      ++ctx.retries;
      go_to_placement(d, robot, log, ctx.options);
      alternatives = resolve(d, robot.world());
      next = next_alternative(alternatives, tried, robot);
    }
    if (!next) {
      if (attempt > 0)
        log.record("event", robot.time(),
                   {{"event", "no further alternative"}, {"tried", attempt}});
      break;
    }
    if (attempt > 0) {
      ++ctx.retries;
      log.record("recovery", robot.time(),
                 {{"recovery", "next designator solution"}, {"index", attempt}});
    }
    tried.insert(alternative_key(*next));
    if (next->type == ActionType::Cutting)
      ctx.slices_before_last =
          measure_cut(out.world_start, robot.world().objects(), next->object, 0, 0).slices_made;
    out.action = *next;
    ++out.alternatives_tried;
    log.record("action", robot.time(),
               {{"event", "alternative"}, {"index", attempt}, {"resolved", next->to_json(false)}});
    try {
      out.checks = plan_of(next->type).carry_out(robot, log, ctx, *next);
      out.success = out.checks.ok;
      if (!out.success) {
        out.failure = std::string(failure_name(FailureKind::ManipulationGoalNotReached));
        out.detail = fmt::format("the world does not show the {} done: {}",
                                 action_type_name(next->type), out.checks.to_json().dump());
      }
      return;
    } catch (const Failure& f) {
      record_failure(out, f, log, robot.time());
      if (attempt + 1 >= ctx.options.max_alternatives || f.kind() == FailureKind::EpisodeTimeout)
        return;
      // What slipped out of the hand is taken up again the same way, from where it lies now.
      if (f.kind() == FailureKind::GripperClosedCompletely) tried.erase(alternative_key(*next));
      put_everything_back(robot, log, ctx);
      try {
        alternatives = resolve(d, robot.world());  // the world changed: resolve again
      } catch (const Failure& again) {
        // Nothing is left to try (a cut food may be too short to cut again): the outcome
        // keeps the failure that ended the attempt.
        log.record(
            "failure", robot.time(),
            {{"failure", again.name()}, {"detail", again.what()}, {"during", "resolving again"}});
        return;
      }
    }
  }
  if (!out.action && !alternatives.empty() && alternatives.front().type == ActionType::Navigating) {
    out.failure = std::string(failure_name(FailureKind::NavigationPoseUnreachable));
    out.detail = fmt::format(
        "none of the {} places around {} fits the base{}", alternatives.size(),
        alternatives.front().object,
        alternatives.front().navigate().sees.empty() ? "" : " and lets the head camera see it");
  } else if (!out.action) {
    out.failure = std::string(failure_name(FailureKind::ObjectUnreachable));
    out.detail = "no alternative is reachable from here";
  }
}

/// What a recovery did: nothing (it does not apply), failed (`out` says why), done, or found
/// that it is the food that no place reaches (the knife in hand; `out` says so, the knife is
/// back where it lay).
enum class Recovery { NotTried, Failed, Done, FoodOutOfReach };

/// Long food that points at the robot puts one end out of reach of the hand that must hold it
/// or cut there, wherever the robot stands at the counter. Food that the hand can take up (the
/// weisswurst, a loaf narrower than the gripper opens) is taken up and laid down where it lay,
/// turned across the robot's view, before it is cut. The verdict then judges the held food from
/// where it was laid.
Recovery turn_the_food(const Designator& d, SimulatedRobot& robot, EpisodeLog& log, Context& ctx,
                       Outcome& out) {
  std::string food;
  try {
    const std::vector<ResolvedAction> alternatives = resolve(d, robot.world());
    if (alternatives.empty()) return Recovery::NotTried;
    food = alternatives.front().object;
  } catch (const Failure&) {
    return Recovery::NotTried;
  }
  const ObjectState o = robot.world().object(food);
  if (o.held_by || !is_elongated(o.size)) return Recovery::NotTried;
  const Designator pick = validate(parse_sexpr(
      fmt::format("(an action (type picking-up) (object (an object (name {}))))", food)));
  try {
    if (resolve(pick, robot.world()).empty()) return Recovery::NotTried;
  } catch (const Failure&) {
    return Recovery::NotTried;  // no grasp for it, or it does not fit the gripper
  }
  try {
    go_to_placement(pick, robot, log, ctx.options);
  } catch (const Failure&) {
    return Recovery::NotTried;  // no place to take it up from
  }
  // Its long axis across the heading of the robot that takes it up: the nearer of the two
  // headings. Food that lies across already (within 30 degrees) is left as it is.
  const double across = yaw_of(robot.base()) + std::numbers::pi / 2;
  const double off = wrap_angle(across - yaw_of(o.pose));
  if (std::abs(std::abs(off) - std::numbers::pi / 2) > std::numbers::pi / 3)
    return Recovery::NotTried;
  const double yaw = std::abs(off) <= std::numbers::pi / 2 ? across : across + std::numbers::pi;
  log.record("recovery", robot.time(), {{"recovery", "turn the food first"}, {"object", food}});
  ++ctx.retries;
  auto failed = [&](const std::string& step, const Outcome& step_outcome) {
    out.failure = step_outcome.failure;
    out.detail = fmt::format("{} {} to turn it: {}", step, food, step_outcome.detail);
    return Recovery::Failed;
  };
  Outcome picked;
  try {
    try_alternatives(pick, robot, log, ctx, picked);
  } catch (const Failure& f) {
    record_failure(picked, f, log, robot.time());
  }
  if (!picked.success) return failed("taking up", picked);
  // Laid down where it lay.
  const auto from = ctx.picked_from.extract(food);
  const Vec3 at = (from ? from.mapped() : o.pose).translation();
  const Quat turned(Eigen::AngleAxisd(wrap_angle(yaw), Vec3::UnitZ()));
  const Designator place = validate(parse_sexpr(fmt::format(
      "(an action (type placing) (object (an object (name {}))) (location (a location (pose ({} "
      "{} {} {} {} {} {})))))",
      food, at.x(), at.y(), at.z(), turned.x(), turned.y(), turned.z(), turned.w())));
  Outcome placed;
  try {
    go_to_placement(place, robot, log, ctx.options);
    try_alternatives(place, robot, log, ctx, placed);
    robot.park_arms();
  } catch (const Failure& f) {
    record_failure(placed, f, log, robot.time());
  }
  if (!placed.success) return failed("laying down", placed);
  ctx.food_laid = robot.world().object_pose(food);
  log.record("recovery", robot.time(),
             {{"recovery", "food turned"}, {"object", food}, {"pose", to_array(*ctx.food_laid)}});
  return Recovery::Done;
}

/// The knife where it lies can be out of reach from every place that reaches the food (its
/// handle toward the robot, say: the hand would start its approach inside the robot's body).
/// Then the robot takes it up first, from a place of its own, cuts with it in hand, and lays it
/// back where it lay from that same place, the pick-up reversed. False (nothing done) when the
/// knife is already in a hand.
Recovery cut_with_the_knife_fetched(const Designator& d, SimulatedRobot& robot, EpisodeLog& log,
                                    Context& ctx, Outcome& out) {
  const std::vector<ResolvedAction> alternatives = resolve(d, robot.world());
  if (alternatives.empty() || alternatives.front().tool_held) return Recovery::NotTried;
  const std::string knife = alternatives.front().tool;
  log.record("recovery", robot.time(),
             {{"recovery", "take up the knife first"}, {"object", knife}});
  ++ctx.retries;
  // The hand the designator gives the knife (or not the holding one), else the one on the
  // knife's side takes it and the other holds the food.
  std::string arm;
  if (const auto given = d.find_symbol("arm"))
    arm = fmt::format(" (arm {})", *given);
  else if (const auto holder = d.find_symbol("holding-arm"))
    arm = *holder == "left" ? " (arm right)" : " (arm left)";
  const Designator pick = validate(parse_sexpr(
      fmt::format("(an action (type picking-up) (object (an object (name {}))){})", knife, arm)));
  try {
    go_to_placement(pick, robot, log, ctx.options);
  } catch (const Failure& f) {
    if (f.kind() != FailureKind::ObjectUnreachable) throw;
    log.record("failure", robot.time(), {{"failure", f.name()}, {"detail", f.what()}});
    return Recovery::NotTried;  // no place to take it up from either
  }
  const Pose pick_base = robot.base();
  const double pick_torso = robot.world().robot_state().joints[robot.ik().torso_index()];
  Outcome picked;
  try_alternatives(pick, robot, log, ctx, picked);
  if (!picked.success) {
    out.failure = picked.failure;
    out.detail = fmt::format("taking up {} first: {}", knife, picked.detail);
    return Recovery::Failed;
  }
  // Where it lay is out of reach from where the robot cuts: the cut keeps it in hand, and
  // this puts it back from the place it was taken up from.
  auto lay = ctx.picked_from.extract(knife);
  try {
    robot.park_arms();  // the knife in hand, clear of the counter while the robot moves
    go_to_placement(d, robot, log, ctx.options);
    try_alternatives(d, robot, log, ctx, out);
  } catch (const Failure& f) {
    record_failure(out, f, log, robot.time());
  }
  const bool food_out_of_reach =
      !out.success && out.failure == failure_name(FailureKind::ObjectUnreachable);
  if (lay) ctx.picked_from.insert(std::move(lay));
  const std::optional<Arm> hand = robot.world().object(knife).held_by;
  if (!hand) return Recovery::Done;
  try {
    robot.park_arms();
    robot.move_base(pick_base);
    robot.move_torso(pick_torso);
    put_back(robot, ctx, knife, *hand, manipulation_of(robot.world(), knife));
    log.record("recovery", robot.time(), {{"recovery", "put back"}, {"object", knife}});
  } catch (const Failure& f) {
    out.success = false;
    record_failure(out, f, log, robot.time());
    return Recovery::Failed;
  }
  return food_out_of_reach ? Recovery::FoodOutOfReach : Recovery::Done;
}

}  // namespace

Outcome perform(const Designator& action, SimulatedRobot& robot, EpisodeLog& log,
                const PerformOptions& options) {
  Outcome out;
  Context ctx{options, log, 0, {}, 0, {}};
  const double start = robot.time();
  log.record("action", start,
             {{"event", "start"}, {"designator", to_sexpr(action)}, {"seed", options.seed}});
  robot.set_watchdog(options.max_sim_time, options.max_wall_time);
  robot.begin_episode();
  out.world_start = robot.world().objects();
  std::optional<ActionType> type;
  try {
    Designator d = validate(action);
    type = parse_action_type(d.type());
    bool done = false;
    // False when no place reaches a cut (logged): the cut's recoveries follow.
    std::optional<Failure> unreachable;
    auto placed = [&] {
      try {
        go_to_placement(d, robot, log, options);
        return true;
      } catch (const Failure& f) {
        if (f.kind() != FailureKind::ObjectUnreachable || *type != ActionType::Cutting ||
            !options.choose_base)
          throw;
        log.record("failure", robot.time(), {{"failure", f.name()}, {"detail", f.what()}});
        unreachable = f;
        return false;
      }
    };
    if (plan_of(*type).needs_placement && !placed()) {
      // The knife taken up first (it may lie where no place that reaches the food reaches it
      // too); when it is the food that no place reaches, the food turned across the robot's
      // view, and the place chosen again (the knife taken up first again if need be); then the
      // food held at its middle.
      Recovery r = cut_with_the_knife_fetched(d, robot, log, ctx, out);
      bool reached = false;  // a place reaches the cut now: it is carried out as usual
      if (r == Recovery::NotTried || r == Recovery::FoodOutOfReach) {
        const Recovery turned = turn_the_food(d, robot, log, ctx, out);
        if (turned == Recovery::Done) {
          out.failure.clear(), out.detail.clear();
          reached = placed();
          if (!reached) r = cut_with_the_knife_fetched(d, robot, log, ctx, out);
        } else if (turned == Recovery::Failed) {
          r = Recovery::Failed;
        }
      }
      // Held at its middle instead of near its end, the food's far end need not be reached (a
      // loaf too wide to turn that points at the robot): fewer slices, and the place chosen
      // again, the knife taken up first again if need be. Not when no slice fits beside the
      // hand there (a short sausage): the food stays out of reach.
      const Designator middle = d.with("hold-offset", Value(0.0));
      const auto resolves = [&](const Designator& x) {
        try {
          return !resolve(x, robot.world()).empty();
        } catch (const Failure&) {
          return false;
        }
      };
      if (!reached && (r == Recovery::NotTried || r == Recovery::FoodOutOfReach) &&
          !d.has("hold-offset") && resolves(middle)) {
        log.record("recovery", robot.time(),
                   {{"recovery", "hold the food at its middle"}, {"hold_offset", 0.0}});
        ++ctx.retries;
        d = middle;
        out.failure.clear(), out.detail.clear();
        reached = placed();
        if (!reached) r = cut_with_the_knife_fetched(d, robot, log, ctx, out);
      }
      if (!reached && r == Recovery::NotTried) throw *unreachable;
      done = !reached;
    }
    if (!done) try_alternatives(d, robot, log, ctx, out);
  } catch (const Failure& f) {
    record_failure(out, f, log, robot.time());
  }
  if (out.success) out.failure.clear(), out.detail.clear();
  end_episode(robot, log, out, ctx, type);
  out.retries = ctx.retries;
  out.sim_time = robot.time() - start;
  log.record("action", robot.time(),
             {{"event", "end"},
              {"success", out.success},
              {"failure", out.failure},
              {"checks", out.checks.to_json()}});
  return out;
}

nlohmann::json Checks::to_json() const {
  nlohmann::json j = {{"ok", ok}};
  if (cut) {
    j["slices_planned"] = cut->slices_planned;
    j["strokes_through"] = cut->strokes_through;
  }
  if (cut_outcome) j.update(cut_outcome->to_json());
  if (pour_outcome) j.update(pour_outcome->to_json());
  if (pour) {
    j["tilt_reached_deg"] = pour->tilt_reached_deg;
    j["onset_angle_deg"] =
        pour->onset_deg ? nlohmann::json(std::round(*pour->onset_deg * 10) / 10) : nlohmann::json();
  }
  if (!detected.empty()) j["detected"] = detected;
  return j;
}

nlohmann::json Outcome::to_json() const {
  nlohmann::json j;
  j["action"] = action ? nlohmann::json(action_type_name(action->type)) : nlohmann::json();
  j["object"] = action ? nlohmann::json(action->object) : nlohmann::json();
  j["tool"] = action && !action->tool.empty() ? nlohmann::json(action->tool) : nlohmann::json();
  j["arm"] = action && action->arm ? nlohmann::json(arm_name(*action->arm)) : nlohmann::json();
  const PourDetails* pour = action ? std::get_if<PourDetails>(&action->details) : nullptr;
  const CutDetails* cut = action ? std::get_if<CutDetails>(&action->details) : nullptr;
  j["side"] = pour ? nlohmann::json(pour_side_name(pour->side)) : nlohmann::json();
  j["success"] = success;
  j["failure"] = failure.empty() ? nlohmann::json() : nlohmann::json(failure);
  j["detail"] = detail.empty() ? nlohmann::json() : nlohmann::json(detail);
  j["slices_planned"] = cut ? nlohmann::json(cut->slice_count) : nlohmann::json();
  j["alternatives_tried"] = alternatives_tried;
  j["retries"] = retries;
  j["checks"] = checks.to_json();
  j["sim_time_s"] = std::round(sim_time * 1e3) / 1e3;
  nlohmann::json broken = nlohmann::json::array();
  for (const Violation& v : violations)
    broken.push_back({{"object", v.object},
                      {"rule", v.rule},
                      {"moved_m", std::round(v.moved_m * 1e4) / 1e4},
                      {"turned_deg", std::round(v.turned_deg * 10) / 10},
                      {"detail", v.detail}});
  j["violations"] = broken;
  j["world"] = {{"start", world_entries(world_start)}, {"end", world_entries(world_end)}};
  return j;
}

}  // namespace cutpour
