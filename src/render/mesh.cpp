#include "cutpour/render/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cutpour {

namespace {

using V3 = Eigen::Vector3f;

std::uint32_t add_vertex(Mesh& m, const V3& p, const V3& n) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

void add_triangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// An axis-aligned box, 4 vertices per face so that faces shade flat.
void add_box(Mesh& m, const V3& centre, const V3& half) {
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      V3 n = V3::Zero();
      n[axis] = sign;
      // u x v = n: seen from outside, u points right and v up.
      V3 u = V3::Zero(), v = V3::Zero();
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) u = -u;
      V3 c = centre + n.cwiseProduct(half);
      V3 hu = u.cwiseProduct(half), hv = v.cwiseProduct(half);
      std::uint32_t a = add_vertex(m, c - hu - hv, n);
      std::uint32_t b = add_vertex(m, c + hu - hv, n);
      std::uint32_t d = add_vertex(m, c + hu + hv, n);
      std::uint32_t e = add_vertex(m, c - hu + hv, n);
      add_triangle(m, a, b, d);
      add_triangle(m, a, d, e);
    }
  }
}

void add_cylinder(Mesh& m, float r, float h, int segments) {
  const float zb = -h / 2, zt = h / 2;
  auto ring = [&](int i) {
    float t = 2 * std::numbers::pi_v<float> * static_cast<float>(i % segments) /
              static_cast<float>(segments);
    return V3(std::cos(t), std::sin(t), 0);
  };
  // Side: smooth normals, quads counter-clockwise seen from outside.
  for (int i = 0; i < segments; ++i) {
    V3 n0 = ring(i), n1 = ring(i + 1);
    std::uint32_t a = add_vertex(m, r * n0 + V3(0, 0, zb), n0);
    std::uint32_t b = add_vertex(m, r * n1 + V3(0, 0, zb), n1);
    std::uint32_t c = add_vertex(m, r * n1 + V3(0, 0, zt), n1);
    std::uint32_t d = add_vertex(m, r * n0 + V3(0, 0, zt), n0);
    add_triangle(m, a, b, c);
    add_triangle(m, a, c, d);
  }
  // Caps: fans around their centres.
  for (float z : {zb, zt}) {
    V3 n(0, 0, z > 0 ? 1.0f : -1.0f);
    std::uint32_t centre = add_vertex(m, V3(0, 0, z), n);
    std::uint32_t first = add_vertex(m, r * ring(0) + V3(0, 0, z), n);
    for (int i = 1; i < segments; ++i) add_vertex(m, r * ring(i) + V3(0, 0, z), n);
    for (int i = 0; i < segments; ++i) {
      std::uint32_t a = first + static_cast<std::uint32_t>(i);
      std::uint32_t b = first + static_cast<std::uint32_t>((i + 1) % segments);
      if (z > 0)
        add_triangle(m, centre, a, b);
      else
        add_triangle(m, centre, b, a);
    }
  }
}

void add_sphere(Mesh& m, float r, int segments, int rings) {
  const float pi = std::numbers::pi_v<float>;
  std::uint32_t top = add_vertex(m, V3(0, 0, r), V3::UnitZ());
  std::uint32_t first = static_cast<std::uint32_t>(m.positions.size());
  for (int k = 1; k < rings; ++k) {
    float phi = pi * static_cast<float>(k) / static_cast<float>(rings);
    for (int i = 0; i < segments; ++i) {
      float t = 2 * pi * static_cast<float>(i) / static_cast<float>(segments);
      V3 n(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi));
      add_vertex(m, r * n, n);
    }
  }
  std::uint32_t bottom = add_vertex(m, V3(0, 0, -r), -V3::UnitZ());
  auto at = [&](int k, int i) {  // ring k (1 .. rings-1), segment i
    return first + static_cast<std::uint32_t>((k - 1) * segments + (i % segments));
  };
  for (int i = 0; i < segments; ++i) {
    add_triangle(m, top, at(1, i), at(1, i + 1));
    for (int k = 1; k + 1 < rings; ++k) {
      add_triangle(m, at(k + 1, i), at(k + 1, i + 1), at(k, i + 1));
      add_triangle(m, at(k + 1, i), at(k, i + 1), at(k, i));
    }
    add_triangle(m, bottom, at(rings - 1, i + 1), at(rings - 1, i));
  }
}

// A piece of an ellipsoid: its surface between rings (normals from the whole's surface) and
// its flat cut faces.
void add_ellipsoid_piece(Mesh& m, const EllipsoidPiece& piece, int segments) {
  const std::vector<std::vector<Vec3>> rings = piece.rings(std::max(4, segments / 2 * 2), segments);
  std::vector<std::vector<std::uint32_t>> at;
  for (const auto& ring : rings) {
    std::vector<std::uint32_t>& ids = at.emplace_back();
    for (const Vec3& p : ring)
      ids.push_back(add_vertex(m, p.cast<float>(), piece.normal_at(p).cast<float>()));
  }
  const auto id = [&](std::size_t k, int i) {  // a pole is one point
    return at[k].size() == 1 ? at[k][0] : at[k][static_cast<std::size_t>(i % segments)];
  };
  for (std::size_t k = 0; k + 1 < rings.size(); ++k)
    for (int i = 0; i < segments; ++i) {
      // x grows with k and i turns counter-clockwise about +x: (a, b, c) faces outward.
      const std::uint32_t a = id(k, i), b = id(k, i + 1), c = id(k + 1, i + 1), d = id(k + 1, i);
      if (a != b) add_triangle(m, a, b, c);
      if (c != d) add_triangle(m, a, c, d);
    }
  for (const bool high : {false, true}) {
    const std::vector<Vec3>& rim = high ? rings.back() : rings.front();
    if (rim.size() == 1) continue;  // the whole's pole: no cut face
    const V3 n(high ? 1.0f : -1.0f, 0, 0);
    const std::uint32_t centre = add_vertex(m, V3(static_cast<float>(rim[0].x()), 0, 0), n);
    const std::uint32_t first = add_vertex(m, rim[0].cast<float>(), n);
    for (int i = 1; i < segments; ++i)
      add_vertex(m, rim[static_cast<std::size_t>(i)].cast<float>(), n);
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = first + static_cast<std::uint32_t>(i),
                          b = first + static_cast<std::uint32_t>((i + 1) % segments);
      if (high)
        add_triangle(m, centre, a, b);
      else
        add_triangle(m, centre, b, a);
    }
  }
}

}  // namespace

Mesh make_mesh(Shape shape, const Vec3& size, double wall, int segments,
               const EllipsoidPiece& piece, const Spout& spout) {
  segments = std::max(segments, 3);
  const V3 s = size.cast<float>();
  Mesh m;
  switch (shape) {
    case Shape::Box:
      add_box(m, V3::Zero(), s / 2);
      break;
    case Shape::Cylinder:
      add_cylinder(m, std::max(s.x(), s.y()) / 2, s.z(), segments);
      break;
    case Shape::Sphere:
      add_sphere(m, s.maxCoeff() / 2, segments, std::max(2, segments / 2));
      break;
    case Shape::Container:  // the physics' boxes, which do not overlap
      for (const AABB& part : container_walls(size, wall, spout))
        add_box(m, part.center().cast<float>(), part.half_extents().cast<float>());
      break;
    case Shape::Ellipsoid:
      add_ellipsoid_piece(m, piece, segments);
      break;
  }
  return m;
}

ShapeKey shape_key(const Drawable& d) {
  const bool round = d.shape == Shape::Ellipsoid;
  return {static_cast<double>(d.shape),
          d.size.x(),
          d.size.y(),
          d.size.z(),
          d.shape == Shape::Container ? d.wall : 0.0,
          round ? d.piece.whole.x() : 0.0,
          round ? d.piece.whole.y() : 0.0,
          round ? d.piece.whole.z() : 0.0,
          round ? d.piece.lo : 0.0,
          round ? d.piece.z_bounds().x() : 0.0,
          round ? d.piece.z_bounds().y() : 0.0,
          d.spout.side.x(),
          d.spout.side.y(),
          d.spout.width,
          d.spout.depth};
}

Mesh make_mesh(const Drawable& d, int segments) {
  return make_mesh(d.shape, d.size, d.wall, segments, d.piece, d.spout);
}

Mesh particle_mesh(double radius) {
  Mesh m;
  add_sphere(m, static_cast<float>(radius), 8, 6);
  return m;
}

}  // namespace cutpour
