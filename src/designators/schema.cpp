#include "cutpour/designators/schema.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "cutpour/knowledge/colours.hpp"

namespace cutpour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<PropertySpec> make_property_specs() {
  const std::vector<std::string_view> arms{"left", "right"};
  return {
      {"object",
       ValueType::ObjectDesignator,
       "",
       0,
       0,
       false,
       {},
       "The object acted on. For pouring: the container poured into (the target). Locations "
       "with `reachable-for` or `visible-for`: what must be reached or seen from there."},
      {"target",
       ValueType::ObjectDesignator,
       "",
       0,
       0,
       false,
       {},
       "Pouring only: another name for `object`, the container poured into; renamed to "
       "`object` by validation. Giving both is an error."},
      {"source",
       ValueType::ObjectDesignator,
       "",
       0,
       0,
       false,
       {},
       "Pouring: the container poured from. May be left out: it is then inferred (the object "
       "held or found)."},
      {"tool",
       ValueType::ObjectDesignator,
       "",
       0,
       0,
       false,
       {},
       "Cutting: the knife. Inferred from the object type when left out."},
      {"arm",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {"left", "right", "both"},
       "The arm that acts: cuts (holds the tool), pours (holds the source), grasps, parks. "
       "`both`: a pour from a source taken by two handles (a pot), one in each hand."},
      {"holding-arm", ValueType::Symbol, "", 0, 0, false, arms,
       "Cutting: the arm that holds the object still. Must differ from `arm`."},
      {"grasp",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {"top", "front", "left", "right", "back", "handle", "blade", "tip", "left-top", "right-top"},
       "How the gripper takes the object (a grasp of its type's knowledge: `handle`, `blade` "
       "and `tip` are a knife's); for cutting the slice position (left-top, right-top)."},
      {"side",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {"left", "right", "front", "back"},
       "Pouring: the side of the target that the source approaches from."},
      {"slice-thickness",
       ValueType::Number,
       "m",
       0.002,
       0.2,
       false,
       {},
       "Cutting: thickness d of each slice; as many slices as fit beside the holding hand, the "
       "heel what remains (the thesis' rule, `cut.rule: thesis`, divides the length equally "
       "instead). At least 2 mm, about a blade's thickness."},
      {"technique",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {"slicing", "halving", "quartering"},
       "Cutting: slices of a thickness, two equal halves (one cut through the middle) or four "
       "equal quarters (the middle, then each half's middle). Inferred from the food's "
       "knowledge (`cut.technique`, slicing unless it says otherwise)."},
      {"slice-count",
       ValueType::Integer,
       "",
       1,
       100,
       false,
       {},
       "Cutting: number of slices N, each of the slice-thickness (given, or the food's "
       "default); at most as many as fit."},
      {"hold-offset",
       ValueType::Number,
       "m",
       0,
       0.5,
       false,
       {},
       "Cutting, holding: how far from the object's centre, along its length, the holding hand "
       "presses or grasps (bread 0.1 m from its knowledge, scaled to the loaf's length; kept so "
       "that the hand stays on the food). A cut that no place reaches is tried again held at "
       "the middle (docs/plans.md)."},
      {"tilt-angle",
       ValueType::Number,
       "deg",
       0,
       180,
       true,
       {},
       "Pouring: how far the source is tilted."},
      {"duration",
       ValueType::Number,
       "s",
       0,
       600,
       true,
       {},
       "Pouring: the longest the source stays at tilt-angle, its most tilted (the thesis' "
       "wait); the flow control tilts back earlier when the amount has left."},
      {"amount",
       ValueType::Number,
       "ml",
       0,
       10000,
       true,
       {},
       "Pouring: how much liquid to pour; without it, until the source is empty or the "
       "target full."},
      {"location",
       ValueType::LocationDesignator,
       "",
       0,
       0,
       false,
       {},
       "Where: the place to put the object, to go to, to look at or to search."},
      {"pose",
       ValueType::PoseValue,
       "m",
       0,
       0,
       false,
       {},
       "A pose in the map frame: (x y z) or (x y z qx qy qz qw). Navigating and looking: the "
       "goal; objects: where the object is."},
      {"left-poses",
       ValueType::PoseList,
       "m",
       0,
       0,
       false,
       {},
       "Atomic actions: the left gripper's poses in the map frame, in order."},
      {"right-poses",
       ValueType::PoseList,
       "m",
       0,
       0,
       false,
       {},
       "Atomic actions: the right gripper's poses in the map frame, in order."},
      {"collision-mode",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {"avoid-all", "allow-hand", "allow-attached", "allow-all"},
       "Atomic actions: which contacts the arm motion may make."},
      {"colour", ValueType::Symbol, "", 0, 0, false, colour_names(),
       "Objects: the colour name nearest the object's colour (docs/designators.md)."},
      {"on",
       ValueType::ObjectDesignator,
       "",
       0,
       0,
       false,
       {},
       "Locations: on top of this object or kitchen body (a counter-top, the island, a plate), "
       "resting on it or on something that rests on it."},
      {"near",
       ValueType::ObjectDesignator,
       "",
       0,
       0,
       false,
       {},
       "Locations: within `distance` of this object or kitchen body (its centre from the other's "
       "footprint, seen from above), the nearest first."},
      {"distance",
       ValueType::Number,
       "m",
       0,
       10,
       false,
       {},
       "Locations with `near`: how near. Objects: the centre from the other's footprint, 0.3 m "
       "when not given; navigating: the base's centre from it, 0.55 m."},
      {"reachable-for",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {},
       "Locations: where the robot (its name, `pr2`) or one arm (`left`, `right`) reaches the "
       "location's `object` (navigating: a place for the base, ranked by the reachability map; "
       "objects: within reach from where the robot stands)."},
      {"visible-for",
       ValueType::Symbol,
       "",
       0,
       0,
       false,
       {},
       "Locations: where the robot's head camera (the robot's name, `pr2`) sees the location's "
       "`object` (navigating: a place for the base from which the camera, pointed at it, would "
       "see it unhidden)."},
      {"name",
       ValueType::Name,
       "",
       0,
       0,
       false,
       {},
       "Objects: the name of one particular object, e.g. cup-2."},
  };
}

std::vector<ActionSpec> make_action_specs() {
  const std::vector<PropertyUse> atomic{
      {"left-poses"}, {"right-poses"}, {"collision-mode", false, "allow-all"}};
  const std::vector<std::vector<std::string_view>> some_poses{{"left-poses", "right-poses"}};
  const auto atomic_action = [&](std::string_view type, std::string_view doc) {
    return ActionSpec{type, true, doc, atomic, some_poses, {}, {}};
  };
  return {
      {"cutting",
       false,
       "Cut the object into slices, holding it with one arm and the knife with the other. "
       "`slicing` with an `object` is accepted as this action (the thesis' name).",
       {{"object", true},
        {"tool"},
        {"arm"},
        {"holding-arm"},
        {"grasp"},
        {"technique"},
        {"slice-thickness", false, "0.02"},
        {"slice-count"},
        {"hold-offset"}},
       {},
       {},
       {}},
      {"pouring",
       false,
       "Pour from the source into the object (the target): approach, tilt under flow control "
       "until the amount has left (or the source is empty, or the target full), tilt back.",
       {{"object", true},
        {"source"},
        {"arm"},
        {"grasp"},
        {"side"},
        {"tilt-angle", false, "100"},
        {"duration", false, "2"},
        {"amount"}},
       {},
       {},
       {{"target", "object"}}},
      {"picking-up",
       false,
       "Grasp the object and lift it.",
       {{"object", true}, {"arm"}, {"grasp"}},
       {},
       {},
       {}},
      {"placing",
       false,
       "Put the held object down at the location, turned as its pose says when that has an "
       "orientation.",
       {{"object", true}, {"arm"}, {"location"}},
       {},
       {},
       {}},
      {"holding",
       false,
       "Hold the object still (at its edge) while the other arm works.",
       {{"object", true}, {"arm"}, {"grasp"}, {"hold-offset"}},
       {},
       {},
       {}},
      {"detecting",
       false,
       "Find the object with the head camera.",
       {{"object", true}, {"location"}},
       {},
       {},
       {}},
      {"navigating",
       false,
       "Drive the base to the location or pose.",
       {{"location"}, {"pose"}},
       {{"location", "pose"}},
       {{"location", "pose"}},
       {}},
      {"parking",
       false,
       "Move the arm (both when no arm is given) to its park position.",
       {{"arm"}},
       {},
       {},
       {}},
      {"looking",
       false,
       "Point the head at the object, location or pose.",
       {{"object"}, {"location"}, {"pose"}},
       {{"object", "location", "pose"}},
       {{"object", "location", "pose"}},
       {}},
      atomic_action("approaching", "Move the grippers through the poses towards the object."),
      atomic_action("slicing", "Move the knife down through the object (one slice)."),
      atomic_action("tilting", "Tilt the held source over the target."),
      atomic_action("tilting-back", "Tilt the held source back upright."),
      atomic_action("retracting", "Move the grippers away from the object."),
  };
}

std::string range_text(const PropertySpec& p) {
  if (!p.choices.empty()) {
    std::string out;
    for (std::string_view c : p.choices) out += (out.empty() ? "" : " \\| ") + std::string(c);
    return out;
  }
  if (p.type != ValueType::Number && p.type != ValueType::Integer) return "";
  const std::string max = p.max == kInf ? "inf)" : fmt::format("{}]", p.max);
  return fmt::format("{}{}, {}", p.min_open ? "(" : "[", p.min, max);
}

std::string_view type_text(ValueType t) {
  switch (t) {
    case ValueType::Symbol:
      return "symbol";
    case ValueType::Number:
      return "number";
    case ValueType::Integer:
      return "integer";
    case ValueType::Name:
      return "symbol or string";
    case ValueType::ObjectDesignator:
      return "object designator";
    case ValueType::LocationDesignator:
      return "location designator";
    case ValueType::PoseValue:
      return "pose";
    case ValueType::PoseList:
      return "list of poses";
  }
  return "";
}

}  // namespace

const std::vector<PropertySpec>& property_specs() {
  static const std::vector<PropertySpec> specs = make_property_specs();
  return specs;
}

const std::vector<ActionSpec>& action_specs() {
  static const std::vector<ActionSpec> specs = make_action_specs();
  return specs;
}

const std::vector<PropertyUse>& object_properties() {
  static const std::vector<PropertyUse> uses{{"name"}, {"pose"}, {"location"}, {"colour"}};
  return uses;
}

const std::vector<PropertyUse>& location_properties() {
  static const std::vector<PropertyUse> uses{
      {"pose"}, {"on"}, {"near"}, {"distance"}, {"object"}, {"reachable-for"}, {"visible-for"}};
  return uses;
}

const PropertySpec* find_property_spec(std::string_view key) {
  const auto& specs = property_specs();
  const auto it =
      std::find_if(specs.begin(), specs.end(), [&](const PropertySpec& p) { return p.key == key; });
  return it == specs.end() ? nullptr : &*it;
}

const ActionSpec* find_action_spec(std::string_view type) {
  const auto& specs = action_specs();
  const auto it =
      std::find_if(specs.begin(), specs.end(), [&](const ActionSpec& a) { return a.type == type; });
  return it == specs.end() ? nullptr : &*it;
}

std::string schema_markdown() {
  std::string out = "### Action types\n\n| type | kind | properties (**required**) | what |\n";
  out += "|---|---|---|---|\n";
  for (const ActionSpec& a : action_specs()) {
    std::string props;
    for (const PropertyUse& u : a.properties) {
      const std::string key = fmt::format("`{}`", u.key);
      props += (props.empty() ? "" : ", ") + (u.required ? "**" + key + "**" : key);
    }
    for (const auto& group : a.at_least_one) {
      std::string keys;
      for (std::string_view k : group) keys += (keys.empty() ? "" : " or ") + std::string(k);
      props += fmt::format("; at least one of {}", keys);
    }
    for (const auto& group : a.at_most_one) {
      std::string keys;
      for (std::string_view k : group) keys += (keys.empty() ? "" : ", ") + std::string(k);
      props += fmt::format("; at most one of {}", keys);
    }
    out += fmt::format("| `{}` | {} | {} | {} |\n", a.type, a.atomic ? "atomic" : "plan", props,
                       a.doc);
  }
  out +=
      "\n### Properties\n\n| property | value | unit | range or choices | default | taken by "
      "| meaning |\n|---|---|---|---|---|---|---|\n";
  for (const PropertySpec& p : property_specs()) {
    std::string users;
    std::string defaults;
    for (const ActionSpec& a : action_specs()) {
      for (const PropertyUse& u : a.properties) {
        if (u.key != p.key) continue;
        users += (users.empty() ? "" : ", ") + std::string(a.type);
        if (!u.default_value.empty() && defaults.find(u.default_value) == std::string::npos) {
          defaults += (defaults.empty() ? "" : ", ") + std::string(u.default_value);
        }
      }
      for (const auto& [alias, key] : a.property_aliases) {
        if (alias == p.key) users += (users.empty() ? "" : ", ") + std::string(a.type);
      }
    }
    for (const PropertyUse& u : object_properties()) {
      if (u.key == p.key) users += (users.empty() ? "" : ", ") + std::string("objects");
    }
    for (const PropertyUse& u : location_properties()) {
      if (u.key == p.key) users += (users.empty() ? "" : ", ") + std::string("locations");
    }
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", p.key, type_text(p.type), p.unit,
                       range_text(p), defaults, users, p.doc);
  }
  return out;
}

}  // namespace cutpour
