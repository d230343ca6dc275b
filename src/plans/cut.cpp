// The cut (docs/plans.md, "Cutting"): the knife taken up (or in hand), the food held, a stroke
// per slice down through the food and back up, the food let go and the knife put back. The robot
// finds what each stroke did; the slices are counted in the world at the end (measure_cut).
#include <algorithm>
#include <cmath>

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

/// Stroke k: over the cut, down through the food, back up. Returns whether it went through.
bool stroke(RobotInterface& robot, Context& ctx, const ResolvedAction& a, const Strokes& s,
            size_t k, const std::vector<Pose>& first_legs) {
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
  robot.begin_stroke(a.tool, a.object);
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
      robot.end_stroke(*a.arm, a.tool, a.object, a.cut().holding_arm, ctx.options.plan.cut_through);
  events::write(
      ctx.log, robot.time(),
      events::Slice{static_cast<int>(k + 1), r.knife_in_hand, r.piece,
                    std::round(r.edge_over_bottom * 1e5) / 1e5, std::round(r.uncovered * 1e5) / 1e5,
                    r.through ? std::optional(r.slice) : std::nullopt});
  atomic_motion(robot, ctx, ActionType::Retracting, over);
  robot.end_strokes(a.tool, a.object);
  return r.through;
}

}  // namespace

Checks cut(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  const World& w = robot.belief();
  const CutDetails& cd = a.cut();
  const Arm arm = *a.arm, holder = cd.holding_arm;
  Strokes s{segment(a, Phase::SliceUp), segment(a, Phase::SliceDown)};
  if (!a.tool_held) take_up_knife(robot, ctx, a, s);
  detect_with_retries(robot, ctx, {std::nullopt, a.object}, w.object_pose(a.object).translation());
  hold_food(robot, ctx, a, holder, cd.hold, cd.hold_opening);
  Checks checks;
  checks.cut = Checks::Cut{static_cast<int>(s.up.poses.size()), 0};
  const std::vector<Pose> first_legs = legs_after_first_approach(w, a, s);
  try {
    for (size_t k = 0; k < s.up.poses.size(); ++k)
      if (stroke(robot, ctx, a, s, k, first_legs)) ++checks.cut->strokes_through;
  } catch (const Failure&) {
    // What comes next (a recovery, another alternative) starts with the food let go: a hand
    // holding it would drag it along.
    if (robot.belief().has_object(a.object) && robot.belief().object(a.object).held_by == holder)
      robot.open_gripper(holder, std::max(cd.hold_opening, 0.05));
    throw;
  }
  // Let go of the food first, so that the knife can go back across the table.
  robot.open_gripper(holder, std::max(cd.hold_opening, 0.05));
  run_segment(robot, ctx, a, Phase::Release);
  robot.park_arms(holder);
  robot.park_arms(arm);  // up and away from the food first when the direct way touches it
  put_back(robot, ctx, a.tool, arm, manipulation_of(w, a.tool));
  robot.park_arms();
  checks.ok = checks.cut->strokes_through == checks.cut->slices_planned;
  return checks;
}

}  // namespace cutpour::steps
