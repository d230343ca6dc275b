#include "cutpour/knowledge/knowledge.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/shapes.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/yaml/yaml_input.hpp"
#include "manipulation_yaml.hpp"

namespace cutpour {
namespace {

constexpr double kMaxSize = 5.0;

ShapeKind read_shape(const YamlInput& in, const YAML::Node& node) {
  const std::string s = in.string(node, "shape");
  if (const auto shape = kShapeNames.value(s)) return *shape;
  in.fail(node, fmt::format("unknown shape '{}' ({})", s, kShapeNames.list()));
}

constexpr double kLeastHandle = 0.003, kMostHandle = 0.3;  // m, each side of a handle's box

/// A unit +-x or +-y axis of the object frame ("handle side", "spout side").
Vec3 read_side(const YamlInput& in, const YAML::Node& node, const std::string& what) {
  const std::string s = in.string(node, what);
  if (s == "+x") return Vec3::UnitX();
  if (s == "-x") return -Vec3::UnitX();
  if (s == "+y") return Vec3::UnitY();
  if (s == "-y") return -Vec3::UnitY();
  in.fail(node, fmt::format("{} '{}' must be +x, -x, +y or -y", what, s));
}

std::vector<Handle> read_handles(const YamlInput& in, const YAML::Node& node,
                                 const std::string& type) {
  in.require_sequence(node, "handles");
  std::vector<Handle> handles;
  for (const YAML::Node& h : node) {
    in.require_map(h, "handle", {"name", "side", "size", "z"});
    Handle handle;
    if (h["name"]) handle.name = in.string(h["name"], "handle name");
    handle.side = read_side(in, in.required(h, "side", "handle"), "handle side");
    handle.size = in.vec3(in.required(h, "size", "handle"), "handle size [out, along, up]",
                          kLeastHandle, kMostHandle);
    if (h["z"]) handle.z = in.number(h["z"], "handle z", -kMaxSize, kMaxSize);
    for (const Handle& before : handles)
      if (before.name == handle.name)
        in.fail(h, fmt::format("type '{}' has two handles named '{}'", type, handle.name));
    handles.push_back(handle);
  }
  return handles;
}

Spout read_spout(const YamlInput& in, const YAML::Node& node) {
  in.require_map(node, "spout", {"side", "width", "depth"});
  Spout spout;
  spout.side = read_side(in, in.required(node, "side", "spout"), "spout side");
  spout.width = in.number(in.required(node, "width", "spout"), "spout width", 0.005, kMaxSize);
  spout.depth = in.number(in.required(node, "depth", "spout"), "spout depth", 0.002, kMaxSize);
  return spout;
}

/// Reads one type entry; fields it omits are inherited from `parent` when given.
ObjectType read_type(const YamlInput& in, const std::string& name, const YAML::Node& node,
                     const ObjectType* parent) {
  ObjectType t;
  if (parent) t = *parent;
  t.name = name;
  t.parent = parent ? parent->name : "";
  if (node["size"]) {
    t.size = in.vec3(node["size"], "size", -1e300, 1e300);
    for (int i = 0; i < 3; ++i)
      if ((*t.size)[i] <= 0.0 || (*t.size)[i] > kMaxSize)
        in.fail(node["size"][i], fmt::format("size {} of type '{}' must be in (0, {}] m",
                                             node["size"][i].Scalar(), name, kMaxSize));
  }
  if (node["shape"]) t.shape = read_shape(in, node["shape"]);
  if (node["wall-thickness"])
    t.wall_thickness = in.number(node["wall-thickness"], "wall-thickness", 1e-4, 0.1);
  if (node["mass"]) t.mass = in.number(node["mass"], "mass", 1e-4, 100.0);
  if (node["rolling-friction"])
    t.rolling_friction = in.number(node["rolling-friction"], "rolling-friction", 0.0, 0.1);
  if (node["colour"]) t.colour = in.numbers(node["colour"], "colour", 4, 0.0, 1.0);
  if (node["manipulation"])
    t.manipulation = read_manipulation(in, node["manipulation"], t.manipulation);
  if (t.size)
    if (const std::string problem = shape_size_problem(t.shape, *t.size); !problem.empty())
      in.fail(node["size"] ? node["size"] : node, fmt::format("type '{}': {}", name, problem));
  if (const YAML::Node slots = node["slots"]) {
    in.require_sequence(slots, "slots");
    t.slots.clear();
    for (const YAML::Node& slot : slots) {
      const Eigen::VectorXd v = in.numbers(slot, "slot [width, depth]", 2, 1e-3, kMaxSize);
      t.slots.push_back({v[0], v[1]});
    }
  }
  if (node["handles"]) t.handles = read_handles(in, node["handles"], name);
  if (node["spout"]) t.spout = read_spout(in, node["spout"]);
  if (t.spout.present() && t.shape != ShapeKind::Container)
    in.fail(node["spout"] ? node["spout"] : node,
            fmt::format("type '{}': a spout goes with shape container", name));
  for (const Handle& h : t.handles)
    if (t.spout.present() && h.side == t.spout.side)
      in.fail(node["spout"] ? node["spout"] : node,
              fmt::format("type '{}': its spout and its handle '{}' are on the same side", name,
                          h.name));
  if (const std::optional<PourSpec>& pour = t.manipulation.pour; pour && pour->hands == 2) {
    const bool opposite = t.handles.size() == 2 && t.handles[0].side.dot(t.handles[1].side) < -0.5;
    if (!opposite)
      in.fail(node["manipulation"] ? node["manipulation"] : node,
              fmt::format("type '{}' is poured with 2 hands but has not two handles on opposite "
                          "sides (it has {})",
                          name, t.handles.size()));
  }
  if (!t.handles.empty() && t.shape != ShapeKind::Container)
    in.fail(node["handles"] ? node["handles"] : node,
            fmt::format("type '{}': handles go with shape container", name));
  if (t.size)
    for (const Handle& h : t.handles)
      if (std::abs(h.z) + h.size.z() / 2 > t.size->z() / 2 + 1e-9)
        in.fail(node["handles"] ? node["handles"] : node,
                fmt::format("handle '{}' of type '{}' ({} m tall at z {}) reaches past the body's "
                            "{} m height",
                            h.name, name, h.size.z(), h.z, t.size->z()));
  if ((t.shape == ShapeKind::Slotted) != !t.slots.empty())
    in.fail(node, fmt::format("type '{}': slots go with shape slotted, and it needs them", name));
  if (t.shape == ShapeKind::Slotted && t.size)
    if (const std::string problem = slots_problem(*t.size, t.slots, t.wall_thickness);
        !problem.empty())
      in.fail(node["slots"], fmt::format("type '{}': {}", name, problem));
  if (t.shape == ShapeKind::Container && t.size) {
    const Vec3& s = *t.size;
    if (2 * t.wall_thickness >= std::min(s.x(), s.y()) || t.wall_thickness >= s.z())
      in.fail(node, fmt::format("wall-thickness {} of container '{}' does not fit its size",
                                t.wall_thickness, name));
    if (const std::string problem = spout_problem(s, t.wall_thickness, t.spout); !problem.empty())
      in.fail(node["spout"] ? node["spout"] : node, fmt::format("type '{}': {}", name, problem));
  }
  return t;
}

}  // namespace

Knowledge Knowledge::from_yaml_string(const std::string& text, const std::string& source) {
  return Knowledge().extended(text, source);
}

Knowledge Knowledge::from_yaml_file(const std::string& path) {
  return Knowledge().extended_from_file(path);
}

Knowledge Knowledge::extended_from_file(const std::string& path) const {
  return extended_with(YamlInput::from_file(path));
}

Knowledge Knowledge::extended(const std::string& text, const std::string& source) const {
  return extended_with(YamlInput(text, source));
}

Knowledge Knowledge::extended_with(const YamlInput& in) const {
  in.require_map(in.root(), "knowledge file", {"types"});
  const YAML::Node types = in.root()["types"];
  in.require_map(types, "types");
  struct Entry {
    YAML::Node key, body;
  };
  Knowledge k = *this;
  std::map<std::string, Entry> pending;
  std::vector<std::pair<std::string, YAML::Node>> bodies;  // the file's types, for the checks
  for (const auto& kv : types) {
    const std::string name = in.string(kv.first, "type name");
    if (k.has(name))
      in.fail(kv.first, fmt::format("type '{}' is already defined at {}", name,
                                    k.types_.at(name).defined_at));
    const YAML::Node body = kv.second.IsNull() ? YAML::Node(YAML::NodeType::Map) : kv.second;
    in.require_map(body, fmt::format("type '{}'", name),
                   {"is-a", "size", "shape", "wall-thickness", "slots", "handles", "spout", "mass",
                    "rolling-friction", "colour", "manipulation"});
    pending.emplace(name, Entry{kv.first, body});
    bodies.emplace_back(name, body);
  }
  // Parents may come later in the same file: resolve in dependency order.
  while (!pending.empty()) {
    bool progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const Entry& e = it->second;
      const ObjectType* parent = nullptr;
      if (const YAML::Node is_a = e.body["is-a"]) {
        const std::string p = in.string(is_a, "is-a");
        if (!k.has(p)) {
          if (!pending.count(p))
            in.fail(is_a, fmt::format("unknown parent type '{}' of '{}'", p, it->first));
          ++it;
          continue;
        }
        parent = &k.types_.at(p);
      }
      ObjectType t = read_type(in, it->first, e.body, parent);
      t.defined_at = in.where(e.key);
      k.types_.emplace(it->first, std::move(t));
      it = pending.erase(it);
      progress = true;
    }
    if (!progress) {
      const auto& [name, e] = *pending.begin();
      in.fail(e.body["is-a"], fmt::format("type '{}' is part of an is-a cycle", name));
    }
  }
  // Cut tools may name types defined anywhere in this file or before; each must have an edge.
  // (read_manipulation has checked the shape of every `tools` list.)
  for (const auto& [name, body] : bodies) {
    const YAML::Node m = body["manipulation"];
    if (!m || !m["cut"] || !m["cut"]["tools"]) continue;
    for (const YAML::Node& tool : m["cut"]["tools"]) {
      const std::string t = tool.Scalar();
      if (!k.has(t))
        in.fail(tool, fmt::format("cut tool '{}' of '{}' is not a known type", t, name));
      if (!k.type(t).manipulation.edge)
        in.fail(tool,
                fmt::format("cut tool '{}' of '{}' has no edge (manipulation: edge)", t, name));
    }
  }
  return k;
}

const ObjectType& Knowledge::type(const std::string& name) const {
  const auto it = types_.find(name);
  if (it == types_.end()) throw InputError(fmt::format("unknown object type '{}'", name));
  return it->second;
}

std::vector<std::string> Knowledge::type_names() const {
  std::vector<std::string> names;
  for (const auto& [name, t] : types_) names.push_back(name);
  return names;
}

std::vector<std::string> Knowledge::lineage(const std::string& name) const {
  std::vector<std::string> out;
  for (const ObjectType* t = &type(name);; t = &type(t->parent)) {
    out.push_back(t->name);
    if (t->parent.empty()) break;
  }
  return out;
}

bool Knowledge::is_a(const std::string& t, const std::string& ancestor) const {
  type(ancestor);
  const std::vector<std::string> l = lineage(t);
  return std::find(l.begin(), l.end(), ancestor) != l.end();
}

std::string default_knowledge_path() {
  return data_dir() + "/knowledge/objects.yaml";
}

}  // namespace cutpour
