// Grounding the actions that move the head, the base or the arms without objects: detecting,
// looking, navigating, parking and the atomic arm motions.
#include "grounding.hpp"

namespace cutpour::grounding {
namespace {

Vec3 point_of(const Designator& d, const WorldView& w, std::string* why) {
  if (auto o = d.find_designator("object")) {
    const ObjectState obj = ground(*o, w).front();
    *why = fmt::format("the centre of {}", obj.name);
    return obj.pose.translation();
  }
  const Value* p = d.find("pose");
  if (!p) {
    if (auto loc = d.find_designator("location")) p = loc->find("pose");
  }
  if (!p)
    throw Failure(FailureKind::DesignatorUnresolvable,
                  fmt::format("cannot ground {}: it names no object or pose", describe(d)));
  *why = "the given pose";
  return pose_of(*p).translation();
}

ResolvedAction action_of(const Designator& d, const Pose& base) {
  ResolvedAction a;
  a.type = parse_action_type(d.type());
  a.map_T_base = base;
  return a;
}

}  // namespace

void resolve_detecting(const Designator& d, const WorldView& w, const Pose& base, Why&,
                       std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  const ObjectState o = ground(d.designator("object"), w).front();
  a.object = o.name, a.object_type = o.type;
  a.details = LookDetails{o.pose.translation()};
  a.explanations["look_point"] = fmt::format("look at {} where the world last saw it", o.name);
  out.push_back(std::move(a));
}

void resolve_looking(const Designator& d, const WorldView& w, const Pose& base, Why&,
                     std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  std::string why;
  a.details = LookDetails{point_of(d, w, &why)};
  a.explanations["look_point"] = why;
  out.push_back(std::move(a));
}

void resolve_navigating(const Designator& d, const WorldView&, const Pose& base, Why&,
                        std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  const Value* p = d.find("pose");
  if (!p && d.find_designator("location")) p = d.find_designator("location")->find("pose");
  if (!p)
    throw Failure(FailureKind::DesignatorUnresolvable,
                  fmt::format("cannot ground {}: no target pose", describe(d)));
  const Pose target = pose_of(*p);
  a.details = NavigateDetails{
      planar_pose(target.translation().x(), target.translation().y(), yaw_of(target))};
  a.explanations["target"] = "the given pose, on the floor";
  out.push_back(std::move(a));
}

void resolve_parking(const Designator& d, const WorldView&, const Pose& base, Why&,
                     std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  if (auto arm = d.find_symbol("arm")) a.arm = arm_from(*arm);
  a.explanations["arm"] = a.arm ? "given" : "both arms";
  out.push_back(std::move(a));
}

void resolve_atomic(const Designator& d, const WorldView&, const Pose& base, Why&,
                    std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const Value* poses = d.find(fmt::format("{}-poses", arm_name(arm)));
    if (!poses) continue;
    TrajectorySegment s{std::string(d.type()), arm, {}, Phase::Atomic, ""};
    for (const Value& p : poses->as_list()) s.poses.push_back(pose_of(p));
    if (!s.poses.empty()) a.segments.push_back(s);  // an empty list: that arm stays
  }
  a.details =
      AtomicDetails{parse_collision_mode(d.find_symbol("collision-mode").value_or("allow-all"))};
  a.explanations["collision_mode"] =
      d.has("collision-mode") ? "given" : "allow-all, as the thesis' atomic actions";
  out.push_back(std::move(a));
}

}  // namespace cutpour::grounding
