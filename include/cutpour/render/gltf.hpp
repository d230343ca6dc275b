#pragma once
/// Animated glTF 2.0 binary (.glb) export: one node per drawable and per particle, one
/// animation with translation and rotation keyframes at shared times.
#include <string>
#include <vector>

#include "cutpour/render/scene.hpp"

namespace cutpour {

/// One node: its shape (name, size, colour; the pose is used when `poses` is empty) and its
/// poses at the scene's times.
struct GltfNode {
  Drawable drawable;
  std::vector<Pose> poses;  ///< empty (static) or one per time
  /// Empty (always visible at the drawable's size) or one per time, stepped: the size then over
  /// the drawable's size per axis (a box that is cut shrinks), 0 where it is not visible.
  std::vector<Vec3> scales;
  bool particle = false;  ///< a sphere with the particles' low-polygon mesh
};

/// The nodes and the animation's shared times (seconds, strictly increasing).
struct GltfScene {
  std::vector<double> times;
  std::vector<GltfNode> nodes;
};

/// A scene from frames sampled at `times`: drawables are matched by name, particle i of set
/// "s" becomes the sphere node "s/i". A node missing from a frame is invisible there (and keeps
/// its last pose); nodes whose pose never changes are static; a box or cylinder may change its
/// size (scaled from its first). Throws InputError when another shape changes, times do not
/// increase or a frame has a duplicate name.
GltfScene gltf_scene_from_frames(const std::vector<double>& times,
                                 const std::vector<DrawList>& frames);

/// Writes the scene as .glb. Map (z up) becomes glTF's y-up world through a root node "map".
/// Throws InputError naming the path when it cannot be written, or naming the node when its
/// poses do not match the times.
void write_glb(const std::string& path, const GltfScene& scene);

/// What a .glb holds, for tests and checks (read back with tinygltf).
struct GlbSummary {
  int nodes = 0;  ///< all nodes, the root "map" included
  int meshes = 0;
  int animations = 0;
  int channels = 0;   ///< of the first animation
  int keyframes = 0;  ///< times of the first animation's first sampler
};
/// Throws InputError naming the path when it is not a readable glTF binary.
GlbSummary read_glb_summary(const std::string& path);

}  // namespace cutpour
