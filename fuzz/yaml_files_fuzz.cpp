// libFuzzer target for the YAML file parsers (scene, knowledge, kitchen): any input is either
// accepted or refused with an InputError, never a crash. The first byte picks the parser.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/world/kitchen.hpp"
#include "cutpour/world/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        cutpour::Scene::from_yaml_string(text, "fuzz.yaml");
        break;
      case 1:
        cutpour::Knowledge::from_yaml_string(text, "fuzz.yaml");
        break;
      default:
        cutpour::Kitchen::from_yaml_string(text, "fuzz.yaml");
        break;
    }
  } catch (const cutpour::InputError&) {
  }
  return 0;
}
