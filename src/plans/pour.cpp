// The pour (docs/plans.md, "Pouring"): the source taken up (or in hand), its lip over the target,
// the flow control of Yamaguchi and Atkeson turning it about its lip by the outflow the robot
// senses, the tilt back and the source put back. What the liquid did is counted in the world at
// the end (measure_pour); the onset is measured there too, never sensed.
#include <algorithm>
#include <cmath>

#include "cutpour/fluid/fluid.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

/// The liquid the robot senses in the source (its weight at the wrist) and the target (its fill
/// as the camera sees it) before it pours, ml.
struct Sensed {
  double source_ml = 0, target_ml = 0;
};

/// What a pour should achieve: the designator's amount, else until the source is empty or,
/// when the target cannot take all the source holds, until the target is full.
fluid::PourGoal pour_goal(const World& w, const ResolvedAction& a, double full_fraction,
                          const Sensed& sensed) {
  if (a.pour().amount_ml) return fluid::PourGoal::amount(*a.pour().amount_ml);
  const double capacity = full_fraction * inner_volume_ml(w.model(), w.object(a.object));
  if (capacity - sensed.target_ml < sensed.source_ml)
    return fluid::PourGoal::until_full(capacity, sensed.target_ml);
  return fluid::PourGoal::until_empty();
}

/// The tilt at which an ideal liquid starts to leave the source as it is now, holding
/// `source_ml` (its fill of its cavity, the cavity's extent along the pour;
/// fluid::ideal_onset_angle).
double ideal_onset(const World& w, const ResolvedAction& a, double source_ml) {
  const ObjectState source = w.object(a.tool);
  const ObjectType& type = w.knowledge().type(source.type);
  const fluid::Container cavity{source.size, type.wall_thickness, type.spout};
  const Vec3 inner = cavity.inner_size();
  const Vec3 toward = a.pour().pivot.axis.cross(Vec3::UnitZ());
  const Vec3 along = (source.pose.linear().transpose() * toward).cwiseAbs();
  return fluid::ideal_onset_of(cavity, source_ml, along.x() * inner.x() + along.y() * inner.y());
}

/// An angle (rad) in degrees to a tenth, for the log; none stays none.
events::Degrees degrees(std::optional<double> angle) {
  return angle ? events::Degrees(std::round(*angle / kDeg * 10) / 10) : std::nullopt;
}

/// The tilt under flow control, from the source's lip over the target until the goal is met,
/// the pour has lasted its longest, or the most tilted angle has been held for the designator's
/// duration (the thesis' wait).
struct Tilting {
  double pre_tilt = 0;  ///< rad the source is tilted to before the control begins
  double tilt = 0;      ///< rad where it ended
  double most = 0;      ///< rad, the largest tilt
};

Tilting tilt_under_flow_control(RobotInterface& robot, Context& ctx, const ResolvedAction& a,
                                OnsetMeter& onset) {
  const World& w = robot.belief();
  const Arm arm = *a.arm;
  const PourDetails& pd = a.pour();
  const PlanParams& plan = ctx.options.plan;
  const Sensed before{robot.sensed_liquid_ml(a.tool), robot.sensed_liquid_ml(a.object)};
  const fluid::PourGoal goal = pour_goal(w, a, plan.full_fraction, before);
  fluid::FlowControllerParams params;
  params.max_tilt = pd.tilt_angle_deg * kDeg;
  const double pre_tilt = std::min(pd.pre_tilt_deg * kDeg, params.max_tilt);
  params.min_tilt = pre_tilt < params.max_tilt ? pre_tilt : 0;
  // Fast to a little before the ideal liquid would flow, then slowly until it does.
  params.slow_from =
      std::clamp(ideal_onset(w, a, before.source_ml) - plan.slow_before_onset_deg * kDeg, pre_tilt,
                 params.max_tilt);
  fluid::FlowController control(goal, params);
  fluid::FlowMeter meter;
  const double start_ml = before.source_ml;
  double sensed = start_ml;  // the source's liquid as last sensed
  double tilt = pre_tilt, flow = 0, max_tilt_since = -1, most = tilt;
  int failed_steps = 0;              // control steps in a row whose tilt could not be reached
  std::optional<double> flow_start;  // the tilt at which the robot sensed the flow start
  ArmMoveRequest request = request_for(w, segment(a, Phase::Tilt));
  request.pace = plan.pour_step;  // the tilt goes on at the controller's rate, step after step
  for (int k = 0; !control.done() && k * plan.pour_step < plan.max_pour_time; ++k) {
    // What the robot senses of the liquid (noisy when faults say so), once per control step.
    const double source_ml = robot.sensed_liquid_ml(a.tool), poured = start_ml - source_ml;
    const double rate = control.tilt_rate({tilt, flow, poured, source_ml}, plan.pour_step);
    const double next =
        std::clamp(tilt + rate * plan.pour_step, params.min_tilt, control.max_tilt());
    const double t0 = robot.time();
    // Tilting an empty source back, the arm may go round a joint limit the straight way would
    // jump across: nothing is left to spill.
    request.free_if_jump = next < tilt && source_ml <= params.empty_ml;
    try {
      with_retries(robot, ctx, request.label,
                   [&] { robot.move_arm(arm, {pd.pivot.tilted(next)}, request); });
      tilt = next;
      failed_steps = 0;
    } catch (const Failure& f) {
      // The step's tilt is out of reach or collides: the pour holds the tilt it has for this
      // step. After PlanParams::tilt_tries such steps in a row, tilting further is limited to it
      // for good, and tilting back that cannot be done ends the pour.
      if (++failed_steps >= plan.tilt_tries) {
        if (next <= tilt) throw;
        control.limit_tilt(tilt);
        events::write(ctx.log, robot.time(),
                      events::TiltLimited{std::round(tilt / kDeg * 10) / 10, f.what()});
      }
    }
    most = std::max(most, tilt);
    robot.wait(std::max(0.0, plan.pour_step - (robot.time() - t0)));
    sensed = robot.sensed_liquid_ml(a.tool);
    flow = meter.update(robot.time(), start_ml - sensed);
    if (!flow_start && start_ml - sensed >= params.flow_start_ml) flow_start = tilt;
    onset.update(tilt);
    if (tilt >= control.max_tilt() - 1e-9 && max_tilt_since < 0) max_tilt_since = robot.time();
    if (max_tilt_since >= 0 && robot.time() - max_tilt_since >= pd.duration) break;
  }
  events::write(ctx.log, robot.time(),
                events::Poured{degrees(most), degrees(flow_start),
                               std::round((start_ml - sensed) * 10) / 10});
  return {pre_tilt, tilt, most};
}

/// Puts the source back once the pour is done. From where the pour ended the way down can
/// collide (the elbow against the counter) or be out of reach; then the recovery table's rule
/// for the source's way back applies: the arm parks, still holding the source, and puts it back
/// from there, rather than give up a pour that is done. What failed first is logged.
void put_source_back(RobotInterface& robot, Context& ctx, const std::string& source, Arm arm) {
  const Manipulation m = manipulation_of(robot.belief(), source);
  const RecoveryRule* rule = nullptr;
  try {
    put_back(robot, ctx, source, arm, m);
    return;
  } catch (const Failure& f) {
    rule = recovery_for(RecoveryStage::PutSourceBack, ActionType::Pouring, f.kind());
    if (!rule || robot.belief().object(source).held_by != arm) throw;
    log_failure(ctx.log, robot.time(), f, "putting the source back");
  }
  ++ctx.retries;
  robot.park_arms(arm);
  put_back(robot, ctx, source, arm, m);
  events::Recovery r{std::string(rule->name)};
  r.object = source;
  events::write(ctx.log, robot.time(), r);
}

}  // namespace

Checks pour(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  const World& w = robot.belief();
  const Arm arm = *a.arm;
  // The target first, while the hands are free: a source held up in front of the camera hides
  // what is behind it.
  detect_with_retries(robot, ctx, {std::nullopt, a.object}, w.object_pose(a.object).translation());
  if (!a.tool_held) {
    detect_with_retries(robot, ctx, {std::nullopt, a.tool}, w.object_pose(a.tool).translation());
    pick_up(robot, ctx, a, a.tool, SegmentRole::Source, arm);
  }
  atomic_motion(robot, ctx, ActionType::Approaching, segment(a, Phase::Approach), true);
  OnsetMeter onset(robot.truth(), a.tool);  // measured in the world, for the checks only
  const Tilting t = tilt_under_flow_control(robot, ctx, a, onset);
  // Back the way it tilted, about the lip in small steps: in one straight line from the most
  // tilted pose the wrist can pass a posture where the arm's joints would jump.
  const PlanParams& plan = ctx.options.plan;
  std::vector<Pose> back;
  for (double angle = t.tilt - plan.tilt_back_step_deg * kDeg; angle > t.pre_tilt;
       angle -= plan.tilt_back_step_deg * kDeg)
    back.push_back(a.pour().pivot.tilted(angle));
  back.push_back(a.pour().pivot.tilted(t.pre_tilt));
  atomic_motion(robot, ctx, ActionType::TiltingBack,
                {"tilt-back", arm, back, Phase::TiltBack, a.object});
  robot.wait(plan.drip_time);
  onset.update(std::nullopt);  // what ran back into the source did not leave it
  const std::optional<double> onset_angle = onset.onset();
  events::write(ctx.log, robot.time(), events::PourOnset{degrees(onset_angle)});
  atomic_motion(robot, ctx, ActionType::Retracting, segment(a, Phase::Retract));
  put_source_back(robot, ctx, a.tool, arm);
  robot.park_arms();
  Checks checks;
  checks.pour = Checks::Pour{std::round(t.most / kDeg * 1e3) / 1e3,
                             onset_angle ? std::optional(*onset_angle / kDeg) : std::nullopt};
  checks.ok = true;  // judged from the liquid at the end (measure_pour)
  return checks;
}

}  // namespace cutpour::steps
