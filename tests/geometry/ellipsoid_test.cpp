// Pieces of an ellipsoid (geometry/ellipsoid.hpp): volumes from the geometry, boxes, hulls.
#include "cutpour/geometry/ellipsoid.hpp"

#include <numbers>

#include <gtest/gtest.h>

namespace cutpour {
namespace {

const Vec3 kApple(0.076, 0.076, 0.070);

TEST(Ellipsoid, AWholeIsFourThirdsPiABCAndItsPiecesAddUpToIt) {
  const EllipsoidPiece whole = EllipsoidPiece::of_whole(kApple);
  EXPECT_NEAR(whole.volume(), 4.0 / 3 * std::numbers::pi * 0.038 * 0.038 * 0.035, 1e-15);
  EXPECT_TRUE(whole.box().isApprox(kApple, 1e-12));
  EXPECT_TRUE(whole.turns_freely());
  const auto [left, right] = whole.split_at(0.0);
  EXPECT_NEAR(left.volume(), whole.volume() / 2, 1e-15);
  EXPECT_FALSE(right.turns_freely());
  // A cap 10 mm tall: pi b c h^2 (3a - h) / (3 a^2) for a sphere-like cap of height h.
  const auto [rest, cap] = whole.split_at(0.028);
  const double h = 0.010, a = 0.038;
  EXPECT_NEAR(cap.volume(), std::numbers::pi * 0.038 * 0.035 * h * h * (3 * a - h) / (3 * a * a),
              1e-15);
  EXPECT_NEAR(rest.volume() + cap.volume(), whole.volume(), 1e-15);
  // The cap's box: 10 mm long, as wide as the cross-section at its rim.
  EXPECT_NEAR(cap.box().x(), 0.010, 1e-12);
  EXPECT_NEAR(cap.box().y(), 0.076 * std::sqrt(1 - (0.028 / a) * (0.028 / a)), 1e-12);
  EXPECT_TRUE(rest.box().isApprox(Vec3(0.066, 0.076, 0.070), 1e-12));
}

TEST(Ellipsoid, TheHullLiesOnTheSurfaceAndItsRimsAndPiecesShareTheWholesRings) {
  const EllipsoidPiece whole = EllipsoidPiece::of_whole(kApple);
  const auto [rest, cap] = whole.split_at(0.028);
  for (const EllipsoidPiece& p : {whole, rest, cap}) {
    for (const Vec3& q : p.hull()) {
      const Vec3 w = (q + Vec3(p.middle(), 0, 0)).cwiseQuotient(kApple / 2);
      EXPECT_LE(w.squaredNorm(), 1 + 1e-9);
      EXPECT_GE(q.x(), -p.box().x() / 2 - 1e-12);
      EXPECT_LE(q.x(), p.box().x() / 2 + 1e-12);
    }
    // Moved in by a margin, every point is inside by about it.
    for (const Vec3& q : p.hull(0.001))
      EXPECT_LT((q + Vec3(p.middle(), 0, 0)).cwiseQuotient(kApple / 2).squaredNorm(), 1);
  }
  // The rest keeps the whole's rings below the cut (its bottom facet is the whole's), so a cut
  // does not change what it stands on.
  double lowest_whole = 0, lowest_rest = 0;
  for (const Vec3& q : whole.hull()) lowest_whole = std::min(lowest_whole, q.z());
  for (const Vec3& q : rest.hull()) lowest_rest = std::min(lowest_rest, q.z());
  EXPECT_NEAR(lowest_whole, lowest_rest, 1e-12);
  // Points for perception lie inside the piece.
  for (const Vec3& u : {Vec3(0.45, 0.45, 0.45), Vec3(-0.45, 0.45, -0.45), Vec3(0, 0, 0)}) {
    const Vec3 q = cap.inside(u) + Vec3(cap.middle(), 0, 0);
    EXPECT_LT(q.cwiseQuotient(kApple / 2).squaredNorm(), 1) << u.transpose();
  }
  // The top under pads over the middle is the crest; off it, lower.
  EXPECT_NEAR(whole.top_over(-0.01, 0.01), 0.035, 1e-12);
  EXPECT_NEAR(whole.top_over(0.014, 0.038),
              0.035 * std::sqrt(1 - (0.014 / 0.038) * (0.014 / 0.038)), 1e-12);
}

// A half turned cut face up and cut again across its old z (quartering a round food): wedges
// bounded in z as well as x, whose volumes come from the geometry and add up to the half's.
TEST(Ellipsoid, AHalfCutSquareToZGivesTwoQuartersThatAddUpToIt) {
  const EllipsoidPiece whole = EllipsoidPiece::of_whole(kApple);
  const EllipsoidPiece half = whole.split_at(0.0).second;
  const auto [below, above] = half.split_at_z(0.0);
  EXPECT_TRUE(below.cut_in_z());
  EXPECT_FALSE(below.turns_freely());
  EXPECT_NEAR(below.volume(), whole.volume() / 4, 1e-15);
  EXPECT_NEAR(above.volume(), whole.volume() / 4, 1e-15);
  // Off the axis by 3 mm: unequal, still adding up to the half.
  const auto [less, more] = half.split_at_z(0.003);
  EXPECT_GT(less.volume(), more.volume());
  EXPECT_NEAR(less.volume() + more.volume(), half.volume(), 1e-12 * half.volume());
  // A quarter's box: the half's length and width, half its height; its frame at the middle of
  // its span in z.
  EXPECT_TRUE(above.box().isApprox(Vec3(0.038, 0.076, 0.035), 1e-12)) << above.box().transpose();
  EXPECT_TRUE(above.centre().isApprox(Vec3(0.019, 0, 0.0175), 1e-12));
  EXPECT_NEAR(above.top_over(-0.02, -0.018), 0.0175, 1e-12);  // over the whole's middle
  EXPECT_NEAR(below.top_over(-0.02, -0.018), 0.0175, 1e-12);
  // Its hull within the whole and on its side of the cut; moved in, inside by about the margin;
  // the points on the cut face have the face's normal.
  for (const EllipsoidPiece& p : {above, below}) {
    const double sign = p.zlo == 0 ? 1 : -1;
    int on_face = 0;
    for (const Vec3& q : p.hull()) {
      const Vec3 w = q + p.centre();
      EXPECT_LE(w.cwiseQuotient(kApple / 2).squaredNorm(), 1 + 1e-9);
      EXPECT_GE(sign * w.z(), -1e-12);
      if (std::abs(w.z()) < 1e-12) {
        ++on_face;
        EXPECT_EQ(p.normal_at(q), Vec3(0, 0, -sign));
      }
    }
    EXPECT_GT(on_face, 20);
    for (const Vec3& q : p.hull(0.001)) {
      const Vec3 w = q + p.centre();
      EXPECT_LT(w.cwiseQuotient(kApple / 2).squaredNorm(), 1);
      EXPECT_GE(sign * w.z(), 0.001 - 1e-12);
    }
    for (const Vec3& u : {Vec3(0.45, 0.45, 0.45), Vec3(-0.45, -0.45, -0.45), Vec3(0, 0, 0)}) {
      const Vec3 w = p.inside(u) + p.centre();
      EXPECT_LT(w.cwiseQuotient(kApple / 2).squaredNorm(), 1) << u.transpose();
      EXPECT_GT(sign * w.z(), 0) << u.transpose();
    }
  }
  // A wedge cut again across x: the parts keep its bounds in z.
  const auto [inner, outer] = above.split_at(0.02);
  EXPECT_EQ(inner.zlo, 0.0);
  EXPECT_EQ(outer.zhi, INFINITY);
  EXPECT_NEAR(inner.volume() + outer.volume(), above.volume(), 1e-12 * above.volume());
}

}  // namespace
}  // namespace cutpour
