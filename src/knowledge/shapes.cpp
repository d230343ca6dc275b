// The shapes' sizes and the boxes of compound shapes (include/cutpour/knowledge/shapes.hpp).
#include "cutpour/knowledge/shapes.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cutpour {
namespace {

constexpr double kLeastSlotWall = 0.003;   // m between two slots
constexpr double kLeastSlotFloor = 0.005;  // m under a slot
constexpr double kLeastSlotLength = 0.01;  // m between a slot's end walls

double slot_wall(const Vec3& size, const std::vector<Slot>& slots) {
  double widths = 0;
  for (const Slot& s : slots) widths += s.width;
  return (size.x() - widths) / static_cast<double>(slots.size() + 1);
}

}  // namespace

std::string shape_size_problem(ShapeKind shape, const Vec3& size) {
  if (shape != ShapeKind::Cylinder || std::abs(size.x() - size.y()) <= 1e-3) return "";
  return fmt::format(
      "a cylinder stands along z, so its size x and y are its diameter and must be equal, got "
      "[{}, {}, {}] (a box serves for lying or flat objects)",
      size.x(), size.y(), size.z());
}

std::vector<BoxPart> container_parts(const Vec3& size, double wall, const Spout& spout) {
  // The walls reach down to the body's bottom (through the bottom slab): what it stands on
  // bears on them too.
  std::vector<BoxPart> parts;
  for (AABB box : container_walls(size, wall, spout)) {
    if (!parts.empty() && box.min.z() <= -size.z() / 2 + wall + 1e-12) box.min.z() = -size.z() / 2;
    parts.push_back({box.center(), box.size()});
  }
  return parts;
}

double width_along(const BoxPart& part, const Mat3& map_R_body, const Vec3& across) {
  return (map_R_body.transpose() * across).cwiseAbs().dot(part.extent);
}

std::vector<BoxPart> handle_parts(const Vec3& size, const std::vector<Handle>& handles) {
  std::vector<BoxPart> parts;
  for (const Handle& h : handles) {
    const Vec3 along = Vec3::UnitZ().cross(h.side);  // horizontal, along the wall
    const double from_centre = h.side.cwiseAbs().dot(size) / 2 + h.size.x() / 2;
    parts.push_back(
        {h.side * from_centre + Vec3(0, 0, h.z),
         h.side.cwiseAbs() * h.size.x() + along.cwiseAbs() * h.size.y() + Vec3(0, 0, h.size.z())});
  }
  return parts;
}

std::vector<BoxPart> grip_parts(const Vec3& size, const std::vector<Handle>& handles) {
  std::vector<BoxPart> parts = {{Vec3::Zero(), size}};
  for (const BoxPart& h : handle_parts(size, handles)) parts.push_back(h);
  return parts;
}

double outside_of(const BoxPart& part, const Vec3& p) {
  return ((p - part.centre).cwiseAbs() - part.extent / 2).maxCoeff();
}

const BoxPart& part_at(const std::vector<BoxPart>& parts, const Vec3& p) {
  return *std::min_element(parts.begin(), parts.end(), [&](const BoxPart& a, const BoxPart& b) {
    return outside_of(a, p) < outside_of(b, p);
  });
}

std::vector<BoxPart> slotted_parts(const Vec3& size, const std::vector<Slot>& slots,
                                   double end_wall) {
  const Vec3 h = size / 2;
  const double wall = slot_wall(size, slots);
  std::vector<BoxPart> parts;
  double x = -h.x();  // where the next wall begins
  for (size_t i = 0; i <= slots.size(); ++i) {
    parts.push_back({{x + wall / 2, 0, 0}, {wall, size.y(), size.z()}});
    x += wall;
    if (i == slots.size()) break;
    const Slot& s = slots[i];
    const double cx = x + s.width / 2, floor = size.z() - s.depth;
    parts.push_back({{cx, 0, -h.z() + floor / 2}, {s.width, size.y(), floor}});
    for (const double side : {-1.0, 1.0})
      parts.push_back(
          {{cx, side * (h.y() - end_wall / 2), h.z() - s.depth / 2}, {s.width, end_wall, s.depth}});
    x += s.width;
  }
  return parts;
}

Vec3 slot_floor(const Vec3& size, const std::vector<Slot>& slots, size_t i) {
  const double wall = slot_wall(size, slots);
  double x = -size.x() / 2 + wall;
  for (size_t j = 0; j < i; ++j) x += slots[j].width + wall;
  return {x + slots[i].width / 2, 0, size.z() / 2 - slots[i].depth};
}

double slot_length(const Vec3& size, double end_wall) {
  return size.y() - 2 * end_wall;
}

std::string slots_problem(const Vec3& size, const std::vector<Slot>& slots, double end_wall) {
  if (slots.empty()) return "a slotted body needs at least one slot";
  if (slot_wall(size, slots) < kLeastSlotWall)
    return fmt::format("{} slots leave walls under {} m in a body {} m wide", slots.size(),
                       kLeastSlotWall, size.x());
  for (const Slot& s : slots)
    if (s.depth > size.z() - kLeastSlotFloor)
      return fmt::format("a slot {} m deep leaves a floor under {} m in a body {} m tall", s.depth,
                         kLeastSlotFloor, size.z());
  if (slot_length(size, end_wall) < kLeastSlotLength)
    return fmt::format("end walls of {} m leave slots under {} m long in a body {} m long",
                       end_wall, kLeastSlotLength, size.y());
  return "";
}

}  // namespace cutpour
