#pragma once
/// What the renderer and the glTF exporter draw: primitive shapes at poses in `map`, and sets
/// of small spheres (liquid particles). Plain data, filled by the caller from the world.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cutpour/geometry/container.hpp"
#include "cutpour/geometry/ellipsoid.hpp"
#include "cutpour/geometry/pose.hpp"

namespace cutpour {

/// A colour, components in 0..1; alpha < 1 is drawn blended (docs/render.md).
struct Rgba {
  double r = 1, g = 1, b = 1, a = 1;
};

enum class Shape {
  Box,        ///< a solid box of `size`
  Cylinder,   ///< along z, radius max(size.x, size.y) / 2, height size.z
  Sphere,     ///< radius max(size) / 2
  Container,  ///< an open-top box: a bottom and four walls of thickness `wall` inside `size`
  Ellipsoid,  ///< `piece` of an ellipsoid (a whole one, a half, a slice); `size` is its box
};

/// One shape to draw. The shape's frame is at its centre (the centre of its size box).
struct Drawable {
  std::string name;
  Shape shape = Shape::Box;
  Pose map_T_shape = Pose::Identity();
  Vec3 size = Vec3::Ones();
  Rgba colour;
  double wall = 0.005;        ///< wall thickness of a Container
  Spout spout = {};           ///< a Container's, if any
  EllipsoidPiece piece = {};  ///< of an Ellipsoid
};

/// Many spheres of one radius and colour, e.g. liquid particles. The renderer draws each as a
/// sphere impostor (one point sprite with a sphere's normal and depth), the glTF exporter as a
/// node with particle_mesh.
struct ParticleSet {
  std::string name = "particles";
  double radius = 0.005;
  Rgba colour{0.2, 0.45, 0.9, 1.0};
  std::vector<Vec3> centres;  ///< in map
};

/// Everything in one frame.
struct DrawList {
  std::vector<Drawable> drawables;
  std::vector<ParticleSet> particles;
};

/// The axis-aligned box (in map) around a drawable, a particle set or a whole draw list
/// (empty for an empty list).
Eigen::AlignedBox3d bounds(const Drawable& d);
Eigen::AlignedBox3d bounds(const ParticleSet& p);
Eigen::AlignedBox3d bounds(const DrawList& list);

/// Throws InputError naming the drawable or particle set when a pose, size, radius or colour
/// is not finite, a size is negative, a container's wall does not fit its size or an
/// ellipsoid's piece has no volume.
void validate(const DrawList& list);

}  // namespace cutpour
