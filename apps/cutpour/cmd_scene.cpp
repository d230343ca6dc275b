// `cutpour scene FILE [--json]`: loads a scene, lets the objects settle, prints their poses.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "cutpour/world/world.hpp"
#include "cutpour/world/world_entries.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

struct SceneOptions {
  std::string scene_path;
  std::string kitchen_path = default_kitchen_path();
  std::vector<std::string> knowledge_paths;
  double settle_time = 3.0;
  bool json = false;
};

int run_scene(const Globals& g, const SceneOptions& o) {
  if (!(o.settle_time >= 0 && o.settle_time <= 1e4))  // NaN too
    throw InputError(fmt::format("--settle-time {} s is out of range [0, 1e4]", o.settle_time));
  ModelFiles files = default_model_files();
  files.robot = g.robot_path;
  files.kitchen = o.kitchen_path;
  files.extra_knowledge = o.knowledge_paths;
  World world = World::from_scene(WorldModel::load(files), Scene::from_yaml_file(o.scene_path));
  const double t = world.settle(o.settle_time);
  const std::vector<ObjectState> objects = world.objects();
  if (o.json) {
    const nlohmann::json out = {{"objects", world_entries(objects)}, {"settle_time", t}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: {} objects, settled after {:.3f} s\n", o.scene_path, objects.size(),
                           t);
  for (const ObjectState& s : objects) {
    const Vec3 p = s.pose.translation();
    std::cout << fmt::format(
        "  {:14} {:11} at ({:.4f}, {:.4f}, {:.4f}) yaw {:+.4f}  size {:.3f} x {:.3f} x {:.3f}  on "
        "{}\n",
        s.name, s.type, p.x(), p.y(), p.z(), yaw_of(s.pose), s.size.x(), s.size.y(), s.size.z(),
        s.supported_by.empty() ? "nothing" : s.supported_by);
  }
  return 0;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("scene", "load a scene file, let the objects settle, print their poses");
  auto o = std::make_shared<SceneOptions>();
  sub->add_option("FILE", o->scene_path, "scene file (YAML)")->required();
  sub->add_option("--kitchen", o->kitchen_path, "kitchen file (YAML)")->capture_default_str();
  add_knowledge_option(sub, o->knowledge_paths);
  sub->add_option("--settle-time", o->settle_time, "longest simulated settling time (s)")
      ->capture_default_str();
  sub->add_flag("--json", o->json, "print JSON");
  return [o](const Globals& g) { return run_scene(g, *o); };
});

}  // namespace
}  // namespace cutpour::cli
