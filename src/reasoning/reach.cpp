// What the arms reach from a base pose, by the robot's reachability map (docs/robot.md), for
// the location designators reachable-for and visible-for.
#include <bit>
#include <cmath>

#include "grounding.hpp"

namespace cutpour::grounding {

const ReachabilityMaps& reachability_of(const WorldView& w, const Designator& location) {
  const ReachabilityMaps* maps = w.model().reachability();
  if (!maps)
    throw InputError(
        fmt::format("{}reachable-for needs the robot's reachability map, and the "
                    "robot file names none (docs/robot.md)",
                    error_prefix(location.pos())));
  return *maps;
}

std::optional<Arm> reaching_arm(const WorldView& w, const Designator& location) {
  const Value* v = location.find("reachable-for");
  const std::string who(v->as_symbol());
  if (who == "left" || who == "right") return arm_from(who);
  if (who != w.robot_model().name())
    throw InputError(
        fmt::format("{}reachable-for names the robot ({}) or an arm (left, right), "
                    "not '{}'",
                    error_prefix(v->pos()), w.robot_model().name(), who));
  return std::nullopt;
}

void require_robot(const WorldView& w, const Designator& location, const std::string& key) {
  const Value* v = location.find(key);
  if (v && v->as_symbol() != w.robot_model().name())
    throw InputError(fmt::format("{}{} names the robot ({}), not '{}'", error_prefix(v->pos()), key,
                                 w.robot_model().name(), v->as_symbol()));
}

Reach best_reach(const WorldView& w, const Pose& map_T_base, const Vec3& point,
                 std::optional<Arm> arm, const ReachabilityMaps& maps) {
  const RobotModel& robot = w.robot_model();
  const int torso_index = robot.position_index(w.model().config().torso_joint);
  const Joint& torso = robot.actuated_joint(torso_index);
  JointPositions q = w.robot_state().joints;
  const Vec3 in_base = map_T_base.inverse() * point;
  Reach best;
  // The torso from its top down, kTorsoStep apart, and its lowest position.
  for (double t = torso.upper; t > torso.lower - kTorsoStep; t -= kTorsoStep) {
    q[torso_index] = std::max(t, torso.lower);
    const Vec3 in_torso = robot.link_pose(q, "torso_lift_link").inverse() * in_base;
    for (Arm a : {Arm::Right, Arm::Left}) {
      if (arm && a != *arm) continue;
      const std::uint16_t mask = maps.arm(a).mask_at(in_torso);
      const int count = std::popcount(mask);
      if (count > best.orientations) best = {count, a, q[torso_index]};
    }
  }
  return best;
}

}  // namespace cutpour::grounding
