#include "cutpour/world/world_files.hpp"

namespace cutpour {

World load_world(WorldModelPtr model, const std::string& scene, double settle_time) {
  World world = World::from_scene(std::move(model), Scene::from_yaml_file(scene));
  world.settle(settle_time);
  return world;
}

World load_world(const WorldFiles& files, double settle_time) {
  return load_world(WorldModel::load(files.model), files.scene, settle_time);
}

}  // namespace cutpour
