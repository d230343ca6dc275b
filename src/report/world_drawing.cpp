#include "cutpour/report/world_drawing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/shapes.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Rgba rgba(const Eigen::Vector4d& c) {
  return {c[0], c[1], c[2], c[3]};
}

Pose at(const Vec3& p) {
  return Pose(Eigen::Translation3d(p));
}

Shape shape_of(ShapeKind k) {
  switch (k) {
    case ShapeKind::Cylinder:
      return Shape::Cylinder;
    case ShapeKind::Container:
      return Shape::Container;
    case ShapeKind::Ellipsoid:
      return Shape::Ellipsoid;
    case ShapeKind::Box:
    case ShapeKind::Slotted:  // drawn whole: what stands in its slots shows above its top
      break;
  }
  return Shape::Box;
}

bool contains(const std::string& s, const char* part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

ReplayFrame frame_of(const World& world) {
  ReplayFrame f;
  f.t = world.sim_time();
  f.base = world.robot_state().base;
  f.q = world.robot_state().joints;
  for (const ObjectState& o : world.objects())
    f.objects.push_back({o.name, o.type, o.shape, o.size, o.pose, o.piece});
  return f;
}

Rgba kitchen_colour(const KitchenBody& body) {
  if (body.surface) return {0.45, 0.48, 0.52, 1};              // dark stone: food reads on it
  if (body.box.max.z() <= 1e-3) return {0.74, 0.70, 0.63, 1};  // floor: light, warm
  return {0.90, 0.88, 0.83, 1};                                // walls
}

Rgba robot_colour(const std::string& link, std::size_t shape) {
  const Rgba light{0.80, 0.81, 0.83, 1}, mid{0.56, 0.57, 0.60, 1}, dark{0.27, 0.28, 0.30, 1};
  if (link == "base_link") return shape == 0 ? dark : light;
  if (contains(link, "finger") || contains(link, "head") || contains(link, "wrist") ||
      contains(link, "elbow") || contains(link, "shoulder_lift"))
    return dark;
  if (contains(link, "palm")) return mid;
  return light;  // torso, shoulder pan, upper arm, forearm
}

Rgba object_colour(const Knowledge& knowledge, const std::string& type) {
  if (knowledge.has(type))
    if (const auto& c = knowledge.type(type).colour) return rgba(*c);
  return {0.6, 0.6, 0.6, 1};
}

namespace {

/// The robot's collision shapes at the frame's base and joints, named "link/i".
void add_robot(std::vector<Drawable>& out, const RobotModel& robot, const ReplayFrame& frame) {
  if (frame.q.size() != robot.dof())
    throw InputError(fmt::format("a frame at t = {} has {} joint positions, the robot {}", frame.t,
                                 frame.q.size(), robot.dof()));
  const std::vector<Pose> fk = robot.forward_kinematics(frame.q);
  const Pose map_T_base = planar_pose(frame.base.x, frame.base.y, frame.base.yaw);
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const Link& link = robot.links()[l];
    for (std::size_t i = 0; i < link.shapes.size(); ++i) {
      const CollisionShape& s = link.shapes[i];
      Drawable d{fmt::format("{}/{}", link.name, i), Shape::Box, map_T_base * fk[l] * s.origin,
                 s.box_size, robot_colour(link.name, i)};
      if (s.kind == CollisionShape::Kind::Cylinder)
        d.shape = Shape::Cylinder, d.size = Vec3(2 * s.radius, 2 * s.radius, s.length);
      if (s.kind == CollisionShape::Kind::Sphere)
        d.shape = Shape::Sphere, d.size = Vec3::Constant(2 * s.radius);
      out.push_back(d);
    }
  }
}

}  // namespace

DrawList draw_frame(const WorldModel& models, const ReplayFrame& frame) {
  DrawList list;
  for (const KitchenBody& b : models.kitchen().bodies)
    list.drawables.push_back(
        {b.name, Shape::Box, at(b.box.center()), b.box.size(), kitchen_colour(b)});
  add_robot(list.drawables, models.robot(), frame);
  for (const ReplayObject& o : frame.objects) {
    Drawable d{o.name, shape_of(o.shape), o.pose, o.size,
               object_colour(models.knowledge(), o.type)};
    if (o.shape == ShapeKind::Container && models.knowledge().has(o.type)) {
      d.wall = models.knowledge().type(o.type).wall_thickness;
      d.spout = models.knowledge().type(o.type).spout;
    }
    if (o.piece) d.piece = *o.piece;
    list.drawables.push_back(d);
    if (!models.knowledge().has(o.type)) continue;
    const std::vector<Handle>& handles = models.knowledge().type(o.type).handles;
    const std::vector<BoxPart> parts = handle_parts(o.size, handles);
    for (std::size_t i = 0; i < parts.size(); ++i)
      list.drawables.push_back({fmt::format("{}/{}", o.name, handles[i].name), Shape::Box,
                                o.pose * at(parts[i].centre), parts[i].extent, d.colour});
  }
  return list;
}

Eigen::AlignedBox3d work_view(const WorldModel& models, const ReplayFrame& frame) {
  Eigen::AlignedBox3d view;
  std::vector<Drawable> robot;
  add_robot(robot, models.robot(), frame);
  for (const Drawable& d : robot) view.extend(bounds(d));
  const Eigen::Vector2d base(frame.base.x, frame.base.y);
  const Surface* nearest = nullptr;
  double best = INFINITY;
  const std::vector<Surface> surfaces = models.kitchen().surfaces();
  for (const Surface& s : surfaces) {
    const double dx = std::max({s.x_min - base.x(), 0.0, base.x() - s.x_max});
    const double dy = std::max({s.y_min - base.y(), 0.0, base.y() - s.y_max});
    if (std::hypot(dx, dy) < best) best = std::hypot(dx, dy), nearest = &s;
  }
  if (!nearest) return view;
  const double reach = 0.6;  // of the surface, what lies within this of the base counts
  const Eigen::Vector2d lo(std::max(nearest->x_min, std::min(base.x() - reach, nearest->x_max)),
                           std::max(nearest->y_min, std::min(base.y() - reach, nearest->y_max)));
  const Eigen::Vector2d hi(std::min(nearest->x_max, std::max(base.x() + reach, nearest->x_min)),
                           std::min(nearest->y_max, std::max(base.y() + reach, nearest->y_min)));
  view.extend(Vec3(lo.x(), lo.y(), nearest->top));
  view.extend(Vec3(hi.x(), hi.y(), nearest->top + 0.2));
  for (const ReplayObject& o : frame.objects) {  // what stands on that part of the surface
    const Vec3 p = o.pose.translation();
    if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y())
      view.extend(bounds(Drawable{o.name, shape_of(o.shape), o.pose, o.size, {}}));
  }
  return view;
}

std::vector<std::string> camera_names(const Kitchen& kitchen) {
  std::vector<std::string> names = {"default", "head"};
  for (const KitchenCamera& c : kitchen.cameras) names.push_back(c.name);
  return names;
}

Camera picture_camera(const std::string& name, const WorldModel& models, const ReplayFrame& frame,
                      const Eigen::AlignedBox3d& view, int width, int height) {
  if (name == "default")
    return framing_camera(view, intrinsics_from_hfov(width, height, 57 * kDeg),
                          frame.base.yaw + 1.7, 0.85, 0.03);
  if (name == "head") {
    const Pose map_T_base = planar_pose(frame.base.x, frame.base.y, frame.base.yaw);
    return Camera{head_camera_intrinsics(width, height),
                  map_T_base * models.robot().link_pose(frame.q, "head_camera_optical_frame")};
  }
  for (const KitchenCamera& c : models.kitchen().cameras)
    if (c.name == name)
      return look_at(intrinsics_from_hfov(width, height, c.fov_deg * kDeg), c.eye, c.target);
  throw InputError(fmt::format("--camera {}: no such camera (known: {})", name,
                               fmt::join(camera_names(models.kitchen()), ", ")));
}

RenderOptions picture_options(const ReplayFrame& frame, const Eigen::AlignedBox3d& view) {
  RenderOptions o;
  o.light_from = Eigen::AngleAxisd(frame.base.yaw, Vec3::UnitZ()) * o.light_from;
  o.shadow_region = Eigen::AlignedBox3d(view.min() - Vec3(1, 1, 1), view.max() + Vec3(1, 1, 0.5));
  return o;
}

Image render_frame(Renderer& renderer, const WorldModel& models, const ReplayFrame& frame,
                   const PictureOptions& options, const std::optional<Eigen::AlignedBox3d>& view) {
  const Eigen::AlignedBox3d region = view ? *view : work_view(models, frame);
  const Camera camera =
      picture_camera(options.camera, models, frame, region, options.width, options.height);
  return renderer.render(draw_frame(models, frame), camera, picture_options(frame, region));
}

std::pair<int, int> parse_image_size(const std::string& text) {
  const auto bad = [&] {
    return InputError(fmt::format(
        "--size {}: expected WIDTHxHEIGHT, each 16 to 8192 pixels, e.g. 640x480", text));
  };
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw bad();
  int size[2];
  const std::string parts[2] = {text.substr(0, x), text.substr(x + 1)};
  for (int i = 0; i < 2; ++i) {
    const char* end = parts[i].data() + parts[i].size();
    const auto [ptr, ec] = std::from_chars(parts[i].data(), end, size[i]);
    if (parts[i].empty() || ec != std::errc() || ptr != end || size[i] < 16 || size[i] > 8192)
      throw bad();
  }
  return {size[0], size[1]};
}

}  // namespace cutpour
