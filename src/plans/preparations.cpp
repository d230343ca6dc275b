// What is done before an action so that it can be done, and undone after it (docs/plans.md,
// "The knife laid at an edge"): a knife lying flat where no grasp it cuts in can be made is laid
// with its handle over a counter's edge first, and back where it lay at the end.
#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

// Food with no board to go on that lies farther in from the counter's edge than a hand holding
// the knife level reaches (the forearm would be on the counter) is brought nearer first: a
// weisswurst cut with the small knife is reached up to 0.22 m in, not at 0.26 (docs/plans.md).
constexpr double kFoodWithinReach = 0.18;  // m from the edge to the food's centre
constexpr double kFoodBroughtTo = 0.14;

/// The cutting board nearest `food`; none when it lies on one already.
std::optional<std::string> board_for(const World& w, const ObjectState& food) {
  std::optional<std::string> best;
  double nearest = INFINITY;
  for (const ObjectState& o : w.objects()) {
    if (!w.knowledge().is_a(o.type, "cutting-board") || o.held_by) continue;
    if (support_of(w, food.name) == o.name) return std::nullopt;  // on a board already
    const double d = translation_distance(o.pose, food.pose);
    if (d < nearest) nearest = d, best = o.name;
  }
  return best;
}

/// Puts the held knife back into the slot it was drawn out of, from where it was taken up: the
/// taking up reversed (a placing puts things on tops, not into slots).
Outcome into_its_slot(RobotInterface& robot, Context& ctx, const KnifeLaid& laid) {
  Outcome placed;
  try {
    robot.park_arms();
    robot.move_base(laid.taken_from.first);
    robot.move_torso(laid.taken_from.second);
    const std::optional<Arm> hand = robot.belief().object(laid.knife).held_by;
    ctx.picked_from[laid.knife] = laid.where;
    placed.success = hand && put_back(robot, ctx, laid.knife, *hand,
                                      manipulation_of(robot.belief(), laid.knife));
    robot.park_arms();
  } catch (const Failure& f) {
    record_failure(placed, f, ctx.log, robot.time());
  }
  ctx.picked_from.erase(laid.knife);
  return placed;
}

}  // namespace

void put_the_food_where_it_is_cut(const Designator& d, RobotInterface& robot, Context& ctx) {
  const World& w = robot.belief();
  std::vector<ObjectState> foods;
  try {
    foods = matching_objects(d.designator("object"), w);
  } catch (const InputError&) {
    return;  // resolving names it
  }
  if (foods.empty() || foods.front().held_by) return;
  const ObjectState food = foods.front();
  const std::optional<std::string> board =
      w.knowledge().has("cutting-board") ? board_for(w, food) : std::nullopt;
  std::optional<Pose> nearer;
  if (!board) {
    nearer = nearer_place(w, food.name, kFoodWithinReach, kFoodBroughtTo);
    if (!nearer) return;  // on a board already, or near enough the edge
  }
  try {
    resolve(picking_up(food.name, ""), w);
  } catch (const Failure& f) {
    // A loaf wider than the gripper opens: cut where it lies, the result's cut_on says so.
    events::write(ctx.log, robot.time(),
                  events::Prepared{fmt::format("cut where it lies: {}", f.what()), food.name});
    return;
  }
  const auto [step, done] =
      board ? std::pair{"put the food on the board", "food put on the board"}
            : std::pair{"bring the food nearer the edge", "food brought nearer the edge"};
  events::write(ctx.log, robot.time(), events::Prepared{step, food.name});
  if (!take_up(robot, ctx, food.name, "").success) {
    put_everything_back(robot, ctx);
    return;  // the cut goes on where it lies
  }
  const Outcome placed = lay_down(robot, ctx, food.name,
                                  board ? fmt::format("(on (an object (name {})))", *board)
                                        : fmt::format("(pose {})", pose_list(*nearer)));
  if (!placed.success) {
    put_everything_back(robot, ctx);
    return;
  }
  ctx.picked_from.erase(food.name);
  ctx.food_laid = w.object_pose(food.name);
  ctx.food_laid_on = support_of(w, food.name);
  events::write(
      ctx.log, robot.time(),
      events::Prepared{done, food.name, pose_values(*ctx.food_laid), support_of(w, food.name)});
}

std::optional<KnifeLaid> lay_the_knife_at_an_edge(const Designator& d, RobotInterface& robot,
                                                  Context& ctx) {
  const std::optional<KnifeLaying> laying = knife_laying(d, robot.belief());
  if (!laying || laying->places.empty()) return std::nullopt;
  const std::string& knife = laying->knife;
  KnifeLaid laid{knife, laying->grasps.front(), robot.belief().object_pose(knife)};
  events::write(ctx.log, robot.time(), events::Prepared{"lay the knife at an edge", knife});
  // Lying far in, the handle may be out of reach where the blade is not: the next grasp is
  // tried while no place reached the last one (nothing was carried out).
  Outcome picked;
  for (const std::string& grasp : laying->grasps) {
    picked = take_up(robot, ctx, knife, grasp);
    if (picked.success || picked.action) break;
  }
  laid.taken_from = {robot.base(), robot.torso()};
  if (picked.action) laid.arm = picked.action->arm, laid.grasp = picked.action->grasp;
  if (!picked.success) {
    put_everything_back(robot, ctx);
    throw Failure(failure_kind(picked.failure).value_or(FailureKind::ManipulationGoalNotReached),
                  fmt::format("taking up {} to lay it at an edge: {}", knife, picked.detail));
  }
  Outcome placed;
  for (const Pose& at : laying->places) {
    placed = lay_down(robot, ctx, knife, fmt::format("(pose {})", pose_list(at)));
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
      !picked.success ? Outcome{}
      : standing_in(robot.belief().objects(), knife, laid.where)
          ? into_its_slot(robot, ctx, laid)
          : lay_down(robot, ctx, laid.knife, fmt::format("(pose {})", pose_list(laid.where)),
                     laid.taken_from);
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
