// Handling objects, the steps several plans share: detecting with retries, taking up, putting
// back where it lay, holding the food.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour::steps {

std::vector<Detection> detect_with_retries(RobotInterface& robot, Context& ctx,
                                           const PerceptionQuery& q, const Vec3& look) {
  const int torso = robot.ik().torso_index();
  const Joint& joint = robot.belief().robot_model().actuated_joint(torso);
  const double height = robot.torso();
  const double views[] = {height, height + 0.1, height - 0.1, joint.upper, joint.lower};
  const auto restore = [&] {
    if (std::abs(height - robot.torso()) > 1e-9) robot.move_torso(height);
  };
  for (int i = 1;; ++i) {
    const double h = std::clamp(views[std::min(i - 1, 4)], joint.lower, joint.upper);
    if (std::abs(h - robot.torso()) > 1e-9) robot.move_torso(h);
    robot.look_at(look);
    try {
      std::vector<Detection> found = robot.detect(q);
      restore();
      return found;
    } catch (const Failure& f) {
      log_failure(ctx.log, robot.time(), f, std::nullopt, i);
      const RecoveryRule* rule = recovery_for(RecoveryStage::Detection, std::nullopt, f.kind());
      if (!rule || i >= ctx.options.detect_attempts) {
        restore();
        throw;
      }
      ++ctx.retries;
      events::Recovery r{std::string(rule->name)};
      r.attempt = i + 1;
      events::write(ctx.log, robot.time(), r);
    }
  }
}

bool in_view(RobotInterface& robot, const std::string& object) {
  const PerceptionOptions seen;
  robot.look_at(robot.belief().object_pose(object).translation());
  return robot.belief().visible_fraction(object, seen) + 1e-12 >= seen.min_visible;
}

void pick_up(RobotInterface& robot, Context& ctx, const ResolvedAction& a,
             const std::string& object, SegmentRole role, Arm arm) {
  ctx.picked_from[object] = robot.belief().object_pose(object);
  robot.open_gripper(arm, a.gripper_opening);
  run_segment(robot, ctx, a, Phase::PreGrasp, role);
  run_segment(robot, ctx, a, Phase::Grasp, role);
  close_on(robot, arm, object, a.effort, "took");
  run_segment(robot, ctx, a, Phase::Lift, role);
}

void close_on(RobotInterface& robot, Arm arm, const std::string& object, double effort,
              std::string_view what) {
  const std::string got = robot.close_gripper(arm, effort);
  if (got != object)
    throw Failure(FailureKind::ManipulationLowLevelFailure,
                  fmt::format("the {} hand {} {} instead of {}", arm_name(arm), what, got, object));
}

Pose backed_out(Pose p, double distance) {
  p.translation() -= p.linear().col(0) * distance;
  return p;
}

std::optional<PutBackPoses> put_back_poses(const World& w, const Context& ctx,
                                           const std::string& object, Arm arm,
                                           const Manipulation& m) {
  const auto from = ctx.picked_from.find(object);
  if (from == ctx.picked_from.end()) return std::nullopt;
  const Pose gripper_T_object = w.link_pose(tool_frame(w, arm)).inverse() * w.object_pose(object);
  const Pose back_in_place = from->second * gripper_T_object.inverse();
  PutBackPoses p{back_in_place, back_in_place, back_in_place, 0};
  p.place.translation().z() +=
      ctx.options.plan.place_drop;  // let it drop the last millimetres onto the surface
  const TakeUpDistances moves =
      take_up_distances(w.objects(), w.object(object), from->second, {m.pregrasp, m.lift});
  p.above.translation().z() += moves.lift;
  p.retreat_distance = moves.pregrasp;  // as resolved
  p.retreat = backed_out(back_in_place, p.retreat_distance);
  return p;
}

/// Holding it as it is held now.
bool put_back(RobotInterface& robot, Context& ctx, const std::string& object, Arm arm,
              const Manipulation& m) {
  const World& w = robot.belief();
  const std::optional<PutBackPoses> p = put_back_poses(w, ctx, object, arm, m);
  if (!p) return false;
  run_segment(robot, ctx, {"pre-place " + object, arm, {p->above}, Phase::PrePlace, object},
              {p->place, p->retreat});
  run_segment(robot, ctx, {"place " + object, arm, {p->place}, Phase::Place, object});
  robot.open_gripper(arm, std::min(m.opening, w.model().max_gripper_opening(arm)));
  run_segment(robot, ctx, {"retreat from " + object, arm, {p->retreat}, Phase::Retreat, object});
  return true;
}

void hold_food(RobotInterface& robot, Context& ctx, const ResolvedAction& a, Arm holder,
               HoldMode mode, double opening) {
  robot.open_gripper(holder, mode == HoldMode::Press ? 0.0 : opening);
  run_segment(robot, ctx, a, Phase::PreHold);
  run_segment(robot, ctx, a, Phase::Hold);
  // A round food rolls from under fingers that only rest on it: they bear down.
  if (mode == HoldMode::Press && robot.belief().object(a.object).piece)
    robot.bear_down(holder, a.object);
  if (mode == HoldMode::Grasp) {
    ctx.picked_from[a.object] = robot.belief().object_pose(a.object);
    close_on(robot, holder, a.object, a.effort, "held");
  }
}

std::string pose_list(const Pose& p) {
  const std::array<double, 7> v = to_array(p);
  return fmt::format("({})", fmt::join(v, " "));
}

std::vector<double> pose_values(const Pose& p) {
  const std::array<double, 7> v = to_array(p);
  return {v.begin(), v.end()};
}

Designator picking_up(const std::string& object, const std::string& grasp, std::optional<Arm> arm) {
  return validate(
      parse_sexpr(fmt::format("(an action (type picking-up) (object (an object (name {}))){}{})",
                              object, grasp.empty() ? "" : fmt::format(" (grasp {})", grasp),
                              arm ? fmt::format(" (arm {})", arm_name(*arm)) : "")));
}

Outcome take_up(RobotInterface& robot, Context& ctx, const std::string& object,
                const std::string& grasp, std::optional<Arm> arm) {
  const Designator pick = picking_up(object, grasp, arm);
  Outcome picked;
  try {
    go_to_placement(pick, robot, ctx.log, ctx.options);
    try_alternatives(pick, robot, ctx, picked);
  } catch (const Failure& f) {
    record_failure(picked, f, ctx.log, robot.time());
  }
  return picked;
}

Outcome lay_down(RobotInterface& robot, Context& ctx, const std::string& object,
                 const std::string& location, const std::optional<std::pair<Pose, double>>& from) {
  const Designator place = validate(parse_sexpr(fmt::format(
      "(an action (type placing) (object (an object (name {}))) (location (a location {})))",
      object, location)));
  Outcome placed;
  try {
    // What the hand holds clear of the counter while the robot moves; a knife taken by its tip
    // may meet the counter on the way there: the base backs away first.
    const std::optional<Arm> hand = robot.belief().object(object).held_by;
    if (const std::optional<Failure> f =
            hand ? park_holding(robot, ctx.log, *hand, "laying it down") : std::nullopt)
      throw *f;
    robot.park_arms();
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

}  // namespace cutpour::steps
