#include "cutpour/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <tuple>

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h; the 3.3 core entry points come from glext.h (libOSMesa exports
// them).
#include <GL/glext.h>
#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/render/mesh.hpp"

namespace cutpour {

namespace {

using Mat4f = Eigen::Matrix4f;

// Shaders are put together from parts (glShaderSource concatenates them); each starts with
// kVersion.
constexpr const char* kVersion = "#version 330 core\n";

// Meshes: the vertex stage is shared by the shadow pass and the colour pass.
constexpr const char* kMeshVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;            // map_T_shape
uniform mat4 view_proj;        // clip_T_map of the camera or of the light
uniform mat4 light_view_proj;  // clip_T_map of the light (colour pass)
uniform float normal_offset;   // shadow lookup shifted along the normal (metres)
out vec3 v_normal;
out vec3 v_light;
void main() {
  vec4 world = model * vec4(position, 1.0);
  v_normal = mat3(model) * normal;
  vec4 l = light_view_proj * (world + vec4(normalize(v_normal) * normal_offset, 0.0));
  v_light = l.xyz / l.w * 0.5 + 0.5;
  gl_Position = view_proj * world;
}
)";

// Shading shared by meshes and particles: Lambert + sky ambient, the light's share reduced by
// the shadow map (four bilinear comparisons: a soft edge of about 3 texels).
constexpr const char* kShade = R"(
uniform vec4 colour;
uniform vec3 light_dir;  // toward the light
uniform float ambient;
uniform float diffuse;
uniform int use_shadows;
uniform float texel;
uniform sampler2DShadow shadow_map;
out vec4 frag;
vec4 shade(vec3 n, vec3 light_coord) {
  float ndl = max(dot(n, light_dir), 0.0);
  float lit = 1.0;
  if (use_shadows == 1 && ndl > 0.0) {
    lit = 0.25 * (texture(shadow_map, light_coord + vec3(-0.5, -0.5, 0.0) * texel) +
                  texture(shadow_map, light_coord + vec3(0.5, -0.5, 0.0) * texel) +
                  texture(shadow_map, light_coord + vec3(-0.5, 0.5, 0.0) * texel) +
                  texture(shadow_map, light_coord + vec3(0.5, 0.5, 0.0) * texel));
  }
  float sky = 0.75 + 0.25 * n.z;  // full from above, half from below
  return vec4(colour.rgb * (ambient * sky + diffuse * ndl * lit), colour.a);
}
)";

constexpr const char* kMeshColour = R"(
in vec3 v_normal;
in vec3 v_light;
void main() { frag = shade(normalize(v_normal), v_light); }
)";

constexpr const char* kEmpty = "void main() {}\n";

// Particles are sphere impostors: one point sprite each, sized to the sphere, whose fragments
// outside the disc are discarded and inside get the sphere's normal and depth.
constexpr const char* kSpriteVertex = R"(
layout(location = 0) in vec3 centre;
uniform mat4 view_proj;
uniform float radius;
uniform float point_scale;  // pixels per metre: at depth 1 (perspective) or anywhere (ortho)
uniform int orthographic;
flat out vec3 v_centre;
void main() {
  v_centre = centre;
  gl_Position = view_proj * vec4(centre, 1.0);
  gl_PointSize = 2.0 * radius * point_scale / (orthographic == 1 ? 1.0 : gl_Position.w);
}
)";

constexpr const char* kSpriteColour = R"(
flat in vec3 v_centre;
uniform mat3 map_R_camera;
uniform mat4 view_proj;
uniform mat4 light_view_proj;
uniform float radius;
uniform float normal_offset;
void main() {
  // gl_PointCoord runs right and down in the image, as the optical frame's x and y do.
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(p, p);
  if (r2 > 1.0) discard;
  vec3 n = map_R_camera * vec3(p, -sqrt(1.0 - r2));
  vec3 world = v_centre + radius * n;
  vec4 clip = view_proj * vec4(world, 1.0);
  gl_FragDepth = clip.z / clip.w * 0.5 + 0.5;
  vec4 l = light_view_proj * vec4(world + n * normal_offset, 1.0);
  frag = shade(n, l.xyz / l.w * 0.5 + 0.5);
}
)";

constexpr const char* kSpriteDepth = R"(
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  if (dot(p, p) > 1.0) discard;
}
)";

GLuint compile(GLenum type, std::initializer_list<const char*> parts) {
  std::vector<const char*> sources{kVersion};
  sources.insert(sources.end(), parts.begin(), parts.end());
  GLuint s = glCreateShader(type);
  glShaderSource(s, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(fmt::format("render: shader does not compile: {}", log));
  }
  return s;
}

GLuint link(const char* vertex, std::initializer_list<const char*> fragment) {
  GLuint vs = compile(GL_VERTEX_SHADER, {vertex});
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(fmt::format("render: shader program does not link: {}", log));
  }
  return p;
}

// clip_T_camera for OpenCV pixel coordinates (centre of pixel (i, j) at (i, j), v down) in
// the optical frame (z forward), mapped so that image row 0 is the top of the GL viewport.
Mat4f projection(const Camera& c) {
  const Intrinsics& k = c.intrinsics;
  const double w = k.width, h = k.height, n = c.near, f = c.far;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 * k.fx / w;
  p(0, 2) = 2 * (k.cx + 0.5) / w - 1;
  p(1, 1) = -2 * k.fy / h;
  p(1, 2) = 1 - 2 * (k.cy + 0.5) / h;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = 1;
  return p.cast<float>();
}

// clip_T_map of an orthographic light along -light_from that covers `region` sideways and the
// whole scene in depth (so that every caster between the region and the light is kept).
Mat4f light_view_projection(const Vec3& light_from, const Eigen::AlignedBox3d& region,
                            const Eigen::AlignedBox3d& scene) {
  const Vec3 z = light_from.normalized();
  const Vec3 helper = std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = helper.cross(z).normalized();
  const Vec3 y = z.cross(x);
  Mat3 light_R_map;
  light_R_map << x.transpose(), y.transpose(), z.transpose();
  Eigen::AlignedBox3d side, depth;
  for (int i = 0; i < 8; ++i) {
    side.extend(light_R_map * region.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    depth.extend(light_R_map * scene.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }
  const Vec3 lo(side.min().x(), side.min().y(), depth.min().z() - 0.01);
  const Vec3 hi(side.max().x(), side.max().y(), depth.max().z() + 0.01);
  const Vec3 span = (hi - lo).cwiseMax(1e-6);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  // ndc x, y in [-1, 1] across the region; ndc z = -1 nearest the light (largest z).
  m.block<1, 3>(0, 0) = 2 * light_R_map.row(0) / span.x();
  m.block<1, 3>(1, 0) = 2 * light_R_map.row(1) / span.y();
  m.block<1, 3>(2, 0) = -2 * light_R_map.row(2) / span.z();
  m(0, 3) = -2 * lo.x() / span.x() - 1;
  m(1, 3) = -2 * lo.y() / span.y() - 1;
  m(2, 3) = 2 * hi.z() / span.z() - 1;
  return m.cast<float>();
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
};

// (shape, size x, y, z, wall): what a mesh depends on.
using MeshKey = ShapeKey;

// What differs between the shadow pass and the colour pass.
struct Pass {
  Mat4f view_proj;        // clip_T_map
  float point_scale = 1;  // sprite pixels per metre (at depth 1 when perspective)
  bool orthographic = false;
  bool colour = false;      // the colour pass (else depth only)
  Vec3 eye = Vec3::Zero();  // camera position (colour pass: far-to-near sorting)
};

/// The light's view of the scene for the shadow pass, and how far lookups shift along the normal.
struct Shadows {
  bool on = false;
  Mat4f light = Mat4f::Identity();
  float normal_offset = 0;
  float per_metre = 0;  ///< texels per metre (the map's coarser axis)
};

}  // namespace

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> default_buffer = std::vector<std::uint8_t>(4 * 4 * 4);
  GLuint mesh_colour = 0, mesh_depth = 0, sprite_colour = 0, sprite_depth = 0;
  std::map<MeshKey, GpuMesh> meshes;
  GLuint sprite_vao = 0, sprite_vbo = 0;
  GLuint shadow_fbo = 0, shadow_texture = 0;
  int shadow_size = 0;
  GLuint target_fbo = 0, target_colour = 0, target_depth = 0;  // the colour pass's target
  GLuint resolve_fbo = 0, resolve_colour = 0;                  // single-sampled, for reading
  int target_w = 0, target_h = 0, target_samples = 0;
  std::vector<std::uint8_t> pixels;  // read-back buffer (RGBA), reused across frames

  Impl();
  ~Impl() {
    if (context) OSMesaDestroyContext(context);  // frees every GL object with it
  }
  void make_current() {
    if (!OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 4, 4))
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
  }
  const GpuMesh& mesh(const Drawable& d);
  void ensure_shadow_map(int size);
  void ensure_target(int w, int h, int samples);
  void draw(const DrawList& list, const Pass& pass);
  /// Depth as the light sees the scene, into the shadow map.
  void shadow_pass(const DrawList& list, const RenderOptions& o, const Shadows& sh,
                   std::initializer_list<GLuint> programs);
  /// The picture, into the colour target.
  void colour_pass(const DrawList& list, const Camera& camera, const RenderOptions& o,
                   const Shadows& sh, std::initializer_list<GLuint> programs);
  /// The colour target's pixels, top row first.
  Image read_back(int w, int h, int samples);
};

Renderer::Impl::Impl() {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) throw std::runtime_error("render: OSMesa cannot create a GL 3.3 core context");
  make_current();
  mesh_colour = link(kMeshVertex, {kShade, kMeshColour});
  mesh_depth = link(kMeshVertex, {kEmpty});
  sprite_colour = link(kSpriteVertex, {kShade, kSpriteColour});
  sprite_depth = link(kSpriteVertex, {kSpriteDepth});
  glGenVertexArrays(1, &sprite_vao);
  glBindVertexArray(sprite_vao);
  glGenBuffers(1, &sprite_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, sprite_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glEnable(GL_PROGRAM_POINT_SIZE);
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("render: GL setup failed");
}

const GpuMesh& Renderer::Impl::mesh(const Drawable& d) {
  const MeshKey key = shape_key(d);
  if (auto it = meshes.find(key); it != meshes.end()) return it->second;
  if (meshes.size() > 4096) {  // a caller that changes sizes every frame: start afresh
    for (auto& [k, g] : meshes) {
      glDeleteVertexArrays(1, &g.vao);
      glDeleteBuffers(1, &g.vbo);
      glDeleteBuffers(1, &g.ebo);
    }
    meshes.clear();
  }
  const Mesh m = make_mesh(d);
  std::vector<float> interleaved;
  interleaved.reserve(m.positions.size() * 6);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    interleaved.insert(interleaved.end(), m.positions[i].data(), m.positions[i].data() + 3);
    interleaved.insert(interleaved.end(), m.normals[i].data(), m.normals[i].data() + 3);
  }
  GpuMesh g;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
               interleaved.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glGenBuffers(1, &g.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  g.count = static_cast<GLsizei>(m.indices.size());
  glBindVertexArray(0);
  return meshes[key] = g;
}

void Renderer::Impl::ensure_shadow_map(int size) {
  if (shadow_size == size) return;
  if (shadow_fbo) {
    glDeleteFramebuffers(1, &shadow_fbo);
    glDeleteTextures(1, &shadow_texture);
  }
  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, size, size, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_SHORT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float white[] = {1, 1, 1, 1};  // outside the map: lit
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("render: the shadow map framebuffer is incomplete");
  shadow_size = size;
}

void Renderer::Impl::ensure_target(int w, int h, int samples) {
  if (target_w == w && target_h == h && target_samples == samples) return;
  if (target_fbo) {
    glDeleteFramebuffers(1, &target_fbo);
    glDeleteRenderbuffers(1, &target_colour);
    glDeleteRenderbuffers(1, &target_depth);
  }
  if (resolve_fbo) {
    glDeleteFramebuffers(1, &resolve_fbo);
    glDeleteRenderbuffers(1, &resolve_colour);
  }
  target_fbo = resolve_fbo = 0;
  auto make = [&](GLuint& fbo, GLuint& colour, GLuint* depth, int s) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    if (depth) {
      glGenRenderbuffers(1, depth);
      glBindRenderbuffer(GL_RENDERBUFFER, *depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT24, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, *depth);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(
          fmt::format("render: {} x {} x {} framebuffer is incomplete", w, h, s));
  };
  make(target_fbo, target_colour, &target_depth, samples > 1 ? samples : 0);
  if (samples > 1) make(resolve_fbo, resolve_colour, nullptr, 0);
  target_w = w;
  target_h = h;
  target_samples = samples;
}

// Draws the list in one pass: opaque meshes, particles, then (colour pass) the translucent
// meshes far to near, blended. The shared uniforms are already set in every program.
void Renderer::Impl::draw(const DrawList& list, const Pass& pass) {
  auto colour_of = [&](GLuint program, const Rgba& c) {
    if (pass.colour)
      glUniform4f(glGetUniformLocation(program, "colour"), static_cast<float>(c.r),
                  static_cast<float>(c.g), static_cast<float>(c.b), static_cast<float>(c.a));
  };
  const GLuint meshes_program = pass.colour ? mesh_colour : mesh_depth;
  const GLint model_loc = glGetUniformLocation(meshes_program, "model");
  auto draw_mesh = [&](const Drawable& d) {
    const GpuMesh& g = mesh(d);
    const Mat4f model = d.map_T_shape.matrix().cast<float>();
    glUniformMatrix4fv(model_loc, 1, GL_FALSE, model.data());
    colour_of(meshes_program, d.colour);
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
  };
  std::vector<const Drawable*> translucent;
  glUseProgram(meshes_program);
  for (const Drawable& d : list.drawables) {
    if (pass.colour && d.colour.a < 1)
      translucent.push_back(&d);
    else if (d.colour.a > 0)
      draw_mesh(d);
  }

  const GLuint sprites = pass.colour ? sprite_colour : sprite_depth;
  glUseProgram(sprites);
  glBindVertexArray(sprite_vao);
  glBindBuffer(GL_ARRAY_BUFFER, sprite_vbo);
  for (const ParticleSet& p : list.particles) {
    if (p.centres.empty()) continue;
    std::vector<float> centres;
    centres.reserve(p.centres.size() * 3);
    for (const Vec3& c : p.centres)
      centres.insert(centres.end(), {static_cast<float>(c.x()), static_cast<float>(c.y()),
                                     static_cast<float>(c.z())});
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(centres.size() * sizeof(float)),
                 centres.data(), GL_STREAM_DRAW);
    glUniform1f(glGetUniformLocation(sprites, "radius"), static_cast<float>(p.radius));
    colour_of(sprites, p.colour);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(p.centres.size()));
  }

  if (translucent.empty()) return;
  std::sort(translucent.begin(), translucent.end(), [&](const Drawable* a, const Drawable* b) {
    return (a->map_T_shape.translation() - pass.eye).squaredNorm() >
           (b->map_T_shape.translation() - pass.eye).squaredNorm();
  });
  glUseProgram(meshes_program);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const Drawable* d : translucent) draw_mesh(*d);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

namespace {

void validate(const Camera& c, const RenderOptions& o) {
  const Intrinsics& k = c.intrinsics;
  if (k.width < 1 || k.height < 1 || k.width > 8192 || k.height > 8192)
    throw InputError(fmt::format("camera: {} x {} pixels, need 1 .. 8192 each", k.width, k.height));
  if (!(k.fx > 0 && k.fy > 0 && std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) &&
        std::isfinite(k.cy)))
    throw InputError(fmt::format("camera: intrinsics fx {} fy {} cx {} cy {} are invalid", k.fx,
                                 k.fy, k.cx, k.cy));
  if (!c.map_T_camera.matrix().allFinite()) throw InputError("camera: map_T_camera is not finite");
  if (!(c.near > 0 && c.far > c.near && std::isfinite(c.far)))
    throw InputError(fmt::format("camera: clipping near {} far {} is invalid", c.near, c.far));
  if (o.samples != 1 && o.samples != 2 && o.samples != 4)
    throw InputError(fmt::format("render: {} samples, need 1, 2 or 4", o.samples));
  if (o.shadows && (o.shadow_map_size < 16 || o.shadow_map_size > 8192))
    throw InputError(
        fmt::format("render: shadow map of {} texels, need 16 .. 8192", o.shadow_map_size));
  if (o.shadows && (!o.light_from.allFinite() || o.light_from.norm() < 1e-9))
    throw InputError("render: light_from must be a finite non-zero direction");
}

// Sets a uniform in every program that has it (glUniform ignores location -1).
template <class F>
void for_programs(std::initializer_list<GLuint> programs, const char* name, F set) {
  for (GLuint p : programs) {
    glUseProgram(p);
    set(glGetUniformLocation(p, name));
  }
}

}  // namespace

namespace {

Shadows shadows_for(const DrawList& list, const RenderOptions& o) {
  Shadows sh;
  const Eigen::AlignedBox3d scene = bounds(list);
  sh.on = o.shadows && !scene.isEmpty();
  if (!sh.on) return sh;
  Eigen::AlignedBox3d region = o.shadow_region.value_or(scene);
  if (region.isEmpty()) region = scene;
  sh.light = light_view_projection(o.light_from, region, scene);
  // Lookups shift 1.5 texels along the normal.
  sh.per_metre = static_cast<float>(o.shadow_map_size) / 2 *
                 std::min(sh.light.row(0).head<3>().norm(), sh.light.row(1).head<3>().norm());
  sh.normal_offset = 1.5f / sh.per_metre;
  return sh;
}

}  // namespace

void Renderer::Impl::shadow_pass(const DrawList& list, const RenderOptions& o, const Shadows& sh,
                                 std::initializer_list<GLuint> programs) {
  // Depth as the light sees the region (16 bits: the scene's depth in light space is a few
  // metres, a unit is a fraction of a millimetre).
  ensure_shadow_map(o.shadow_map_size);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, o.shadow_map_size, o.shadow_map_size);
  glClear(GL_DEPTH_BUFFER_BIT);
  for_programs(programs, "view_proj",
               [&](GLint loc) { glUniformMatrix4fv(loc, 1, GL_FALSE, sh.light.data()); });
  for_programs(programs, "point_scale", [&](GLint loc) { glUniform1f(loc, sh.per_metre); });
  for_programs(programs, "orthographic", [&](GLint loc) { glUniform1i(loc, 1); });
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glEnable(GL_CULL_FACE);  // every mesh is closed: the faces toward the light suffice
  Pass pass;
  pass.view_proj = sh.light;
  draw(list, pass);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::colour_pass(const DrawList& list, const Camera& camera, const RenderOptions& o,
                                 const Shadows& sh, std::initializer_list<GLuint> programs) {
  const int w = camera.intrinsics.width, h = camera.intrinsics.height;
  ensure_target(w, h, o.samples);
  glBindFramebuffer(GL_FRAMEBUFFER, target_fbo);
  glViewport(0, 0, w, h);
  glClearColor(static_cast<float>(o.background.r), static_cast<float>(o.background.g),
               static_cast<float>(o.background.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Mat4f view_proj = projection(camera) * camera.map_T_camera.inverse().matrix().cast<float>();
  const Eigen::Matrix3f map_R_camera = camera.map_T_camera.linear().cast<float>();
  const Eigen::Vector3f l = o.light_from.normalized().cast<float>();
  const float focal = static_cast<float>((camera.intrinsics.fx + camera.intrinsics.fy) / 2);
  for_programs(programs, "view_proj",
               [&](GLint loc) { glUniformMatrix4fv(loc, 1, GL_FALSE, view_proj.data()); });
  for_programs(programs, "light_view_proj",
               [&](GLint loc) { glUniformMatrix4fv(loc, 1, GL_FALSE, sh.light.data()); });
  for_programs(programs, "map_R_camera",
               [&](GLint loc) { glUniformMatrix3fv(loc, 1, GL_FALSE, map_R_camera.data()); });
  for_programs(programs, "point_scale", [&](GLint loc) { glUniform1f(loc, focal); });
  for_programs(programs, "orthographic", [&](GLint loc) { glUniform1i(loc, 0); });
  for_programs(programs, "light_dir", [&](GLint loc) { glUniform3f(loc, l.x(), l.y(), l.z()); });
  for_programs(programs, "ambient",
               [&](GLint loc) { glUniform1f(loc, static_cast<float>(o.ambient)); });
  for_programs(programs, "diffuse",
               [&](GLint loc) { glUniform1f(loc, static_cast<float>(o.diffuse)); });
  for_programs(programs, "use_shadows", [&](GLint loc) { glUniform1i(loc, sh.on ? 1 : 0); });
  for_programs(programs, "texel", [&](GLint loc) {
    glUniform1f(loc, 1.0f / static_cast<float>(std::max(o.shadow_map_size, 1)));
  });
  for_programs(programs, "normal_offset", [&](GLint loc) { glUniform1f(loc, sh.normal_offset); });
  for_programs(programs, "shadow_map", [&](GLint loc) { glUniform1i(loc, 0); });
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, sh.on ? shadow_texture : 0);
  Pass pass;
  pass.view_proj = view_proj;
  pass.colour = true;
  pass.eye = camera.map_T_camera.translation();
  draw(list, pass);
}

Image Renderer::Impl::read_back(int w, int h, int samples) {
  // Multisamples resolved first; GL rows run bottom to top.
  GLuint read = target_fbo;
  if (samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    read = resolve_fbo;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t>& rgba = pixels;
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    throw std::runtime_error(fmt::format("render: GL error 0x{:x}", e));
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = &rgba[static_cast<std::size_t>(h - 1 - y) * w * 4];
    std::uint8_t* dst = &image.rgb[static_cast<std::size_t>(y) * w * 3];
    for (int x = 0; x < w; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  return image;
}

Image Renderer::render(const DrawList& list, const Camera& camera, const RenderOptions& o) {
  CUTPOUR_ASSERT(impl_);  // not a moved-from Renderer
  cutpour::validate(list);
  validate(camera, o);
  Impl& r = *impl_;
  r.make_current();
  const auto programs = {r.mesh_colour, r.mesh_depth, r.sprite_colour, r.sprite_depth};
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  const Shadows sh = shadows_for(list, o);
  if (sh.on) r.shadow_pass(list, o, sh, programs);
  r.colour_pass(list, camera, o, sh, programs);
  return r.read_back(camera.intrinsics.width, camera.intrinsics.height, o.samples);
}

Image render(const DrawList& list, const Camera& camera, const RenderOptions& options) {
  Renderer r;
  return r.render(list, camera, options);
}

}  // namespace cutpour
