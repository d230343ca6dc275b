#include "cutpour/knowledge/manipulation.hpp"

#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "cutpour/enum_names.hpp"
#include "cutpour/yaml/yaml_input.hpp"
#include "manipulation_yaml.hpp"

namespace cutpour {
namespace {

constexpr auto kCutTechniques = enum_names<CutTechnique::Quartering>({
    {CutTechnique::Slicing, "slicing"},
    {CutTechnique::Halving, "halving"},
    {CutTechnique::Quartering, "quartering"},
});

constexpr auto kCutStrokes = enum_names<CutStroke::Sawing>({
    {CutStroke::Press, "press"},
    {CutStroke::Sawing, "sawing"},
});

constexpr double kMaxOffset = 2.0;  // metres: nothing a gripper reaches is further from an object

/// Two unit-length, orthogonal axis vectors or an error at `node`.
void require_axes(const YamlInput& in, const YAML::Node& node, const Vec3& x, const Vec3& z) {
  if (x.norm() < 1e-9 || z.norm() < 1e-9 || std::abs(x.normalized().dot(z.normalized())) > 1e-6)
    in.fail(node, fmt::format("axes ({}, {}, {}) and ({}, {}, {}) must be non-zero and orthogonal",
                              x.x(), x.y(), x.z(), z.x(), z.y(), z.z()));
}

GraspSpec read_grasp(const YamlInput& in, const std::string& name, const YAML::Node& node) {
  in.require_map(node, fmt::format("grasp '{}'", name), {"position", "approach", "up"});
  GraspSpec g;
  g.name = name;
  const std::string what = fmt::format("grasp '{}'", name);
  g.position = in.vec3(in.required(node, "position", what), "position", -kMaxOffset, kMaxOffset);
  g.approach = in.vec3(in.required(node, "approach", what), "approach", -1.0, 1.0);
  g.up = in.vec3(in.required(node, "up", what), "up", -1.0, 1.0);
  require_axes(in, node, g.approach, g.up);
  return g;
}

}  // namespace

std::string_view cut_technique_name(CutTechnique t) {
  return kCutTechniques.name(t);
}
std::optional<CutTechnique> parse_cut_technique(std::string_view name) {
  return kCutTechniques.value(name);
}
std::string_view cut_stroke_name(CutStroke s) {
  return kCutStrokes.name(s);
}
int pieces_of(CutTechnique t) {
  return t == CutTechnique::Halving ? 2 : t == CutTechnique::Quartering ? 4 : 0;
}

Pose GraspSpec::pose() const {
  return frame_from_xz(position, approach, up);
}
Pose EdgeSpec::pose() const {
  return frame_from_xz(position, along, spine);
}

const GraspSpec* Manipulation::grasp(const std::string& name) const {
  for (const GraspSpec& g : grasps)
    if (g.name == name) return &g;
  return nullptr;
}

Manipulation read_manipulation(const YamlInput& in, const YAML::Node& node,
                               const Manipulation& inherited) {
  in.require_map(node, "manipulation",
                 {"grasp-frame", "grasps", "pregrasp", "lift", "opening", "effort", "hold", "cut",
                  "edge", "pour"});
  Manipulation m = inherited;
  if (const YAML::Node f = node["grasp-frame"]) {
    const std::string frame = in.string(f, "grasp-frame");
    if (frame != "work" && frame != "object")
      in.fail(f, fmt::format("grasp-frame '{}' must be work or object", frame));
    m.grasp_in_object_frame = frame == "object";
  }
  if (const YAML::Node grasps = node["grasps"]) {
    in.require_map(grasps, "grasps");
    m.grasps.clear();
    for (const auto& kv : grasps) m.grasps.push_back(read_grasp(in, kv.first.Scalar(), kv.second));
    if (m.grasps.empty()) in.fail(grasps, "grasps: at least one grasp is needed");
  }
  if (node["pregrasp"]) m.pregrasp = in.number(node["pregrasp"], "pregrasp", 0.0, 0.5);
  if (node["lift"]) m.lift = in.number(node["lift"], "lift", 0.0, 0.5);
  if (node["opening"]) m.opening = in.number(node["opening"], "opening", 0.0, 0.2);
  if (node["effort"]) m.effort = in.number(node["effort"], "effort", 0.0, 1000.0);
  if (const YAML::Node h = node["hold"]) {
    in.require_map(h, "hold", {"offset", "mode", "depth"});
    HoldSpec hold = m.hold.value_or(HoldSpec{});
    if (h["offset"]) hold.offset = in.number(h["offset"], "hold offset", 0.0, kMaxOffset);
    if (h["depth"]) hold.depth = in.number(h["depth"], "hold depth", 0.0, 0.1);
    if (const YAML::Node mode = h["mode"]) {
      const std::string s = in.string(mode, "hold mode");
      if (s != "press" && s != "grasp")
        in.fail(mode, fmt::format("hold mode '{}' must be press or grasp", s));
      hold.press = s == "press";
    }
    m.hold = hold;
  }
  if (const YAML::Node c = node["cut"]) {
    in.require_map(c, "cut",
                   {"tools", "technique", "stroke", "saw-amplitude", "saw-passes", "thickness",
                    "above", "stop", "clearance", "rule"});
    CutSpec cut = m.cut.value_or(CutSpec{});
    if (const YAML::Node tools = c["tools"]) {
      in.require_sequence(tools, "cut tools");
      cut.tools.clear();
      for (const auto& t : tools) cut.tools.push_back(in.string(t, "cut tool"));
    }
    if (c["technique"]) {
      const std::string t = in.string(c["technique"], "cut technique");
      const std::optional<CutTechnique> technique = parse_cut_technique(t);
      if (!technique)
        in.fail(c["technique"],
                fmt::format("cut technique must be {}, got '{}'", kCutTechniques.list(), t));
      cut.technique = *technique;
    }
    if (c["stroke"]) {
      const std::string t = in.string(c["stroke"], "cut stroke");
      const std::optional<CutStroke> stroke = kCutStrokes.value(t);
      if (!stroke)
        in.fail(c["stroke"], fmt::format("cut stroke must be {}, got '{}'", kCutStrokes.list(), t));
      cut.stroke = *stroke;
    }
    if (c["saw-amplitude"])
      cut.saw_amplitude = in.number(c["saw-amplitude"], "cut saw-amplitude", 0.005, 0.1);
    if (c["saw-passes"])
      cut.saw_passes = static_cast<int>(in.whole_number(c["saw-passes"], "cut saw-passes", 2, 20));
    if (c["thickness"]) cut.thickness = in.number(c["thickness"], "cut thickness", 0.002, 0.2);
    if (c["rule"]) {
      const std::string rule = in.string(c["rule"], "cut rule");
      if (rule != "clearance" && rule != "thesis")
        in.fail(c["rule"], fmt::format("cut rule must be clearance or thesis, got '{}'", rule));
      cut.thesis_rule = rule == "thesis";
    }
    if (c["above"]) cut.above = in.number(c["above"], "cut above", 0.0, 0.3);
    if (c["stop"]) cut.stop = in.number(c["stop"], "cut stop", 0.0, 0.1);
    if (c["clearance"]) cut.clearance = in.number(c["clearance"], "cut clearance", 0.0, 0.5);
    if (cut.tools.empty()) in.fail(c, "cut: tools must name at least one tool type");
    m.cut = cut;
  }
  if (const YAML::Node e = node["edge"]) {
    in.require_map(e, "edge", {"position", "along", "spine", "lean", "length", "grasps"});
    EdgeSpec edge = m.edge.value_or(EdgeSpec{});
    if (e["position"])
      edge.position = in.vec3(e["position"], "edge position", -kMaxOffset, kMaxOffset);
    if (e["along"]) edge.along = in.vec3(e["along"], "edge along", -1.0, 1.0);
    if (e["spine"]) edge.spine = in.vec3(e["spine"], "edge spine", -1.0, 1.0);
    if (e["lean"]) edge.lean_deg = in.number(e["lean"], "edge lean", 0.0, 60.0);
    if (e["length"]) edge.length = in.number(e["length"], "edge length", 0.005, kMaxOffset);
    if (const YAML::Node g = e["grasps"]) {
      edge.grasps.clear();
      if (!g.IsSequence()) in.fail(g, "edge grasps: a list of grasp names is needed");
      for (const YAML::Node& name : g) {
        edge.grasps.push_back(in.string(name, "edge grasp"));
        if (!m.grasp(edge.grasps.back()))
          in.fail(name, fmt::format("edge grasp '{}' is not one of the type's grasps",
                                    edge.grasps.back()));
      }
    }
    require_axes(in, e, edge.along, edge.spine);
    m.edge = edge;
  }
  if (const YAML::Node p = node["pour"]) {
    in.require_map(p, "pour",
                   {"from", "into", "lip", "tilt-angle", "duration", "fill", "pre-tilt", "hands"});
    PourSpec pour = m.pour.value_or(PourSpec{});
    if (p["from"]) pour.from = in.boolean(p["from"], "pour from");
    if (p["into"]) pour.into = in.boolean(p["into"], "pour into");
    if (p["pre-tilt"]) pour.pre_tilt_deg = in.number(p["pre-tilt"], "pre-tilt", 5.0, 80.0);
    if (p["fill"]) pour.fill = in.number(p["fill"], "pour fill", 0.0, 1.0);
    if (p["tilt-angle"]) pour.tilt_angle_deg = in.number(p["tilt-angle"], "tilt-angle", 1.0, 180.0);
    if (p["duration"]) pour.duration = in.number(p["duration"], "pour duration", 0.0, 60.0);
    if (p["hands"]) {
      const double hands = in.number(p["hands"], "pour hands", 1, 2);
      if (hands != 1 && hands != 2)
        in.fail(p["hands"], fmt::format("pour hands must be 1 or 2, got {}", hands));
      pour.hands = static_cast<int>(hands);
    }
    if (const YAML::Node lip = p["lip"]) {
      in.require_map(lip, "pour lip", {"left", "right", "front", "back"});
      for (const auto& kv : lip)
        pour.lip[kv.first.Scalar()] = in.vec3(kv.second, "lip", -kMaxOffset, kMaxOffset);
    }
    m.pour = pour;
  }
  return m;
}

}  // namespace cutpour
