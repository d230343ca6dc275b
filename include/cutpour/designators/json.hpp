#pragma once
/// The JSON form of designators (docs/designators.md):
///   {"an": "action", "type": "cutting", "object": {"an": "object", "type": "bread"}}
/// A designator is an object with an "an" or "a" key naming its kind and one key per
/// property, in order; symbols are JSON strings, numbers are numbers, lists are arrays, nested
/// designators are objects, and quoted strings are {"string": "text"}.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cutpour/designators/designator.hpp"

namespace cutpour {

/// @throws InputError "designator: $.path: message" naming the JSON path of the offending
/// value, or "designator:LINE:COL: message" for JSON syntax errors.
Designator parse_json(std::string_view text);
/// @throws InputError as parse_json().
Designator from_json(const nlohmann::ordered_json& j);

/// The JSON form; numbers that are exact integers print without a fraction.
nlohmann::ordered_json to_json(const Designator& d);
nlohmann::ordered_json to_json(const Value& v);
/// to_json(d).dump(indent): one line for indent < 0.
std::string to_json_text(const Designator& d, int indent = -1);

}  // namespace cutpour
