// An open box's solid parts and its spout (include/cutpour/geometry/container.hpp).
#include "cutpour/geometry/container.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace cutpour {

std::vector<AABB> container_walls(const Vec3& size, double wall, const Spout& spout) {
  const Vec3 h = size / 2;
  const double w = wall, wall_height = size.z() - w, wall_z = w / 2;
  std::vector<AABB> parts{
      AABB::from_center_size({0, 0, -h.z() + w / 2}, {size.x(), size.y(), w}),
      AABB::from_center_size({-h.x() + w / 2, 0, wall_z}, {w, size.y(), wall_height}),
      AABB::from_center_size({h.x() - w / 2, 0, wall_z}, {w, size.y(), wall_height}),
      AABB::from_center_size({0, -h.y() + w / 2, wall_z}, {size.x() - 2 * w, w, wall_height}),
      AABB::from_center_size({0, h.y() - w / 2, wall_z}, {size.x() - 2 * w, w, wall_height})};
  if (!spout.present()) return parts;
  const int out = std::abs(spout.side.x()) > 0.5 ? 0 : 1;  // the axis the wall is thin along
  const int along = 1 - out;
  const int index = 1 + 2 * out + (spout.side[out] > 0 ? 1 : 0);
  const AABB whole = parts[index];
  parts[index].max.z() -= spout.depth;    // below the notch
  for (const double end : {-1.0, 1.0}) {  // either side of it, the wall's full height
    AABB piece = whole;
    if (end < 0)
      piece.max[along] = -spout.width / 2;
    else
      piece.min[along] = spout.width / 2;
    piece.min.z() = whole.max.z() - spout.depth;
    parts.push_back(piece);
  }
  return parts;
}

std::string spout_problem(const Vec3& size, double wall, const Spout& spout) {
  if (!spout.present()) return "";
  const int out = std::abs(spout.side.x()) > 0.5 ? 0 : 1;
  const double room =
      size[1 - out] - 2 * wall - 2 * wall;  // the wall's length, less a wall each end
  if (!(spout.width > 0) || spout.width > room)
    return fmt::format("a spout {} m wide does not fit a wall {} m long between its ends",
                       spout.width, room);
  if (!(spout.depth > 0) || spout.depth > size.z() - 2 * wall)
    return fmt::format("a spout {} m deep leaves under a wall's thickness of a {} m tall wall",
                       spout.depth, size.z() - wall);
  return "";
}

Vec3 spout_lip(const Vec3& size, const Spout& spout) {
  return spout.side.cwiseProduct(size / 2) + Vec3(0, 0, size.z() / 2 - spout.depth);
}

}  // namespace cutpour
