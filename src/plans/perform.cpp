// perform(): a designator resolved, a place chosen, its alternatives carried out until one is,
// the recoveries of the recovery table on the way, the verdict from the world at the end.
#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour {
namespace steps {

std::string alternative_key(const ResolvedAction& a) {
  const CutDetails* cut = std::get_if<CutDetails>(&a.details);
  const PourDetails* pour = std::get_if<PourDetails>(&a.details);
  return fmt::format("{}|{}|{}|{}|{}|{}|{}|{}", action_type_name(a.type), a.object, a.tool,
                     a.arm ? arm_name(*a.arm) : "-", a.grasp, a.grasp_turned,
                     cut ? cut->tip_away : false, pour ? pour_side_name(pour->side) : "-");
}

void record_failure(Outcome& out, const Failure& f, EpisodeLog& log, double t) {
  out.failure = std::string(f.name());
  out.detail = f.what();
  log_failure(log, t, f);
}

namespace {

/// The first untried alternative that the projection finds reachable from where the robot
/// stands; nullptr if none.
const ResolvedAction* next_alternative(const std::vector<ResolvedAction>& alternatives,
                                       const std::set<std::string>& tried, RobotInterface& robot) {
  std::optional<Projection> projection;  // what-if, made only when an alternative needs it
  const double torso = robot.torso();
  for (const ResolvedAction& a : alternatives) {
    if (tried.count(alternative_key(a))) continue;
    if (plan_of(a.type).needs_placement) {
      if (!projection) projection.emplace(robot.belief());
      if (!projection->reachable(a, torso)) continue;
    }
    // A place around an object (reachable-for, visible-for) that the base does not fit
    // (a turned base's corner in a counter), or from which the camera would not see what it
    // must, is passed over for the next.
    if (a.type == ActionType::Navigating && !a.object.empty()) {
      if (!projection) projection.emplace(robot.belief());
      const NavigateDetails& n = a.navigate();
      if (!projection->base_fits(n.target)) continue;
      if (!n.sees.empty() && !projection->sees(n.target, n.torso.value_or(torso), n.sees)) continue;
    }
    return &a;
  }
  return nullptr;
}

/// The next alternative to carry out. What was reachable where the robot chose its place may
/// not be, now that it stands there (the world moved a little on the way, settling by fractions
/// of a millimetre, and a marginal pose went out of reach): the recovery table's arrival rule
/// chooses the place once more, from here.
const ResolvedAction* next_or_choose_again(const Designator& d, RobotInterface& robot, Context& ctx,
                                           std::vector<ResolvedAction>& alternatives,
                                           const std::set<std::string>& tried, int attempt) {
  const ResolvedAction* next = next_alternative(alternatives, tried, robot);
  if (next || attempt > 0 || alternatives.empty() || !ctx.options.choose_base) return next;
  const ActionType type = alternatives.front().type;
  if (!plan_of(type).needs_placement) return next;
  const RecoveryRule* rule =
      recovery_for(RecoveryStage::Arrival, type, FailureKind::ObjectUnreachable);
  if (!rule) return next;
  events::write(ctx.log, robot.time(), events::Recovery{std::string(rule->name)});
  ++ctx.retries;
  go_to_placement(d, robot, ctx.log, ctx.options);
  alternatives = resolve(d, robot.belief());
  return next_alternative(alternatives, tried, robot);
}

/// Why no alternative was carried out at all.
void no_alternative(const std::vector<ResolvedAction>& alternatives, Outcome& out) {
  if (!alternatives.empty() && alternatives.front().type == ActionType::Navigating) {
    out.failure = std::string(failure_name(FailureKind::NavigationPoseUnreachable));
    out.detail = fmt::format(
        "none of the {} places around {} fits the base{}", alternatives.size(),
        alternatives.front().object,
        alternatives.front().navigate().sees.empty() ? "" : " and lets the head camera see it");
  } else {
    out.failure = std::string(failure_name(FailureKind::ObjectUnreachable));
    out.detail = "no alternative is reachable from here";
  }
}

}  // namespace

/// After a failure the recovery table's alternative row applies: the hands put back what they
/// took up and the designator is resolved again (the next alternative, or the same one again
/// for what slipped out of the hand).
void try_alternatives(const Designator& d, RobotInterface& robot, Context& ctx, Outcome& out) {
  std::vector<ResolvedAction> alternatives = resolve(d, robot.belief());
  std::set<std::string> tried;
  const RecoveryRule* recovering = nullptr;  // the rule that answered the last failure
  for (int attempt = 0; attempt < ctx.options.max_alternatives; ++attempt) {
    const ResolvedAction* next = next_or_choose_again(d, robot, ctx, alternatives, tried, attempt);
    if (!next) {
      if (attempt > 0) events::write(ctx.log, robot.time(), events::NoFurtherAlternative{attempt});
      break;
    }
    if (attempt > 0) {
      ++ctx.retries;
      events::write(ctx.log, robot.time(),
                    events::Recovery{.recovery = std::string(recovering->name), .index = attempt});
    }
    tried.insert(alternative_key(*next));
    if (next->type == ActionType::Cutting)
      ctx.slices_before_last =
          measure_cut(out.world_start, robot.belief().objects(), next->object, 0, 0).slices_made;
    out.action = *next;
    ++out.alternatives_tried;
    events::write(ctx.log, robot.time(), events::AlternativeChosen{attempt, next->to_json(false)});
    try {
      out.checks = plan_of(next->type).carry_out(robot, ctx, *next);
      out.success = out.checks.ok;
      if (!out.success) {
        out.failure = std::string(failure_name(FailureKind::ManipulationGoalNotReached));
        out.detail = fmt::format("the world does not show the {} done: {}",
                                 action_type_name(next->type), out.checks.to_json().dump());
      }
      return;
    } catch (const Failure& f) {
      record_failure(out, f, ctx.log, robot.time());
      recovering = recovery_for(RecoveryStage::Alternative, next->type, f.kind());
      if (attempt + 1 >= ctx.options.max_alternatives || !recovering) return;
      if (recovering->does == RecoveryAction::SameAlternativeAgain)
        tried.erase(alternative_key(*next));
      put_everything_back(robot, ctx);
      try {
        alternatives = resolve(d, robot.belief());  // the world changed: resolve again
      } catch (const Failure& again) {
        // Nothing is left to try (a cut food may be too short to cut again): the outcome
        // keeps the failure that ended the attempt.
        log_failure(ctx.log, robot.time(), again, "resolving again");
        return;
      }
    }
  }
  if (!out.action) no_alternative(alternatives, out);
}

}  // namespace steps

Outcome perform(const Designator& action, RobotInterface& robot, EpisodeLog& log,
                const PerformOptions& options) {
  Outcome out;
  steps::Context ctx{options, log, 0, {}, 0, {}, {}, {}};
  const double start = robot.time();
  events::write(log, start, events::ActionStart{to_sexpr(action), options.seed});
  robot.set_watchdog(options.max_sim_time, options.max_wall_time);
  robot.begin_episode();
  out.world_start = robot.truth().objects();
  std::optional<ActionType> type;
  try {
    Designator d = validate(action);
    type = parse_action_type(d.type());
    // False when no place reaches the action and the recovery table answers that (logged).
    std::optional<Failure> unreachable;
    auto placed = [&] {
      try {
        steps::go_to_placement(d, robot, log, options);
        return true;
      } catch (const Failure& f) {
        if (!options.choose_base ||
            recoveries_for(RecoveryStage::Placement, *type, f.kind()).empty())
          throw;
        steps::log_failure(log, robot.time(), f);
        unreachable = f;
        return false;
      }
    };
    std::optional<steps::KnifeLaid> laid;
    if (*type == ActionType::Cutting && options.choose_base) {
      steps::put_the_food_where_it_is_cut(d, robot, ctx);
      laid = steps::lay_the_knife_at_an_edge(d, robot, ctx);
    }
    try {
      bool reached = !steps::plan_of(*type).needs_placement || placed();
      if (!reached) reached = steps::recover_unreachable(d, robot, ctx, out, *unreachable, placed);
      if (reached) steps::try_alternatives(d, robot, ctx, out);
    } catch (const Failure& f) {
      steps::record_failure(out, f, log, robot.time());
    }
    if (laid) steps::lay_the_knife_back(*laid, robot, ctx, out);
  } catch (const Failure& f) {
    steps::record_failure(out, f, log, robot.time());
  }
  if (out.success) out.failure.clear(), out.detail.clear();
  steps::end_episode(robot, out, ctx, type);
  out.retries = ctx.retries;
  out.sim_time = robot.time() - start;
  events::write(log, robot.time(),
                events::ActionEnd{out.success, out.failure, out.checks.to_json()});
  return out;
}

}  // namespace cutpour
