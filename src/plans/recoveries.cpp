// The recoveries (docs/plans.md, "Recovery"): the recovery table, and what each of its
// recoveries does that is not a retry in place (those are where they happen: motions.cpp,
// handling.cpp, pour.cpp, perform.cpp).
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour {

const std::vector<RecoveryRule>& recovery_table() {
  using A = RecoveryAction;
  using F = FailureKind;
  using S = RecoveryStage;
  static const std::vector<RecoveryRule> table{
      {S::Motion,
       {},
       {F::ManipulationPoseUnreachable, F::ManipulationGoalNotReached},
       {},
       A::RetryMotion,
       "retry the motion"},
      {S::Detection,
       {},
       {},
       {},
       A::DetectFromAnotherHeight,
       "detect again from another torso height"},
      {S::Placement,
       ActionType::Cutting,
       {F::ObjectUnreachable},
       {},
       A::FetchKnifeFirst,
       "take up the knife first"},
      {S::Placement,
       ActionType::Pouring,
       {F::ObjectUnreachable},
       {},
       A::FetchSourceFirst,
       "take up the source first"},
      {S::Placement,
       ActionType::Cutting,
       {F::ObjectUnreachable},
       {},
       A::TurnFoodFirst,
       "turn the food first"},
      {S::Placement,
       ActionType::Cutting,
       {F::ObjectUnreachable},
       {},
       A::HoldAtMiddle,
       "hold the food at its middle"},
      {S::Arrival,
       {},
       {F::ObjectUnreachable},
       {},
       A::ChoosePlaceAgain,
       "choose the place again on arrival"},
      {S::Alternative,
       {},
       {F::GripperClosedCompletely},
       {},
       A::SameAlternativeAgain,
       "next designator solution"},
      {S::Alternative, {}, {}, {F::EpisodeTimeout}, A::NextAlternative, "next designator solution"},
      {S::PutSourceBack,
       ActionType::Pouring,
       {},
       {F::EpisodeTimeout},
       A::PutBackFromParkedArm,
       "put back from the parked arm"},
      {S::ParkBetween, {}, {}, {}, A::BackOffEmptyHands, "backed off"},
      {S::ParkHolding, {}, {}, {}, A::BackBaseAwayToPark, "backed the base away to park"},
  };
  return table;
}

std::vector<const RecoveryRule*> recoveries_for(RecoveryStage stage, std::optional<ActionType> type,
                                                FailureKind failure) {
  const auto has = [](const std::vector<FailureKind>& kinds, FailureKind k) {
    return std::find(kinds.begin(), kinds.end(), k) != kinds.end();
  };
  std::vector<const RecoveryRule*> out;
  for (const RecoveryRule& r : recovery_table())
    if (r.stage == stage && (!r.action || r.action == type) &&
        (r.on.empty() || has(r.on, failure)) && !has(r.except, failure))
      out.push_back(&r);
  return out;
}

const RecoveryRule* recovery_for(RecoveryStage stage, std::optional<ActionType> type,
                                 FailureKind failure) {
  const std::vector<const RecoveryRule*> rules = recoveries_for(stage, type, failure);
  return rules.empty() ? nullptr : rules.front();
}

const RecoveryRule& recovery_rule(RecoveryStage stage, RecoveryAction does) {
  for (const RecoveryRule& r : recovery_table())
    if (r.stage == stage && r.does == does) return r;
  CUTPOUR_ASSERT(false);
}

namespace steps {
namespace {

/// The name the recovery table gives a recovery of the cut's placement.
std::string_view rule_name(RecoveryAction does) {
  return recovery_rule(RecoveryStage::Placement, does).name;
}

/// A hand that holds nothing backs away from where it is: open, then `back_off` back along its
/// approach (its tool frame's x) and up, its fingers free to brush what they are at (an object
/// that slipped out of them). Whether it could is logged.
void back_off_empty_hands(RobotInterface& robot, EpisodeLog& log, double back_off) {
  const World& w = robot.belief();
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
        events::write(log, robot.time(),
                      events::Recovery{
                          .recovery = std::string(recovery_rule(RecoveryStage::ParkBetween,
                                                                RecoveryAction::BackOffEmptyHands)
                                                      .name),
                          .arm = std::string(arm_name(arm))});
        break;
      } catch (const Failure& f) {
        log_failure(log, robot.time(), f, "backing off");
      }
    }
  }
}

/// What a recovery did: nothing (it does not apply), failed (`out` says why), done, or found
/// that it is the food that no place reaches (the knife in hand; `out` says so, the knife is
/// back where it lay).
enum class Recovery { NotTried, Failed, Done, FoodOutOfReach };

/// Food no hand can take up (a loaf wider than the gripper opens) is pushed round instead, and
/// nearer the edge if need be (docs/plans.md, "Turning the food").
Recovery push_the_food_round(const std::string& food, RobotInterface& robot, Context& ctx) {
  constexpr double kAlongEnough = 30;  // deg
  if (food_pushes(robot.belief(), food, kAlongEnough, kFoodWithinReach, kFoodBroughtTo).empty())
    return Recovery::NotTried;
  events::write(ctx.log, robot.time(),
                events::Recovery{.recovery = "push the food round", .object = food});
  ++ctx.retries;
  return push_the_food(robot, ctx, food, kAlongEnough) > 0 ? Recovery::Done : Recovery::NotTried;
}

/// Long food that points at the robot puts one end out of reach of the hand that must hold it
/// or cut there, wherever the robot stands at the counter. Food that the hand can take up (the
/// weisswurst, a loaf narrower than the gripper opens) is taken up and laid down where it lay,
/// turned across the robot's view, before it is cut. The verdict then judges the held food from
/// where it was laid.
Recovery turn_the_food(const Designator& d, RobotInterface& robot, Context& ctx, Outcome& out) {
  std::string food;
  try {
    const std::vector<ResolvedAction> alternatives = resolve(d, robot.belief());
    if (alternatives.empty()) return Recovery::NotTried;
    food = alternatives.front().object;
  } catch (const Failure&) {
    return Recovery::NotTried;
  }
  const ObjectState o = robot.belief().object(food);
  if (o.held_by || !is_elongated(o.size)) return Recovery::NotTried;
  const Designator pick = picking_up(food, "");
  try {
    if (resolve(pick, robot.belief()).empty()) return push_the_food_round(food, robot, ctx);
  } catch (const Failure&) {
    return push_the_food_round(food, robot, ctx);  // no grasp, or it does not fit the hand
  }
  try {
    go_to_placement(pick, robot, ctx.log, ctx.options);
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
  events::write(ctx.log, robot.time(),
                events::Recovery{.recovery = std::string(rule_name(RecoveryAction::TurnFoodFirst)),
                                 .object = food});
  ++ctx.retries;
  auto failed = [&](const std::string& step, const Outcome& step_outcome) {
    out.failure = step_outcome.failure;
    out.detail = fmt::format("{} {} to turn it: {}", step, food, step_outcome.detail);
    return Recovery::Failed;
  };
  Outcome picked;
  try {
    try_alternatives(pick, robot, ctx, picked);
  } catch (const Failure& f) {
    record_failure(picked, f, ctx.log, robot.time());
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
    go_to_placement(place, robot, ctx.log, ctx.options);
    try_alternatives(place, robot, ctx, placed);
    robot.park_arms();
  } catch (const Failure& f) {
    record_failure(placed, f, ctx.log, robot.time());
  }
  if (!placed.success) return failed("laying down", placed);
  ctx.food_laid = robot.belief().object_pose(food);
  events::write(
      ctx.log, robot.time(),
      events::Recovery{
          .recovery = "food turned", .object = food, .pose = pose_values(*ctx.food_laid)});
  return Recovery::Done;
}

/// Goes to a place from which the `arm` hand (else either) takes `object` up: a knife in the
/// first grasp it cuts in that a place reaches (one it cannot cut in would leave it in hand
/// uncut with), anything else in any grasp. The picking-up; none when no place reaches it
/// (logged).
std::optional<Designator> go_to_take_up(RobotInterface& robot, Context& ctx,
                                        const std::string& object, std::optional<Arm> arm) {
  std::vector<std::string> grasps{""};
  if (const Manipulation& m = manipulation_of(robot.belief(), object);
      m.edge && !m.edge->grasps.empty())
    grasps = m.edge->grasps;
  for (const std::string& grasp : grasps) {
    try {
      const Designator pick = picking_up(object, grasp, arm);
      go_to_placement(pick, robot, ctx.log, ctx.options);
      return pick;
    } catch (const InputError& e) {  // a knowledge grasp the language has no symbol for
      log_failure(ctx.log, robot.time(), Failure(FailureKind::DesignatorUnresolvable, e.what()));
    } catch (const Failure& f) {
      if (f.kind() != FailureKind::ObjectUnreachable &&
          f.kind() != FailureKind::DesignatorUnresolvable)
        throw;
      log_failure(ctx.log, robot.time(), f);
    }
  }
  return std::nullopt;
}

/// Sets the held source down on the target's surface beside the target (a pour from the back
/// side with the hand on the source's front reaches no place to pour from).
/// @throws Failure when it cannot be set down there.
void set_down_by_the_target(RobotInterface& robot, Context& ctx, const std::string& source,
                            const std::string& target) {
  const Outcome placed =
      lay_down(robot, ctx, source,
               fmt::format("(on (an object (name {}))) (near (an object (name {})))",
                           support_of(robot.belief(), target), target));
  if (!placed.success)
    throw Failure(failure_kind(placed.failure).value_or(FailureKind::ObjectUnreachable),
                  fmt::format("setting {} down by {}: {}", source, target, placed.detail));
  events::write(ctx.log, robot.time(),
                events::Recovery{.recovery = "source set down by the target",
                                 .object = source,
                                 .pose = pose_values(robot.belief().object_pose(source))});
}

/// The knife (or a pour's source) where it lies can be out of reach from every place that
/// reaches the food (its handle toward the robot, say: the hand would start its approach inside
/// the robot's body), or the target (on another counter). Then the robot takes it up first, from
/// a place of its own, cuts or pours with it in hand, and lays it back where it lay from that
/// same place, the pick-up reversed. False (nothing done) when it is already in a hand, or
/// when it is a source both hands pour from (one hand does not carry a pot).
Recovery act_with_the_tool_fetched(const Designator& d, RobotInterface& robot, Context& ctx,
                                   Outcome& out, RecoveryAction does) {
  const std::vector<ResolvedAction> alternatives = resolve(d, robot.belief());
  if (alternatives.empty() || alternatives.front().tool_held) return Recovery::NotTried;
  if (const PourDetails* pour = std::get_if<PourDetails>(&alternatives.front().details);
      pour && pour->second_arm)
    return Recovery::NotTried;
  const std::string knife = alternatives.front().tool;
  events::write(ctx.log, robot.time(),
                events::Recovery{.recovery = std::string(rule_name(does)), .object = knife});
  ++ctx.retries;
  // The hand the designator gives the knife (or not the holding one), else the one on the
  // knife's side takes it and the other holds the food.
  std::optional<Arm> arm;
  if (const auto given = d.find_symbol("arm"))
    arm = *given == "left" ? Arm::Left : Arm::Right;
  else if (const auto holder = d.find_symbol("holding-arm"))
    arm = *holder == "left" ? Arm::Right : Arm::Left;
  const std::optional<Designator> pick = go_to_take_up(robot, ctx, knife, arm);
  if (!pick) return Recovery::NotTried;  // no place to take it up from either
  const Pose pick_base = robot.base();
  const double pick_torso = robot.torso();
  Outcome picked;
  try_alternatives(*pick, robot, ctx, picked);
  if (!picked.success) {
    out.failure = picked.failure;
    out.detail = fmt::format("taking up {} first: {}", knife, picked.detail);
    return Recovery::Failed;
  }
  // Where it lay is out of reach from where the robot cuts: the cut keeps it in hand, and
  // this puts it back from the place it was taken up from.
  auto lay = ctx.picked_from.extract(knife);
  const bool source = does == RecoveryAction::FetchSourceFirst;
  const std::string unreachable(failure_name(FailureKind::ObjectUnreachable));
  try {
    // The tool in hand, clear of the counter while the robot moves.
    if (try_park(robot, ctx.log, "taking the tool up first"))
      for (Arm hand : {Arm::Left, Arm::Right})
        if (const std::optional<Failure> f =
                park_holding(robot, ctx.log, hand, "taking the tool up first"))
          throw *f;
    try {
      go_to_placement(d, robot, ctx.log, ctx.options);
      try_alternatives(d, robot, ctx, out);
    } catch (const Failure& f) {
      if (!source || f.kind() != FailureKind::ObjectUnreachable || out.action) throw;
      record_failure(out, f, ctx.log, robot.time());
    }
    // Held as it was taken up, the source reached no place to pour from: set down by the
    // target, the pour takes it up as it needs to and puts it back there.
    if (source && !out.action && out.failure == unreachable) {
      set_down_by_the_target(robot, ctx, knife, alternatives.front().object);
      lay = {};
      out.failure.clear(), out.detail.clear();
      go_to_placement(d, robot, ctx.log, ctx.options);
      try_alternatives(d, robot, ctx, out);
    }
  } catch (const Failure& f) {
    record_failure(out, f, ctx.log, robot.time());
  }
  const bool food_out_of_reach =
      !out.success && out.failure == failure_name(FailureKind::ObjectUnreachable);
  if (lay) ctx.picked_from.insert(std::move(lay));
  const std::optional<Arm> hand = robot.belief().object(knife).held_by;
  if (!hand) return Recovery::Done;
  try {
    robot.park_arms();
    robot.move_base(pick_base);
    robot.move_torso(pick_torso);
    put_back(robot, ctx, knife, *hand, manipulation_of(robot.belief(), knife));
    events::write(ctx.log, robot.time(), events::Recovery{.recovery = "put back", .object = knife});
  } catch (const Failure& f) {
    out.success = false;
    record_failure(out, f, ctx.log, robot.time());
    return Recovery::Failed;
  }
  return food_out_of_reach ? Recovery::FoodOutOfReach : Recovery::Done;
}

/// Held at its middle instead of near its end, the food's far end need not be reached (a loaf
/// too wide to turn that points at the robot): fewer slices. Not when no slice fits beside the
/// hand there (a short sausage), nor when the designator gives the hold. Returns whether it is.
bool hold_at_middle(Designator& d, RobotInterface& robot, Context& ctx) {
  if (d.has("hold-offset")) return false;
  const Designator middle = d.with("hold-offset", Value(0.0));
  try {
    if (resolve(middle, robot.belief()).empty()) return false;
  } catch (const Failure&) {
    return false;
  }
  events::write(ctx.log, robot.time(),
                events::Recovery{.recovery = std::string(rule_name(RecoveryAction::HoldAtMiddle)),
                                 .hold_offset = 0.0});
  ++ctx.retries;
  d = middle;
  return true;
}

}  // namespace

/// Recovery before the next alternative: whatever the hands took up in this episode goes back
/// where it lay, then both arms park (an empty hand that cannot park backs off first). A failure
/// on the way is logged and the object stays held.
void put_everything_back(RobotInterface& robot, Context& ctx) {
  const World& w = robot.belief();
  if (const std::optional<Failure> f = try_park(robot, ctx.log, "recovery");
      f && recovery_for(RecoveryStage::ParkBetween, std::nullopt, f->kind())) {
    back_off_empty_hands(robot, ctx.log, ctx.options.plan.back_off);
    try_park(robot, ctx.log, "recovery");
  }
  for (const ObjectState& held : w.objects()) {
    if (!held.held_by) continue;
    try {
      if (put_back(robot, ctx, held.name, *held.held_by, manipulation_of(w, held.name)))
        events::write(ctx.log, robot.time(),
                      events::Recovery{.recovery = "put back", .object = held.name});
    } catch (const Failure& f) {
      log_failure(ctx.log, robot.time(), f, "recovery");
    }
    try_park(robot, ctx.log, "recovery");
  }
}

/// Parks `arm` (`during` says when, for the log). A hand that holds what it took up may swing it
/// into where it lay on the way to the park posture (a bottle into the counter, next to a cup):
/// the base then backs straight away by kParkBackOff, and the arm parks from there.
std::optional<Failure> park_holding(RobotInterface& robot, EpisodeLog& log, Arm arm,
                                    const std::string& during) {
  constexpr double kParkBackOff = 0.25;  // m
  const std::optional<Failure> f = try_park(robot, log, during, arm);
  if (!f || !holds_something(robot.belief(), arm)) return f;
  const RecoveryRule* rule = recovery_for(RecoveryStage::ParkHolding, std::nullopt, f->kind());
  if (!rule) return f;
  try {
    robot.move_base(robot.base() * make_pose(Vec3(-kParkBackOff, 0, 0)));
  } catch (const Failure& g) {
    log_failure(log, robot.time(), g, "backing away to park");
    return f;
  }
  events::write(
      log, robot.time(),
      events::Recovery{.recovery = std::string(rule->name), .arm = std::string(arm_name(arm))});
  return try_park(robot, log, during, arm);
}

/// The rules of the action's type in the table's order, each while no place reaches it and none
/// has failed. A pour: the source taken up first (it may stand on another counter than the
/// target). A cut: the knife taken up first (it may lie where no place that reaches the food
/// reaches it too); when
/// it is the food that no place reaches, the food turned across the robot's view; then the food
/// held at its middle. After a recovery that moves the food or its hold, the place is chosen
/// again, and the knife taken up first again if need be.
bool recover_unreachable(Designator& d, RobotInterface& robot, Context& ctx, Outcome& out,
                         const Failure& unreachable, const std::function<bool()>& placed) {
  Recovery r = Recovery::NotTried;
  bool reached = false;
  const auto choose_again = [&] {
    out.failure.clear(), out.detail.clear();
    reached = placed();
    if (!reached)
      r = act_with_the_tool_fetched(d, robot, ctx, out, RecoveryAction::FetchKnifeFirst);
  };
  for (const RecoveryRule* rule :
       recoveries_for(RecoveryStage::Placement, parse_action_type(d.type()), unreachable.kind())) {
    if (reached || (r != Recovery::NotTried && r != Recovery::FoodOutOfReach)) break;
    switch (rule->does) {
      case RecoveryAction::FetchKnifeFirst:
      case RecoveryAction::FetchSourceFirst:
        r = act_with_the_tool_fetched(d, robot, ctx, out, rule->does);
        break;
      case RecoveryAction::TurnFoodFirst:
        if (const Recovery turned = turn_the_food(d, robot, ctx, out); turned == Recovery::Done)
          choose_again();
        else if (turned == Recovery::Failed)
          r = Recovery::Failed;
        break;
      case RecoveryAction::HoldAtMiddle:
        if (hold_at_middle(d, robot, ctx)) choose_again();
        break;
      default:
        break;
    }
  }
  if (!reached && r == Recovery::NotTried) throw unreachable;
  return reached;
}

}  // namespace steps
}  // namespace cutpour
