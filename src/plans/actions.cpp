// The plans of the action types other than cutting and pouring, and the table of every type's
// plan.
#include "cutpour/errors.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

Checks ok_if(bool ok) {
  Checks c;
  c.ok = ok;
  return c;
}

Checks pick(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  pick_up(robot, ctx, a, a.object, SegmentRole::Own, *a.arm);
  return ok_if(held_in(robot.belief(), a.object, *a.arm));
}

Checks place(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  run_segment(robot, ctx, a, Phase::PrePlace);
  run_segment(robot, ctx, a, Phase::Place);
  robot.open_gripper(*a.arm, a.gripper_opening);
  run_segment(robot, ctx, a, Phase::Retreat);
  return ok_if(!held_in(robot.belief(), a.object, *a.arm));
}

Checks hold(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  hold_food(robot, ctx, a, *a.arm, a.holding().hold, a.holding().hold_opening);
  return ok_if(a.holding().hold == HoldMode::Press || held_in(robot.belief(), a.object, *a.arm));
}

Checks detect(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  Checks c = ok_if(true);
  for (const Detection& d :
       detect_with_retries(robot, ctx, {a.object_type, std::nullopt}, a.look().look_point))
    c.detected.push_back(d.name);
  return c;
}

Checks look(RobotInterface& robot, Context&, const ResolvedAction& a) {
  robot.look_at(a.look().look_point);
  return ok_if(true);
}

/// Drives the base to the target (and sets the torso height it names). The robot then finds its
/// base there, the torso at its height and, for visible-for, its camera seeing what it must
/// (pointed at each, as detection must see it).
Checks navigate(RobotInterface& robot, Context&, const ResolvedAction& a) {
  const NavigateDetails& n = a.navigate();
  robot.move_base(n.target);
  if (n.torso) robot.move_torso(*n.torso);
  bool there = translation_distance(robot.base(), n.target) < 1e-6 &&
               (!n.torso || std::abs(robot.torso() - *n.torso) < 1e-6);
  for (const std::string& name : n.sees) there = in_view(robot, name) && there;
  return ok_if(there);
}

Checks park(RobotInterface& robot, Context&, const ResolvedAction& a) {
  robot.park_arms(a.arm);
  return ok_if(true);
}

Checks atomic(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  move_arms_in_sequence(robot, ctx, AtomicMotion::of(a));
  return ok_if(true);
}

}  // namespace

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

}  // namespace cutpour::steps
