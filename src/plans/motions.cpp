// The motions every plan is made of: a phase's arm motion with its collision rule, retries of a
// motion that ends short, the atomic actions called typed, parking.
#include <algorithm>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "steps.hpp"

namespace cutpour::steps {

const TrajectorySegment& segment(const ResolvedAction& a, Phase phase, SegmentRole role,
                                 std::optional<Arm> arm) {
  const TrajectorySegment* s = a.segment(phase, role, arm);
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

const Manipulation& manipulation_of(const World& w, const std::string& object) {
  return w.knowledge().type(w.object(object).type).manipulation;
}

/// Free moves into a pre-pose or a pour's approach touch nothing; a grasp and a lift may touch
/// the object and what it rests on, a hold and the knife's strokes the food and its support, a
/// placing and the retreat from it the object, the surfaces below the hand and below the object
/// and any object below, the pour's
/// tilt and retract the target. Everything else is avoided (CollisionMode::AvoidAll).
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
      // A knife laid with its handle over a counter's edge is held beyond the edge.
      if (w.has_object(o) && w.object(o).held_by)
        r.may_touch.push_back(surface_below(s.poses.back() * w.object(o).link_T_object));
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

/// When a motion ends short of its goal (no IK solution found, the goal not reached: what an IK
/// service or a controller does now and then) it is tried again from where the arm is, at most
/// PlanParams::motion_retries times (the thesis' per-step retries; the recovery table's motion
/// row), each retry logged. A motion that fails the same way every time costs only its planning
/// again.
void with_retries(RobotInterface& robot, Context& ctx, const std::string& label,
                  const std::function<void()>& motion) {
  for (int attempt = 1;; ++attempt) {
    try {
      motion();
      return;
    } catch (const Failure& f) {
      const RecoveryRule* rule = recovery_for(RecoveryStage::Motion, std::nullopt, f.kind());
      if (!rule || attempt > ctx.options.plan.motion_retries) throw;
      ++ctx.retries;
      events::Recovery r{std::string(rule->name)};
      r.motion = label, r.attempt = attempt + 1, r.after = f.what();
      events::write(ctx.log, robot.time(), r);
    }
  }
}

namespace {

void move_arm(RobotInterface& robot, Context& ctx, Arm arm, const std::vector<Pose>& poses,
              const ArmMoveRequest& r) {
  with_retries(robot, ctx, r.label, [&] { robot.move_arm(arm, poses, r); });
}

}  // namespace

std::vector<Move> planned_moves(const World& w, const ResolvedAction& a) {
  std::vector<Move> moves;
  const TrajectorySegment* down = a.segment(Phase::SliceDown);
  const CutDetails* cut = std::get_if<CutDetails>(&a.details);
  for (const TrajectorySegment& s : a.segments) {
    if (s.phase == Phase::SliceDown) continue;
    ArmMoveRequest r = request_for(w, s);
    if (s.phase == Phase::SliceUp && down) {
      for (size_t k = 0; k < s.poses.size(); ++k) {
        r.straight = k > 0;
        moves.push_back({s.arm, Phase::SliceUp, r, {s.poses[k]}, s.object, s.role});
        r.straight = true;
        std::vector<Pose> through =
            stroke_down(s.poses[k], down->poses[k], cut ? cut->saw : SawStroke{});
        through.push_back(s.poses[k]);
        moves.push_back({s.arm, Phase::SliceDown, r, through, s.object, s.role});
      }
      continue;
    }
    moves.push_back({s.arm, s.phase, r, s.poses, s.object, s.role});
  }
  return moves;
}

std::vector<Pose> straight_legs_after(const std::vector<Move>& moves, size_t i) {
  std::vector<Pose> legs;
  for (size_t j = i + 1; j < moves.size(); ++j) {
    if (moves[j].arm != moves[i].arm) continue;
    if (!moves[j].request.straight) break;
    legs.insert(legs.end(), moves[j].poses.begin(), moves[j].poses.end());
  }
  return legs;
}

void run_segment(RobotInterface& robot, Context& ctx, const TrajectorySegment& s,
                 const std::vector<Pose>& then) {
  ArmMoveRequest r = request_for(robot.belief(), s);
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

void run_segment(RobotInterface& robot, Context& ctx, const ResolvedAction& a, Phase phase,
                 SegmentRole role, std::optional<Arm> arm) {
  const TrajectorySegment& s = segment(a, phase, role, arm);
  std::vector<Pose> then;
  if (!request_for(robot.belief(), s).straight) {
    const std::vector<Move> moves = planned_moves(robot.belief(), a);
    for (size_t i = 0; i < moves.size(); ++i)
      if (moves[i].phase == phase && moves[i].role == role && moves[i].arm == s.arm) {
        then = straight_legs_after(moves, i);
        break;
      }
  }
  run_segment(robot, ctx, s, then);
}

AtomicMotion AtomicMotion::of(const ResolvedAction& atomic) {
  AtomicMotion m{atomic.type, {}, {}, atomic.atomic().collision};
  for (const TrajectorySegment& s : atomic.segments)
    (s.arm == Arm::Left ? m.left : m.right) = s.poses;
  return m;
}

/// Each arm with poses goes through them, both arms together pose by pose when both have poses.
/// An arm's first pose is reached by a free move (if `free_first`, or by default unless the hand
/// is within PlanParams::nearby of it), the rest in straight lines, in the motion's collision mode.
void move_arms_in_sequence(RobotInterface& robot, Context& ctx, const AtomicMotion& motion,
                           const AtomicRule& rule) {
  const std::string label(action_type_name(motion.type));
  std::vector<Pose> rest[2] = {motion.left, motion.right};
  for (Arm arm : {Arm::Left, Arm::Right}) {
    std::vector<Pose>& poses = rest[static_cast<int>(arm)];
    if (poses.empty()) continue;
    const Pose now = robot.belief().link_pose(tool_frame(robot.belief(), arm));
    const bool near = translation_distance(now, poses.front()) < ctx.options.plan.nearby &&
                      rotation_distance(now, poses.front()) < 0.3;
    if (rule.free_first.value_or(!near)) {
      ArmMoveRequest free{label, motion.collision, false, rule.may_touch};
      free.then.assign(poses.begin() + 1, poses.end());
      free.then.insert(free.then.end(), rule.then.begin(), rule.then.end());
      move_arm(robot, ctx, arm, {poses.front()}, free);
      poses.erase(poses.begin());
    }
  }
  if (!rest[0].empty() || !rest[1].empty())
    with_retries(robot, ctx, label, [&] {
      ArmMoveRequest straight{label, motion.collision, true, rule.may_touch};
      straight.free_if_jump = rule.free_if_jump;
      robot.move_arms(rest[0], rest[1], straight);
    });
  events::write(ctx.log, robot.time(), events::MoveArmsInSequence{label});
}

void atomic_motion(RobotInterface& robot, Context& ctx, ActionType type,
                   const TrajectorySegment& phase, bool free_first, const std::vector<Pose>& then) {
  const ArmMoveRequest rule = request_for(robot.belief(), phase);
  AtomicMotion m{type, {}, {}, rule.collision};
  std::vector<Pose>& poses = phase.arm == Arm::Left ? m.left : m.right;
  for (const Pose& p : phase.poses) {
    const std::array<double, 7> carried = to_array(p);
    poses.push_back(make_pose(Vec3(carried[0], carried[1], carried[2]),
                              Quat(carried[6], carried[3], carried[4], carried[5])));
  }
  move_arms_in_sequence(robot, ctx, m, {free_first, rule.may_touch, then, rule.free_if_jump});
}

std::optional<Failure> try_park(RobotInterface& robot, EpisodeLog& log, const std::string& during,
                                std::optional<Arm> only) {
  try {
    robot.park_arms(only);
    return std::nullopt;
  } catch (const Failure& f) {
    log_failure(log, robot.time(), f, during);
    return f;
  }
}

}  // namespace cutpour::steps
