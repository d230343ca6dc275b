#pragma once
// Shared loaders for the world tests: the model (the PR2, the object knowledge, the kitchen),
// loaded once, and worlds of the shipped scenes.
#include <algorithm>
#include <string>

#include "cutpour/paths.hpp"
#include "cutpour/text_file.hpp"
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
/// The text of a shipped scene, e.g. scene_text("pour-sink").
inline std::string scene_text(const std::string& name) {
  return read_text_file(scene_path(name));
}
inline World load_scene(const std::string& name) {
  return World::from_scene(model(), Scene::from_yaml_file(scene_path(name)));
}
inline World scene_from_text(const std::string& text, const WorldModelPtr& m = model()) {
  return World::from_scene(m, Scene::from_yaml_string(text, "scene.yaml"));
}
/// A scene's start state, no physics: what reasoning reads. Objects stand where the scene puts
/// them (on the surface below), as a settled world has them within a fraction of a millimetre.
struct SceneState {
  WorldModelPtr model;
  WorldState state;

  SceneState(const Scene& scene, WorldModelPtr m = test::model())
      : model(std::move(m)), state(state_from_scene(*model, scene)) {
    set_down();
  }
  /// What a scene spawns in the air (the thesis' 0.95 m) is set down on what is below it,
  /// lowest first, as the physics would settle it: no physics here.
  void set_down() {
    std::vector<ObjectState*> order;
    for (ObjectState& o : state.objects) order.push_back(&o);
    std::sort(order.begin(), order.end(), [](auto* a, auto* b) {
      return a->pose.translation().z() < b->pose.translation().z();
    });
    std::vector<const ObjectState*> placed;
    for (ObjectState* o : order) {
      const Vec3 c = o->pose.translation();
      double floor = 0;
      if (const auto s = model->surface_below(c)) floor = s->top;
      for (const ObjectState* p : placed) {
        const Vec3 local = p->pose.inverse() * Vec3(c.x(), c.y(), p->pose.translation().z());
        if (std::abs(local.x()) <= p->size.x() / 2 && std::abs(local.y()) <= p->size.y() / 2)
          floor = std::max(floor, p->pose.translation().z() + p->size.z() / 2);
      }
      o->pose.translation().z() = floor + o->size.z() / 2;
      placed.push_back(o);
    }
  }
  WorldView view() const { return WorldView(*model, state); }
  void remove(const std::string& name) {
    std::erase_if(state.objects, [&](const ObjectState& o) { return o.name == name; });
  }
  /// The object is in `arm`'s hand, where it is.
  void hold(const std::string& name, Arm arm) {
    const std::string& frame = model->config().arm(arm).tool_frame;
    const Pose map_T_tool = view().link_pose(frame);
    for (ObjectState& o : state.objects)
      if (o.name == name) {
        o.attached_to = frame;
        o.held_by = arm;
        o.link_T_object = map_T_tool.inverse() * o.pose;
      }
  }
};
inline SceneState scene_state(const std::string& name) {
  return SceneState(Scene::from_yaml_file(scene_path(name)));
}
inline SceneState scene_state_from_text(const std::string& text, const WorldModelPtr& m = model()) {
  return SceneState(Scene::from_yaml_string(text, "scene.yaml"), m);
}

/// The z of the object's bottom face (its frame is at the box centre, z up).
inline double bottom_of(const ObjectState& s) {
  return s.pose.translation().z() - s.size.z() / 2;
}

}  // namespace cutpour::test
