#include "cutpour/fluid/fluid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "pour_bench.hpp"

namespace cutpour::fluid {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

Pose at(const Vec3& t, double pitch = 0) {
  Pose p = Pose::Identity();
  p.translation() = t;
  p.rotate(Eigen::AngleAxisd(pitch, Vec3::UnitY()));
  return p;
}

/// The cup standing with its bottom at z = 0.
Pose cup_pose(const Container& c) {
  return at(Vec3(0, 0, c.size.z() / 2));
}

/// The cup tilted by `tilt` about its +x rim's outer edge (the lip), which stays in place.
Pose tilted_about_lip(const Container& c, double tilt) {
  const Vec3 lip_local(c.size.x() / 2, 0, c.size.z() / 2);
  Pose p = at(cup_pose(c) * lip_local, tilt);
  p.translate(-lip_local);
  return p;
}

TEST(IdealOnset, MatchesHandComputedValues) {
  // The cup's cavity: 0.070 (tilt direction) x 0.083 deep.
  // f = 0.6: tan = 2 * 0.4 * 0.083 / 0.070 = 0.948571 -> 43.49 degrees.
  EXPECT_NEAR(ideal_onset_angle(0.070, 0.083, 0.6) / kDeg, 43.49, 0.01);
  // f = 0.25: tan = 0.083 / (2 * 0.25 * 0.070) = 2.371429 -> 67.14 degrees.
  EXPECT_NEAR(ideal_onset_angle(0.070, 0.083, 0.25) / kDeg, 67.14, 0.01);
  // f = 0.5: both cases give tan = H / L -> 49.86 degrees.
  EXPECT_NEAR(ideal_onset_angle(0.070, 0.083, 0.5) / kDeg, 49.86, 0.01);
  EXPECT_NEAR(ideal_onset_angle(0.070, 0.083, 0.5 - 1e-9), ideal_onset_angle(0.070, 0.083, 0.5),
              1e-6);
  EXPECT_DOUBLE_EQ(ideal_onset_angle(0.070, 0.083, 1.0), 0.0);
  EXPECT_THROW(ideal_onset_angle(0.070, 0.083, 0.0), InputError);
  EXPECT_THROW(ideal_onset_angle(-0.07, 0.083, 0.5), InputError);
}

TEST(IdealOnset, ParticleSizeDelaysTheCentresReachingTheRim) {
  // Without a size it is the ideal angle, in both regimes.
  EXPECT_NEAR(particle_onset_angle(0.070, 0.083, 0.6, 0, 0), ideal_onset_angle(0.070, 0.083, 0.6),
              1e-9);
  EXPECT_NEAR(particle_onset_angle(0.070, 0.083, 0.25, 0, 0), ideal_onset_angle(0.070, 0.083, 0.25),
              1e-9);
  // The cup at 60 %: tan a (L/2 - r) - d / (2 cos a) = (1 - f) H. 1000 particles (d = 6.28 mm,
  // r = d/2): 50.09 degrees; 300 (d = 9.38 mm): 53.59, already 10.1 past the ideal 43.49.
  const Container cup;
  const double d1000 = fill_spacing(cup, 1000), d300 = fill_spacing(cup, 300);
  EXPECT_NEAR(d1000, 0.006279, 1e-6);
  EXPECT_NEAR(particle_onset_angle(0.070, 0.083, 0.6, d1000, d1000 / 2) / kDeg, 50.09, 0.01);
  EXPECT_NEAR(particle_onset_angle(0.070, 0.083, 0.6, d300, d300 / 2) / kDeg, 53.59, 0.01);
  // A particle too large for the cavity never reaches the rim.
  EXPECT_DOUBLE_EQ(particle_onset_angle(0.070, 0.083, 0.25, 0.08, 0.04), -1);
  EXPECT_THROW(particle_onset_angle(0.070, 0.083, 0.6, -0.01, 0), InputError);
}

TEST(IdealOnset, PourOnsetSkipsAnIsolatedStray) {
  const std::vector<double> departures{0.95, 0.1, 0.91, 0.9, 1.3};
  EXPECT_DOUBLE_EQ(pour_onset(departures, 1, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(pour_onset(departures, 3, 0.1), 0.9);  // 0.1 is alone, 0.9 has 0.91, 0.95
  EXPECT_DOUBLE_EQ(pour_onset(departures, 4, 0.1), -1);
  EXPECT_DOUBLE_EQ(pour_onset({}, 1, 0.1), -1);
  EXPECT_THROW(pour_onset(departures, 0, 0.1), InputError);
}

TEST(Fluid, CohesionLeavesAFlatSurfaceAlone) {
  // The top particle of the rest lattice at h = 1.8 d: itself, 4 + 4 neighbours in its layer and
  // 1 + 4 + 4 in the layer below, of a full sum with both layers (poly6 weights (1 - r^2/h^2)^3).
  const auto w = [](double r2) { return std::pow(1 - r2 / (1.8 * 1.8), 3); };
  const double layer = 1 + 4 * w(1) + 4 * w(2), next = w(1) + 4 * w(2) + 4 * w(3);
  EXPECT_NEAR(Fluid(0.01).surface_density(), (layer + next) / (layer + 2 * next), 1e-12);
  EXPECT_NEAR(Fluid(0.01).surface_density(), 0.848, 1e-3);
}

TEST(Fluid, RejectsBadInput) {
  EXPECT_THROW(Fluid(-0.01), InputError);
  FluidParams p;
  p.iterations = 0;
  EXPECT_THROW(Fluid(0.01, p), InputError);
  EXPECT_THROW(fill(Container{}, cup_pose(Container{}), 300, 1.5), InputError);
  EXPECT_THROW((Container{Vec3(0.05, 0.05, 0.05), 0.03}.validate()), InputError);
  Fluid f(0.01);
  f.add_particles({Vec3(0, 0, 0.1)});
  Pose bad = Pose::Identity();
  bad.translation().x() = NAN;
  EXPECT_THROW(f.step(1.0 / 60, {Collider::box(Vec3(1, 1, 0.1), bad)}), InputError);
  EXPECT_THROW(f.step(-1, {}), InputError);
}

TEST(Fluid, ANearlyFullCupIsFilledAndKeepsItsLiquid) {
  // At 90 % the lattice of 7 x 7 columns of 300-particle spacing would put its last, partial
  // layer above the rim; 8 x 8 columns hold it. Nothing leaves the cavity while it settles, and
  // the level is the nominal one within a particle diameter.
  const Container cup;
  const Pose pose = cup_pose(cup);
  const int n = static_cast<int>(std::lround(0.9 * 300 / 0.6));
  const Fluid f = fill(cup, pose, n, 0.9);
  EXPECT_EQ(count(f, {{cup, pose}}).in[0], n);
  double mean = 0;
  for (const Vec3& x : f.positions()) mean += (pose.inverse() * x).z() / n;
  const double bottom = -cup.size.z() / 2 + cup.wall;
  EXPECT_NEAR(2 * (mean - bottom), 0.9 * cup.inner_size().z(), f.spacing());
}

TEST(Fluid, ADeepColumnStandsStillAtItsLevel) {
  // 24 layers in a 5 x 5 x 40 cm jar. At two substeps per 1/60 s the 4 iterations could not
  // hold the column up: it boiled at 0.3 to 0.5 m/s and stood 2 cm low (a deeper one erupted).
  // The column's depth now sets the substeps.
  const Container jar{Vec3(0.05, 0.05, 0.40), 0.005};
  const Pose pose = cup_pose(jar);
  Fluid f = fill(jar, pose, 300, 0.6);
  const std::vector<Collider> colliders{Collider::container(jar, pose)};
  for (int k = 0; k < 120; ++k) f.step(1.0 / 60, colliders);
  EXPECT_EQ(f.last_substeps(), 3);
  EXPECT_EQ(count(f, {{jar, pose}}).in[0], 300);
  double top = -1, fastest = 0;
  for (const Vec3& x : f.positions()) top = std::max(top, x.z());
  for (const Vec3& v : f.velocities()) fastest = std::max(fastest, v.norm());
  EXPECT_LT(fastest, 0.1);
  EXPECT_NEAR(top + f.spacing() / 2, jar.wall + 0.6 * jar.inner_size().z(), f.spacing());
}

TEST(Fluid, FilledCupSettlesToRestDensity) {
  const Container cup;
  const Pose pose = cup_pose(cup);
  const int n = 1000;
  const Fluid f = fill(cup, pose, n, 0.6);
  ASSERT_EQ(f.size(), static_cast<size_t>(n));
  // The nominal fill: 60 % of the inner volume, to rounding.
  EXPECT_NEAR(f.volume_ml(), 0.6 * cup.inner_volume_ml(), 1e-9);
  // Nothing outside the cavity after 1 s.
  EXPECT_EQ(count(f, {{cup, pose}}).in[0], n);
  const double d = f.spacing(), h = f.kernel_radius();
  const Vec3 half = cup.inner_size() / 2;
  double top = -1;
  for (const Vec3& x : f.positions()) top = std::max(top, x.z());
  // Flat: the highest particle of each of 3 x 3 columns, within a particle diameter.
  double column[3][3];
  for (auto& row : column) std::fill(row, row + 3, -1.0);
  for (const Vec3& x : f.positions()) {
    const int i = std::clamp(static_cast<int>((x.x() + half.x()) / (2 * half.x()) * 3), 0, 2);
    const int j = std::clamp(static_cast<int>((x.y() + half.y()) / (2 * half.y()) * 3), 0, 2);
    column[i][j] = std::max(column[i][j], x.z());
  }
  double lo = 1, hi = -1;
  for (const auto& row : column)
    for (double z : row) lo = std::min(lo, z), hi = std::max(hi, z);
  EXPECT_LE(hi - lo, d);
  // The level (top centres + d/2) is the nominal fill height within a particle diameter.
  const double nominal = cup.wall + 0.6 * cup.inner_size().z();
  EXPECT_NEAR(top + d / 2, nominal, d);
  // Density of the particles farther than h from walls and surface: within 8 % of rest.
  const std::vector<double> rho = f.relative_densities();
  double error = 0;
  int interior = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    const Vec3& x = f.positions()[i];
    if (std::abs(x.x()) < half.x() - h && std::abs(x.y()) < half.y() - h && x.z() > cup.wall + h &&
        x.z() < top - h) {
      error += std::abs(rho[i] - 1);
      ++interior;
    }
  }
  ASSERT_GT(interior, 50);
  EXPECT_LT(error / interior, 0.08);
}

TEST(Fluid, FastParticleDoesNotTunnelThroughAThinWall) {
  // 9 m/s against a 5 mm wall: 7.5 cm per 1/120 s substep, 15 wall thicknesses.
  const Container cup;
  const Pose pose = cup_pose(cup);
  Fluid f(0.006);
  f.add_particles({Vec3(0, 0, 0.03)}, Vec3(9, 0, 0));
  for (int i = 0; i < 60; ++i) {
    f.step(1.0 / 60, {Collider::container(cup, pose)});
    ASSERT_TRUE(in_cavity(cup, pose, f.positions()[0])) << "step " << i;
  }
}

TEST(Fluid, ADropOnARimRollsOffToTheNearerSide) {
  // One particle on each wall's top, 1 mm off the wall's middle: inwards on the -x and -y
  // walls, outwards on the +x and +y walls. A round rim sheds them to that side; on the flat
  // top of the box collider they stayed, neither in the cup nor spilled.
  const Container cup;
  const Pose pose = cup_pose(cup);
  const double d = 0.007, middle_x = cup.size.x() / 2 - cup.wall / 2,
               middle_y = cup.size.y() / 2 - cup.wall / 2, top = cup.size.z() / 2 + d / 2;
  Fluid f(d);
  f.add_particles({pose * Vec3(-middle_x + 0.001, 0, top), pose * Vec3(0, -middle_y + 0.001, top),
                   pose * Vec3(middle_x + 0.001, 0, top), pose * Vec3(0, middle_y + 0.001, top)});
  const Vec3 floor_size(0.5, 0.5, 0.02);
  const Collider floor = Collider::box(floor_size, at(Vec3(0, 0, -floor_size.z() / 2)));
  for (int i = 0; i < 30; ++i) f.step(1.0 / 60, {Collider::container(cup, pose), floor});
  EXPECT_TRUE(in_cavity(cup, pose, f.positions()[0]));
  EXPECT_TRUE(in_cavity(cup, pose, f.positions()[1]));
  for (int k : {2, 3}) {
    EXPECT_FALSE(in_cavity(cup, pose, f.positions()[k])) << k;
    EXPECT_LT(f.positions()[k].z(), d) << k << ": on the floor beside the cup";
  }
}

TEST(Fluid, CarriedAndShakenCupLosesNothingThroughItsWalls) {
  // A lid (a box resting on the rim, moving with the cup) closes the only way out: any particle
  // outside the cavity has gone through a wall.
  const Container cup;
  const int n = 500;
  const Vec3 lid(cup.size.x(), cup.size.y(), 0.01);
  const auto motion = [&](double t) {  // 0.5 m/s to and fro, tilted +-55 degrees at 3 rad/s
    const double w = 3.0 / 0.96;       // tilt amplitude 0.96 rad, peak rate 3 rad/s
    return at(Vec3(0.5 / 8 * std::sin(8 * t), 0, 0.3 + 0.02 * std::sin(11 * t)),
              0.96 * std::sin(w * t));
  };
  Fluid f = fill(cup, motion(0), n, 0.6);
  const double dt = 1.0 / 60;
  for (int k = 0; k < 240; ++k) {
    const Pose a = motion(k * dt), b = motion((k + 1) * dt);
    const Pose lid_a = a * at(Vec3(0, 0, (cup.size.z() + lid.z()) / 2));
    const Pose lid_b = b * at(Vec3(0, 0, (cup.size.z() + lid.z()) / 2));
    f.step(dt, {Collider::container(cup, a, b), Collider::box(lid, lid_a, lid_b)});
    const FluidCount c = count(f, {{cup, b}});
    ASSERT_EQ(c.in[0], n) << "at t = " << (k + 1) * dt << " s";
    ASSERT_EQ(c.in[0] + c.elsewhere, c.total);
  }
}

TEST(Fluid, SlowTiltStartsPouringNearTheIdealOnset) {
  // 10 degrees/s about the lip, 1000 particles. The onset (docs/fluid.md): the tilt at which the
  // first particle whose centre crossed the rim plane (the cavity without tolerance) left, among
  // those still out at the end, and followed by 1 % of the particles within 5 degrees.
  // Measured 52.0 (51.5 +- 0.3 over 8 fills) against the ideal 43.5; the particle size alone
  // (centres a radius inside the wall, half a spacing below the surface) accounts for 6.6 of
  // the 8.5 (particle_onset_angle: 50.1).
  const Container cup;
  Fluid f = fill(cup, cup_pose(cup), 1000, 0.6);
  const double ideal = ideal_onset_angle(cup.inner_size().x(), cup.inner_size().z(), 0.6);
  const double floor = particle_onset_angle(cup.inner_size().x(), cup.inner_size().z(), 0.6,
                                            f.spacing(), f.particle_radius());
  const double rate = 10 * kDeg, dt = 1.0 / 60, window = 5 * kDeg;
  std::vector<double> left_at(f.size(), -1);
  double tilt = 0, onset = -1;
  while (tilt < 90 * kDeg && (onset < 0 || tilt < onset + window)) {
    const double next = tilt + rate * dt;
    f.step(dt,
           {Collider::container(cup, tilted_about_lip(cup, tilt), tilted_about_lip(cup, next))});
    tilt = next;
    const Pose inverse = tilted_about_lip(cup, tilt).inverse();
    std::vector<double> departures;
    for (size_t i = 0; i < f.size(); ++i) {
      if (in_cavity(cup, Pose::Identity(), inverse * f.positions()[i], 0))
        left_at[i] = -1;
      else if (left_at[i] < 0)
        left_at[i] = tilt;
      if (left_at[i] >= 0) departures.push_back(left_at[i]);
    }
    onset = pour_onset(departures, 10, window);  // 1 % of the particles within 5 degrees
  }
  ASSERT_GT(onset, 0) << "never poured";
  EXPECT_GT(onset, ideal);  // not before the liquid can reach the lip
  EXPECT_LT(onset - ideal, 10 * kDeg) << onset / kDeg << " vs " << ideal / kDeg;
  // Beyond the particle size, little lag: the tilt rate and the solver.
  EXPECT_GT(onset, floor - 1 * kDeg) << onset / kDeg << " vs " << floor / kDeg;
  EXPECT_LT(onset, floor + 3 * kDeg) << onset / kDeg << " vs " << floor / kDeg;
}

// A spout (a notch 3 cm wide and 2 cm deep in the wall the cup tilts over) lets the liquid out
// earlier, and by the notch alone: the first particles leave within its width. Measured: the
// tenth particle out at 36.5 degrees against 51.8 without the spout; the ideal liquid's onset
// at the notch is 20.7 (the notch is under five particle spacings wide: they queue).
TEST(Fluid, ASpoutLetsTheLiquidOutByItsNotchFirst) {
  Container spouted;
  spouted.spout = {Vec3::UnitX(), 0.03, 0.02};
  EXPECT_EQ(container_walls(spouted.size, spouted.wall, spouted.spout).size(), 7u);
  const auto first_out = [](const Container& cup, std::vector<double>* leaving_y) {
    Fluid f = fill(cup, cup_pose(cup), 1000, 0.6);
    const double rate = 10 * kDeg, dt = 1.0 / 60;
    std::vector<bool> out(f.size(), false);
    int count = 0;
    for (double tilt = 0; tilt < 90 * kDeg;) {
      const double next = tilt + rate * dt;
      f.step(dt,
             {Collider::container(cup, tilted_about_lip(cup, tilt), tilted_about_lip(cup, next))});
      tilt = next;
      const Pose inverse = tilted_about_lip(cup, tilt).inverse();
      for (size_t i = 0; i < f.size(); ++i) {
        const Vec3 q = inverse * f.positions()[i];
        if (out[i] || in_cavity(cup, Pose::Identity(), q, 0)) continue;
        out[i] = true;
        if (leaving_y) leaving_y->push_back(q.y());
        if (++count == 10) return tilt;
      }
    }
    return -1.0;
  };
  std::vector<double> ys;
  const double with_spout = first_out(spouted, &ys), without = first_out(Container{}, nullptr);
  const double ml = 0.6 * spouted.inner_volume_ml();
  const double ideal = ideal_onset_of(spouted, ml, spouted.inner_size().x());
  EXPECT_NEAR(ideal / kDeg, 20.7, 0.1);  // atan(2 (1 - f') H' / L), H' the depth to the notch
  ASSERT_GT(with_spout, 0);
  ASSERT_GT(without, 0);
  EXPECT_GT(with_spout, ideal);
  EXPECT_LT(with_spout, without - 10 * kDeg) << with_spout / kDeg << " vs " << without / kDeg;
  for (const double y : ys) EXPECT_LT(std::abs(y), 0.015) << y;
}

bench::PourScenario pour(int particles) {
  bench::PourScenario s;
  s.particles = particles;
  return s;
}

TEST(Pour, EmptiesIntoTheTargetWithoutSpilling) {
  const bench::PourOutcome o = bench::run_pour(pour(300));
  EXPECT_TRUE(o.controller_done);
  EXPECT_GT(o.left_source_ml, 0.9 * o.initial_ml);
  EXPECT_GE(o.in_target_ml, 0.95 * o.left_source_ml);
  EXPECT_LE(o.elsewhere_ml, 0.02 * o.initial_ml);
  // Conserved to the particle.
  EXPECT_NEAR(o.in_source_ml + o.in_target_ml + o.elsewhere_ml, o.initial_ml, 1e-9);
  // The onset: after the ideal, and at most 3 degrees after the particle size's floor, which for
  // 300 particles is already 10.1 degrees past the ideal (docs/fluid.md). Measured 53.6 to 55.2
  // over 8 fills against the floor 53.6.
  EXPECT_GT(o.onset_angle, o.ideal_onset_angle);
  EXPECT_LT(o.onset_angle, o.particle_onset_angle + 3 * kDeg)
      << o.onset_angle / kDeg << " vs " << o.particle_onset_angle / kDeg;
  EXPECT_GE(o.onset_1pct_angle, o.onset_angle);
}

TEST(Pour, FlowControlledHalfPourHitsTheGoal) {
  bench::PourScenario s = pour(300);
  s.goal_fraction_of_content = 0.5;
  const bench::PourOutcome o = bench::run_pour(s);
  EXPECT_TRUE(o.controller_done);
  EXPECT_NEAR(o.left_source_ml, 0.5 * o.initial_ml, 0.05 * o.initial_ml);
  EXPECT_LE(o.elsewhere_ml, 0.02 * o.initial_ml);
}

TEST(Pour, SmallTargetIsNotOverfilled) {
  bench::PourScenario s = pour(300);
  // The cup's footprint, 50 mm high: a 70 x 71 x 45 mm cavity of 223.6 ml.
  s.target = Container{Vec3(0.080, 0.081, 0.050), 0.005};
  s.goal = PourGoal::until_full(0, 0);  // capacity filled in by the scenario: 80 %, 179 ml
  const bench::PourOutcome o = bench::run_pour(s);
  const double capacity = 0.8 * s.target.inner_volume_ml();
  ASSERT_LT(capacity, o.initial_ml);
  EXPECT_TRUE(o.controller_done);
  EXPECT_LE(o.in_target_ml, capacity + 0.05 * o.initial_ml);
  EXPECT_GE(o.in_target_ml, capacity - 0.05 * o.initial_ml);
  EXPECT_LE(o.elsewhere_ml, 0.02 * o.initial_ml);
  EXPECT_GE(o.in_source_ml, o.initial_ml - capacity - 0.05 * o.initial_ml);  // stopped early
}

TEST(Fluid, IsDeterministic) {
  const auto run = [] {
    const Container cup;
    Fluid f = fill(cup, cup_pose(cup), 400, 0.6, {}, 0.3);
    for (int k = 0; k < 60; ++k)
      f.step(1.0 / 60, {Collider::container(cup, tilted_about_lip(cup, k * 1.5 * kDeg),
                                            tilted_about_lip(cup, (k + 1) * 1.5 * kDeg))});
    return f.positions();
  };
  const std::vector<Vec3> a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
}

TEST(Fluid, IslandsSplitWhereParticlesAreFartherApartThanTheGap) {
  // Two clusters 10 cm apart, a stray 4.5 cm from the second, a chain of 1.5 cm steps.
  const std::vector<Vec3> x{Vec3(0, 0, 0),     Vec3(0.10, 0, 0),  Vec3(0.005, 0, 0),
                            Vec3(0.15, 0, 0),  Vec3(0.105, 0, 0), Vec3(0.5, 0, 0),
                            Vec3(0.515, 0, 0), Vec3(0.53, 0, 0)};
  const std::vector<std::vector<int>> split = islands(x, 0.02);
  ASSERT_EQ(split.size(), 4u);
  EXPECT_EQ(split[0], (std::vector<int>{0, 2}));
  EXPECT_EQ(split[1], (std::vector<int>{1, 4}));
  EXPECT_EQ(split[2], (std::vector<int>{3}));
  EXPECT_EQ(split[3], (std::vector<int>{5, 6, 7}));             // each neighbour within the gap
  EXPECT_EQ(islands(x, 0.04)[1], (std::vector<int>{1, 3, 4}));  // the stray joins at 4 cm
  EXPECT_TRUE(islands({}, 0.02).empty());
  EXPECT_THROW(islands(x, 0), InputError);
  EXPECT_THROW(islands(x, std::nan("")), InputError);
}

TEST(FlowController, ApproachesRegulatesAndTiltsBack) {
  FlowControllerParams p;
  FlowController c(PourGoal::amount(100), p);
  const double dt = 0.01;
  EXPECT_DOUBLE_EQ(c.tilt_rate({0.5, 0, 0, 200}, dt), p.fast_rate);
  EXPECT_EQ(c.phase(), FlowController::Phase::Approach);
  // Flow started, below the target flow: tilt further; above it: tilt back a little.
  EXPECT_GT(c.tilt_rate({0.8, 0.5 * p.target_flow, 5, 195}, dt), 0);
  EXPECT_EQ(c.phase(), FlowController::Phase::Regulate);
  EXPECT_LT(c.tilt_rate({0.8, 2 * p.target_flow, 20, 180}, dt), 0);
  // Poured + flow * lag reaches the goal: tilt back until upright.
  const double flow = 60;
  EXPECT_DOUBLE_EQ(c.tilt_rate({0.9, flow, 100 - flow * p.tilt_back_lag, 110}, dt), -p.back_rate);
  EXPECT_EQ(c.phase(), FlowController::Phase::TiltBack);
  EXPECT_NEAR(c.tilt_rate({0.005, 10, 100, 100}, dt), -0.5, 1e-12);  // stops at 0
  EXPECT_DOUBLE_EQ(c.tilt_rate({0, 0, 100, 100}, dt), 0);
  EXPECT_TRUE(c.done());
}

TEST(FlowController, SlowsItsApproachFromSlowFrom) {
  FlowControllerParams p;
  p.slow_from = 0.6;
  FlowController c(PourGoal::amount(100), p);
  const double dt = 0.01;
  EXPECT_DOUBLE_EQ(c.tilt_rate({0.3, 0, 0, 200}, dt), p.fast_rate);
  EXPECT_NEAR(c.tilt_rate({0.599, 0, 0, 200}, dt), 0.1, 1e-9);  // lands on slow_from
  EXPECT_DOUBLE_EQ(c.tilt_rate({0.6, 0, 0, 200}, dt), p.slow_rate);
  EXPECT_DOUBLE_EQ(c.tilt_rate({0.9, 0, 1, 199}, dt), p.slow_rate);
  EXPECT_EQ(c.phase(), FlowController::Phase::Approach);
  // The flow has started: regulate as before.
  EXPECT_GT(c.tilt_rate({0.95, 0.5 * p.target_flow, 5, 195}, dt), 0);
  EXPECT_EQ(c.phase(), FlowController::Phase::Regulate);
  p.slow_from = -1;
  EXPECT_THROW(FlowController(PourGoal::amount(100), p), InputError);
}

TEST(FlowController, ClampsAtMaxTiltAndStopsWhenDry) {
  FlowControllerParams p;
  p.fast_rate = 1;
  FlowController c(PourGoal::until_empty(), p);
  const double dt = 0.1;
  // Approaching 0.05 rad below the clamp: only 0.05 rad more.
  EXPECT_NEAR(c.tilt_rate({p.max_tilt - 0.05, 0, 0, 200}, dt), 0.5, 1e-12);
  // At the clamp with no flow and liquid left: nothing more comes out, so tilt back.
  EXPECT_LT(c.tilt_rate({p.max_tilt, 0, 0, 200}, dt), 0);
  FlowController empty(PourGoal::until_empty(), p);
  EXPECT_LT(empty.tilt_rate({1.0, 30, 240, 0.5}, dt), 0);  // source holds <= empty_ml
  EXPECT_THROW(PourGoal::amount(-1), InputError);
  EXPECT_DOUBLE_EQ(PourGoal::until_full(130, 150).ml, 0);
}

TEST(FlowController, RegulatesAWideMouthedSourceWithoutSurges) {
  // The neckless bottle measured in the kitchen (1000-per-cup spacing): the outflow grows by
  // about 1000 ml/s per radian of tilt past the onset (0 at 72 degrees, 150 ml/s at 81) and
  // follows the tilt about 0.15 s late. With twice and a half this gain the loop surged between
  // 4 and 160 ml/s every 0.9 s and the surges shot over the target's far rim.
  constexpr double kOnset = 72 * kDeg, kSensitivity = 1000, kLag = 0.15, kStep = 1.0 / 30;
  FlowControllerParams p;
  p.min_tilt = 55 * kDeg;
  FlowController control(PourGoal::amount(2000), p);  // more than it can pour in the run
  FlowMeter meter;
  std::vector<double> tilts;  // one per control step: the lag is a whole number of steps
  const int lag_steps = static_cast<int>(std::lround(kLag / kStep));
  double tilt = p.min_tilt, flow = 0, poured = 0, low = 1e9, high = 0;
  for (int k = 0; k < 240; ++k) {
    tilt += control.tilt_rate({tilt, flow, poured, 2000 - poured}, kStep) * kStep;
    tilts.push_back(tilt);
    const double lagged = tilts[std::max(0, static_cast<int>(tilts.size()) - 1 - lag_steps)];
    poured += kSensitivity * std::max(0.0, lagged - kOnset) * kStep;
    flow = meter.update((k + 1) * kStep, poured);
    if (k * kStep >= 4) {  // the last 4 s, well after the flow started
      low = std::min(low, flow);
      high = std::max(high, flow);
    }
  }
  EXPECT_EQ(control.phase(), FlowController::Phase::Regulate);
  EXPECT_GT(low, 0.8 * p.target_flow);
  EXPECT_LT(high, 1.2 * p.target_flow);
}

TEST(FlowMeter, SlopeOverTheWindow) {
  FlowMeter m(0.1);
  double flow = 0;
  for (int i = 0; i <= 30; ++i) flow = m.update(i * 0.01, 50.0 * i * 0.01);
  EXPECT_NEAR(flow, 50, 1e-9);
}

}  // namespace
}  // namespace cutpour::fluid
