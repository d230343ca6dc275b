// Projection ("what if"): the plan's own motions of an alternative tried in a copy of a world
// (docs/plans.md), which never changes the world it was made from.
#include "cutpour/plans/simulated_robot.hpp"
#include "steps.hpp"

namespace cutpour {

using steps::Move;
using steps::planned_moves;

Projection::Projection(const World& live)
    : start_(live.robot_state()),
      scratch_(live.model_ptr(), live.state()),
      ik_(live.robot_model(), live.model().config().left.tool_frame,
          live.model().config().right.tool_frame) {}

bool Projection::reachable(const ResolvedAction& a, double torso) {
  World& scratch = stand_at(a.map_T_base);
  JointPositions q = start_.joints;
  q[ik_.torso_index()] = torso;
  const Pose base_inv = a.map_T_base.inverse();
  const JointPositions park = scratch.model().with_posture(q, "park");
  bool holding = false;  // the other hand holds the food (between "hold" and "release")
  // What a grasp takes up leaves its place until it is placed again: the hand that holds the
  // knife must not be blocked by the knife where it lay. The scratch world gets it back after.
  std::vector<std::pair<std::string, Pose>> taken;
  struct PutBack {
    World& world;
    std::vector<std::pair<std::string, Pose>>& taken;
    ~PutBack() {
      for (const auto& [name, pose] : taken) world.set_object_pose(name, pose);
    }
  } put_back{scratch, taken};
  const auto take = [&](const std::string& name) {
    // One in a hand already goes with the hand (and cannot be moved away).
    if (name.empty() || !scratch.has_object(name) || scratch.object(name).held_by) return;
    taken.push_back({name, scratch.object_pose(name)});
    scratch.set_object_pose(name, make_pose(Vec3(0, 0, -100)));  // out of every check's way
  };
  const auto put = [&](const std::string& name) {
    for (auto it = taken.begin(); it != taken.end(); ++it)
      if (it->first == name) {
        scratch.set_object_pose(name, it->second);
        taken.erase(it);
        return;
      }
  };
  for (const Move& m : planned_moves(scratch, a)) {
    if (m.phase == Phase::Place) put(m.object);
    holding = (holding || m.phase == Phase::Hold) && m.phase != Phase::Release;
    // As executed: an arm starts a free move into a pre-pose from its park posture, and so
    // does the other arm unless it holds the food.
    if (m.phase == Phase::PreGrasp || m.phase == Phase::PreHold || m.phase == Phase::PrePlace) {
      for (Arm arm : {Arm::Left, Arm::Right})
        if (arm == m.arm || !holding) ik_.arm(arm).insert(ik_.arm(arm).extract(park), &q);
    }
    // The hand opens as the plan opens it before a grasp (a knife's lower finger goes just
    // under the handle: opened wider it would be in the counter).
    if (m.phase == Phase::PreGrasp)
      q[scratch.robot_model().position_index(scratch.model().config().arm(m.arm).gripper_joint)] =
          a.gripper_opening;
    CollisionOptions allowed;
    allowed.may_touch = m.request.may_touch;
    ArmMotionOptions options = plan_motion_options();
    options.ik.accept =
        collision_free(scratch, m.arm, m.request.collision, allowed, AfterTest::LeaveThere);
    std::vector<Pose> straight_poses;
    for (const Pose& p : m.poses) straight_poses.push_back(base_inv * p);
    if (!m.request.straight) {
      const std::optional<JointPositions> solved =
          ik_.solve(m.arm, straight_poses.front(), q, options.ik);
      if (!solved) return false;
      q = *solved;
      straight_poses.erase(straight_poses.begin());
    }
    if (!straight_poses.empty()) {
      try {
        q = plan_arm_motion(ik_, m.arm, q, straight_poses, options).path.back();
      } catch (const Failure&) {
        return false;
      }
    }
    if (m.phase == Phase::Grasp) take(m.object);
  }
  return true;
}

bool Projection::sees(const ResolvedAction& a, double torso) {
  return sees(a.map_T_base, torso, {a.object, a.tool_held ? std::string() : a.tool});
}

bool Projection::sees(const Pose& map_T_base, double torso,
                      const std::vector<std::string>& objects) {
  World& scratch = stand_at(map_T_base);
  JointPositions q = scratch.model().with_posture(start_.joints, "park");
  q[ik_.torso_index()] = torso;
  scratch.set_joints(q);
  const PerceptionOptions seen;
  for (const std::string& name : objects) {
    if (name.empty() || !scratch.has_object(name) || scratch.object(name).held_by) continue;
    scratch.point_head_at(scratch.object_pose(name).translation());
    if (scratch.visible_fraction(name, seen) + 1e-12 < seen.min_visible) return false;
  }
  return true;
}

World& Projection::stand_at(const Pose& map_T_base) {
  scratch_.set_robot_state(start_);
  scratch_.set_base(
      {map_T_base.translation().x(), map_T_base.translation().y(), yaw_of(map_T_base)});
  return scratch_;
}

bool Projection::base_fits(const Pose& map_T_base) {
  for (const CollisionPair& p :
       stand_at(map_T_base).check_collisions(CollisionMode::AvoidAll, Arm::Right).pairs)
    if (p.a == "base_link" || p.a == "torso_lift_link") return false;
  return true;
}

}  // namespace cutpour
