// cutpour_render_bench: renders a kitchen-like scene (the IAI kitchen's 4 boxes, a PR2 made of
// about 80 primitives, the 6 thesis objects and 1000 liquid particles pouring into the cup)
// at 640 x 480 on one llvmpipe thread and prints the frame times as JSON (docs/render.md).
//
//   cutpour_render_bench [--frames N] [--width W] [--height H] [--samples S] [--no-shadows]
//                        [--particles N] [--shadow-map TEXELS] [--close] [--azimuth A]
//                        [--elevation E] [--light X,Y,Z]
//                        [--png FILE] [--sheet FILE] [--glb FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "run_context.hpp"

#include "cutpour/errors.hpp"
#include "cutpour/render/gltf.hpp"
#include "cutpour/render/renderer.hpp"

using namespace cutpour;

namespace {

constexpr double kPi = std::numbers::pi;

Pose at(const Vec3& p, const Mat3& r = Mat3::Identity()) {
  Pose pose = Pose::Identity();
  pose.linear() = r;
  pose.translation() = p;
  return pose;
}

Mat3 rot(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Drawable box(std::string name, const Vec3& lo, const Vec3& hi, Rgba c) {
  return {std::move(name), Shape::Box, at((lo + hi) / 2), hi - lo, c};
}

// A segment of the robot: a cylinder from a to b.
Drawable rod(std::string name, const Vec3& a, const Vec3& b, double radius, Rgba c) {
  const Vec3 d = b - a;
  const Mat3 r = Quat::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
  return {std::move(name), Shape::Cylinder, at((a + b) / 2, r),
          Vec3(2 * radius, 2 * radius, d.norm()), c};
}

// A PR2-like robot at (x, y) facing +x, its arms reaching toward the counter; `phase` moves
// the right arm (the pouring one) a little.
void add_robot(std::vector<Drawable>& out, double x, double y, double phase) {
  const Rgba grey{0.62, 0.64, 0.68, 1}, dark{0.22, 0.23, 0.25, 1}, white{0.9, 0.9, 0.9, 1},
      red{0.7, 0.15, 0.12, 1};
  const Vec3 o(x, y, 0);
  out.push_back(box("base", o + Vec3(-0.334, -0.334, 0.05), o + Vec3(0.334, 0.334, 0.29), grey));
  out.push_back(box("base-bumper", o + Vec3(-0.34, -0.34, 0.03), o + Vec3(0.34, 0.34, 0.07), dark));
  for (int i = 0; i < 4; ++i) {  // the base's side covers
    const Vec3 c = o + Eigen::AngleAxisd(i * kPi / 2, Vec3::UnitZ()) * Vec3(0.337, 0, 0.17);
    const Vec3 half = i % 2 ? Vec3(0.25, 0.01, 0.08) : Vec3(0.01, 0.25, 0.08);
    out.push_back(box(fmt::format("base-cover-{}", i), c - half, c + half, dark));
  }
  out.push_back(box("base-laser", o + Vec3(0.25, -0.04, 0.29), o + Vec3(0.33, 0.04, 0.34), dark));
  for (int i = 0; i < 4; ++i) {  // casters: a fork and two wheels each
    const Vec3 c = o + Vec3(i < 2 ? 0.22 : -0.22, i % 2 ? 0.22 : -0.22, 0);
    const std::string n = fmt::format("caster-{}", i);
    out.push_back(box(n + "-fork", c + Vec3(-0.04, -0.05, 0.05), c + Vec3(0.04, 0.05, 0.09), dark));
    for (int w = 0; w < 2; ++w)
      out.push_back(rod(fmt::format("{}-wheel-{}", n, w), c + Vec3(0, w ? 0.02 : -0.045, 0.04),
                        c + Vec3(0, w ? 0.045 : -0.02, 0.04), 0.04, dark));
  }
  const double torso = 0.3;
  out.push_back(
      box("torso-column", o + Vec3(-0.25, -0.12, 0.29), o + Vec3(-0.05, 0.12, 0.9 + torso), grey));
  out.push_back(box("torso-lift", o + Vec3(-0.25, -0.3, 0.75 + torso),
                    o + Vec3(0.05, 0.3, 1.05 + torso), grey));
  out.push_back(box("torso-front", o + Vec3(0.05, -0.15, 0.8 + torso),
                    o + Vec3(0.1, 0.15, 1.0 + torso), white));
  for (int i = 0; i < 6; ++i)  // the torso's side panels
    out.push_back(box(fmt::format("torso-panel-{}", i),
                      o + Vec3(-0.24 + 0.04 * i, -0.31, 0.78 + torso),
                      o + Vec3(-0.21 + 0.04 * i, 0.31, 1.02 + torso), dark));
  // Head: pan, tilt, the camera stack.
  const Vec3 head = o + Vec3(-0.05, 0, 1.12 + torso);
  out.push_back(rod("head-pan", head - Vec3(0, 0, 0.07), head, 0.06, dark));
  out.push_back(
      box("head-tilt", head + Vec3(-0.07, -0.14, 0.0), head + Vec3(0.1, 0.14, 0.12), grey));
  for (int i = 0; i < 5; ++i)
    out.push_back(box(fmt::format("head-camera-{}", i), head + Vec3(0.1, -0.12 + 0.05 * i, 0.02),
                      head + Vec3(0.14, -0.09 + 0.05 * i, 0.06 + 0.01 * (i % 2)), dark));
  for (int i = 0; i < 2; ++i)
    out.push_back(box(fmt::format("head-side-{}", i), head + Vec3(-0.05, i ? 0.14 : -0.16, 0.02),
                      head + Vec3(0.08, i ? 0.16 : -0.14, 0.1), dark));
  out.push_back(
      box("head-projector", head + Vec3(0.1, -0.03, 0.07), head + Vec3(0.15, 0.03, 0.1), red));
  // Arms: shoulder pan, shoulder lift, upper arm, elbow, forearm, wrist, palm, fingers.
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1 : -1;  // 1 = left (+y)
    const std::string n = side == 0 ? "l" : "r";
    const double lift = side == 0 ? 0.12 : 0.06 + 0.05 * std::sin(phase);
    const Vec3 shoulder = o + Vec3(-0.05, s * 0.19, 0.75 + torso);
    out.push_back(rod(n + "-shoulder-pan", shoulder - Vec3(0, 0, 0.12), shoulder + Vec3(0, 0, 0.1),
                      0.09, grey));
    out.push_back(rod(n + "-shoulder-cover", shoulder + Vec3(0, 0, 0.1),
                      shoulder + Vec3(0, 0, 0.13), 0.07, white));
    out.push_back({n + "-shoulder-lift", Shape::Sphere, at(shoulder + Vec3(0.1, 0, 0)),
                   Vec3::Constant(0.16), grey});
    const Vec3 dir = (rot(Vec3::UnitY(), lift) * Vec3::UnitX());
    const Vec3 elbow = shoulder + Vec3(0.1, 0, 0) + 0.4 * dir;
    out.push_back(rod(n + "-upper-arm-roll", shoulder + Vec3(0.1, 0, 0) + 0.05 * dir,
                      shoulder + Vec3(0.1, 0, 0) + 0.15 * dir, 0.065, dark));
    out.push_back(
        rod(n + "-upper-arm", shoulder + Vec3(0.1, 0, 0) + 0.15 * dir, elbow, 0.055, grey));
    for (int k = 0; k < 3; ++k)
      out.push_back(rod(fmt::format("{}-upper-arm-ring-{}", n, k),
                        shoulder + Vec3(0.1, 0, 0) + (0.2 + 0.06 * k) * dir,
                        shoulder + Vec3(0.1, 0, 0) + (0.22 + 0.06 * k) * dir, 0.058, dark));
    out.push_back({n + "-elbow", Shape::Sphere, at(elbow), Vec3::Constant(0.11), dark});
    const Vec3 fdir = rot(Vec3::UnitY(), 0.4 + lift) * Vec3::UnitX();
    const Vec3 wrist = elbow + 0.32 * fdir;
    out.push_back(rod(n + "-forearm-roll", elbow, elbow + 0.08 * fdir, 0.05, grey));
    out.push_back(rod(n + "-forearm", elbow + 0.08 * fdir, wrist, 0.045, grey));
    for (int k = 0; k < 2; ++k)
      out.push_back(rod(fmt::format("{}-forearm-cover-{}", n, k), elbow + (0.12 + 0.08 * k) * fdir,
                        elbow + (0.16 + 0.08 * k) * fdir, 0.05, white));
    out.push_back({n + "-wrist-flex", Shape::Sphere, at(wrist), Vec3::Constant(0.07), dark});
    out.push_back(rod(n + "-wrist-roll", wrist, wrist + 0.04 * fdir, 0.035, dark));
    const Mat3 hand = Quat::FromTwoVectors(Vec3::UnitX(), fdir).toRotationMatrix();
    const Vec3 palm = wrist + 0.09 * fdir;
    out.push_back({n + "-palm", Shape::Box, at(palm, hand), Vec3(0.1, 0.09, 0.05), grey});
    out.push_back({n + "-gripper-motor", Shape::Box, at(palm + hand * Vec3(-0.02, 0, 0.035), hand),
                   Vec3(0.06, 0.05, 0.02), dark});
    for (int f = 0; f < 2; ++f) {
      const double fs = f ? 1 : -1;
      const Vec3 base = palm + hand * Vec3(0.06, fs * 0.025, 0);
      out.push_back({fmt::format("{}-finger-{}", n, f), Shape::Box, at(base, hand),
                     Vec3(0.04, 0.01, 0.02), dark});
      out.push_back({fmt::format("{}-fingertip-{}", n, f), Shape::Box,
                     at(base + hand * Vec3(0.04, -fs * 0.008, 0), hand), Vec3(0.04, 0.01, 0.02),
                     dark});
    }
  }
}

struct Kitchen {
  DrawList list;
  std::size_t robot_primitives = 0;
  Eigen::AlignedBox3d interest;
};

// The scene at time `t` (seconds into the pour).
Kitchen kitchen(double t, int particles = 1000) {
  Kitchen k;
  auto& d = k.list.drawables;
  d.push_back(box("floor", {-4, -3, -0.05}, {4, 5, 0}, {0.58, 0.54, 0.5, 1}));
  d.push_back(box("kitchen-island", {-1.47, 0.52, 0}, {-0.67, 2.97, 0.851}, {0.72, 0.58, 0.42, 1}));
  d.push_back(box("sink-counter", {1.28, -0.28, 0}, {1.85, 1.33, 0.85}, {0.82, 0.82, 0.8, 1}));
  d.push_back(box("sink-wall", {1.85, -0.28, 0}, {1.95, 1.33, 2.2}, {0.93, 0.91, 0.86, 1}));
  add_robot(d, 0.73, 0.6, t);
  k.robot_primitives = d.size() - 4;
  const double top = 0.85;
  auto object = [&](std::string name, Shape shape, Vec3 size, Vec3 xy, double yaw, Rgba c) {
    d.push_back({std::move(name), shape,
                 at(Vec3(xy.x(), xy.y(), top + size.z() / 2), rot(Vec3::UnitZ(), yaw)), size, c});
  };
  object("bread-1", Shape::Box, {0.262, 0.097, 0.065}, {1.52, 0.78, 0}, 1.4, {0.8, 0.6, 0.35, 1});
  object("weisswurst-1", Shape::Box, {0.11, 0.044, 0.032}, {1.42, 1.05, 0}, 0.3,
         {0.95, 0.92, 0.85, 1});
  object("big-knife-1", Shape::Box, {0.372, 0.035, 0.012}, {1.45, 0.32, 0}, 1.7,
         {0.75, 0.75, 0.78, 1});
  object("knife-1", Shape::Box, {0.2, 0.021, 0.009}, {1.65, 1.15, 0}, 1.5, {0.75, 0.75, 0.78, 1});
  object("cup-1", Shape::Container, {0.08, 0.081, 0.088}, {1.55, 0.5, 0}, 0, {0.2, 0.4, 0.8, 1});
  // The bottle, tilted over the cup, pours.
  const Vec3 mouth(1.55, 0.5 + 0.02, top + 0.24);
  const double tilt = 1.6 + 0.2 * std::sin(t);
  const Mat3 r = rot(Vec3::UnitX(), tilt);
  d.push_back({"bottle-1",
               Shape::Container,
               at(mouth - r * Vec3(0, 0, 0.09), r),
               {0.072, 0.073, 0.18},
               {0.2, 0.6, 0.3, 1}});
  // 1000 particles: 600 in the cup (a packed pile), 400 in the falling stream.
  ParticleSet liquid;
  liquid.name = "liquid";
  liquid.radius = 0.0045;
  liquid.colour = {0.35, 0.75, 0.95, 1};
  for (int i = 0; i < particles * 3 / 5; ++i) {
    const int ix = i % 7, iy = (i / 7) % 7, iz = i / 49;
    liquid.centres.emplace_back(1.55 - 0.027 + 0.009 * ix, 0.5 - 0.027 + 0.009 * iy,
                                top + 0.005 + 0.0045 + 0.006 * iz);
  }
  for (int i = 0; i < particles - particles * 3 / 5; ++i) {
    const double s = std::fmod(i * 0.0025 + 0.13 * t, 1.0);  // 0 at the mouth, 1 at the pile
    const double wobble = 0.004 * std::sin(i * 2.3);
    liquid.centres.emplace_back(1.55 + wobble, mouth.y() + 0.004 * std::cos(i * 1.7) - 0.01 * s,
                                mouth.z() - s * (mouth.z() - top - 0.08));
  }
  k.list.particles.push_back(liquid);
  k.interest = Eigen::AlignedBox3d(Vec3(0.3, 0.1, 0), Vec3(1.95, 1.3, 1.55));
  return k;
}

// CPU time of the whole process (all of llvmpipe's threads), milliseconds.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) try {
  int frames = 30, width = 640, height = 480, samples = 1, particles = 1000, shadow_map = 2048;
  bool shadows = true, close = false;
  std::string png, sheet, glb;
  double azimuth = -1, elevation = -1;
  Vec3 light = RenderOptions().light_from;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(fmt::format("{} needs a value", a));
      return argv[++i];
    };
    if (a == "--frames")
      frames = std::stoi(value());
    else if (a == "--width")
      width = std::stoi(value());
    else if (a == "--height")
      height = std::stoi(value());
    else if (a == "--samples")
      samples = std::stoi(value());
    else if (a == "--no-shadows")
      shadows = false;
    else if (a == "--close")
      close = true;
    else if (a == "--particles")
      particles = std::stoi(value());
    else if (a == "--shadow-map")
      shadow_map = std::stoi(value());
    else if (a == "--azimuth")
      azimuth = std::stod(value());
    else if (a == "--elevation")
      elevation = std::stod(value());
    else if (a == "--light") {
      const std::string v = value();
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf", &light.x(), &light.y(), &light.z()) != 3)
        throw InputError(fmt::format("--light {}: need x,y,z", v));
    } else if (a == "--png")
      png = value();
    else if (a == "--sheet")
      sheet = value();
    else if (a == "--glb")
      glb = value();
    else
      throw InputError(fmt::format("unknown argument '{}'", a));
  }
  if (frames < 1) throw InputError(fmt::format("--frames {}: need >= 1", frames));
  // One core: llvmpipe reads this when the first context is created (the caller may override).
  setenv("LP_NUM_THREADS", "1", 0);
  Renderer renderer;
  Kitchen first = kitchen(0, particles);
  if (close) first.interest = Eigen::AlignedBox3d(Vec3(1.45, 0.4, 0.85), Vec3(1.65, 0.65, 1.12));
  const Intrinsics k = intrinsics_from_hfov(width, height, 1.0);
  const Camera camera = azimuth < -0.5 && elevation < -0.5
                            ? framing_camera(first.interest, k)
                            : framing_camera(first.interest, k, azimuth, elevation);
  RenderOptions options;
  options.samples = samples;
  options.shadows = shadows;
  options.shadow_region = first.interest;
  options.shadow_map_size = shadow_map;
  options.light_from = light;
  renderer.render(first.list, camera, options);  // warm-up: shaders and meshes
  std::vector<double> ms, cpu;
  std::vector<Image> images;
  for (int f = 0; f < frames; ++f) {
    const Kitchen scene = kitchen(0.1 * f, particles);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_ms();
    Image image = renderer.render(scene.list, camera, options);
    cpu.push_back(cpu_ms() - c0);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (f == 0 && !png.empty()) write_png(png, image);
    if (!sheet.empty() && images.size() < 6) images.push_back(std::move(image));
  }
  if (!sheet.empty()) {
    ContactSheetOptions o;
    for (std::size_t i = 0; i < images.size(); ++i)
      o.captions.push_back(fmt::format("t = {:.1f} s", 0.1 * i));
    write_png(sheet, contact_sheet(images, 3, o));
  }
  if (!glb.empty()) {
    std::vector<double> times;
    std::vector<DrawList> lists;
    for (int f = 0; f < 30; ++f) {
      times.push_back(0.1 * f);
      lists.push_back(kitchen(0.1 * f).list);
    }
    write_glb(glb, gltf_scene_from_frames(times, lists));
  }
  double sum = 0, cpu_sum = 0;
  for (double m : ms) sum += m;
  for (double m : cpu) cpu_sum += m;
  std::size_t primitives = first.list.drawables.size();
  fmt::print(
      "{{\"width\": {}, \"height\": {}, \"frames\": {}, \"mean_ms\": {:.2f}, \"median_ms\": "
      "{:.2f}, "
      "\"min_ms\": {:.2f}, \"cpu_mean_ms\": {:.2f}, \"cpu_median_ms\": {:.2f}, \"primitives\": {}, "
      "\"robot_primitives\": {}, \"particles\": {}, \"samples\": {}, \"shadows\": {}, "
      "\"threads\": \"{}\", \"run\": {}}}\n",
      width, height, frames, sum / frames, median(ms), *std::min_element(ms.begin(), ms.end()),
      cpu_sum / frames, median(cpu), primitives, first.robot_primitives,
      first.list.particles[0].centres.size(), samples, shadows, std::getenv("LP_NUM_THREADS"),
      cutpour::bench::run_context().dump());
  return 0;
} catch (const InputError& e) {
  fmt::print(stderr, "cutpour_render_bench: {}\n", e.what());
  return 2;
} catch (const std::exception& e) {
  fmt::print(stderr, "cutpour_render_bench: {}\n", e.what());
  return 1;
}
