// Collision queries: the robot's link bodies and held objects against everything else.
#include <algorithm>

#include "cutpour/errors.hpp"
#include "cutpour/world/world.hpp"
#include "world_impl.hpp"

namespace cutpour {

CollisionReport World::check_collisions(CollisionMode mode, Arm arm,
                                        const CollisionOptions& options) {
  if (!std::isfinite(options.margin) || options.margin < 0 || options.margin > 0.5)
    throw InputError(fmt::format("collision margin {} m is out of range [0, 0.5]", options.margin));
  CollisionReport report;
  if (mode == CollisionMode::AllowAll) return report;
  Impl& m = *impl_;
  const int a = static_cast<int>(arm);
  const std::string hand_prefix = std::string(arm_prefix(arm)) + "_";
  auto held_by_arm = [&](const ObjectEntry& e) {
    const auto li = m.model.find_link(e.attachment->link);
    return li && m.arm_of_link[*li] == a;
  };
  // may_touch is for the hands and what they hold; the arms touch nothing they may touch.
  auto test = [&](const Body& robot_part, const std::string& name, const Body& other) {
    const bool hand_or_held = robot_part.kind == BodyKind::Object ||
                              m.hand_link[0][robot_part.link] || m.hand_link[1][robot_part.link];
    if (hand_or_held && std::find(options.may_touch.begin(), options.may_touch.end(), other.name) !=
                            options.may_touch.end())
      return;
    // Objects set to pass through each other (set_contacts_enabled) do here as well.
    if (robot_part.kind == BodyKind::Object && m.contacts_off.count(std::minmax(name, other.name)))
      return;
    if (auto d = m.contact_distance(robot_part.body.get(), other.body.get(), options.margin))
      report.pairs.push_back({name, other.name, *d});
  };

  for (const auto& link : m.link_bodies) {
    if (mode == CollisionMode::AllowHand && m.hand_link[a][link->link]) continue;
    for (const auto& k : m.kitchen_bodies) test(*link, link->name, *k);
    for (const ObjectEntry& o : m.objects)
      if (!o.attachment) test(*link, link->name, *o.body);
    // Self-collision: only between the two arms (never adjacent in the tree).
    if (m.arm_of_link[link->link] == 0)
      for (const auto& other : m.link_bodies)
        if (m.arm_of_link[other->link] == 1) test(*link, link->name, *other);
  }
  for (const ObjectEntry& held : m.objects) {
    if (!held.attachment) continue;
    if (mode == CollisionMode::AllowAttached && held_by_arm(held)) continue;
    const int holder = m.model.link_index(held.attachment->link);
    for (const auto& k : m.kitchen_bodies) test(*held.body, held.name, *k);
    for (const ObjectEntry& o : m.objects)
      if (&o != &held && !o.attachment) test(*held.body, held.name, *o.body);
    // The holding hand touches its object by design; every other link counts.
    const int holder_arm = m.arm_of_link[holder];
    for (const auto& link : m.link_bodies) {
      const bool own_hand = holder_arm >= 0 && m.hand_link[holder_arm][link->link];
      if (!own_hand && link->link != holder && !options.held_may_touch_robot)
        test(*held.body, held.name, *link);
    }
  }
  std::stable_sort(
      report.pairs.begin(), report.pairs.end(),
      [](const CollisionPair& x, const CollisionPair& y) { return x.distance < y.distance; });
  return report;
}

}  // namespace cutpour
