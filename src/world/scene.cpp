#include "cutpour/world/scene.hpp"

#include <numbers>
#include <set>

#include <fmt/format.h>

#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {
namespace {

constexpr double kMaxCoordinate = 100.0;  // m
constexpr double kMaxSize = 5.0;          // m
constexpr double kMaxAngle = 2 * std::numbers::pi + 1e-9;

Scene read_scene(const YamlInput& in) {
  Scene s;
  s.source = in.source();
  in.require_map(in.root(), "scene file", {"robot", "objects"});
  if (const YAML::Node robot = in.root()["robot"]) {
    in.require_map(robot, "robot", {"base", "torso", "joints"});
    s.robot_where = in.where(robot["base"] ? robot["base"] : robot);
    if (const YAML::Node base = robot["base"]) {
      in.require_map(base, "robot base", {"x", "y", "yaw"});
      BasePose b;
      b.x = in.number(in.required(base, "x", "base"), "base x", -kMaxCoordinate, kMaxCoordinate);
      b.y = in.number(in.required(base, "y", "base"), "base y", -kMaxCoordinate, kMaxCoordinate);
      if (base["yaw"]) b.yaw = in.number(base["yaw"], "base yaw", -kMaxAngle, kMaxAngle);
      s.base = b;
    }
    if (robot["torso"]) s.torso = in.number(robot["torso"], "torso", 0.0, 0.33);
    if (const YAML::Node joints = robot["joints"]) {
      in.require_map(joints, "joints");
      for (const auto& j : joints)
        s.joints[j.first.as<std::string>()] = in.number(j.second, "joint position", -100, 100);
    }
  }
  const YAML::Node objects = in.root()["objects"];
  if (!objects) return s;
  in.require_sequence(objects, "objects");
  std::set<std::string> names;
  for (const YAML::Node& o : objects) {
    in.require_map(
        o, "object",
        {"name", "type", "position", "in", "yaw", "orientation", "size", "held-by", "fill"});
    SceneObject obj;
    obj.where = in.where(o);
    obj.name = in.string(in.required(o, "name", "object"), "name");
    if (!names.insert(obj.name).second)
      in.fail(o["name"], fmt::format("duplicate object name '{}'", obj.name));
    obj.type = in.string(in.required(o, "type", "object"), "type");
    if (const YAML::Node holder = o["in"]) {
      obj.in = in.string(holder, "in");
      for (const char* key : {"position", "yaw", "orientation", "held-by"})
        if (o[key])
          in.fail(o[key], fmt::format("'{}' stands in '{}': its slot gives its {}, not the scene",
                                      obj.name, obj.in, key));
    } else {
      const YAML::Node p = in.required(o, "position", "object");
      if (!p.IsSequence() || (p.size() != 2 && p.size() != 3))
        in.fail(p, fmt::format("position of '{}' must be [x, y] or [x, y, z]", obj.name));
      obj.x = in.number(p[0], "position x", -kMaxCoordinate, kMaxCoordinate);
      obj.y = in.number(p[1], "position y", -kMaxCoordinate, kMaxCoordinate);
      if (p.size() == 3) obj.z = in.number(p[2], "position z", -kMaxCoordinate, kMaxCoordinate);
    }
    if (o["yaw"]) obj.yaw = in.number(o["yaw"], "yaw", -kMaxAngle, kMaxAngle);
    if (const YAML::Node q = o["orientation"]) {
      if (o["yaw"]) in.fail(q, fmt::format("'{}' has both yaw and orientation", obj.name));
      const Eigen::VectorXd v = in.numbers(q, "orientation [qx, qy, qz, qw]", 4, -1, 1);
      if (std::abs(v.norm() - 1) > 1e-3)
        in.fail(q, fmt::format("orientation of '{}' must be a unit quaternion, has length {}",
                               obj.name, v.norm()));
      obj.orientation = Quat(v[3], v[0], v[1], v[2]).normalized();
    }
    if (const YAML::Node h = o["held-by"]) {
      obj.held_by = in.string(h, "held-by");
      if (obj.held_by != "left" && obj.held_by != "right")
        in.fail(h, fmt::format("held-by must be left or right, got '{}'", obj.held_by));
    }
    if (const YAML::Node f = o["fill"]) obj.fill = in.number(f, "fill", 0.0, 1.0);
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

namespace {

/// The shortest text that reads back as exactly `v`.
std::string exact(double v) {
  return fmt::format("{}", v);
}

/// Where a scene object is, as its entry writes it: in what, or its position and orientation.
std::string where_of(const SceneObject& o) {
  if (!o.in.empty()) return fmt::format(", in: {}", o.in);
  std::string out = fmt::format(", position: [{}, {}", exact(o.x), exact(o.y));
  out += o.z ? fmt::format(", {}]", exact(*o.z)) : std::string("]");
  if (o.orientation)
    out += fmt::format(", orientation: [{}, {}, {}, {}]", exact(o.orientation->x()),
                       exact(o.orientation->y()), exact(o.orientation->z()),
                       exact(o.orientation->w()));
  else if (o.yaw != 0)
    out += fmt::format(", yaw: {}", exact(o.yaw));
  return out;
}

}  // namespace

std::string Scene::to_yaml() const {
  std::string out = "# written by cutpour (docs/formats.md, scene files)\n";
  if (base || torso || !joints.empty()) {
    out += "robot:\n";
    if (base)
      out += fmt::format("  base: {{x: {}, y: {}, yaw: {}}}\n", exact(base->x), exact(base->y),
                         exact(base->yaw));
    if (torso) out += fmt::format("  torso: {}\n", exact(*torso));
    if (!joints.empty()) {
      out += "  joints:\n";
      for (const auto& [name, value] : joints)
        out += fmt::format("    {}: {}\n", name, exact(value));
    }
  }
  out += objects.empty() ? "objects: []\n" : "objects:\n";
  for (const SceneObject& o : objects) {
    out += fmt::format("  - {{name: {}, type: {}{}", o.name, o.type, where_of(o));
    if (o.size)
      out += fmt::format(", size: [{}, {}, {}]", exact(o.size->x()), exact(o.size->y()),
                         exact(o.size->z()));
    if (!o.held_by.empty()) out += fmt::format(", held-by: {}", o.held_by);
    if (o.fill) out += fmt::format(", fill: {}", exact(*o.fill));
    out += "}\n";
  }
  return out;
}

}  // namespace cutpour
