#include "cutpour/world/scene.hpp"

#include <set>

#include <fmt/format.h>

#include "cutpour/yaml_input.hpp"

namespace cutpour {
namespace {

constexpr double kMaxCoordinate = 100.0;  // m
constexpr double kMaxSize = 5.0;          // m
constexpr double kMaxAngle = 2 * M_PI + 1e-9;

Scene read_scene(const YamlInput& in) {
  Scene s;
  s.source = in.source();
  in.require_map(in.root(), "scene file", {"robot", "objects"});
  if (const YAML::Node robot = in.root()["robot"]) {
    in.require_map(robot, "robot", {"base", "torso"});
    if (const YAML::Node base = robot["base"]) {
      in.require_map(base, "robot base", {"x", "y", "yaw"});
      BasePose b;
      b.x = in.number(in.required(base, "x", "base"), "base x", -kMaxCoordinate, kMaxCoordinate);
      b.y = in.number(in.required(base, "y", "base"), "base y", -kMaxCoordinate, kMaxCoordinate);
      if (base["yaw"]) b.yaw = in.number(base["yaw"], "base yaw", -kMaxAngle, kMaxAngle);
      s.base = b;
    }
    if (robot["torso"]) s.torso = in.number(robot["torso"], "torso", 0.0, 0.33);
  }
  const YAML::Node objects = in.root()["objects"];
  if (!objects) return s;
  in.require_sequence(objects, "objects");
  std::set<std::string> names;
  for (const YAML::Node& o : objects) {
    in.require_map(o, "object", {"name", "type", "position", "yaw", "size"});
    SceneObject obj;
    obj.where = in.where(o);
    obj.name = in.string(in.required(o, "name", "object"), "name");
    if (!names.insert(obj.name).second)
      in.fail(o["name"], fmt::format("duplicate object name '{}'", obj.name));
    obj.type = in.string(in.required(o, "type", "object"), "type");
    const YAML::Node p = in.required(o, "position", "object");
    if (!p.IsSequence() || (p.size() != 2 && p.size() != 3))
      in.fail(p, fmt::format("position of '{}' must be [x, y] or [x, y, z]", obj.name));
    obj.x = in.number(p[0], "position x", -kMaxCoordinate, kMaxCoordinate);
    obj.y = in.number(p[1], "position y", -kMaxCoordinate, kMaxCoordinate);
    if (p.size() == 3) obj.z = in.number(p[2], "position z", -kMaxCoordinate, kMaxCoordinate);
    if (o["yaw"]) obj.yaw = in.number(o["yaw"], "yaw", -kMaxAngle, kMaxAngle);
    if (const YAML::Node size = o["size"]) {
      obj.size = in.vec3(size, "size", -1e300, 1e300);
      for (int i = 0; i < 3; ++i)
        if ((*obj.size)[i] <= 0.0 || (*obj.size)[i] > kMaxSize)
          in.fail(size[i], fmt::format("size {} of '{}' must be in (0, {}] m", size[i].Scalar(),
                                       obj.name, kMaxSize));
    }
    s.objects.push_back(obj);
  }
  return s;
}

}  // namespace

Scene Scene::from_yaml_string(const std::string& text, const std::string& source) {
  return read_scene(YamlInput(text, source));
}

Scene Scene::from_yaml_file(const std::string& path) {
  return read_scene(YamlInput::from_file(path));
}

}  // namespace cutpour
