// libFuzzer target for the episode-log reader of `cutpour replay` (parse_episode, report/
// replay.hpp): any input is either an episode or refused with an InputError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cutpour/errors.hpp"
#include "cutpour/report/replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cutpour::Episode e = cutpour::parse_episode(text, "fuzz.jsonl");
    CUTPOUR_ASSERT(!e.frames.empty() && !e.moments.empty());
    for (const cutpour::KeyMoment& m : e.moments) CUTPOUR_ASSERT(m.frame < e.frames.size());
  } catch (const cutpour::InputError&) {
  }
  return 0;
}
