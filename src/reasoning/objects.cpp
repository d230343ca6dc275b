// Matching object designators against the world.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "cutpour/knowledge/colours.hpp"
#include "grounding.hpp"

namespace cutpour {

using grounding::pose_of;

std::optional<std::string> held_object(const WorldView& world, Arm arm) {
  for (const ObjectState& o : world.objects())
    if (o.held_by == arm) return o.name;
  return std::nullopt;
}

namespace {

constexpr double kPoseTolerance = 0.05;  // m: an object is at a pose within its box grown so much
using grounding::footprint_distance;

/// True when `point` lies in the object's box grown by kPoseTolerance.
bool at_point(const ObjectState& o, const Vec3& point) {
  const Vec3 local = o.pose.inverse() * point;
  return ((local.cwiseAbs() - o.size / 2).array() <= kPoseTolerance).all();
}

/// True when `o` rests on one of `supports`, directly or on something resting on it.
bool rests_on(const WorldView& w, const ObjectState& o, const std::set<std::string>& supports) {
  std::string below = o.supported_by;
  for (int depth = 0; depth < 16 && !below.empty(); ++depth) {
    if (supports.count(below)) return true;
    if (!w.has_object(below)) return false;
    below = w.object(below).supported_by;
  }
  return false;
}

}  // namespace

namespace grounding {

double footprint_distance(const WorldView& w, const std::string& name, const Vec3& point) {
  const AABB box = footprint(w, name);
  const double dx = std::max({box.min.x() - point.x(), 0.0, point.x() - box.max.x()});
  const double dy = std::max({box.min.y() - point.y(), 0.0, point.y() - box.max.y()});
  return std::hypot(dx, dy);
}

std::optional<Nearness> nearness_of(const Designator& location, const WorldView& w) {
  const auto near = location.find_designator("near");
  const Value* distance = location.find("distance");
  if (distance && !near)
    throw InputError(fmt::format("{}a location's distance needs near: near what?",
                                 error_prefix(location.pos())));
  if (!near) return std::nullopt;
  return Nearness{matching_places(*near, w), distance ? distance->as_number() : kNearDistance};
}

}  // namespace grounding

std::set<std::string> matching_places(const Designator& d, const WorldView& w) {
  std::set<std::string> names;
  const std::string type(d.type());
  const std::optional<std::string> name = designated_name(d);
  if (!d.has("pose") && !d.has("location") && !d.has("colour")) {
    for (const KitchenBody& b : w.kitchen().bodies)
      if ((type.empty() || w.knowledge().is_a(b.type, type)) && (!name || b.name == *name))
        names.insert(b.name);
  }
  for (const ObjectState& o : matching_objects(d, w)) names.insert(o.name);
  return names;
}

AABB footprint(const WorldView& w, const std::string& name) {
  if (w.has_object(name)) {
    const ObjectState& o = w.object(name);
    return AABB{-o.size / 2, o.size / 2}.transformed(o.pose);
  }
  for (const KitchenBody& b : w.kitchen().bodies)
    if (b.name == name) return b.box;
  throw InputError(fmt::format("no kitchen body or object named '{}'", name));
}

std::optional<std::string> designated_name(const Designator& d) {
  const Value* v = d.find("name");
  if (!v) return std::nullopt;
  return std::string(v->is_symbol() ? v->as_symbol() : v->as_string());
}

std::vector<ObjectState> matching_objects(const Designator& object, const WorldView& world) {
  const std::string type(object.type());
  if (!type.empty() && !world.knowledge().has(type))
    throw InputError(fmt::format("{}unknown object type '{}'", error_prefix(object.pos()), type));
  const std::optional<std::string> name = designated_name(object);
  std::optional<Vec3> point;
  if (const Value* p = object.find("pose")) point = pose_of(*p).translation();
  std::optional<std::set<std::string>> supports, near;
  double within = grounding::kNearDistance;
  // reachable-for: within reach from where the robot stands, by the reachability map.
  const ReachabilityMaps* maps = nullptr;
  std::optional<Arm> reaching;
  if (auto loc = object.find_designator("location")) {
    for (const char* key : {"visible-for", "object"})
      if (loc->has(key))
        throw InputError(fmt::format(
            "{}an object's location cannot take {}: it is for navigating (where the robot "
            "is to stand); detecting finds what the camera sees",
            error_prefix(loc->pos()), key));
    if (loc->has("reachable-for")) {
      maps = &grounding::reachability_of(world, *loc);
      reaching = grounding::reaching_arm(world, *loc);
    }
    if (const Value* p = loc->find("pose")) point = pose_of(*p).translation();
    if (auto on = loc->find_designator("on")) supports = matching_places(*on, world);
    if (const auto n = grounding::nearness_of(*loc, world)) near = n->places, within = n->within;
  }
  // How far an object is from the nearest of what it is to be near (itself aside).
  const auto nearness = [&](const ObjectState& o) {
    double best = std::numeric_limits<double>::infinity();
    for (const std::string& n : *near)
      if (n != o.name) best = std::min(best, footprint_distance(world, n, o.pose.translation()));
    return best;
  };
  const std::optional<std::string_view> colour = object.find_symbol("colour");
  std::vector<ObjectState> out;
  for (const ObjectState& o : world.objects()) {
    if (!type.empty() && !world.knowledge().is_a(o.type, type)) continue;
    if (name && o.name != *name) continue;
    if (point && !at_point(o, *point)) continue;
    if (supports && !rests_on(world, o, *supports)) continue;
    if (near && !(nearness(o) <= within)) continue;
    if (maps && grounding::best_reach(world, grounding::base_pose(world), o.pose.translation(),
                                      reaching, *maps)
                        .orientations < grounding::kMinReach)
      continue;
    if (colour) {
      const auto& rgba = world.knowledge().type(o.type).colour;
      if (!rgba || colour_name(*rgba) != *colour) continue;
    }
    out.push_back(o);
  }
  const Vec3 base(world.robot_state().base.x, world.robot_state().base.y, 0);
  std::stable_sort(out.begin(), out.end(), [&](const ObjectState& a, const ObjectState& b) {
    const Vec3 pa(a.pose.translation().x(), a.pose.translation().y(), 0),
        pb(b.pose.translation().x(), b.pose.translation().y(), 0);
    return (pa - base).norm() < (pb - base).norm();
  });
  if (near)  // the nearest to what they are near first
    std::stable_sort(out.begin(), out.end(), [&](const ObjectState& a, const ObjectState& b) {
      return nearness(a) < nearness(b);
    });
  return out;
}

}  // namespace cutpour
