// Grounding picking up, placing and holding.
#include <algorithm>

#include "grounding.hpp"

namespace cutpour::grounding {

void resolve_picking_up(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                        std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    const Manipulation& m = manipulation_of(w, o.type);
    const double left = (base.inverse() * o.pose.translation()).y();
    for (Arm arm : arms_to_try(d, "arm",
                               left >= 0 ? std::vector<Arm>{Arm::Left, Arm::Right}
                                         : std::vector<Arm>{Arm::Right, Arm::Left})) {
      if (!hand_free_for(w, arm, o.name) || held_object(w, arm) == o.name) {
        why.note(FailureKind::NoFreeHand,
                 fmt::format("the {} hand is not free for {}", arm_name(arm), o.name));
        continue;
      }
      for (const GraspSpec& g : m.grasps) {
        if (auto want = d.find_symbol("grasp"); want && *want != g.name) continue;
        if (!grasp_is_physical(w, o, grasp_frame(o, m, base) * grasp_pose(g, false), g.name, why))
          continue;
        for (bool turned : {false, true}) {
          ResolvedAction a;
          a.type = ActionType::PickingUp;
          a.object = o.name, a.object_type = o.type;
          a.arm = arm;
          a.grasp = g.name;
          a.grasp_turned = turned;
          a.gripper_opening = std::min(m.opening, max_opening(w));
          a.effort = m.effort;
          a.map_T_base = base;
          a.segments = grasp_trajectory(grasp_frame(o, m, base) * grasp_pose(g, turned), m.pregrasp,
                                        m.lift, arm);
          for (TrajectorySegment& s : a.segments) s.object = o.name;
          a.explanations["arm"] =
              d.has("arm") ? "given"
                           : fmt::format("{}: the hand on the object's side first", arm_name(arm));
          a.explanations["grasp"] = d.has("grasp")
                                        ? "given"
                                        : fmt::format("{}{}: {} knowledge", g.name,
                                                      turned ? " (hand turned)" : "", o.type);
          out.push_back(std::move(a));
        }
      }
      if (m.grasps.empty())
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("{} has no grasps in the knowledge", o.type));
    }
  }
}

void resolve_placing(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    for (Arm arm : arms_to_try(d, "arm", {Arm::Right, Arm::Left})) {
      const std::optional<Pose> gripper_T_object = held_pose(w, arm, o.name);
      if (!gripper_T_object) {
        why.note(FailureKind::DesignatorUnresolvable,
                 d.has("arm") ? fmt::format("{} is not in the {} hand", o.name, arm_name(arm))
                              : fmt::format("{} is in neither hand", o.name));
        continue;
      }
      // Where: the location's pose (turned as it says when it has an orientation), else
      // straight below where it is now, on the surface, turned as it is.
      Vec3 spot = o.pose.translation();
      Mat3 turn = o.pose.linear();
      std::string where = "straight below, on the surface under it";
      if (auto loc = d.find_designator("location")) {
        const Value* p = loc->find("pose");
        if (!p)
          throw Failure(
              FailureKind::DesignatorUnresolvable,
              fmt::format("cannot ground {}: a placing location needs a pose", describe(*loc)));
        spot = pose_of(*p).translation();
        if (p->as_list().size() == 7) turn = pose_of(*p).linear();
        where = "the location's pose";
      }
      const std::optional<Surface> surface = w.surface_below(spot);
      if (!surface) {
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("no surface below ({:.2f}, {:.2f})", spot.x(), spot.y()));
        continue;
      }
      // On the surface, or on an object on it (a cutting board).
      double top = surface->top;
      std::string on = surface->name;
      if (const std::optional<ObjectState> below = object_below(w.objects(), spot, o.name))
        if (top_of(*below) > top) top = top_of(*below), on = below->name;
      Pose map_T_object = o.pose;
      map_T_object.linear() = turn;
      map_T_object.translation() = Vec3(spot.x(), spot.y(), top + o.size.z() / 2 + 0.002);
      const Pose place = map_T_object * gripper_T_object->inverse();
      const Manipulation& m = manipulation_of(w, o.type);
      Pose retreat = place;
      retreat.translation() -= place.linear().col(0) * m.pregrasp;
      ResolvedAction a;
      a.type = ActionType::Placing;
      a.object = o.name, a.object_type = o.type;
      a.arm = arm;
      a.map_T_base = base;
      a.segments = {{"pre-place", arm, {with_z_offset(place, m.lift)}, Phase::PrePlace, o.name},
                    {"place", arm, {place}, Phase::Place, o.name},
                    {"retreat", arm, {retreat}, Phase::Retreat, o.name}};
      a.gripper_opening = std::min(m.opening, max_opening(w));
      a.explanations["arm"] = fmt::format("{}: the hand holding {}", arm_name(arm), o.name);
      a.explanations["location"] = fmt::format("{} (on {})", where, on);
      out.push_back(std::move(a));
    }
  }
}

void resolve_holding(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    const Manipulation& m = manipulation_of(w, o.type);
    if (!m.hold) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} has no hold knowledge", o.type));
      continue;
    }
    const Pose fw = work_frame(o.pose, o.size, base);
    const Vec3 size = work_size(o.pose, o.size, fw);
    for (Arm arm : arms_to_try(d, "arm", {Arm::Left, Arm::Right})) {
      if (held_object(w, arm)) {
        why.note(FailureKind::NoFreeHand, fmt::format("the {} hand is not free", arm_name(arm)));
        continue;
      }
      const Pose map_T_hold = hold_pose(
          fw, size, *m.hold,
          hold_offset(*m.hold, w.knowledge().type(o.type), size.y(), d.find_number("hold-offset")),
          arm);
      ResolvedAction a;
      a.type = ActionType::Holding;
      a.object = o.name, a.object_type = o.type;
      a.arm = arm;
      a.effort = m.effort;
      a.map_T_base = base;
      a.details = HoldDetails{m.hold->press ? HoldMode::Press : HoldMode::Grasp,
                              m.hold->press ? 0.0 : std::min(m.opening, max_opening(w))};
      a.segments = {
          {"pre-hold", arm, {with_z_offset(map_T_hold, kApproachHeight)}, Phase::PreHold, o.name},
          {"hold", arm, {map_T_hold}, Phase::Hold, o.name}};
      a.explanations["arm"] =
          d.has("arm") ? "given" : fmt::format("{}: holds the end on its own side", arm_name(arm));
      out.push_back(std::move(a));
    }
  }
}

}  // namespace cutpour::grounding
