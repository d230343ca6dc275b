#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {

namespace {

constexpr double kMaxCoordinate = 100.0;  // m: poses lie within the map's bounds (docs)

// Where a value is: its source position if parsed from text, else its JSON path.
struct Where {
  SourcePos pos;
  std::string path;

  Where child(std::string_view key, SourcePos child_pos) const {
    return {child_pos, fmt::format("{}.{}", path, key)};
  }
  Where item(std::size_t i, SourcePos item_pos) const {
    return {item_pos, fmt::format("{}[{}]", path, i)};
  }
};

[[noreturn]] void fail(const Where& where, const std::string& message) {
  if (where.pos.line > 0) throw InputError(error_prefix(where.pos) + message);
  throw InputError(fmt::format("designator: {}: {}", where.path, message));
}

std::string join(const std::vector<std::string_view>& words, std::string_view sep) {
  std::string out;
  for (std::string_view w : words) out += (out.empty() ? "" : std::string(sep)) + std::string(w);
  return out;
}

Designator check_designator(const Designator& d, const Where& where);

void require_finite(double x, std::string_view key, const Where& where) {
  if (!std::isfinite(x)) fail(where, fmt::format("{} must be a finite number, got {}", key, x));
}

Value check_free(const Value& v, std::string_view key, const Where& where) {
  if (v.is_number()) require_finite(v.as_number(), key, where);
  if (v.is_designator()) return Value(check_designator(v.as_designator(), where), v.pos());
  if (!v.is_list()) return v;
  ValueList items;
  for (std::size_t i = 0; i < v.as_list().size(); ++i) {
    const Value& item = v.as_list()[i];
    items.push_back(check_free(item, key, where.item(i, item.pos())));
  }
  return Value(std::move(items), v.pos());
}

void check_pose(const Value& v, std::string_view key, const Where& where) {
  const auto fail_pose = [&] {
    fail(where, fmt::format("{} must be a pose (x y z) or (x y z qx qy qz qw), got {}", key,
                            v.is_list() ? to_sexpr(v) : v.describe()));
  };
  if (!v.is_list()) fail_pose();
  const ValueList& xs = v.as_list();
  if (xs.size() != 3 && xs.size() != 7) fail_pose();
  for (const Value& x : xs) {
    if (!x.is_number()) fail_pose();
    require_finite(x.as_number(), key, where);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::fabs(xs[i].as_number()) > kMaxCoordinate)
      fail(where, fmt::format("{}: coordinate {} must be within +-{} m of the map origin", key,
                              xs[i].as_number(), kMaxCoordinate));
  }
  if (xs.size() == 7) {
    const double norm = std::hypot(std::hypot(xs[3].as_number(), xs[4].as_number()),
                                   std::hypot(xs[5].as_number(), xs[6].as_number()));
    if (std::fabs(norm - 1) > 1e-3) {
      fail(where, fmt::format("{}: the quaternion ({} {} {} {}) must have unit length, has {}", key,
                              xs[3].as_number(), xs[4].as_number(), xs[5].as_number(),
                              xs[6].as_number(), norm));
    }
  }
}

Value check_number(const PropertySpec& spec, const Value& v, const Where& where) {
  const std::string_view what = spec.type == ValueType::Integer ? "an integer" : "a number";
  if (!v.is_number())
    fail(where, fmt::format("{} must be {}, got {}", spec.key, what, v.describe()));
  const double x = v.as_number();
  require_finite(x, spec.key, where);
  if (spec.type == ValueType::Integer && std::trunc(x) != x) {
    fail(where, fmt::format("{} must be an integer, got {}", spec.key, x));
  }
  const bool low = spec.min_open ? x <= spec.min : x < spec.min;
  if (low || x > spec.max) {
    fail(where,
         fmt::format("{} must be in {}{}, {}]{}{}, got {}", spec.key, spec.min_open ? "(" : "[",
                     spec.min, spec.max, spec.unit.empty() ? "" : " ", spec.unit, x));
  }
  return v;
}

Value check_kind(const Value& v, Kind kind, std::string_view key, const Where& where) {
  if (!v.is_designator() || v.as_designator().kind() != kind) {
    fail(where, fmt::format("{} must be {} {} designator, got {}", key, article(kind),
                            kind_name(kind), v.describe()));
  }
  return Value(check_designator(v.as_designator(), where), v.pos());
}

Value check_value(const PropertySpec& spec, const Value& v, const Where& where) {
  switch (spec.type) {
    case ValueType::Symbol: {
      const bool ok = v.is_symbol() &&
                      (spec.choices.empty() || std::find(spec.choices.begin(), spec.choices.end(),
                                                         v.as_symbol()) != spec.choices.end());
      if (!ok) {
        fail(where, fmt::format("{} must be one of {}, got {}", spec.key, join(spec.choices, ", "),
                                v.describe()));
      }
      return v;
    }
    case ValueType::Number:
    case ValueType::Integer:
      return check_number(spec, v, where);
    case ValueType::Name:
      if (!v.is_symbol() && !v.is_string()) {
        fail(where, fmt::format("{} must be a symbol or a string, got {}", spec.key, v.describe()));
      }
      return v;
    case ValueType::ObjectDesignator:
      return check_kind(v, Kind::Object, spec.key, where);
    case ValueType::LocationDesignator:
      return check_kind(v, Kind::Location, spec.key, where);
    case ValueType::PoseValue:
      check_pose(v, spec.key, where);
      return v;
    case ValueType::PoseList:
      if (!v.is_list()) {
        fail(where, fmt::format("{} must be a list of poses, got {}", spec.key, v.describe()));
      }
      for (std::size_t i = 0; i < v.as_list().size(); ++i) {
        const Value& pose = v.as_list()[i];
        check_pose(pose, spec.key, where.item(i, pose.pos().line > 0 ? pose.pos() : where.pos));
      }
      return v;
  }
  return v;
}

const PropertySpec& spec_of(std::string_view key) {
  const PropertySpec* spec = find_property_spec(key);
  CUTPOUR_ASSERT(spec != nullptr);
  return *spec;
}

// The action type after the `slicing` ambiguity is resolved.
std::string_view resolve_type(const Designator& d, const Where& where) {
  const std::string_view type = d.type();
  if (type != "slicing") return type;
  const bool object = d.has("object");
  const bool poses = d.has("left-poses") || d.has("right-poses");
  if (object && poses) {
    fail(where,
         "slicing with an object is the cutting action, slicing with left-poses or "
         "right-poses is the atomic motion: give one or the other");
  }
  return object ? "cutting" : "slicing";
}

std::vector<Property> rename_aliases(const ActionSpec& spec, const Designator& d,
                                     const Where& where) {
  std::vector<Property> props = d.properties();
  for (const auto& [alias, key] : spec.property_aliases) {
    for (Property& p : props) {
      if (p.key != alias) continue;
      if (d.has(key)) {
        fail(where.child(alias, p.pos),
             fmt::format("{} takes {} or its other name {}, not both", spec.type, key, alias));
      }
      p.key = std::string(key);
    }
  }
  return props;
}

void check_groups(const ActionSpec& spec, const Designator& d, const Where& where) {
  for (const auto& group : spec.at_least_one) {
    if (std::none_of(group.begin(), group.end(), [&](auto k) { return d.has(k); })) {
      fail(where, fmt::format("{} needs one of {}", spec.type, join(group, ", ")));
    }
  }
  for (const auto& group : spec.at_most_one) {
    std::vector<std::string_view> given;
    const Property* last = nullptr;
    for (const Property& p : d) {
      if (std::find(group.begin(), group.end(), p.key) == group.end()) continue;
      given.push_back(p.key);
      last = &p;
    }
    if (given.size() > 1) {
      fail(where.child(last->key, last->pos),
           fmt::format("{} takes at most one of {}, got {}", spec.type, join(group, ", "),
                       join(given, " and ")));
    }
  }
}

void check_contradictions(const Designator& d, const Where& where) {
  const auto arm = d.find("arm");
  const auto holding = d.find("holding-arm");
  if (arm && holding && *arm == *holding) {
    const Property* p = d.find_property("holding-arm");
    fail(where.child(p->key, p->pos),
         fmt::format("arm and holding-arm are both {}: the tool and the object need different arms",
                     holding->as_symbol()));
  }
  if (arm && arm->is_symbol() && arm->as_symbol() == "both" && d.type() != "pouring") {
    const Property* p = d.find_property("arm");
    fail(where.child(p->key, p->pos),
         fmt::format("{} takes one arm, got both (both arms pour from a two-handled source)",
                     d.type()));
  }
  const auto source = d.find("source");
  const auto target = d.find("object");
  if (d.type() == "pouring" && source && target && *source == *target) {
    const Property* p = d.find_property("source");
    fail(where.child(p->key, p->pos), "source and object (the target) are the same object");
  }
}

Designator check_action(const Designator& d, const Where& where) {
  const std::string_view type = resolve_type(d, where);
  const ActionSpec* spec = find_action_spec(type);
  if (!spec) {
    std::vector<std::string_view> known;
    for (const ActionSpec& a : action_specs()) known.push_back(a.type);
    const Property* p = d.find_property("type");
    fail(where.child("type", p->value.pos()),
         fmt::format("unknown action type '{}' (known: {})", type, join(known, ", ")));
  }
  std::vector<Property> props = rename_aliases(*spec, d, where);
  std::vector<std::string_view> taken;
  for (const PropertyUse& u : spec->properties) taken.push_back(u.key);
  for (Property& p : props) {
    if (p.key == "type") {
      p.value = Value(Symbol{std::string(type)}, p.value.pos());
      continue;
    }
    const Where here = where.child(p.key, p.pos);
    if (std::find(taken.begin(), taken.end(), p.key) == taken.end()) {
      fail(here,
           fmt::format("{} takes no property '{}' (it takes {})", type, p.key, join(taken, ", ")));
    }
    p.value = check_value(spec_of(p.key), p.value, where.child(p.key, p.value.pos()));
  }
  const Designator out = Designator::make(Kind::Action, std::move(props), d.pos());
  for (const PropertyUse& u : spec->properties) {
    if (u.required && !out.has(u.key)) fail(where, fmt::format("{} needs ({} ...)", type, u.key));
  }
  check_groups(*spec, out, where);
  check_contradictions(out, where);
  return out;
}

// Objects and locations: every key is one the reasoning uses to constrain what is meant
// (schema), so that nothing a programmer writes is silently ignored.
Designator check_description(const Designator& d, const Where& where,
                             const std::vector<PropertyUse>& known) {
  std::vector<Property> props = d.properties();
  std::vector<std::string_view> keys{"type"};
  for (const PropertyUse& u : known) keys.push_back(u.key);
  for (Property& p : props) {
    if (p.key == "type") continue;
    const Where here = where.child(p.key, p.value.pos());
    if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) {
      fail(where.child(p.key, p.pos), fmt::format("{} designators take {}, not '{}'",
                                                  kind_name(d.kind()), join(keys, ", "), p.key));
    }
    p.value = check_value(spec_of(p.key), p.value, here);
    if (d.kind() == Kind::Object && p.key == "pose" && p.value.as_list().size() != 3) {
      fail(here, "an object's pose is matched by its position: give (x y z)");
    }
  }
  return Designator::make(d.kind(), std::move(props), d.pos());
}

Designator check_designator(const Designator& d, const Where& where) {
  switch (d.kind()) {
    case Kind::Action:
      return check_action(d, where);
    case Kind::Object:
      return check_description(d, where, object_properties());
    case Kind::Location:
      return check_description(d, where, location_properties());
    case Kind::Motion:
      break;
  }
  std::vector<Property> props = d.properties();
  for (Property& p : props) p.value = check_free(p.value, p.key, where.child(p.key, p.value.pos()));
  return Designator::make(d.kind(), std::move(props), d.pos());
}

Value default_value(std::string_view text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec == std::errc() && end == text.data() + text.size()) return Value(x);
  return Value(Symbol{std::string(text)});
}

}  // namespace

Designator validate(const Designator& d) {
  return check_designator(d, Where{d.pos(), "$"});
}

Designator with_defaults(const Designator& d) {
  Designator out = validate(d);
  if (out.kind() != Kind::Action) return out;
  const ActionSpec* spec = find_action_spec(out.type());
  CUTPOUR_ASSERT(spec != nullptr);
  for (const PropertyUse& u : spec->properties) {
    if (u.default_value.empty() || out.has(u.key)) continue;
    const bool excluded =
        std::any_of(spec->at_most_one.begin(), spec->at_most_one.end(), [&](const auto& group) {
          return std::find(group.begin(), group.end(), u.key) != group.end() &&
                 std::any_of(group.begin(), group.end(), [&](auto k) { return out.has(k); });
        });
    if (!excluded) out = out.with(u.key, default_value(u.default_value));
  }
  return out;
}

}  // namespace cutpour
