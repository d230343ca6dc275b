#include "cutpour/render/renderer.hpp"

#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

// OSMesa keeps a few hundred bytes of process-wide driver state until exit: not ours to free.
// LeakSanitizer reads this in sanitizer builds (CUTPOUR_SANITIZE); elsewhere it is unused.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace cutpour {
namespace {

// One Renderer for the whole file (a context per test would work as well, only slower).
Renderer& renderer() {
  static Renderer r;
  return r;
}

Pose at(const Vec3& p) {
  Pose pose = Pose::Identity();
  pose.translation() = p;
  return pose;
}

const Rgba kCounter{0.6, 0.6, 0.6, 1}, kBread{0.8, 0.6, 0.35, 1}, kSky{0.1, 0.2, 0.8, 1};

// A grey counter (1 x 1 m, top at 0.9 m), a bread-coloured box on it, seen from the +x side.
struct KnownScene {
  DrawList list;
  Camera camera;
  RenderOptions options;
  KnownScene() {
    list.drawables.push_back({"counter", Shape::Box, at({0, 0, 0.45}), {1, 1, 0.9}, kCounter});
    list.drawables.push_back(
        {"bread", Shape::Box, at({0, 0, 0.9 + 0.0325}), {0.262, 0.097, 0.065}, kBread});
    camera = look_at(intrinsics_from_hfov(320, 240, 1.0), {1.3, -0.5, 1.9}, {0, 0, 0.9});
    options.background = kSky;
    options.light_from = Vec3(-1, 0, 1);  // 45 degrees: the bread's shadow falls toward +x
  }
  Rgb8 pixel(const Image& image, const Vec3& p) const {
    auto uv = camera.project(p);
    EXPECT_TRUE(uv.has_value());
    return image.at(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
  }
};

// The shaded colour of an upward face: colour * (ambient + diffuse * n.l * lit).
Rgb8 expected_top(const Rgba& c, const RenderOptions& o, double lit) {
  const double k = o.ambient + o.diffuse * o.light_from.normalized().z() * lit;
  auto q = [&](double v) {
    return static_cast<std::uint8_t>(std::lround(std::min(v * k, 1.0) * 255));
  };
  return {q(c.r), q(c.g), q(c.b)};
}

void expect_near(Rgb8 actual, Rgb8 expected, int tolerance, const char* what) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(actual[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)],
                tolerance)
        << what << " channel " << i;
}

// CUTPOUR_RENDER_DUMP=DIR keeps the test images there, to look at.
void dump(const std::string& name, const Image& image) {
  if (const char* dir = std::getenv("CUTPOUR_RENDER_DUMP"))
    write_png(std::string(dir) + "/" + name + ".png", image);
}

int brightness(Rgb8 c) {
  return c[0] + c[1] + c[2];
}

TEST(Renderer, KnownSceneShowsBreadCounterBackgroundAndShadow) {
  KnownScene s;
  const Image image = renderer().render(s.list, s.camera, s.options);
  dump("known-scene", image);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  // The bread's top where the bread projects.
  expect_near(s.pixel(image, {0, 0, 0.965}), expected_top(kBread, s.options, 1), 3, "bread top");
  // The lit counter, away from the bread, on both sides.
  const Rgb8 lit = expected_top(kCounter, s.options, 1);
  expect_near(s.pixel(image, {0.3, 0.3, 0.9}), lit, 3, "counter");
  expect_near(s.pixel(image, {-0.25, -0.2, 0.9}), lit, 3, "counter behind");
  // The background at the four corners.
  const Rgb8 sky{26, 51, 204};
  for (auto [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}})
    expect_near(image.at(x, y), sky, 1, "corner");
  // The shadow next to the bread (+x side, 3 cm out: within the 6.5 cm the 45 degree light
  // throws) is the counter in ambient light only, darker than the lit counter.
  const Rgb8 shadow = s.pixel(image, {0.131 + 0.03, 0, 0.9});
  expect_near(shadow, expected_top(kCounter, s.options, 0), 4, "shadow");
  EXPECT_LT(brightness(shadow), brightness(lit) * 7 / 10);
  // Just past the shadow's end the counter is lit again.
  expect_near(s.pixel(image, {0.131 + 0.1, 0, 0.9}), lit, 3, "past the shadow");
}

TEST(Renderer, WithoutShadowsTheCounterNextToTheBreadIsLit) {
  KnownScene s;
  s.options.shadows = false;
  const Image image = renderer().render(s.list, s.camera, s.options);
  expect_near(s.pixel(image, {0.131 + 0.03, 0, 0.9}), expected_top(kCounter, s.options, 1), 3,
              "no shadow");
}

TEST(Renderer, TwoRendersAreIdentical) {
  KnownScene s;
  s.list.particles.push_back(
      {"liquid", 0.01, {0.3, 0.7, 0.9, 1}, {{0.2, 0.2, 0.95}, {0.2, 0.25, 0.95}}});
  const Image a = renderer().render(s.list, s.camera, s.options);
  const Image b = renderer().render(s.list, s.camera, s.options);
  Renderer other;
  const Image c = other.render(s.list, s.camera, s.options);
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a == c);
}

TEST(Renderer, ASphereAppearsWhereTheCameraProjectsItsCentre) {
  // An off-centre principal point and unequal focal lengths, so that a convention error shows.
  Intrinsics k{300, 260, 140, 95, 320, 240};
  Camera camera = look_at(k, {0.4, -1.2, 1.5}, {0, 0, 1});
  const Vec3 centre(0.15, 0.1, 1.05);
  DrawList list;
  list.drawables.push_back({"ball", Shape::Sphere, at(centre), Vec3::Constant(0.06), {1, 0, 0, 1}});
  RenderOptions o;
  o.background = {0, 0, 0, 1};
  o.shadows = false;
  const Image image = renderer().render(list, camera, o);
  double su = 0, sv = 0, n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y)[0] > 0) {
        su += x;
        sv += y;
        ++n;
      }
  ASSERT_GT(n, 50);
  const auto uv = camera.project(centre);
  ASSERT_TRUE(uv);
  // The centroid of a sphere's image lies slightly outward of its centre's projection off
  // axis; a few tenths of a pixel at this distance.
  EXPECT_NEAR(su / n, uv->x(), 0.6);
  EXPECT_NEAR(sv / n, uv->y(), 0.6);
}

TEST(Renderer, ParticlesAreDrawnInstanced) {
  KnownScene s;
  ParticleSet liquid{"liquid", 0.005, {0.2, 0.8, 0.3, 1}, {}};
  for (int i = 0; i < 1000; ++i)  // a 10 x 10 x 10 block above the counter
    liquid.centres.emplace_back(0.3 + 0.01 * (i % 10), -0.3 + 0.01 * ((i / 10) % 10),
                                0.91 + 0.01 * (i / 100));
  s.list.particles.push_back(liquid);
  // Looking down from 0.3 m: a particle 1 cm across is about 10 pixels.
  s.camera = look_at(s.camera.intrinsics, {0.34, -0.26, 1.3}, {0.34, -0.26, 0.9}, Vec3::UnitX());
  const Image image = renderer().render(s.list, s.camera, s.options);
  // The tops of the top layer face up and are lit (the low-polygon sphere's interpolated
  // normals lean a little toward the light: some levels brighter).
  const Rgb8 top = expected_top(liquid.colour, s.options, 1);
  expect_near(s.pixel(image, {0.34, -0.26, 1.005}), top, 15, "particle top");
  expect_near(s.pixel(image, {0.37, -0.23, 1.005}), top, 15, "another particle top");
  dump("particles", image);
}

TEST(Renderer, AContainerIsOpenAtTheTop) {
  DrawList list;
  list.drawables.push_back(
      {"cup", Shape::Container, at({0, 0, 0.05}), {0.1, 0.1, 0.1}, {0.2, 0.4, 0.8, 1}});
  list.drawables.push_back(
      {"ball", Shape::Sphere, at({0, 0, 0.03}), Vec3::Constant(0.04), {1, 0, 0, 1}});
  Camera camera =
      look_at(intrinsics_from_hfov(160, 120, 0.8), {0, 0, 0.6}, {0, 0, 0}, Vec3::UnitY());
  RenderOptions o;
  o.shadows = false;
  const Image image = renderer().render(list, camera, o);
  dump("container", image);
  const Rgb8 inside = image.at(80, 60);  // the ball, seen through the opening
  EXPECT_GT(inside[0], 200);
  EXPECT_LT(inside[1], 30);
  const auto wall = camera.project({0.0475, 0, 0.1});  // on the rim
  const Rgb8 rim =
      image.at(static_cast<int>(std::lround(wall->x())), static_cast<int>(std::lround(wall->y())));
  EXPECT_GT(rim[2], rim[0]);  // blue
}

TEST(Renderer, MultisamplingSmoothsEdgesOnly) {
  KnownScene s;
  s.options.samples = 4;
  const Image aa = renderer().render(s.list, s.camera, s.options);
  s.options.samples = 1;
  const Image plain = renderer().render(s.list, s.camera, s.options);
  expect_near(s.pixel(aa, {0, 0, 0.965}), s.pixel(plain, {0, 0, 0.965}), 1, "inside a face");
  EXPECT_FALSE(aa == plain);
}

TEST(Renderer, TranslucentDrawablesBlend) {
  KnownScene s;
  s.options.shadows = false;
  const Image before = renderer().render(s.list, s.camera, s.options);
  s.list.drawables.push_back(
      {"glass", Shape::Box, at({0, 0, 1.05}), {0.4, 0.4, 0.02}, {1, 1, 1, 0.5}});
  const Image after = renderer().render(s.list, s.camera, s.options);
  const Rgb8 b = s.pixel(before, {0, 0, 0.965}), a = s.pixel(after, {0, 0, 0.965});
  EXPECT_GT(brightness(a), brightness(b) + 30);  // the bread is seen through a white pane
  EXPECT_GT(a[0], a[2]);                         // and still looks brown
}

TEST(Renderer, BadInputIsAnInputError) {
  KnownScene s;
  s.list.drawables[1].map_T_shape.translation().x() = std::nan("");
  try {
    renderer().render(s.list, s.camera, s.options);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bread"), std::string::npos) << e.what();
  }
  KnownScene t;
  t.camera.intrinsics.width = 0;
  EXPECT_THROW(renderer().render(t.list, t.camera, t.options), InputError);
  t = KnownScene();
  t.options.samples = 3;
  EXPECT_THROW(renderer().render(t.list, t.camera, t.options), InputError);
  t = KnownScene();
  t.list.drawables.push_back({"cup", Shape::Container, at({0, 0, 1}), {0.1, 0.1, 0.1}, {}, 0.06});
  EXPECT_THROW(renderer().render(t.list, t.camera, t.options), InputError);
}

TEST(Renderer, AnEmptyListShowsTheBackground) {
  KnownScene s;
  const Image image = renderer().render({}, s.camera, s.options);
  expect_near(image.at(160, 120), {26, 51, 204}, 1, "background");
}

}  // namespace
}  // namespace cutpour
