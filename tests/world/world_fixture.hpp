#pragma once
// Shared loaders for the world tests: the PR2, the object knowledge and the kitchen.
#include <string>

#include "cutpour/paths.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour::test {

inline const RobotModel& pr2() {
  static const RobotModel model = RobotModel::from_urdf_file(default_robot_path());
  return model;
}
inline const Knowledge& objects() {
  static const Knowledge k = Knowledge::from_yaml_file(default_knowledge_path());
  return k;
}
inline const Kitchen& kitchen() {
  static const Kitchen k = Kitchen::from_yaml_file(default_kitchen_path());
  return k;
}
inline std::string scene_path(const std::string& name) {
  return data_dir() + "/scenes/" + name + ".yaml";
}
inline World load_scene(const std::string& name, const Knowledge& k = objects()) {
  return World::from_scene(pr2(), k, kitchen(), Scene::from_yaml_file(scene_path(name)));
}
inline World scene_from_text(const std::string& text) {
  return World::from_scene(pr2(), objects(), kitchen(),
                           Scene::from_yaml_string(text, "scene.yaml"));
}
/// The z of the object's bottom face (its frame is at the box centre, z up).
inline double bottom_of(const ObjectState& s) {
  return s.pose.translation().z() - s.size.z() / 2;
}

}  // namespace cutpour::test
