// The end of an episode: the free arms park, the world settles, and the verdict is taken from
// the world as it really is then (docs/plans.md, "Verdict"); the outcome's JSON.
#include <cmath>

#include <fmt/format.h>

#include "cutpour/world/world_entries.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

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

/// The verdict of the world as it is at the end, against how it started: the whole-world rules
/// and the action's own outcome (the slices, the liquid). A dry run's world is not physical:
/// nothing fell, poured or settled in it, so nothing is judged.
void judge(RobotInterface& robot, Outcome& out, const Context& ctx) {
  out.world_end = robot.truth().objects();
  if (!robot.physical()) {
    out.judged = false;
    events::write(ctx.log, robot.time(), events::Verdict{.judged = false});
    return;
  }
  ObjectRoles roles = roles_of(out.action, out.world_start);
  if (roles.food) roles.food_laid = ctx.food_laid, roles.food_laid_on = ctx.food_laid_on;
  out.violations =
      judge_world(out.world_start, out.world_end, roles, robot.disturbances(), ctx.options.rules);
  std::vector<std::string> broken;
  for (const Violation& v : out.violations) broken.push_back(v.detail);
  std::string shortfall;
  if (out.action && out.action->type == ActionType::Cutting) {
    const CutDetails& cd = out.action->cut();
    out.checks.cut_outcome = measure_cut(out.world_start, out.world_end, out.action->object,
                                         ctx.slices_before_last + cd.cuts_in_all(),
                                         cd.slice_thickness, ctx.food_laid_on);
    // Halves within 10 % of equal mass, quarters within 15 %.
    if (cd.technique != CutTechnique::Slicing)
      out.checks.cut_outcome->equal_within = cd.technique == CutTechnique::Halving ? 0.10 : 0.15;
    shortfall = out.checks.cut_outcome->shortfall();
  }
  if (out.action && out.action->type == ActionType::Pouring) {
    out.checks.pour_outcome = measure_pour(out.world_start, out.world_end, out.action->tool,
                                           out.action->object, out.action->pour().amount_ml);
    shortfall = out.checks.pour_outcome->shortfall();
  }
  events::write(ctx.log, robot.time(),
                events::Verdict{.violations = broken, .outcome_shortfall = shortfall});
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

}  // namespace

void end_episode(RobotInterface& robot, Outcome& out, const Context& ctx,
                 std::optional<ActionType> type) {
  for (Arm arm : type ? arms_to_park(*type, out.action) : std::vector<Arm>{}) {
    const std::optional<Failure> f = park_holding(robot, ctx.log, arm, "the end of the episode");
    if (f && out.success) {
      out.success = false;
      out.failure = std::string(f->name());
      out.detail = f->what();
    }
  }
  robot.wait(ctx.options.settle_time);
  // A body that is still moving then (a slice rocking on its face after a late jolt of the
  // contact solver) is given as long again, in quarter seconds, to come to rest before the
  // verdict: what is judged is where things come to rest, and one rolling away keeps moving.
  const auto moving = [&] {
    for (const ObjectState& o : robot.truth().objects())
      if (!o.held_by && !at_rest(o)) return true;
    return false;
  };
  for (double waited = 0; waited < ctx.options.settle_time && moving(); waited += 0.25)
    robot.wait(0.25);
  judge(robot, out, ctx);
}

}  // namespace cutpour::steps

namespace cutpour {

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
  const PourDetails* pour = action ? std::get_if<PourDetails>(&action->details) : nullptr;
  const CutDetails* cut = action ? std::get_if<CutDetails>(&action->details) : nullptr;
  j["arm"] = pour && pour->second_arm ? nlohmann::json("both")
             : action && action->arm  ? nlohmann::json(arm_name(*action->arm))
                                      : nlohmann::json();
  j["side"] = pour ? nlohmann::json(pour_side_name(pour->side)) : nlohmann::json();
  j["success"] = success;
  j["failure"] = failure.empty() ? nlohmann::json() : nlohmann::json(failure);
  j["detail"] = detail.empty() ? nlohmann::json() : nlohmann::json(detail);
  j["slices_planned"] = cut ? nlohmann::json(cut->cuts_in_all()) : nlohmann::json();
  j["technique"] = cut ? nlohmann::json(cut_technique_name(cut->technique)) : nlohmann::json();
  j["stroke"] = cut ? nlohmann::json(cut_stroke_name(cut->stroke)) : nlohmann::json();
  j["hold"] = cut ? nlohmann::json(hold_mode_name(cut->hold)) : nlohmann::json();
  // What the food was cut on: a board, or the counter where it lay when there is none.
  j["cut_on"] = nlohmann::json();
  for (const std::vector<ObjectState>* world : {&world_end, &world_start})
    for (const ObjectState& o : *world)
      if (cut && j["cut_on"].is_null() && o.name == action->object && !o.supported_by.empty())
        j["cut_on"] = o.supported_by;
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
  if (!judged) j["judged"] = false;
  return j;
}

}  // namespace cutpour
