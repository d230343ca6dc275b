#pragma once
// Shared loaders for the world tests: the model (the PR2, the object knowledge, the kitchen),
// loaded once, and worlds of the shipped scenes.
#include <string>

#include "cutpour/paths.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour::test {

inline const WorldModelPtr& model() {
  static const WorldModelPtr m = WorldModel::load();
  return m;
}
inline const RobotModel& pr2() {
  return model()->robot();
}
inline const Knowledge& objects() {
  return model()->knowledge();
}
inline const Kitchen& kitchen() {
  return model()->kitchen();
}
/// The shipped model with other knowledge.
inline WorldModelPtr model_with(const Knowledge& k) {
  return std::make_shared<const WorldModel>(pr2(), model()->config(), k, kitchen());
}
inline std::string scene_path(const std::string& name) {
  return data_dir() + "/scenes/" + name + ".yaml";
}
inline World load_scene(const std::string& name) {
  return World::from_scene(model(), Scene::from_yaml_file(scene_path(name)));
}
inline World scene_from_text(const std::string& text, const WorldModelPtr& m = model()) {
  return World::from_scene(m, Scene::from_yaml_string(text, "scene.yaml"));
}
/// The z of the object's bottom face (its frame is at the box centre, z up).
inline double bottom_of(const ObjectState& s) {
  return s.pose.translation().z() - s.size.z() / 2;
}

}  // namespace cutpour::test
