#pragma once
/// Triangle meshes of the primitive shapes, shared by the renderer and the glTF exporter.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "cutpour/render/scene.hpp"

namespace cutpour {

/// An indexed triangle mesh in the shape's frame: counter-clockwise triangles seen from
/// outside, one normal per vertex (flat faces have their own vertices).
struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> indices;  ///< three per triangle
};

/// The mesh of `shape` with `size` (see Shape; `wall` and `spout` for containers, `piece` for
/// ellipsoids). `segments` is the number of sides of a cylinder and of a sphere's or an
/// ellipsoid's circles of latitude (at least 3).
Mesh make_mesh(Shape shape, const Vec3& size, double wall = 0.005, int segments = 24,
               const EllipsoidPiece& piece = {}, const Spout& spout = {});
/// What makes two drawables' meshes the same: the shape, the size, the wall and the spout
/// (containers) and the piece (ellipsoids).
using ShapeKey = std::array<double, 15>;
ShapeKey shape_key(const Drawable& d);
/// make_mesh for a drawable.
Mesh make_mesh(const Drawable& d, int segments = 24);
/// The low-polygon sphere of a particle in a .glb (8 segments, 6 rings: 80 triangles).
Mesh particle_mesh(double radius);

}  // namespace cutpour
