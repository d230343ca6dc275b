#include "cutpour/plans/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace cutpour {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const ObjectState* find(const std::vector<ObjectState>& objects, const std::string& name) {
  for (const ObjectState& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

double tilt_deg(const ObjectState& o) {
  return std::acos(std::clamp(o.pose.linear().col(2).z(), -1.0, 1.0)) / kDeg;
}

}  // namespace

std::vector<Violation> judge_world(const std::vector<ObjectState>& start,
                                   const std::vector<ObjectState>& end, const ObjectRoles& roles,
                                   const std::map<std::string, std::string>& causes,
                                   const VerdictRules& rules) {
  std::vector<Violation> out;
  for (const ObjectState& before : start) {
    const std::string& name = before.name;
    const auto cause = causes.find(name);
    const std::string because = cause == causes.end() ? "" : "; " + cause->second;
    const ObjectState* after = find(end, name);
    if (!after) {
      out.push_back({name, "vanished", 0, 0, fmt::format("{} is no longer in the world", name)});
      continue;
    }
    const double moved = translation_distance(before.pose, after->pose);
    const double turned = rotation_distance(before.pose, after->pose) / kDeg;
    auto violate = [&](const char* rule, const std::string& what) {
      out.push_back({name, rule, moved, turned,
                     fmt::format("{} {} (moved {:.3f} m, turned {:.1f} deg){}", name, what, moved,
                                 turned, because)});
    };
    const auto must_hold = roles.held.find(name);
    if (must_hold != roles.held.end()) {
      if (after->held_by != must_hold->second)
        violate("not-held", fmt::format("is not in the {} hand", arm_name(must_hold->second)));
      continue;
    }
    if (after->held_by) {
      violate("still-held", fmt::format("is still in the {} hand", arm_name(*after->held_by)));
      continue;
    }
    // Where it already was at the start (on the floor, say) it may stay, untouched.
    const bool stayed = moved <= rules.move_tolerance && turned <= rules.turn_tolerance_deg &&
                        after->supported_by == before.supported_by;
    if (after->supported_by == "floor" && !stayed) {
      violate("on-floor", "ended on the floor");
      continue;
    }
    if (after->supported_by.empty() && !stayed) {
      violate("unsupported", "rests on no surface or object");
      continue;
    }
    if (contains(roles.returned, name) || contains(roles.placed, name)) {
      if (tilt_deg(*after) > rules.upright_tolerance_deg)
        violate("not-upright", fmt::format("is tilted {:.1f} deg from upright", tilt_deg(*after)));
      continue;
    }
    if (roles.food == name) {
      if (moved > rules.food_tolerance || after->supported_by != before.supported_by)
        violate("food-moved", fmt::format("left where it was held on {}", before.supported_by));
      continue;
    }
    if (moved > rules.move_tolerance || turned > rules.turn_tolerance_deg)
      violate("moved", "was disturbed");
  }
  return out;
}

}  // namespace cutpour
