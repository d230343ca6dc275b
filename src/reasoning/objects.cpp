// Matching object designators against the world.
#include <algorithm>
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

/// True when `point` lies in the object's box grown by kPoseTolerance.
bool at_point(const ObjectState& o, const Vec3& point) {
  const Vec3 local = o.pose.inverse() * point;
  return ((local.cwiseAbs() - o.size / 2).array() <= kPoseTolerance).all();
}

/// The kitchen bodies and objects that `d` describes (by type, name and, for objects, the
/// rest of what matching_objects() checks).
std::set<std::string> matching_names(const Designator& d, const WorldView& w) {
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
  std::optional<std::set<std::string>> supports;
  if (auto loc = object.find_designator("location")) {
    if (const Value* p = loc->find("pose")) point = pose_of(*p).translation();
    if (auto on = loc->find_designator("on")) supports = matching_names(*on, world);
  }
  const std::optional<std::string_view> colour = object.find_symbol("colour");
  std::vector<ObjectState> out;
  for (const ObjectState& o : world.objects()) {
    if (!type.empty() && !world.knowledge().is_a(o.type, type)) continue;
    if (name && o.name != *name) continue;
    if (point && !at_point(o, *point)) continue;
    if (supports && !rests_on(world, o, *supports)) continue;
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
  return out;
}

}  // namespace cutpour
