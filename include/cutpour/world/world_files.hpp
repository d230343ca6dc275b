#pragma once
/// Builds a World from files: the model (robot, kitchen, knowledge: the shipped objects.yaml
/// plus any extra files, which add types at run time) and a scene.
#include <string>
#include <vector>

#include "cutpour/paths.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

struct WorldFiles {
  std::string scene;
  ModelFiles model = default_model_files();
};

/// The world of the scene in `model`, objects settled (at most `settle_time` simulated
/// seconds). @throws InputError naming the file, line and value of anything malformed.
World load_world(WorldModelPtr model, const std::string& scene, double settle_time = 3.0);
/// The same with the model loaded from `files` first.
World load_world(const WorldFiles& files, double settle_time = 3.0);

}  // namespace cutpour
