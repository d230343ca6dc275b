// The cut (docs/plans.md, "Cutting"): the knife taken up (or in hand), the food held, a stroke
// per slice down through the food and back up, the food let go and the knife put back. The robot
// finds what each stroke did; the slices are counted in the world at the end (measure_cut). A
// round food is quartered by halving it and then each half where it has come to rest.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"

#include "cutpour/robot/arm_motion.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

/// The stroke poses over and through the food, as planned.
struct Strokes {
  TrajectorySegment up, down;
};

/// Takes up the knife. The strokes were planned for the knife as the grasp knowledge holds it;
/// the fingers closing may have moved it in the hand, so the gripper goes where the blade then
/// reaches the planned places: the strokes corrected.
void take_up_knife(RobotInterface& robot, Context& ctx, const ResolvedAction& a, Strokes& s) {
  const World& w = robot.belief();
  const Arm arm = *a.arm;
  // A knife the robot laid at an edge itself may be hidden from where it cuts (behind a knife
  // block): it lies where it was let go of.
  if (ctx.laid_by_hand.contains(a.tool) && !in_view(robot, a.tool))
    events::write(ctx.log, robot.time(),
                  events::Prepared{"the knife lies where it was laid, out of view", a.tool});
  else
    detect_with_retries(robot, ctx, {std::nullopt, a.tool}, w.object_pose(a.tool).translation());
  pick_up(robot, ctx, a, a.tool, SegmentRole::Tool, arm);
  const Pose planned =
      segment(a, Phase::Grasp, SegmentRole::Tool).poses.back().inverse() * ctx.picked_from[a.tool];
  const Pose held = w.link_pose(tool_frame(w, arm)).inverse() * w.object_pose(a.tool);
  const Pose correction = planned * held.inverse();
  for (TrajectorySegment* seg : {&s.up, &s.down})
    for (Pose& p : seg->poses) p = p * correction;
  events::write(ctx.log, robot.time(),
                events::KnifeInHand{std::round(translation_distance(planned, held) * 1e5) / 1e5});
  robot.park_arms(arm);
}

/// What the knife does after its first approach (down, up, over to the next cut), for that free
/// move to end where all of it can be followed: the plan's moves with the corrected strokes.
std::vector<Pose> legs_after_first_approach(const World& w, const ResolvedAction& a,
                                            const Strokes& s) {
  ResolvedAction corrected = a;
  for (TrajectorySegment& seg : corrected.segments)
    if (seg.phase == Phase::SliceUp)
      seg.poses = s.up.poses;
    else if (seg.phase == Phase::SliceDown)
      seg.poses = s.down.poses;
  const std::vector<Move> moves = planned_moves(w, corrected);
  const auto first_stroke = std::find_if(moves.begin(), moves.end(),
                                         [](const Move& m) { return m.phase == Phase::SliceUp; });
  return straight_legs_after(moves, static_cast<size_t>(first_stroke - moves.begin()));
}

/// Stroke k: over the cut, down through `food` (the whole whose pieces the blade may be in),
/// back up. Returns whether it went through.
bool stroke(RobotInterface& robot, Context& ctx, const ResolvedAction& a, const std::string& food,
            const Strokes& s, size_t k, const std::vector<Pose>& first_legs) {
  TrajectorySegment over = s.up, through = s.down;
  over.poses = {s.up.poses[k]};
  through.poses = stroke_down(s.up.poses[k], s.down.poses[k], a.cut().saw);
  // The way to the pose over the cut touches nothing: the knife, let touch the food there,
  // could sweep through the loaf's end and push it along (campaign trial 850: 4.3 cm).
  TrajectorySegment to_over = over;
  to_over.phase = Phase::Approach;
  try {
    atomic_motion(robot, ctx, ActionType::Approaching, to_over, k == 0,
                  k == 0 ? first_legs : std::vector<Pose>{});
  } catch (const JointJump& f) {
    // After a saw's passes the arm may be on another branch of its IK than the straight way to
    // the next cut needs: it goes there by a free move, touching nothing.
    if (k == 0) throw;
    events::write(ctx.log, robot.time(),
                  events::Recovery{.recovery = "a free move instead of the straight line",
                                   .motion = to_over.label,
                                   .after = f.what()});
    atomic_motion(robot, ctx, ActionType::Approaching, to_over, true);
  }
  robot.begin_stroke(a.tool, food);
  try {
    atomic_motion(robot, ctx, ActionType::Slicing, through);
  } catch (const Failure& f) {
    // A saw's passes may take the wrist where its joints jump (or out of reach) when the knife
    // is held otherwise than planned: the stroke goes straight down from where the arm is.
    const bool kinematic = f.kind() == FailureKind::ManipulationGoalNotReached ||
                           f.kind() == FailureKind::ManipulationPoseUnreachable;
    if (through.poses.size() == 1 || !kinematic) throw;
    ++ctx.retries;
    events::write(ctx.log, robot.time(),
                  events::Recovery{.recovery = "pressed instead of sawing",
                                   .motion = through.label,
                                   .after = f.what(),
                                   .index = static_cast<int>(k + 1)});
    through.poses = {s.down.poses[k]};
    atomic_motion(robot, ctx, ActionType::Slicing, through);
  }
  const StrokeResult r =
      robot.end_stroke(*a.arm, a.tool, food, a.cut().holding_arm, ctx.options.plan.cut_through);
  events::write(
      ctx.log, robot.time(),
      events::Slice{static_cast<int>(k + 1), r.knife_in_hand, r.piece,
                    std::round(r.edge_over_bottom * 1e5) / 1e5, std::round(r.uncovered * 1e5) / 1e5,
                    r.through ? std::optional(r.slice) : std::nullopt});
  atomic_motion(robot, ctx, ActionType::Retracting, over);
  robot.end_strokes(a.tool, food);
  return r.through;
}

/// The cuts of `a` through `food`'s pieces: the knife taken up unless it is in the hand, the
/// food held, every stroke, the food let go; the knife stays in the hand. Adds the strokes
/// planned and those that went through to `done`.
void cut_once(RobotInterface& robot, Context& ctx, const ResolvedAction& a, const std::string& food,
              Checks::Cut& done) {
  const World& w = robot.belief();
  const CutDetails& cd = a.cut();
  const Arm holder = cd.holding_arm;
  Strokes s{segment(a, Phase::SliceUp), segment(a, Phase::SliceDown)};
  if (!a.tool_held) take_up_knife(robot, ctx, a, s);
  detect_with_retries(robot, ctx, {std::nullopt, a.object}, w.object_pose(a.object).translation());
  const bool held = cd.hold != HoldMode::None;
  if (held) hold_food(robot, ctx, a, holder, cd.hold, cd.hold_opening);
  done.slices_planned += static_cast<int>(s.up.poses.size());
  const std::vector<Pose> first_legs = legs_after_first_approach(w, a, s);
  try {
    for (size_t k = 0; k < s.up.poses.size(); ++k)
      if (stroke(robot, ctx, a, food, s, k, first_legs)) ++done.strokes_through;
  } catch (const Failure&) {
    // What comes next (a recovery, another alternative) starts with the food let go: a hand
    // holding it would drag it along.
    if (robot.belief().has_object(a.object) && robot.belief().object(a.object).held_by == holder)
      robot.open_gripper(holder, std::max(cd.hold_opening, 0.05));
    throw;
  }
  if (!held) return;
  // Let go of the food first, so that the knife can go back across the table.
  robot.open_gripper(holder, std::max(cd.hold_opening, 0.05));
  run_segment(robot, ctx, a, Phase::Release);
  robot.park_arms(holder);
}

/// Halving `half` where it lies, with the knife in the hand that cut the whole and the same
/// hand holding: resolved from the world as it is now, the first alternative reachable from
/// where the robot stands, or else from a place chosen for it (the knife in the hand).
ResolvedAction halving_of(RobotInterface& robot, Context& ctx, const ResolvedAction& whole,
                          const std::string& half) {
  const Designator d = validate(parse_sexpr(fmt::format(
      "(an action (type cutting) (object (an object (name {}))) (technique halving) (arm {}) "
      "(holding-arm {}))",
      half, arm_name(*whole.arm), arm_name(whole.cut().holding_arm))));
  const auto reachable_here = [&]() -> std::optional<ResolvedAction> {
    Projection projection(robot.belief());
    for (const ResolvedAction& a : resolve(d, robot.belief()))
      if (a.tool == whole.tool && projection.reachable(a, robot.torso())) return a;
    return std::nullopt;
  };
  if (std::optional<ResolvedAction> a = reachable_here()) return *a;
  if (ctx.options.choose_base) {
    go_to_placement(d, robot, ctx.log, ctx.options);
    if (std::optional<ResolvedAction> a = reachable_here()) return *a;
  }
  throw Failure(FailureKind::ObjectUnreachable,
                fmt::format("{}, a half of {}, cannot be halved again from where the robot stands",
                            half, whole.object));
}

}  // namespace

Checks cut(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  const World& w = robot.belief();
  const Arm arm = *a.arm;
  Checks checks;
  checks.cut = Checks::Cut{0, 0};
  const auto pieces = [&] {  // the food and the slices cut from it
    std::vector<std::string> out;
    for (const ObjectState& o : w.objects())
      if (o.name == a.object || o.name.starts_with(a.object + "-slice-")) out.push_back(o.name);
    return out;
  };
  const std::vector<std::string> before = pieces();
  cut_once(robot, ctx, a, a.object, *checks.cut);
  if (a.cut().halves_again && checks.cut->strokes_through > 0) {
    // Quartering a round food: each half where it came to rest (cut face up), the free one
    // (the new piece) first; the wedges are named as slices of the whole.
    std::vector<std::string> halves;
    for (const std::string& p : pieces())
      if (std::find(before.begin(), before.end(), p) == before.end()) halves.push_back(p);
    halves.push_back(a.object);
    for (const std::string& half : halves) {
      robot.park_arms(arm);
      events::write(ctx.log, robot.time(),
                    events::Prepared{"halving a half where it lies, cut face up", half});
      const ResolvedAction again = halving_of(robot, ctx, a, half);
      cut_once(robot, ctx, again, a.object, *checks.cut);
    }
  }
  robot.park_arms(arm);  // up and away from the food first when the direct way touches it
  put_back(robot, ctx, a.tool, arm, manipulation_of(w, a.tool));
  robot.park_arms();
  checks.ok = checks.cut->strokes_through == a.cut().cuts_in_all();
  return checks;
}

}  // namespace cutpour::steps
