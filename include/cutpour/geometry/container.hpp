#pragma once
/// An open box's solid parts (a cup, a pitcher, the fluid's container): one decomposition for the
/// physics, the liquid and the pictures.
#include <string>
#include <vector>

#include "cutpour/geometry/aabb.hpp"

namespace cutpour {

/// A notch at the top of one wall that the liquid leaves by (a pitcher's spout): `width` along
/// the wall, `depth` down from its top.
struct Spout {
  Vec3 side = Vec3::Zero();  ///< the wall's outward axis (a unit +-x or +-y); zero: no spout
  double width = 0, depth = 0;
  bool present() const { return side.squaredNorm() > 0; }
  bool operator==(const Spout&) const = default;
};

/// The solid parts of an open box of outer `size` with walls `wall` thick, in its frame (at the
/// box's centre): the bottom, then the walls at -x, +x (the whole depth) and -y, +y (between
/// them), standing on the bottom. A spout's wall is its part below the notch, and the two pieces
/// either side of the notch come last.
std::vector<AABB> container_walls(const Vec3& size, double wall, const Spout& spout = {});

/// Why a spout does not fit the box ("" when it does): narrower than the wall between the
/// walls across it, shallower than the wall's height.
std::string spout_problem(const Vec3& size, double wall, const Spout& spout);

/// Where the spout's notch bottom is on the outer face of its wall, in the box's frame.
Vec3 spout_lip(const Vec3& size, const Spout& spout);

}  // namespace cutpour
