// libFuzzer target for the demo's setups file (data/demo/setups.yaml, read_demo_setups): any
// input is either accepted (scene files relative to the data directory, designators parsed and
// validated) or refused with an InputError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/report/demo.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    cutpour::read_demo_setups(text, "fuzz.yaml", cutpour::data_dir());
  } catch (const cutpour::InputError&) {
  }
  return 0;
}
