#pragma once
#include <string_view>

#include "cutpour/designators/designator.hpp"

namespace cutpour {

/// Parses a designator in either form: JSON when the text starts with '{' (after blanks),
/// else the S-expression form. @throws InputError as parse_json() / parse_sexpr().
Designator parse_designator(std::string_view text);

}  // namespace cutpour
