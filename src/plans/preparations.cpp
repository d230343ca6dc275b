// What is done before an action so that it can be done, and undone after it (docs/plans.md,
// "The knife laid at an edge"): a knife lying flat where no grasp it cuts in can be made is laid
// with its handle over a counter's edge first, and back where it lay at the end.
#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

std::string pose_list(const Pose& p) {
  const std::array<double, 7> v = to_array(p);
  return fmt::format("({})", fmt::join(v, " "));
}

std::vector<double> pose_values(const Pose& p) {
  const std::array<double, 7> v = to_array(p);
  return {v.begin(), v.end()};
}

/// Takes `object` up with `grasp` (in the `arm` hand, else either) from a place that reaches it;
/// the outcome of the picking-up.
Outcome take_up(RobotInterface& robot, Context& ctx, const std::string& object,
                const std::string& grasp, std::optional<Arm> arm = std::nullopt) {
  const Designator pick = validate(parse_sexpr(
      fmt::format("(an action (type picking-up) (object (an object (name {}))) (grasp {}){})",
                  object, grasp, arm ? fmt::format(" (arm {})", arm_name(*arm)) : "")));
  Outcome picked;
  try {
    go_to_placement(pick, robot, ctx.log, ctx.options);
    try_alternatives(pick, robot, ctx, picked);
  } catch (const Failure& f) {
    record_failure(picked, f, ctx.log, robot.time());
  }
  return picked;
}

/// Lays the held `object` down at `at` (its pose) from a place that reaches it, or from
/// `from` (a base pose and torso height).
Outcome lay_down(RobotInterface& robot, Context& ctx, const std::string& object, const Pose& at,
                 const std::optional<std::pair<Pose, double>>& from = std::nullopt) {
  const Designator place = validate(parse_sexpr(
      fmt::format("(an action (type placing) (object (an object (name {}))) (location (a "
                  "location (pose {}))))",
                  object, pose_list(at))));
  Outcome placed;
  try {
    robot.park_arms();  // what the hand holds clear of the counter while the robot moves
    if (from) {
      robot.move_base(from->first);
      robot.move_torso(from->second);
    } else {
      go_to_placement(place, robot, ctx.log, ctx.options);
    }
    try_alternatives(place, robot, ctx, placed);
    robot.park_arms();
  } catch (const Failure& f) {
    record_failure(placed, f, ctx.log, robot.time());
  }
  return placed;
}

}  // namespace

std::optional<KnifeLaid> lay_the_knife_at_an_edge(const Designator& d, RobotInterface& robot,
                                                  Context& ctx) {
  const WorldState state = robot.belief().state();
  const std::optional<KnifeLaying> laying =
      knife_laying(d, WorldView(robot.belief().model(), state));
  if (!laying || laying->places.empty()) return std::nullopt;
  const std::string& knife = laying->knife;
  KnifeLaid laid{knife, laying->grasp, robot.belief().object_pose(knife)};
  events::write(ctx.log, robot.time(), events::Prepared{"lay the knife at an edge", knife});
  const Outcome picked = take_up(robot, ctx, knife, laying->grasp);
  laid.taken_from = {robot.base(), robot.torso()};
  if (picked.action) laid.arm = picked.action->arm;
  if (!picked.success) {
    put_everything_back(robot, ctx);
    throw Failure(failure_kind(picked.failure).value_or(FailureKind::ManipulationGoalNotReached),
                  fmt::format("taking up {} to lay it at an edge: {}", knife, picked.detail));
  }
  Outcome placed;
  for (const Pose& at : laying->places) {
    placed = lay_down(robot, ctx, knife, at);
    if (placed.success) {
      ctx.picked_from.erase(knife);  // it goes back where it lay at the end, not after the cut
      events::write(ctx.log, robot.time(),
                    events::Prepared{"knife laid at an edge", knife,
                                     pose_values(robot.belief().object_pose(knife)),
                                     support_of(robot.belief(), knife)});
      return laid;
    }
    if (!robot.belief().object(knife).held_by) break;  // it is out of the hand: no other place
  }
  put_everything_back(robot, ctx);
  throw Failure(failure_kind(placed.failure).value_or(FailureKind::ObjectUnreachable),
                fmt::format("{} could not be laid at any of {} places at a counter's edge: {}",
                            knife, laying->places.size(), placed.detail));
}

void lay_the_knife_back(const KnifeLaid& laid, RobotInterface& robot, Context& ctx, Outcome& out) {
  const ObjectState& knife = robot.belief().object(laid.knife);
  if (knife.held_by) return;  // the cut failed with it in hand: the verdict sees it so
  events::write(ctx.log, robot.time(), events::Prepared{"lay the knife back", laid.knife});
  ctx.picked_from.erase(laid.knife);
  // The hand that took it up where it lay lays it back there, from where it stood then.
  const Outcome picked = take_up(robot, ctx, laid.knife, laid.grasp, laid.arm);
  const Outcome placed =
      picked.success ? lay_down(robot, ctx, laid.knife, laid.where, laid.taken_from) : Outcome{};
  if (placed.success) {
    events::write(ctx.log, robot.time(),
                  events::Prepared{"knife laid back", laid.knife,
                                   pose_values(robot.belief().object_pose(laid.knife)),
                                   support_of(robot.belief(), laid.knife)});
    return;
  }
  const Outcome& failed = picked.success ? placed : picked;
  if (out.success) {
    out.success = false;
    out.failure = failed.failure;
    out.detail = fmt::format("laying {} back where it lay: {}", laid.knife, failed.detail);
  }
}

}  // namespace cutpour::steps
