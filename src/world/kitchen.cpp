#include "cutpour/world/kitchen.hpp"

#include <set>

#include <fmt/format.h>

#include "cutpour/paths.hpp"
#include "cutpour/yaml_input.hpp"

namespace cutpour {
namespace {

constexpr double kMaxCoordinate = 100.0;

Kitchen read_kitchen(const YamlInput& in) {
  in.require_map(in.root(), "kitchen file", {"name", "bodies"});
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
    body.type = b["type"] ? in.string(b["type"], "type") : body.surface ? "counter-top" : "furniture";
    k.bodies.push_back(body);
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
