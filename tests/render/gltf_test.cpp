#include "cutpour/render/gltf.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cutpour_render_" + name)).string();
}

Pose pose(const Vec3& p, double yaw) {
  Pose out = Pose::Identity();
  out.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  out.translation() = p;
  return out;
}

// Two moving nodes (a box and a container) and a static cylinder, 5 keyframes.
GltfScene moving_scene() {
  GltfScene s;
  s.times = {0, 0.5, 1.0, 1.5, 2.0};
  GltfNode bread{
      {"bread", Shape::Box, Pose::Identity(), {0.262, 0.097, 0.065}, {0.8, 0.6, 0.35, 1}}, {}, {}};
  GltfNode cup{
      {"cup", Shape::Container, Pose::Identity(), {0.08, 0.081, 0.088}, {0.2, 0.4, 0.8, 1}},
      {},
      {}};
  for (std::size_t i = 0; i < s.times.size(); ++i) {
    bread.poses.push_back(pose({1.5 + 0.1 * i, 0.7, 0.88}, 0.3 * i));
    cup.poses.push_back(pose({1.6, 0.4 - 0.05 * i, 0.9 + 0.02 * i}, -0.7 * i));
  }
  GltfNode counter{
      {"counter", Shape::Cylinder, pose({1.5, 0.5, 0.4}, 0), {0.6, 0.6, 0.8}, {0.8, 0.8, 0.8, 1}},
      {},
      {}};
  s.nodes = {bread, cup, counter};
  return s;
}

std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::uint32_t u32(const std::vector<unsigned char>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// The float elements of an accessor (tightly packed, as write_glb writes them).
std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const int width = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  std::vector<float> out(a.count * static_cast<std::size_t>(width));
  std::memcpy(
      out.data(),
      m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset,
      out.size() * sizeof(float));
  return out;
}

TEST(Glb, HeaderAndChunksAreValidGltfBinary) {
  const std::string path = temp_path("header.glb");
  write_glb(path, moving_scene());
  const auto b = read_bytes(path);
  ASSERT_GT(b.size(), 28u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "glTF");
  EXPECT_EQ(u32(b, 4), 2u);        // version
  EXPECT_EQ(u32(b, 8), b.size());  // total length
  const std::uint32_t json_length = u32(b, 12);
  EXPECT_EQ(u32(b, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_length % 4, 0u);
  const std::string json(b.begin() + 20, b.begin() + 20 + json_length);
  EXPECT_NE(json.find("\"version\":\"2.0\""), std::string::npos);
  const std::size_t bin = 20 + json_length;
  ASSERT_LE(bin + 8, b.size());
  EXPECT_EQ(u32(b, bin + 4), 0x004E4942u);  // "BIN"
  EXPECT_EQ(bin + 8 + u32(b, bin), b.size());
  std::filesystem::remove(path);
}

TEST(Glb, TinygltfReadsBackNodesChannelsAndKeyframes) {
  const GltfScene scene = moving_scene();
  const std::string path = temp_path("anim.glb");
  write_glb(path, scene);
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  // The root "map" (z up to y up) and one node per input node, in order.
  ASSERT_EQ(m.nodes.size(), 1 + scene.nodes.size());
  EXPECT_EQ(m.nodes[0].name, "map");
  EXPECT_EQ(m.nodes[0].children.size(), scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i)
    EXPECT_EQ(m.nodes[i + 1].name, scene.nodes[i].drawable.name);
  // One animation; translation and rotation for each moving node, the times shared.
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& a = m.animations[0];
  ASSERT_EQ(a.channels.size(), 4u);
  for (const auto& s : a.samplers) EXPECT_EQ(s.input, a.samplers[0].input);
  const auto times = floats(m, a.samplers[0].input);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_FLOAT_EQ(times.front(), 0);
  EXPECT_FLOAT_EQ(times.back(), 2);
  int checked = 0;
  for (const auto& c : a.channels) {
    const GltfNode& node = scene.nodes[static_cast<std::size_t>(c.target_node - 1)];
    const auto values = floats(m, a.samplers[static_cast<std::size_t>(c.sampler)].output);
    if (c.target_path == "translation") {
      ASSERT_EQ(values.size(), 15u);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(values[static_cast<std::size_t>(k)], node.poses.front().translation()[k], 1e-6);
        EXPECT_NEAR(values[static_cast<std::size_t>(12 + k)], node.poses.back().translation()[k],
                    1e-6);
      }
      ++checked;
    } else {
      ASSERT_EQ(c.target_path, "rotation");
      ASSERT_EQ(values.size(), 20u);
      const Quat last(values[19], values[16], values[17], values[18]);  // stored x, y, z, w
      EXPECT_NEAR(std::abs(last.dot(Quat(node.poses.back().rotation()))), 1, 1e-6);
    }
  }
  EXPECT_EQ(checked, 2);
  // The static node keeps its pose; meshes carry positions with bounds and a material.
  EXPECT_NEAR(m.nodes[3].translation[2], 0.4, 1e-9);
  EXPECT_EQ(m.meshes.size(), 3u);
  for (const auto& mesh : m.meshes) {
    const auto& prim = mesh.primitives.at(0);
    const auto& pos = m.accessors[static_cast<std::size_t>(prim.attributes.at("POSITION"))];
    EXPECT_EQ(pos.minValues.size(), 3u);
    EXPECT_GE(prim.material, 0);
    EXPECT_TRUE(prim.attributes.count("NORMAL"));
  }
  const GlbSummary summary = read_glb_summary(path);
  EXPECT_EQ(summary.nodes, 4);
  EXPECT_EQ(summary.channels, 4);
  EXPECT_EQ(summary.keyframes, 5);
  std::filesystem::remove(path);
}

TEST(Glb, FramesBecomeNodesParticlesAndVisibility) {
  std::vector<DrawList> frames(3);
  std::vector<double> times{0, 0.1, 0.2};
  for (std::size_t f = 0; f < 3; ++f) {
    frames[f].drawables.push_back({"counter", Shape::Box, pose({0, 0, 0.4}, 0), {1, 1, 0.8}, {}});
    frames[f].drawables.push_back(
        {"knife", Shape::Box, pose({0.1 * f, 0, 0.9}, 0), {0.3, 0.03, 0.01}, {}});
    if (f == 2)
      frames[f].drawables.push_back(
          {"slice-1", Shape::Box, pose({0, 0.2, 0.9}, 0), {0.02, 0.1, 0.06}, {}});
    frames[f].particles.push_back(
        {"liquid", 0.005, {0.3, 0.6, 0.9, 1}, {{0, 0, 1.0 - 0.1 * f}, {0.01, 0, 1}}});
  }
  const GltfScene s = gltf_scene_from_frames(times, frames);
  ASSERT_EQ(s.nodes.size(), 5u);  // counter, knife, liquid/0, liquid/1, slice-1
  EXPECT_EQ(s.nodes[0].drawable.name, "counter");
  EXPECT_TRUE(s.nodes[0].poses.empty());  // static
  EXPECT_EQ(s.nodes[1].poses.size(), 3u);
  EXPECT_EQ(s.nodes[2].drawable.name, "liquid/0");
  EXPECT_TRUE(s.nodes[2].particle);
  EXPECT_NEAR(s.nodes[2].poses.back().translation().z(), 0.8, 1e-12);
  EXPECT_TRUE(s.nodes[3].poses.empty());  // liquid/1 does not move
  EXPECT_EQ(s.nodes[4].drawable.name, "slice-1");
  EXPECT_EQ(s.nodes[4].scales, (std::vector<Vec3>{Vec3::Zero(), Vec3::Zero(), Vec3::Ones()}));
  const std::string path = temp_path("frames.glb");
  write_glb(path, s);
  const GlbSummary summary = read_glb_summary(path);
  EXPECT_EQ(summary.nodes, 6);
  EXPECT_EQ(summary.channels, 2 + 2 + 1);  // knife and liquid/0 move, slice-1 appears
  EXPECT_EQ(summary.meshes, 4);            // counter, knife, particle, slice
  std::filesystem::remove(path);

  // A box that is cut shrinks: scaled from its first size, stepped.
  frames[1].drawables[1].size.x() = 0.15;
  const GltfScene cut = gltf_scene_from_frames(times, frames);
  ASSERT_EQ(cut.nodes[1].scales.size(), 3u);
  EXPECT_TRUE(cut.nodes[1].scales[1].isApprox(Vec3(0.5, 1, 1)));
  EXPECT_TRUE(cut.nodes[1].scales[2].isApprox(Vec3::Ones()));
  // Another shape may not change.
  frames[1].drawables[1].shape = Shape::Sphere;
  EXPECT_THROW(gltf_scene_from_frames(times, frames), InputError);
  EXPECT_THROW(gltf_scene_from_frames({0, 0, 1}, frames), InputError);
  EXPECT_THROW(gltf_scene_from_frames({0, 1}, frames), InputError);
}

TEST(Glb, BadPathsAndFilesAreInputErrors) {
  const std::string path = "/nonexistent-dir/scene.glb";
  try {
    write_glb(path, moving_scene());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  GltfScene bad = moving_scene();
  bad.nodes[0].poses.pop_back();
  EXPECT_THROW(write_glb(temp_path("bad.glb"), bad), InputError);
  const std::string text = temp_path("not.glb");
  std::ofstream(text) << "not a glb";
  EXPECT_THROW(read_glb_summary(text), InputError);
  std::filesystem::remove(text);
}

}  // namespace
}  // namespace cutpour
