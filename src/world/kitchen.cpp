#include "cutpour/world/kitchen.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cutpour/paths.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {
namespace {

constexpr double kMaxCoordinate = 100.0;

PhysicsParams read_physics(const YamlInput& in, const YAML::Node& node) {
  in.require_map(
      node, "physics",
      {"time-step", "solver-iterations", "gravity", "friction", "rolling-friction",
       "spinning-friction", "linear-damping", "angular-damping", "shape-margin", "touching",
       "support-tolerance", "overlap-tolerance", "liquid-spacing", "liquid-step"});
  PhysicsParams p;
  auto set = [&](const char* key, double& value, double lo, double hi) {
    if (node[key]) value = in.number(node[key], key, lo, hi);
  };
  set("time-step", p.time_step, 1e-4, 0.05);
  if (node["solver-iterations"])
    p.solver_iterations =
        static_cast<int>(in.whole_number(node["solver-iterations"], "solver-iterations", 1, 1000));
  set("gravity", p.gravity, 0, 100);
  set("friction", p.friction, 0, 10);
  set("rolling-friction", p.rolling_friction, 0, 1);
  set("spinning-friction", p.spinning_friction, 0, 1);
  set("linear-damping", p.linear_damping, 0, 1);
  set("angular-damping", p.angular_damping, 0, 1);
  set("shape-margin", p.shape_margin, 0, 0.01);
  set("touching", p.touching, 0, 0.01);
  set("support-tolerance", p.support_tolerance, 0, 0.1);
  set("overlap-tolerance", p.overlap_tolerance, 0, 0.05);
  set("liquid-spacing", p.liquid_spacing, 0.002, 0.05);
  set("liquid-step", p.liquid_step, 1e-3, 0.1);
  return p;
}

KitchenCamera read_camera(const YamlInput& in, const YAML::Node& c, std::set<std::string>& names) {
  in.require_map(c, "camera", {"name", "eye", "target", "fov"});
  KitchenCamera camera;
  camera.name = in.string(in.required(c, "name", "camera"), "name");
  if (!names.insert(camera.name).second)
    in.fail(c["name"], fmt::format("duplicate or reserved camera name '{}'", camera.name));
  camera.eye = in.vec3(in.required(c, "eye", "camera"), "eye", -kMaxCoordinate, kMaxCoordinate);
  camera.target =
      in.vec3(in.required(c, "target", "camera"), "target", -kMaxCoordinate, kMaxCoordinate);
  const Vec3 view = camera.target - camera.eye;
  if (view.norm() < 1e-3)
    in.fail(c["target"], fmt::format("camera '{}' has its target at its eye", camera.name));
  if (view.head<2>().norm() < 1e-6 * view.norm())
    in.fail(c["target"], fmt::format("camera '{}' looks straight up or down", camera.name));
  if (c["fov"]) camera.fov_deg = in.number(c["fov"], "fov", 1.0, 170.0);
  return camera;
}

Kitchen read_kitchen(const YamlInput& in) {
  in.require_map(in.root(), "kitchen file", {"name", "bodies", "physics", "cameras"});
  Kitchen k;
  k.name = in.string(in.required(in.root(), "name", "kitchen file"), "name");
  const YAML::Node bodies = in.root()["bodies"];
  in.require_sequence(bodies, "bodies");
  std::set<std::string> names;
  for (const YAML::Node& b : bodies) {
    in.require_map(b, "kitchen body", {"name", "type", "min", "max", "surface"});
    KitchenBody body;
    body.where = in.where(b);
    body.name = in.string(in.required(b, "name", "kitchen body"), "name");
    if (!names.insert(body.name).second)
      in.fail(b["name"], fmt::format("duplicate body name '{}'", body.name));
    body.box.min =
        in.vec3(in.required(b, "min", "kitchen body"), "min", -kMaxCoordinate, kMaxCoordinate);
    body.box.max =
        in.vec3(in.required(b, "max", "kitchen body"), "max", -kMaxCoordinate, kMaxCoordinate);
    if (!(body.box.size().array() > 1e-3).all())
      in.fail(b["max"], fmt::format("body '{}' has max not above min by at least 1 mm", body.name));
    if (b["surface"]) body.surface = in.boolean(b["surface"], "surface");
    body.type = b["type"]      ? in.string(b["type"], "type")
                : body.surface ? "counter-top"
                               : "furniture";
    k.bodies.push_back(body);
  }
  if (const YAML::Node physics = in.root()["physics"]) k.physics = read_physics(in, physics);
  if (const YAML::Node cameras = in.root()["cameras"]) {
    in.require_sequence(cameras, "cameras");
    std::set<std::string> camera_names{"default", "head"};  // the built-in cameras
    for (const YAML::Node& c : cameras) k.cameras.push_back(read_camera(in, c, camera_names));
  }
  return k;
}

}  // namespace

Kitchen Kitchen::from_yaml_string(const std::string& text, const std::string& source) {
  return read_kitchen(YamlInput(text, source));
}

Kitchen Kitchen::from_yaml_file(const std::string& path) {
  return read_kitchen(YamlInput::from_file(path));
}

namespace {
bool is_floor(const KitchenBody& b) {
  return std::abs(b.box.max.z()) < 1e-3;
}
}  // namespace

bool Kitchen::on_floor(double x, double y) const {
  for (const KitchenBody& b : bodies)
    if (is_floor(b) && b.box.contains(Vec3(x, y, 0), 1e-9)) return true;
  return false;
}

AABB Kitchen::floor_bounds() const {
  AABB box{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  for (const KitchenBody& b : bodies)
    if (is_floor(b)) box = box.merged(b.box);
  return box;
}

std::vector<Surface> Kitchen::surfaces() const {
  std::vector<Surface> out;
  for (const KitchenBody& b : bodies)
    if (b.surface)
      out.push_back(
          {b.name, b.box.max.z(), b.box.min.x(), b.box.max.x(), b.box.min.y(), b.box.max.y()});
  return out;
}

std::string default_kitchen_path() {
  return data_dir() + "/kitchens/iai_kitchen.yaml";
}

}  // namespace cutpour
