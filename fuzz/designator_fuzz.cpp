// libFuzzer target for the designator parsers: any input either parses, prints back to an equal
// designator in both forms, or fails with InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cutpour/designators/json.hpp"
#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cutpour::Designator d =
        !text.empty() && text[0] == '{' ? cutpour::parse_json(text) : cutpour::parse_sexpr(text);
    CUTPOUR_ASSERT(cutpour::parse_sexpr(cutpour::to_sexpr(d)) == d);
    CUTPOUR_ASSERT(cutpour::parse_json(cutpour::to_json_text(d)) == d);
    cutpour::with_defaults(d);
  } catch (const cutpour::InputError&) {
  }
  return 0;
}
