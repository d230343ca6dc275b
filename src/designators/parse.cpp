#include "cutpour/designators/parse.hpp"

#include "cutpour/designators/json.hpp"
#include "cutpour/designators/sexpr.hpp"

namespace cutpour {

Designator parse_designator(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return parse_json(text);
  return parse_sexpr(text);
}

}  // namespace cutpour
