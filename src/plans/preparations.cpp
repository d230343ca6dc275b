// What is done before an action so that it can be done, and undone after it (docs/plans.md,
// "The knife laid at an edge"): a knife lying flat where no grasp it cuts in can be made is laid
// with its handle over a counter's edge first, and back where it lay at the end.
#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

/// True when every corner of `o`'s box lies over `support`'s seen from above.
bool lies_within(const ObjectState& o, const ObjectState& support) {
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    if (footprint_margin(support, o.pose * corner.cwiseProduct(o.size)) < 0) return false;
  }
  return true;
}

/// Whether food of footprint `food` fits on a board's top lying along one of its sides.
bool fits_on(const Vec3& food, const Vec3& board) {
  const double long_food = std::max(food.x(), food.y()), short_food = std::min(food.x(), food.y());
  return long_food <= std::max(board.x(), board.y()) &&
         short_food <= std::min(board.x(), board.y());
}

/// The cutting board nearest `food` of those it fits on; none when it lies on one already, all of
/// it over the board (a loaf lying across a board narrower than it is long is put on it again:
/// the end slices would fall off the board's edge). Food longer than every board (a baguette) is
/// cut where it lies.
std::optional<std::string> board_for(const World& w, const ObjectState& food) {
  std::optional<std::string> best;
  double nearest = INFINITY;
  for (const ObjectState& o : w.objects()) {
    if (!w.knowledge().is_a(o.type, "cutting-board") || o.held_by) continue;
    if (!fits_on(food.size, o.size)) continue;
    if (support_of(w, food.name) == o.name)
      return lies_within(food, o) ? std::nullopt : std::optional(o.name);
    const double d = translation_distance(o.pose, food.pose);
    if (d < nearest) nearest = d, best = o.name;
  }
  return best;
}

/// A board of the kitchen when there are boards and `food` fits on none of them.
std::optional<ObjectState> board_too_small(const World& w, const ObjectState& food) {
  std::optional<ObjectState> small;
  for (const ObjectState& o : w.objects()) {
    if (!w.knowledge().is_a(o.type, "cutting-board")) continue;
    if (fits_on(food.size, o.size)) return std::nullopt;
    small = o;
  }
  return small;
}

/// Puts the held knife back into the slot it was drawn out of, from where it was taken up: the
/// taking up reversed (a placing puts things on tops, not into slots).
Outcome into_its_slot(RobotInterface& robot, Context& ctx, const KnifeLaid& laid) {
  Outcome placed;
  try {
    robot.park_arms();
    // The torso first: at another height the parked knife may meet the block on the way.
    robot.move_torso(laid.taken_from.second);
    robot.move_base(laid.taken_from.first);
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

/// One push, as a hold is made: a free move above the food and down beside it (the post's hand
/// first, when it has one), then straight legs that may touch it and what it lies on, the push
/// itself slowly (the food slides, it is not struck); a push stopped short (logged) ends going up
/// out of it. False when a hand could not come down beside the food (nothing moved; the hands are
/// parked again). @throws Failure object-unreachable when no place reaches it (nothing moved),
/// else a motion's failure that leaves the hand where it is.
bool push_once(RobotInterface& robot, Context& ctx, const std::string& food, const FoodPush& push) {
  constexpr double kPushSpeed = 0.1;  // m/s
  ResolvedAction motions;
  motions.type = ActionType::Holding;
  motions.object = food;
  motions.arm = push.arm;
  const std::vector<Pose>& p = push.poses;
  const std::vector<Pose> way(p.begin() + 2, p.end() - 1);
  motions.segments = {{"pre-push", push.arm, {p[0], p[1]}, Phase::PreHold, food},
                      {"push", push.arm, way, Phase::Hold, food},
                      {"push-up", push.arm, {p.back()}, Phase::Release, food}};
  const Arm other = other_arm(push.arm);
  const bool posted = !push.post.empty();
  const TrajectorySegment post{"post", other, push.post, Phase::PreHold, food},
      post_up{
          "post-up", other, {posted ? push.post.front() : Pose::Identity()}, Phase::Release, food};
  if (posted) motions.segments.insert(motions.segments.end(), {post, post_up});
  go_to_placement(motions, robot, ctx.log, ctx.options);
  const ArmMoveRequest straight_up{
      .label = "push-up", .collision = CollisionMode::AllowAll, .may_touch = {}};
  bool post_down = false;
  try {
    if (posted) {
      robot.open_gripper(other, 0.0);
      run_segment(robot, ctx, post, {});
      post_down = true;
    }
    robot.open_gripper(push.arm, 0.0);
    run_segment(robot, ctx, motions, Phase::PreHold);
  } catch (const Failure& f) {
    // The pushing hand away first: the post's straight way up can pass where that arm is.
    log_failure(ctx.log, robot.time(), f);
    robot.park_arms(push.arm);
    if (post_down) robot.move_arm(other, {push.post.front()}, straight_up);
    robot.park_arms();
    return false;
  }
  ArmMoveRequest slowly = request_for(robot.belief(), motions.segments[1]);
  double length = 0;
  for (size_t i = 1; i + 2 < p.size(); ++i) length += translation_distance(p[i], p[i + 1]);
  slowly.pace = length / kPushSpeed;
  try {
    with_retries(robot, ctx, slowly.label, [&] { robot.move_arm(push.arm, way, slowly); });
    run_segment(robot, ctx, motions, Phase::Release);
    if (posted) run_segment(robot, ctx, post_up, {});
  } catch (const Failure& f) {
    // The food, pushed, came against the arm (it moves where no projection saw it): the hands
    // go straight up out of it, whatever they touch on the way (a failure here is thrown).
    log_failure(ctx.log, robot.time(), f);
    robot.move_arm(push.arm, {p.back()}, straight_up);
    if (posted) robot.move_arm(other, {push.post.front()}, straight_up);
  }
  robot.park_arms();
  events::write(ctx.log, robot.time(),
                events::Prepared{push.turns ? "food pushed round" : "food pushed nearer", food,
                                 pose_values(robot.belief().object_pose(food)),
                                 support_of(robot.belief(), food)});
  return true;
}

}  // namespace

int push_the_food(RobotInterface& robot, Context& ctx, const std::string& food,
                  double along_enough_deg) {
  constexpr int kPushes = 10;
  int pushes = 0;
  std::optional<Vec3> edge_in;  // toward the edge of the first push, not another it comes near
  // It is judged (and cut) where the last push left it.
  const auto end_pushing = [&] {
    if (pushes > 0) {
      ctx.food_laid = robot.belief().object_pose(food);
      ctx.food_laid_on = support_of(robot.belief(), food);
    }
    return pushes;
  };
  for (bool pushed = true; pushed && pushes < kPushes;) {
    pushed = false;
    // The first of the ways to push it that a place reaches.
    for (const FoodPush& push : food_pushes(robot.belief(), food, along_enough_deg,
                                            kFoodWithinReach, kFoodBroughtTo, edge_in)) {
      try {
        if (!push_once(robot, ctx, food, push)) continue;
        pushed = true, edge_in = push.edge_in, ++pushes;
        break;
      } catch (const Failure& f) {
        log_failure(ctx.log, robot.time(), f);
        if (f.kind() != FailureKind::ObjectUnreachable) return end_pushing();
      }
    }
  }
  return end_pushing();
}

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
  const std::optional<ObjectState> small = board ? std::nullopt : board_too_small(w, food);
  if (small)
    events::write(ctx.log, robot.time(),
                  events::Prepared{fmt::format("no board holds it: {} ({} by {} m) is larger than "
                                               "{} ({} by {} m)",
                                               food.name, food.size.x(), food.size.y(), small->name,
                                               small->size.x(), small->size.y()),
                                   food.name});
  std::optional<Pose> nearer, off_board;
  if (!board) {
    nearer = nearer_place(w, food.name, kFoodWithinReach, kFoodBroughtTo);
    if (!nearer) off_board = off_board_place(w, food.name, kFoodBroughtTo);
    if (off_board) nearer = off_board;
    const std::string support = support_of(w, food.name);
    if (!nearer && small && w.has_object(support) &&
        w.knowledge().is_a(w.object(support).type, "cutting-board"))
      events::write(
          ctx.log, robot.time(),
          events::Prepared{fmt::format("no place on the counter beside {} is free for it", support),
                           food.name});
    if (!nearer) return;  // on a board already, or near enough the edge
  }
  try {
    resolve(picking_up(food.name, ""), w);
  } catch (const Failure& f) {
    // A loaf wider than the gripper opens: cut where it lies, the result's cut_on says so;
    // pushed nearer the edge first when it lies far in.
    events::write(ctx.log, robot.time(),
                  events::Prepared{fmt::format("cut where it lies: {}", f.what()), food.name});
    if (!food_pushes(w, food.name, 90, kFoodWithinReach, kFoodBroughtTo).empty()) {
      events::write(ctx.log, robot.time(),
                    events::Prepared{"push the food nearer the edge", food.name});
      push_the_food(robot, ctx, food.name, 90);
    }
    return;
  }
  const auto [step, done] =
      board       ? std::pair{"put the food on the board", "food put on the board"}
      : off_board ? std::pair{"take the food off the board too short for it",
                              "food laid on the counter beside the board"}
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
      ctx.laid_by_hand.insert(knife);
      laid.at_edge = robot.belief().object_pose(knife);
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
  Outcome placed = !picked.success ? Outcome{}
                   : standing_in(robot.belief().objects(), knife, laid.where)
                       ? into_its_slot(robot, ctx, laid)
                       : lay_down(robot, ctx, laid.knife,
                                  fmt::format("(pose {})", pose_list(laid.where)), laid.taken_from);
  // Where it lay is out of reach now (the cut's slices lie in the way, say): it stays where it
  // was cut from, at the edge, and the event says so.
  const bool at_edge = !placed.success && robot.belief().object(laid.knife).held_by;
  if (at_edge)
    placed = lay_down(robot, ctx, laid.knife, fmt::format("(pose {})", pose_list(laid.at_edge)));
  if (placed.success) {
    events::write(ctx.log, robot.time(),
                  events::Prepared{at_edge ? "knife laid back at the edge" : "knife laid back",
                                   laid.knife, pose_values(robot.belief().object_pose(laid.knife)),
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
