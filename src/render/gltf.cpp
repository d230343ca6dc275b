#include "cutpour/render/gltf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>
#include <tiny_gltf.h>  // Debian's libtinygltf: the implementation is in the shared library

#include "cutpour/errors.hpp"
#include "cutpour/render/mesh.hpp"

namespace cutpour {

namespace {

void require_times(const std::vector<double>& times, const std::string& what) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]) || (i > 0 && times[i] <= times[i - 1]))
      throw InputError(fmt::format("{}: time {} ({}) is not finite or not after the one before",
                                   what, i, times[i]));
  }
}

bool same_size(const Drawable& a, const Drawable& b) {
  // Sizes computed from poses (a link between two joints) may differ in the last bits.
  return (a.size - b.size).cwiseAbs().maxCoeff() <= 1e-9;
}

// b can be drawn as a scaled: the same shape, and the same size unless scaling is exact.
bool scalable_to(const Drawable& a, const Drawable& b) {
  if (a.shape != b.shape) return false;
  if (a.shape == Shape::Box || a.shape == Shape::Cylinder) return (b.size.array() > 0).all();
  return same_size(a, b) &&
         (a.shape != Shape::Container || (std::abs(a.wall - b.wall) <= 1e-9 && a.spout == b.spout));
}

bool equal(const Pose& a, const Pose& b) {
  return a.matrix() == b.matrix();
}

// Appends raw bytes to the buffer, 4-byte aligned, and returns a view of them.
int add_view(tinygltf::Model& model, const void* data, std::size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  const std::size_t offset = buffer.size();
  buffer.resize(offset + ((bytes + 3) / 4) * 4, 0);
  std::memcpy(buffer.data() + offset, data, bytes);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = bytes;
  view.target = target;
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

// An accessor of `count` float elements of `type` (TINYGLTF_TYPE_*), with their min and max.
int add_floats(tinygltf::Model& model, const std::vector<float>& values, int type, int width,
               int target, bool min_max) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, values.data(), values.size() * sizeof(float), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = values.size() / static_cast<std::size_t>(width);
  if (min_max) {
    a.minValues.assign(static_cast<std::size_t>(width), std::numeric_limits<double>::max());
    a.maxValues.assign(static_cast<std::size_t>(width), std::numeric_limits<double>::lowest());
    for (std::size_t i = 0; i < values.size(); ++i) {
      double& lo = a.minValues[i % static_cast<std::size_t>(width)];
      double& hi = a.maxValues[i % static_cast<std::size_t>(width)];
      lo = std::min(lo, static_cast<double>(values[i]));
      hi = std::max(hi, static_cast<double>(values[i]));
    }
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size() - 1);
}

// glTF base colours are linear; ours are display (sRGB) colours.
double linear_from_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Quaternion [x, y, z, w] of a pose's rotation, the sign continuing `previous`'s hemisphere
// so that interpolation takes the short way.
std::array<float, 4> rotation_of(const Pose& p, const std::array<float, 4>* previous) {
  Quat q(p.rotation());
  q.normalize();
  std::array<float, 4> r{static_cast<float>(q.x()), static_cast<float>(q.y()),
                         static_cast<float>(q.z()), static_cast<float>(q.w())};
  const float dot = previous ? r[0] * (*previous)[0] + r[1] * (*previous)[1] +
                                   r[2] * (*previous)[2] + r[3] * (*previous)[3]
                             : r[3];
  if (dot < 0)
    for (float& v : r) v = -v;
  return r;
}

}  // namespace

GltfScene gltf_scene_from_frames(const std::vector<double>& times,
                                 const std::vector<DrawList>& frames) {
  if (times.size() != frames.size() || times.empty())
    throw InputError(fmt::format("glTF frames: {} times for {} frames (need as many, >= 1)",
                                 times.size(), frames.size()));
  require_times(times, "glTF frames");
  const std::size_t n = times.size();
  GltfScene scene;
  scene.times = times;
  std::unordered_map<std::string, std::size_t> index;
  std::vector<std::vector<std::optional<Pose>>> poses;
  std::vector<std::vector<Vec3>> sizes;
  auto place = [&](const Drawable& d, bool particle, std::size_t frame) {
    // A piece of an ellipsoid that is cut keeps its name but is another shape: a node of its own.
    auto [it, fresh] = index.try_emplace(d.shape == Shape::Ellipsoid
                                             ? fmt::format("{}@{}:{}@{}:{}", d.name, d.piece.lo,
                                                           d.piece.hi, d.piece.zlo, d.piece.zhi)
                                             : d.name,
                                         scene.nodes.size());
    if (fresh) {
      scene.nodes.push_back({d, {}, {}, particle});
      poses.emplace_back(n);
      sizes.emplace_back(n, Vec3::Zero());
    }
    GltfNode& node = scene.nodes[it->second];
    if (!scalable_to(node.drawable, d) || node.particle != particle)
      throw InputError(
          fmt::format("glTF frames: '{}' changes its shape or size at frame {}", d.name, frame));
    auto& slot = poses[it->second][frame];
    if (slot) throw InputError(fmt::format("glTF frames: '{}' twice in frame {}", d.name, frame));
    slot = d.map_T_shape;
    sizes[it->second][frame] = d.size;
  };
  for (std::size_t f = 0; f < n; ++f) {
    validate(frames[f]);
    for (const Drawable& d : frames[f].drawables) place(d, false, f);
    for (const ParticleSet& p : frames[f].particles) {
      Drawable d;
      d.shape = Shape::Sphere;
      d.size = Vec3::Constant(2 * p.radius);
      d.colour = p.colour;
      for (std::size_t i = 0; i < p.centres.size(); ++i) {
        d.name = fmt::format("{}/{}", p.name, i);
        d.map_T_shape = Pose(Eigen::Translation3d(p.centres[i]));
        place(d, true, f);
      }
    }
  }
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    GltfNode& node = scene.nodes[i];
    auto& slots = poses[i];
    // Missing frames keep the last pose (or, before the first appearance, the first one).
    const Pose first = **std::find_if(slots.begin(), slots.end(),
                                      [](const std::optional<Pose>& s) { return s.has_value(); });
    Pose last = first;
    for (std::size_t f = 0; f < n; ++f) {
      if (slots[f]) last = *slots[f];
      node.poses.push_back(last);
      node.scales.push_back(sizes[i][f].cwiseQuotient(node.drawable.size));
    }
    node.drawable.map_T_shape = first;
    if (std::all_of(node.poses.begin(), node.poses.end(),
                    [&](const Pose& p) { return equal(p, first); }))
      node.poses.clear();
    if (std::all_of(node.scales.begin(), node.scales.end(),
                    [](const Vec3& s) { return (s.array() - 1).abs().maxCoeff() <= 1e-9; }))
      node.scales.clear();
  }
  return scene;
}

namespace {

/// The scene's nodes checked against its times: as many poses and scales as times (or none), all
/// finite, scales not negative. @throws InputError naming the file and the node.
void validate_scene(const std::string& path, const GltfScene& scene) {
  require_times(scene.times, path);
  DrawList shapes;
  for (const GltfNode& node : scene.nodes) {
    shapes.drawables.push_back(node.drawable);
    const bool animated = !node.poses.empty() || !node.scales.empty();
    if ((!node.poses.empty() && node.poses.size() != scene.times.size()) ||
        (!node.scales.empty() && node.scales.size() != scene.times.size()))
      throw InputError(fmt::format("{}: node '{}' has {} poses and {} scales for {} times", path,
                                   node.drawable.name, node.poses.size(), node.scales.size(),
                                   scene.times.size()));
    if (animated && scene.times.empty())
      throw InputError(fmt::format("{}: node '{}' is animated but there are no times", path,
                                   node.drawable.name));
    for (const Pose& p : node.poses)
      if (!p.matrix().allFinite())
        throw InputError(
            fmt::format("{}: node '{}' has a pose that is not finite", path, node.drawable.name));
    for (const Vec3& s : node.scales)
      if (!s.allFinite() || (s.array() < 0).any())
        throw InputError(fmt::format("{}: node '{}' has a scale that is not finite and >= 0", path,
                                     node.drawable.name));
  }
  validate(shapes);
}

/// Builds the glTF model of a scene: geometry and materials shared among nodes of the same shape
/// and colour, one node per scene node under a root that turns map (z up) into glTF's y up, and
/// the animation's channels.
class GlbBuilder {
 public:
  explicit GlbBuilder(const GltfScene& scene) : scene_(scene) {
    model_.asset.version = "2.0";
    model_.asset.generator = "cutpour render";
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.defaultScene = 0;
    tinygltf::Node root;  // a -90 degree rotation about x
    root.name = "map";
    root.rotation = {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
    model_.nodes.push_back(root);
    model_.scenes[0].nodes.push_back(0);
    animation_.name = "episode";
  }

  /// The scene's nodes added and animated: the model.
  tinygltf::Model& build() {
    for (const GltfNode& node : scene_.nodes) add_node(node);
    if (!animation_.channels.empty()) model_.animations.push_back(animation_);
    return model_;
  }

 private:
  using GeometryKey = std::pair<ShapeKey, bool>;  // the shape, and whether a particle

  /// The accessors of the node's shape: position, normal, index.
  std::array<int, 3> geometry_of(const GltfNode& node, const GeometryKey& key) {
    if (const auto g = geometry_.find(key); g != geometry_.end()) return g->second;
    const Drawable& d = node.drawable;
    const Mesh m = node.particle ? particle_mesh(d.size.maxCoeff() / 2) : make_mesh(d);
    std::vector<float> positions, normals;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      positions.insert(positions.end(), m.positions[i].data(), m.positions[i].data() + 3);
      normals.insert(normals.end(), m.normals[i].data(), m.normals[i].data() + 3);
    }
    tinygltf::Accessor idx;
    idx.bufferView = add_view(model_, m.indices.data(), m.indices.size() * sizeof(std::uint32_t),
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    idx.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    idx.type = TINYGLTF_TYPE_SCALAR;
    idx.count = m.indices.size();
    const int p =
        add_floats(model_, positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    const int nrm =
        add_floats(model_, normals, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    model_.accessors.push_back(idx);
    return geometry_
        .emplace(key, std::array<int, 3>{p, nrm, static_cast<int>(model_.accessors.size() - 1)})
        .first->second;
  }

  /// The material of a colour.
  int material_of(const Rgba& colour) {
    const std::array<double, 4> rgba{colour.r, colour.g, colour.b, colour.a};
    if (const auto mat = materials_.find(rgba); mat != materials_.end()) return mat->second;
    tinygltf::Material m;
    m.name =
        fmt::format("rgba({:.3g}, {:.3g}, {:.3g}, {:.3g})", rgba[0], rgba[1], rgba[2], rgba[3]);
    m.pbrMetallicRoughness.baseColorFactor = {linear_from_srgb(rgba[0]), linear_from_srgb(rgba[1]),
                                              linear_from_srgb(rgba[2]),
                                              std::clamp(rgba[3], 0.0, 1.0)};
    m.pbrMetallicRoughness.metallicFactor = 0;
    m.pbrMetallicRoughness.roughnessFactor = 0.8;
    if (rgba[3] < 1) m.alphaMode = "BLEND";
    model_.materials.push_back(m);
    return materials_.emplace(rgba, static_cast<int>(model_.materials.size() - 1)).first->second;
  }

  /// The mesh of the node's shape and colour.
  int mesh_of(const GltfNode& node) {
    const Drawable& d = node.drawable;
    const GeometryKey key{shape_key(d), node.particle};
    const std::array<int, 3> g = geometry_of(node, key);
    const int material = material_of(d.colour);
    auto [it, fresh] = meshes_.try_emplace({key, material}, static_cast<int>(model_.meshes.size()));
    if (fresh) {
      tinygltf::Primitive prim;
      prim.attributes["POSITION"] = g[0];
      prim.attributes["NORMAL"] = g[1];
      prim.indices = g[2];
      prim.material = material;
      prim.mode = TINYGLTF_MODE_TRIANGLES;
      tinygltf::Mesh mesh;
      mesh.name = d.name;
      mesh.primitives.push_back(prim);
      model_.meshes.push_back(mesh);
    }
    return it->second;
  }

  void add_channel(int node, const char* path_name, std::vector<float> values, int type, int width,
                   const char* interpolation) {
    if (times_accessor_ < 0) {
      std::vector<float> t(scene_.times.begin(), scene_.times.end());
      times_accessor_ = add_floats(model_, t, TINYGLTF_TYPE_SCALAR, 1, 0, true);
    }
    tinygltf::AnimationSampler sampler;
    sampler.input = times_accessor_;
    sampler.output = add_floats(model_, values, type, width, 0, false);
    sampler.interpolation = interpolation;
    animation_.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation_.samplers.size() - 1);
    channel.target_node = node;
    channel.target_path = path_name;
    animation_.channels.push_back(channel);
  }

  void add_node(const GltfNode& node) {
    const Pose& start = node.poses.empty() ? node.drawable.map_T_shape : node.poses.front();
    tinygltf::Node n;
    n.name = node.drawable.name;
    n.mesh = mesh_of(node);
    const Vec3 t = start.translation();
    const auto q = rotation_of(start, nullptr);
    n.translation = {t.x(), t.y(), t.z()};
    n.rotation = {q[0], q[1], q[2], q[3]};
    if (!node.scales.empty()) {
      const Vec3& s0 = node.scales.front();
      n.scale = {s0.x(), s0.y(), s0.z()};
    }
    const int id = static_cast<int>(model_.nodes.size());
    model_.nodes.push_back(n);
    model_.nodes[0].children.push_back(id);
    if (!node.poses.empty()) {
      std::vector<float> translations, rotations;
      std::array<float, 4> previous{};
      for (std::size_t i = 0; i < node.poses.size(); ++i) {
        const Vec3 p = node.poses[i].translation();
        translations.insert(
            translations.end(),
            {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
        previous = rotation_of(node.poses[i], i ? &previous : nullptr);
        rotations.insert(rotations.end(), previous.begin(), previous.end());
      }
      add_channel(id, "translation", std::move(translations), TINYGLTF_TYPE_VEC3, 3, "LINEAR");
      add_channel(id, "rotation", std::move(rotations), TINYGLTF_TYPE_VEC4, 4, "LINEAR");
    }
    if (!node.scales.empty()) {
      std::vector<float> scales;
      for (const Vec3& s : node.scales)
        scales.insert(scales.end(), {static_cast<float>(s.x()), static_cast<float>(s.y()),
                                     static_cast<float>(s.z())});
      add_channel(id, "scale", std::move(scales), TINYGLTF_TYPE_VEC3, 3, "STEP");
    }
  }

  const GltfScene& scene_;
  tinygltf::Model model_;
  tinygltf::Animation animation_;
  int times_accessor_ = -1;
  std::map<GeometryKey, std::array<int, 3>> geometry_;
  std::map<std::array<double, 4>, int> materials_;
  std::map<std::pair<GeometryKey, int>, int> meshes_;
};

}  // namespace

void write_glb(const std::string& path, const GltfScene& scene) {
  validate_scene(path, scene);
  GlbBuilder builder(scene);
  tinygltf::Model& model = builder.build();
  std::ostringstream bytes;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, bytes, false, true))
    throw InputError(fmt::format("{}: tinygltf cannot serialise the scene", path));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const std::string data = bytes.str();
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (!out) throw InputError(fmt::format("{}: cannot write the .glb file", path));
}

GlbSummary read_glb_summary(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&model, &err, &warn, path))
    throw InputError(fmt::format("{}: not a readable glTF binary ({})", path, err));
  GlbSummary s;
  s.nodes = static_cast<int>(model.nodes.size());
  s.meshes = static_cast<int>(model.meshes.size());
  s.animations = static_cast<int>(model.animations.size());
  if (!model.animations.empty()) {
    const tinygltf::Animation& a = model.animations[0];
    s.channels = static_cast<int>(a.channels.size());
    if (!a.samplers.empty())
      s.keyframes =
          static_cast<int>(model.accessors[static_cast<std::size_t>(a.samplers[0].input)].count);
  }
  return s;
}

}  // namespace cutpour
