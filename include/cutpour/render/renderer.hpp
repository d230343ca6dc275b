#pragma once
/// Offscreen rendering with OSMesa (software OpenGL 3.3 core, llvmpipe): Lambert + ambient
/// shading, one directional light with shadow mapping.
#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "cutpour/render/camera.hpp"
#include "cutpour/render/image.hpp"
#include "cutpour/render/scene.hpp"

namespace cutpour {

struct RenderOptions {
  Rgba background{0.62, 0.74, 0.88, 1.0};
  /// Direction toward the light, in map (normalised): by default from above the default
  /// framing camera's left shoulder, so that the faces it sees are lit and shadows show.
  Vec3 light_from{-0.55, 0.35, 1.0};
  double ambient = 0.38;  ///< light from the sky (from below it fades to half)
  double diffuse = 0.72;  ///< the directional light's strength
  bool shadows = true;
  int shadow_map_size = 1024;  ///< texels per side (its cost grows with the square)
  /// The region whose shadows are resolved (shadow map extent); default: the draw list's
  /// bounds. Make it the region of interest when the list holds a large floor.
  std::optional<Eigen::AlignedBox3d> shadow_region;
  int samples = 1;  ///< multisample anti-aliasing: 1 = off, 2 or 4
};

/// One OSMesa context, reused across frames; meshes are cached by shape and size. Not
/// thread-safe: use one Renderer per thread. Rendering makes the context current on the
/// calling thread.
class Renderer {
 public:
  /// Creates the context; throws std::runtime_error when OSMesa cannot make one. llvmpipe
  /// reads LP_NUM_THREADS when the process's first context is created.
  Renderer();
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the list as the camera sees it (an image of the camera's width x height).
  /// Throws InputError for invalid drawables, intrinsics or options.
  Image render(const DrawList& list, const Camera& camera, const RenderOptions& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Renders one frame with a Renderer of its own (creating a context costs a few ms: reuse a
/// Renderer for many frames).
Image render(const DrawList& list, const Camera& camera, const RenderOptions& options = {});

}  // namespace cutpour
