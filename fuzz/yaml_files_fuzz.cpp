// libFuzzer target for the YAML file parsers (scene, knowledge, kitchen, faults, task, plans): any
// input is either accepted or refused with an InputError, never a crash. The first byte picks the
// parser ('0' scene, '1' knowledge, '2' kitchen, '3' faults, '4' task, '5' plans: its distance
// from '0' modulo 6). A scene that parses is also
// turned into a world state of the shipped model (types, sizes, surfaces, the robot's place),
// a knowledge file is also read as an extension of the shipped knowledge.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/report/task.hpp"
#include "cutpour/world/kitchen.hpp"
#include "cutpour/world/scene.hpp"
#include "cutpour/world/world.hpp"

namespace {

// The shipped model with a coarse liquid (5 cm apart: a few particles per container), so that
// filling a scene's containers (a second of simulated settling) stays far below the fuzzer's
// per-input timeout; the loaders under test are the same.
const cutpour::WorldModel& shipped_model() {
  static const cutpour::WorldModelPtr model = [] {
    const cutpour::WorldModelPtr shipped = cutpour::WorldModel::load();
    cutpour::Kitchen kitchen = shipped->kitchen();
    kitchen.physics.liquid_spacing = 0.05;
    return std::make_shared<const cutpour::WorldModel>(shipped->robot(), shipped->config(),
                                                       shipped->knowledge(), kitchen);
  }();
  return *model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const cutpour::WorldModel& model = shipped_model();
  try {
    switch ((data[0] - '0' + 256) % 6) {
      case 0:
        cutpour::state_from_scene(model, cutpour::Scene::from_yaml_string(text, "fuzz.yaml"));
        break;
      case 1:
        try {
          cutpour::Knowledge::from_yaml_string(text, "fuzz.yaml");
        } catch (const cutpour::InputError&) {
        }
        model.knowledge().extended(text, "fuzz.yaml");
        break;
      case 2:
        cutpour::Kitchen::from_yaml_string(text, "fuzz.yaml");
        break;
      case 3:
        cutpour::FaultSettings::from_yaml_string(text, "fuzz.yaml");
        break;
      case 4:  // scene paths relative to the shipped tasks' directory
        cutpour::read_task(text, "fuzz.yaml", cutpour::data_dir() + "/tasks");
        break;
      default:
        cutpour::PerformOptions::from_yaml_string(text, "fuzz.yaml");
        break;
    }
  } catch (const cutpour::InputError&) {
  }
  return 0;
}
