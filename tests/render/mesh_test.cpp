#include "cutpour/render/mesh.hpp"

#include <gtest/gtest.h>

namespace cutpour {
namespace {

using V3 = Eigen::Vector3f;

// Checks a mesh of a convex shape centred at the origin: every triangle faces away from the
// centre, vertex normals are unit and on the triangle's side.
void expect_outward(const Mesh& m, const char* what) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_EQ(m.positions.size(), m.normals.size());
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const V3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
             c = m.positions[m.indices[t + 2]];
    const V3 n = (b - a).cross(c - a);
    ASSERT_GT(n.norm(), 0) << what << " degenerate triangle " << t / 3;
    EXPECT_GT(n.dot((a + b + c) / 3), 0) << what << " triangle " << t / 3 << " faces inward";
    for (std::size_t k = 0; k < 3; ++k) {
      const V3 vn = m.normals[m.indices[t + k]];
      EXPECT_NEAR(vn.norm(), 1, 1e-5);
      EXPECT_GT(vn.dot(n), 0) << what << " triangle " << t / 3;
    }
  }
}

Eigen::AlignedBox3f box_of(const Mesh& m) {
  Eigen::AlignedBox3f b;
  for (const V3& p : m.positions) b.extend(p);
  return b;
}

TEST(Mesh, BoxCylinderSphereAreClosedOutwardAndSized) {
  const Mesh box = make_mesh(Shape::Box, {0.4, 0.2, 0.1});
  EXPECT_EQ(box.indices.size(), 36u);
  expect_outward(box, "box");
  EXPECT_TRUE(box_of(box).max().isApprox(V3(0.2f, 0.1f, 0.05f)));

  const Mesh cyl = make_mesh(Shape::Cylinder, {0.1, 0.06, 0.3}, 0, 16);
  EXPECT_EQ(cyl.indices.size(), 3u * (2 * 16 + 2 * 16));
  expect_outward(cyl, "cylinder");
  EXPECT_TRUE(box_of(cyl).max().isApprox(V3(0.05f, 0.05f, 0.15f), 1e-5f));  // radius max/2

  const Mesh sphere = make_mesh(Shape::Sphere, Vec3::Constant(0.2), 0, 12);
  expect_outward(sphere, "sphere");
  EXPECT_TRUE(box_of(sphere).max().isApprox(V3(0.1f, 0.1f, 0.1f), 1e-5f));
  for (const V3& p : sphere.positions) EXPECT_NEAR(p.norm(), 0.1f, 1e-6);

  const Mesh particle = particle_mesh(0.005);
  EXPECT_EQ(particle.indices.size(), 3u * 80);
  expect_outward(particle, "particle");
}

// A round food's pieces are drawn as themselves: closed (their volume is the geometry's, within
// what 24 sides and 12 rings leave out), facing out, their cut faces flat, inside their box.
TEST(Mesh, AnEllipsoidsPiecesAreClosedOutwardAndTheirRealVolume) {
  const EllipsoidPiece whole = EllipsoidPiece::of_whole({0.076, 0.076, 0.070});
  const auto [half, other] = whole.split_at(0.0);
  const auto [rest, cap] = other.split_at(0.028);
  for (const EllipsoidPiece& p : {whole, half, rest, cap}) {
    const Mesh m = make_mesh(Shape::Ellipsoid, p.box(), 0, 24, p);
    expect_outward(m, "ellipsoid piece");
    double volume = 0;  // the divergence theorem over the closed mesh
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
      volume += m.positions[m.indices[t]].cast<double>().dot(
                    m.positions[m.indices[t + 1]].cast<double>().cross(
                        m.positions[m.indices[t + 2]].cast<double>())) /
                6;
    EXPECT_NEAR(volume, p.volume(), 0.05 * p.volume()) << p.lo << " .. " << p.hi;
    // Its points lie half a step off the axes round the rings and along x: within 2 % of its box.
    const Vec3 reach = box_of(m).max().cast<double>().cwiseQuotient(p.box() / 2);
    EXPECT_LE(reach.maxCoeff(), 1 + 1e-6) << p.lo;
    EXPECT_GE(reach.minCoeff(), 0.98) << p.lo;
  }
}

TEST(Mesh, ContainerIsOpenAtTheTopWithWallsOfItsThickness) {
  const Vec3 size(0.08, 0.1, 0.12);
  const double t = 0.005;
  const Mesh m = make_mesh(Shape::Container, size, t);
  EXPECT_EQ(m.indices.size(), 5u * 36);  // a bottom and four walls
  EXPECT_TRUE(box_of(m).max().isApprox(V3(0.04f, 0.05f, 0.06f), 1e-6f));
  bool inner_bottom = false;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const V3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
             c = m.positions[m.indices[i + 2]];
    const V3 centroid = (a + b + c) / 3;
    const V3 n = (b - a).cross(c - a).normalized();
    // Nothing covers the opening: no triangle at the top inside the walls.
    if (std::abs(centroid.z() - 0.06f) < 1e-6f) {
      EXPECT_TRUE(std::abs(centroid.x()) > 0.04f - t - 1e-6f ||
                  std::abs(centroid.y()) > 0.05f - t - 1e-6f)
          << "triangle over the opening at " << centroid.transpose();
    }
    if (n.z() > 0.99f && std::abs(centroid.z() - (-0.06f + t)) < 1e-6f &&
        std::abs(centroid.x()) < 0.03f)
      inner_bottom = true;
  }
  EXPECT_TRUE(inner_bottom);
}

TEST(Mesh, AContainersSpoutIsANotchInItsWall) {
  const Vec3 size(0.1, 0.1, 0.2);
  const Mesh m = make_mesh(Shape::Container, size, 0.003, 24, {}, {Vec3::UnitY(), 0.03, 0.02});
  EXPECT_EQ(m.indices.size(), 7u * 36);  // the notched wall in three boxes
  // The +y wall's top faces: at the rim only either side of the notch, and 2 cm lower (the
  // wall under the notch, its whole length: the pieces beside the notch stand on it).
  bool notch_floor = false;
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    const V3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
             c = m.positions[m.indices[i + 2]];
    const V3 centroid = (a + b + c) / 3;
    if (centroid.y() < 0.047f || (b - a).cross(c - a).normalized().z() < 0.99f) continue;
    if (std::abs(centroid.z() - 0.1f) < 1e-6f)
      EXPECT_GT(std::abs(centroid.x()), 0.015f) << "rim over the notch at " << centroid.transpose();
    else if (std::abs(centroid.z() - 0.08f) < 1e-6f)
      notch_floor = true;
  }
  EXPECT_TRUE(notch_floor);
}

}  // namespace
}  // namespace cutpour
