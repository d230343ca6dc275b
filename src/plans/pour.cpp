// The pour (docs/plans.md, "Pouring"): the source taken up (or in hand), its lip over the target,
// the flow control of Yamaguchi and Atkeson turning it about its lip by the outflow the robot
// senses, the tilt back and the source put back. What the liquid did is counted in the world at
// the end (measure_pour); the onset is measured there too, never sensed.
#include <algorithm>
#include <cmath>

#include "cutpour/fluid/fluid.hpp"
#include "cutpour/robot/arm_motion.hpp"
#include "steps.hpp"

namespace cutpour::steps {
namespace {

constexpr double kChainStep = 0.01;      // m the acting hand moves at most per step with both
constexpr double kChainTurn = 2 * kDeg;  // rad it turns at most per step

/// Poses from `from` through each of `to`, in steps of at most kChainStep and kChainTurn.
std::vector<Pose> in_small_steps(Pose from, const std::vector<Pose>& to) {
  std::vector<Pose> out;
  for (const Pose& p : to) {
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::max(translation_distance(from, p) / kChainStep,
                                                        rotation_distance(from, p) / kChainTurn))));
    for (int i = 1; i <= n; ++i) out.push_back(interpolate(from, p, double(i) / n));
    from = p;
  }
  return out;
}

/// Both hands through their poses together (move_arms): `arm`'s and the other's.
void move_hands(RobotInterface& robot, Arm arm, const std::vector<Pose>& acting,
                const std::vector<Pose>& other, const ArmMoveRequest& request) {
  robot.move_arms(arm == Arm::Left ? acting : other, arm == Arm::Left ? other : acting, request);
}

/// Moves the hands holding the source so that the acting hand goes through `poses`: it alone,
/// or, when both hold the source, the acting hand in small steps from where it is and the other
/// at its fixed place to it at each step (PourDetails::tool_T_second). The two keep the
/// source's one pose, where a straight line of each hand's own would part them as it turns.
void move_source(RobotInterface& robot, Context& ctx, const ResolvedAction& a,
                 const std::vector<Pose>& poses, ArmMoveRequest request) {
  const Arm arm = *a.arm;
  if (!a.pour().second_arm) {
    with_retries(robot, ctx, request.label, [&] { robot.move_arm(arm, poses, request); });
    return;
  }
  request.straight = true;
  request.may_touch.push_back(a.tool);  // held by the other hand too
  // From where the hand is at each try: a retry starts where the last one stopped.
  with_retries(robot, ctx, request.label, [&] {
    const World& w = robot.belief();
    const std::vector<Pose> acting = in_small_steps(w.link_pose(tool_frame(w, arm)), poses);
    std::vector<Pose> other;
    for (const Pose& p : acting) other.push_back(p * a.pour().tool_T_second);
    move_hands(robot, arm, acting, other, request);
  });
}

/// A pour's motion of the source through a segment: the atomic action `type` with one hand,
/// both hands together as one (move_source) when both hold it.
void source_motion(RobotInterface& robot, Context& ctx, const ResolvedAction& a, ActionType type,
                   const TrajectorySegment& s, bool free_first = false) {
  if (!a.pour().second_arm) {
    atomic_motion(robot, ctx, type, s, free_first);
    return;
  }
  move_source(robot, ctx, a, s.poses, request_for(robot.belief(), s));
}

/// Takes the source up with both hands, one on each handle: each hand to its pre-grasp on its
/// own, both onto the handles together, each closes, and they lift it together.
void pick_up_with_both(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  const Arm hands[] = {*a.arm, *a.pour().second_arm};
  ctx.picked_from[a.tool] = robot.belief().object_pose(a.tool);
  for (Arm hand : hands) {
    robot.open_gripper(hand, a.gripper_opening);
    run_segment(robot, ctx, a, Phase::PreGrasp, SegmentRole::Source, hand);
  }
  const TrajectorySegment& onto = segment(a, Phase::Grasp, SegmentRole::Source, hands[0]);
  const TrajectorySegment& other = segment(a, Phase::Grasp, SegmentRole::Source, hands[1]);
  const ArmMoveRequest r = request_for(robot.belief(), onto);
  with_retries(robot, ctx, r.label,
               [&] { move_hands(robot, hands[0], onto.poses, other.poses, r); });
  for (Arm hand : hands) close_on(robot, hand, a.tool, a.effort, "took");
  const TrajectorySegment& lift = segment(a, Phase::Lift, SegmentRole::Source, hands[0]);
  move_source(robot, ctx, a, lift.poses, request_for(robot.belief(), lift));
}

/// Puts the source held in both hands back where they took it up: together down onto its
/// place, the other hand lets go first (the source hangs from the acting one), then the acting
/// one, and both back out along their approaches.
void put_back_with_both(RobotInterface& robot, Context& ctx, const ResolvedAction& a) {
  const Arm arm = *a.arm, second = *a.pour().second_arm;
  const World& w = robot.belief();
  const Manipulation m = manipulation_of(w, a.tool);
  const std::optional<PutBackPoses> p = put_back_poses(w, ctx, a.tool, arm, m);
  CUTPOUR_ASSERT(p.has_value());  // pick_up_with_both noted where it was taken from
  for (const TrajectorySegment& s :
       {TrajectorySegment{"pre-place " + a.tool, arm, {p->above}, Phase::PrePlace, a.tool},
        TrajectorySegment{"place " + a.tool, arm, {p->place}, Phase::Place, a.tool}})
    move_source(robot, ctx, a, s.poses, request_for(robot.belief(), s));
  for (Arm hand : {second, arm})
    robot.open_gripper(hand, std::min(m.opening, w.model().max_gripper_opening(hand)));
  const TrajectorySegment out{"retreat from " + a.tool, arm, {p->retreat}, Phase::Retreat, a.tool};
  const std::vector<Pose> other{backed_out(p->place * a.pour().tool_T_second, p->retreat_distance)};
  const ArmMoveRequest r = request_for(robot.belief(), out);
  with_retries(robot, ctx, r.label, [&] { move_hands(robot, arm, out.poses, other, r); });
}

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
      move_source(robot, ctx, a, {pd.pivot.tilted(next)}, request);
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
  const bool both = a.pour().second_arm.has_value();
  if (!a.tool_held) {
    detect_with_retries(robot, ctx, {std::nullopt, a.tool}, w.object_pose(a.tool).translation());
    if (both)
      pick_up_with_both(robot, ctx, a);
    else
      pick_up(robot, ctx, a, a.tool, SegmentRole::Source, arm);
  }
  source_motion(robot, ctx, a, ActionType::Approaching, segment(a, Phase::Approach), true);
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
  source_motion(robot, ctx, a, ActionType::TiltingBack,
                {"tilt-back", arm, back, Phase::TiltBack, a.object});
  robot.wait(plan.drip_time);
  onset.update(std::nullopt);  // what ran back into the source did not leave it
  const std::optional<double> onset_angle = onset.onset();
  events::write(ctx.log, robot.time(), events::PourOnset{degrees(onset_angle)});
  source_motion(robot, ctx, a, ActionType::Retracting, segment(a, Phase::Retract));
  if (both)
    put_back_with_both(robot, ctx, a);
  else
    put_source_back(robot, ctx, a.tool, arm);
  robot.park_arms();
  Checks checks;
  checks.pour = Checks::Pour{std::round(t.most / kDeg * 1e3) / 1e3,
                             onset_angle ? std::optional(*onset_angle / kDeg) : std::nullopt};
  checks.ok = true;  // judged from the liquid at the end (measure_pour)
  return checks;
}

}  // namespace cutpour::steps
