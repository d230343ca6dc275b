#pragma once
/// Which sizes suit which collision shape (checked for a knowledge type's size and for a scene
/// object's own size alike), and the boxes compound shapes are made of.
#include <string>
#include <vector>

#include "cutpour/knowledge/knowledge.hpp"

namespace cutpour {

/// Why `size` does not suit `shape` ("" when it does). A cylinder stands along z, so its size's
/// x and y are its diameter and must be equal (within 1 mm): a lying cylinder would roll off
/// every counter, so it is not offered, and a box serves for lying or flat objects.
std::string shape_size_problem(ShapeKind shape, const Vec3& size);

/// One box of a compound body: its centre and extent in the body's frame (at the body's centre).
struct BoxPart {
  Vec3 centre, extent;
};

/// A container's bottom, then its walls at -x, +x (full depth) and -y, +y (between the x walls),
/// each the body's full height, then the pieces beside a spout (container_walls).
std::vector<BoxPart> container_parts(const Vec3& size, double wall, const Spout& spout = {});

/// How wide `part` of a body turned by `map_R_body` is along the map direction `across` (a unit
/// vector): what fingers closing along it close on.
double width_along(const BoxPart& part, const Mat3& map_R_body, const Vec3& across);

/// The handles' boxes on a container of `size` (each against its wall, knowledge.hpp Handle).
std::vector<BoxPart> handle_parts(const Vec3& size, const std::vector<Handle>& handles);

/// What fingers may close on: the body's box of `size`, then the handles' boxes.
std::vector<BoxPart> grip_parts(const Vec3& size, const std::vector<Handle>& handles);

/// The part `p` (in the body's frame) lies deepest in, or is nearest to: the one its distance
/// to (largest coordinate beyond the half extent) is least.
const BoxPart& part_at(const std::vector<BoxPart>& parts, const Vec3& p);
/// How far `p` is outside `part` (negative inside): the largest coordinate beyond its half extent.
double outside_of(const BoxPart& part, const Vec3& p);

/// A slotted body: its slots side by side across x with walls of one thickness between and
/// outside them, each slot running along y between end walls of `end_wall`, above a floor left
/// under it (size z less its depth).
std::vector<BoxPart> slotted_parts(const Vec3& size, const std::vector<Slot>& slots,
                                   double end_wall);
/// The centre of slot `i`'s floor, in the body's frame.
Vec3 slot_floor(const Vec3& size, const std::vector<Slot>& slots, size_t i);
/// How long slot `i` is along y (between the end walls).
double slot_length(const Vec3& size, double end_wall);
/// Why the slots do not fit a body of `size` ("" when they do): walls at least 3 mm, a floor at
/// least 5 mm, end walls leaving at least 1 cm.
std::string slots_problem(const Vec3& size, const std::vector<Slot>& slots, double end_wall);

}  // namespace cutpour
