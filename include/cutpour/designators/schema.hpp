#pragma once
/// The schema of the designator language: every known action type, the properties each takes
/// with value type, unit, range and default, and validate(), which checks a designator against
/// it. docs/designators.md embeds schema_markdown() (a test keeps the two equal).
#include <string>
#include <string_view>
#include <vector>

#include "cutpour/designators/designator.hpp"

namespace cutpour {

/// What a property's value must be.
enum class ValueType {
  Symbol,              ///< one of `choices`, or any symbol when there are none
  Number,              ///< finite, within [min, max] (bounds open where marked)
  Integer,             ///< a Number without fraction
  Name,                ///< a symbol or a string
  ObjectDesignator,    ///< (an object ...), validated in turn
  LocationDesignator,  ///< (a location ...), validated in turn
  PoseValue,           ///< (x y z) or (x y z qx qy qz qw): metres in the map frame, unit quaternion
  PoseList,            ///< a list of poses, possibly empty
};

/// One property: the same key means the same thing in every action type that takes it.
struct PropertySpec {
  std::string_view key;
  ValueType type;
  std::string_view unit;  ///< "m", "deg", "s", or empty
  double min = 0;         ///< range of Number and Integer values
  double max = 0;
  bool min_open = false;                  ///< min itself is excluded
  std::vector<std::string_view> choices;  ///< allowed symbols of a Symbol value
  std::string_view doc;
};

/// A property as one action type uses it.
struct PropertyUse {
  PropertyUse(std::string_view k, bool req = false, std::string_view def = {})
      : key(k), required(req), default_value(def) {}

  std::string_view key;
  bool required = false;
  std::string_view default_value;  ///< S-expression text of the default, empty if none
};

/// One action type.
struct ActionSpec {
  std::string_view type;
  bool atomic = false;  ///< an arm motion (move-arms-in-sequence) rather than a plan
  std::string_view doc;
  std::vector<PropertyUse> properties;
  std::vector<std::vector<std::string_view>> at_least_one;  ///< give one or more of these
  std::vector<std::vector<std::string_view>> at_most_one;   ///< give no more than one of these
  /// Alternative keys accepted and renamed: {alias, key}.
  std::vector<std::pair<std::string_view, std::string_view>> property_aliases;
};

/// Every property key of actions and objects, in documentation order.
const std::vector<PropertySpec>& property_specs();
/// Every action type, high-level first, then atomic ones.
const std::vector<ActionSpec>& action_specs();
/// The properties object designators take besides `type` (others are refused).
const std::vector<PropertyUse>& object_properties();
/// The properties location designators take besides `type` (others are refused).
const std::vector<PropertyUse>& location_properties();
/// nullptr if unknown.
const PropertySpec* find_property_spec(std::string_view key);
/// The spec of an action type as written after normalisation (so `slicing` is the atomic
/// motion); nullptr if unknown.
const ActionSpec* find_action_spec(std::string_view type);

/// Checks `d` and every nested designator against the schema and returns it normalised:
/// `(type slicing)` with an `object` becomes `(type cutting)`; pouring's `target` becomes
/// `object`. Properties keep their order and source positions.
/// @throws InputError "designator:LINE:COL: message" (or "designator: $.path: message" when
/// the designator did not come from S-expression text) for the first problem found.
Designator validate(const Designator& d);

/// validate(d) with the schema's defaults added for absent properties of the top-level action
/// (a default is skipped when another key of its at-most-one group is present).
/// @throws InputError as validate().
Designator with_defaults(const Designator& d);

/// Markdown tables of every action type and property, as embedded in docs/designators.md.
std::string schema_markdown();

}  // namespace cutpour
