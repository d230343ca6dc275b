#include "cutpour/world/world_files.hpp"

namespace cutpour {

World load_world(const WorldFiles& files, double settle_time) {
  Knowledge knowledge = Knowledge::from_yaml_file(default_knowledge_path());
  for (const std::string& path : files.extra_knowledge)
    knowledge = knowledge.extended_from_file(path);
  World world =
      World::from_scene(RobotModel::from_urdf_file(files.robot), std::move(knowledge),
                        Kitchen::from_yaml_file(files.kitchen), Scene::from_yaml_file(files.scene));
  world.settle(settle_time);
  return world;
}

}  // namespace cutpour
