// libFuzzer target for the robot file (data/robots/pr2.yaml, RobotConfig::from_yaml_string): any
// input is either accepted or refused with an InputError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cutpour/errors.hpp"
#include "cutpour/world/world_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    cutpour::RobotConfig::from_yaml_string(text, "fuzz/robot.yaml");
  } catch (const cutpour::InputError&) {
  }
  return 0;
}
