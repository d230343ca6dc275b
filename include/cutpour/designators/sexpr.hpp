#pragma once
/// The S-expression form of designators, as in the thesis:
///   (an action (type cutting) (object (an object (type bread))))
/// Grammar and rules: docs/designators.md.
#include <string>
#include <string_view>

#include "cutpour/designators/designator.hpp"

namespace cutpour {

/// Parses one designator; `;` starts a comment to the end of the line. Values remember their
/// line and column so that later errors (validate()) can point at them.
/// @throws InputError "designator:LINE:COL: message" on any syntax or structure error.
Designator parse_sexpr(std::string_view text);

struct SexprStyle {
  /// Break designators over several lines, indenting each property by two spaces per level,
  /// when they do not fit in `width` columns.
  bool pretty = false;
  int width = 80;
};

/// The canonical text of `d`: lowercase, canonical articles, single spaces, numbers in their
/// shortest round-trip form. parse_sexpr(to_sexpr(d)) == d for finite numbers.
std::string to_sexpr(const Designator& d, SexprStyle style = {});
/// The canonical text of a single value.
std::string to_sexpr(const Value& v);

}  // namespace cutpour
