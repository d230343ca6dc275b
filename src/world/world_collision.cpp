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
  auto held_by_arm = [&](const ObjectEntry& e) {
    const auto li = m.model.find_link(e.attachment->link);
    return li && m.arm_of_link[*li] == a;
  };
  // Each body's box once: every part is tested against every other body.
  std::vector<BodyBox> kitchen, links, objects;
  for (const auto& k : m.kitchen_bodies) kitchen.push_back(box_of(*k));
  for (const auto& l : m.link_bodies) links.push_back(box_of(*l));
  for (const ObjectEntry& o : m.objects) objects.push_back(box_of(*o.body));
  const auto done = [&] { return options.first_only && !report.pairs.empty(); };
  // may_touch is for the hands and what they hold; the arms touch nothing they may touch.
  auto test = [&](const BodyBox& part, const BodyBox& other) {
    if (done()) return;
    const Body& robot_part = *part.body;
    const std::string& name = robot_part.name;
    const bool hand_or_held = robot_part.kind == BodyKind::Object ||
                              m.hand_link[0][robot_part.link] || m.hand_link[1][robot_part.link];
    if (hand_or_held && std::find(options.may_touch.begin(), options.may_touch.end(),
                                  other.body->name) != options.may_touch.end())
      return;
    // Objects set to pass through each other (set_contacts_enabled) do here as well.
    if (robot_part.kind == BodyKind::Object &&
        m.contacts_off.count(std::minmax(name, other.body->name)))
      return;
    if (auto d = m.contact_distance(part, other, options.margin))
      report.pairs.push_back({name, other.body->name, *d});
  };

  const auto in_arm = [&](int link) { return !options.only_arm || m.arm_of_link[link] == a; };
  const auto test_free_bodies = [&](const BodyBox& part) {
    for (const BodyBox& k : kitchen) test(part, k);
    for (size_t o = 0; o < m.objects.size(); ++o)
      if (!m.objects[o].attachment && objects[o].body != part.body) test(part, objects[o]);
  };
  for (size_t l = 0; l < links.size() && !done(); ++l) {
    const int link = m.link_bodies[l]->link;
    if (mode == CollisionMode::AllowHand && m.hand_link[a][link]) continue;
    if (in_arm(link)) test_free_bodies(links[l]);
    // Self-collision: only between the two arms (never adjacent in the tree). Every such pair
    // involves either arm, so only_arm keeps them all.
    if (m.arm_of_link[link] == 0)
      for (size_t other = 0; other < links.size(); ++other)
        if (m.arm_of_link[m.link_bodies[other]->link] == 1) test(links[l], links[other]);
  }
  for (size_t h = 0; h < m.objects.size() && !done(); ++h) {
    const ObjectEntry& held = m.objects[h];
    if (!held.attachment) continue;
    if (mode == CollisionMode::AllowAttached && held_by_arm(held)) continue;
    const bool mine = !options.only_arm || held_by_arm(held);
    if (mine) test_free_bodies(objects[h]);
    // The holding hand touches its object by design; every other link counts, but for the other
    // hand on an object it may touch (a pot held by both handles).
    const int holder = m.model.link_index(held.attachment->link);
    const int holder_arm = m.arm_of_link[holder];
    const bool hands_may_touch = std::find(options.may_touch.begin(), options.may_touch.end(),
                                           held.body->name) != options.may_touch.end();
    for (size_t l = 0; l < links.size(); ++l) {
      const int link = m.link_bodies[l]->link;
      const bool own_hand = holder_arm >= 0 && m.hand_link[holder_arm][link];
      const bool a_hand = m.hand_link[0][link] || m.hand_link[1][link];
      if (hands_may_touch && a_hand) continue;
      if (!own_hand && link != holder && !options.held_may_touch_robot && (mine || in_arm(link)))
        test(objects[h], links[l]);
    }
  }
  std::stable_sort(
      report.pairs.begin(), report.pairs.end(),
      [](const CollisionPair& x, const CollisionPair& y) { return x.distance < y.distance; });
  return report;
}

}  // namespace cutpour
