// The world's liquid: a position-based fluid (docs/fluid.md) moved by the world's containers,
// resting on its objects and kitchen bodies, counted per container.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/geometry/aabb.hpp"
#include "world_impl.hpp"

namespace cutpour {
namespace {

constexpr double kReach = 0.15;  // m around the liquid within which bodies collide with it
// m around an island at rest within which a body that moves wakes it: its container, or a body
// that could touch the liquid within a step (a carried cup passing by does not).
constexpr double kWakeReach = 0.02;
// An island of liquid in containers is at rest, and sleeps while nothing near it moves, when its
// particles are slower than this on average and none is faster than the second (none falls: one
// step of free fall is 0.16 m/s). A column at rest keeps a jitter of a few cm/s (a tall bottle's
// 0.015 to 0.025 m/s on average, 0.07 to 0.13 m/s at most).
constexpr double kRestMeanSpeed = 0.03;  // m/s
constexpr double kRestMaxSpeed = 0.2;    // m/s
// A free body has moved when it is this far from where it last moved (the sum of smaller steps
// counts: a slow creep wakes the liquid too).
constexpr double kStillDistance = 5e-5;  // m
constexpr double kStillAngle = 5e-4;     // rad
constexpr double kFillSettle = 1.0;      // s a new filling settles in its container
// m between liquid islands that step on their own: a kernel radius (1.8 spacings, 17 mm) and
// more than a step's travel at any pouring speed (1/60 s at 1 m/s: 17 mm).
constexpr double kIslandGap = 0.04;

fluid::Container container_of(const Knowledge& k, const std::string& type, const Vec3& size) {
  return {size, k.type(type).wall_thickness, k.type(type).spout};
}

AABB box_around(const Vec3& size, const Pose& pose) {
  return AABB::from_center_size(Vec3::Zero(), size).transformed(pose);
}

}  // namespace

void fill_container(LiquidState& liquid, const WorldModel& model, const ObjectState& container,
                    double fraction) {
  if (container.shape != ShapeKind::Container)
    throw InputError(fmt::format("'{}' ({}) is not a container and holds no liquid", container.name,
                                 container.type));
  if (!std::isfinite(fraction) || fraction <= 0 || fraction > 1)
    throw InputError(
        fmt::format("fill of '{}' is {}: it must be in (0, 1]", container.name, fraction));
  const fluid::Container c = container_of(model.knowledge(), container.type, container.size);
  const double spacing = liquid.spacing > 0 ? liquid.spacing : model.physics().liquid_spacing;
  const int count = std::max(
      1, static_cast<int>(std::lround(fraction * c.inner_size().prod() / std::pow(spacing, 3))));
  const fluid::Fluid f = fluid::fill(c, container.pose, count, fraction, {}, kFillSettle);
  if (liquid.spacing == 0) liquid.spacing = f.spacing();
  liquid.positions.insert(liquid.positions.end(), f.positions().begin(), f.positions().end());
  liquid.velocities.insert(liquid.velocities.end(), f.velocities().begin(), f.velocities().end());
}

void count_liquid(const WorldModel& model, const LiquidState& liquid,
                  std::vector<ObjectState>& objects) {
  if (liquid.positions.empty()) return;
  std::vector<fluid::PlacedContainer> placed;
  for (const ObjectState& o : objects)
    if (o.shape == ShapeKind::Container)
      placed.push_back({container_of(model.knowledge(), o.type, o.size), o.pose});
  const fluid::FluidCount c = fluid::count(liquid.positions, liquid.ml_per_particle(), placed);
  size_t k = 0;
  for (ObjectState& o : objects)
    if (o.shape == ShapeKind::Container) o.liquid_ml = c.ml_in(k++);
}

double inner_volume_ml(const WorldModel& model, const ObjectState& container) {
  return container_of(model.knowledge(), container.type, container.size).inner_volume_ml();
}

std::vector<fluid::PlacedContainer> World::Impl::containers() const {
  std::vector<fluid::PlacedContainer> out;
  for (const ObjectEntry& e : objects)
    if (e.shape == ShapeKind::Container)
      out.push_back(
          {container_of(knowledge, e.type, e.size), from_bt(e.body->body->getWorldTransform())});
  return out;
}

World::Impl::BodyMotion World::Impl::liquid_body_motion() const {
  // Moved since by more than a resting body's jitter (a woken Bullet body creeps by microns).
  BodyMotion m;
  for (const ObjectEntry& e : objects) {
    m.end.push_back(from_bt(e.body->body->getWorldTransform()));
    const auto before = liquid_poses.find(e.name);
    m.start.push_back(before == liquid_poses.end() ? m.end.back() : before->second);
    // A held object moves only with the robot, exactly: any change counts (a slow tilt too).
    const double still_distance = e.attachment ? 1e-12 : kStillDistance;
    const double still_angle = e.attachment ? 1e-12 : kStillAngle;
    m.moved.push_back(translation_distance(m.start.back(), m.end.back()) > still_distance ||
                      rotation_distance(m.start.back(), m.end.back()) > still_angle);
  }
  return m;
}

World::Impl::ActiveLiquid World::Impl::active_liquid(const BodyMotion& bodies) const {
  // Islands farther apart than a kernel radius and a step's travel do not interact. One sleeps
  // while its particles are at rest and the bodies near it do not move (the liquid in a cup
  // standing by while another is poured); the others step together, with the bodies near them.
  const std::vector<fluid::PlacedContainer> cavities = containers();
  ActiveLiquid active{
      {}, std::vector<bool>(objects.size(), false), std::vector<bool>(kitchen.bodies.size())};
  for (const std::vector<int>& island : fluid::islands(liquid.positions, kIslandGap)) {
    AABB region{liquid.positions[island[0]], liquid.positions[island[0]]};
    double speed_sum = 0, speed_max = 0;
    for (const int i : island) {
      region = region.merged({liquid.positions[i], liquid.positions[i]});
      const double speed = liquid.velocities[i].norm();
      speed_sum += speed;
      speed_max = std::max(speed_max, speed);
    }
    // Liquid outside every cavity (on a rim, on the counter) keeps moving: frozen on a rim it
    // would stay there, spilled, where a drop rolls off or into the cup.
    const auto in_cavities = [&] {
      return std::all_of(island.begin(), island.end(), [&](int i) {
        return std::any_of(cavities.begin(), cavities.end(), [&](const fluid::PlacedContainer& c) {
          return fluid::in_cavity(c.shape, c.pose, liquid.positions[i]);
        });
      });
    };
    const bool at_rest = speed_sum < kRestMeanSpeed * static_cast<double>(island.size()) &&
                         speed_max < kRestMaxSpeed && in_cavities();
    const AABB wake{region.min - Vec3::Constant(kWakeReach),
                    region.max + Vec3::Constant(kWakeReach)};
    region = {region.min - Vec3::Constant(kReach), region.max + Vec3::Constant(kReach)};
    std::vector<size_t> near;
    bool moved = false;
    for (size_t k = 0; k < objects.size(); ++k) {
      const AABB box = box_around(objects[k].size, bodies.end[k]);
      if (!region.intersects(box)) continue;
      near.push_back(k);
      moved = moved || (bodies.moved[k] && wake.intersects(box));
    }
    if (!moved && at_rest) continue;
    active.particles.insert(active.particles.end(), island.begin(), island.end());
    for (const size_t k : near) active.objects[k] = true;
    for (size_t k = 0; k < kitchen.bodies.size(); ++k)
      if (region.intersects(kitchen.bodies[k].box)) active.kitchen[k] = true;
  }
  return active;
}

void World::Impl::step_active_liquid(const ActiveLiquid& active, const BodyMotion& bodies,
                                     double dt) {
  std::vector<fluid::Collider> colliders;
  for (size_t k = 0; k < objects.size(); ++k) {
    if (!active.objects[k]) continue;
    const ObjectEntry& e = objects[k];
    if (e.shape == ShapeKind::Container)
      colliders.push_back(fluid::Collider::container(container_of(knowledge, e.type, e.size),
                                                     bodies.start[k], bodies.end[k]));
    else
      colliders.push_back(fluid::Collider::box(e.size, bodies.start[k], bodies.end[k]));
  }
  for (size_t k = 0; k < kitchen.bodies.size(); ++k)
    if (active.kitchen[k]) {
      Pose p = Pose::Identity();
      p.translation() = kitchen.bodies[k].box.center();
      colliders.push_back(fluid::Collider::box(kitchen.bodies[k].box.size(), p));
    }
  std::vector<int> stepping = active.particles;
  std::sort(stepping.begin(), stepping.end());
  std::vector<Vec3> x, v;
  for (const int i : stepping) {
    x.push_back(liquid.positions[i]);
    v.push_back(liquid.velocities[i]);
  }
  // One solver for the world's life: its buffers are reused from step to step.
  if (!liquid_solver || liquid_solver->spacing() != liquid.spacing)
    liquid_solver = std::make_unique<fluid::Fluid>(liquid.spacing);
  liquid_solver->clear_particles();
  liquid_solver->add_particles(x, v);
  liquid_solver->step(dt, colliders);
  for (size_t k = 0; k < stepping.size(); ++k) {
    liquid.positions[stepping[k]] = liquid_solver->positions()[k];
    liquid.velocities[stepping[k]] = liquid_solver->velocities()[k];
  }
}

void World::Impl::step_liquid() {
  if (liquid.positions.empty() || time - liquid_time < physics.liquid_step - 1e-12) return;
  const double dt = time - liquid_time;
  const BodyMotion bodies = liquid_body_motion();
  const ActiveLiquid active = active_liquid(bodies);
  liquid_time = time;
  liquid_poses.clear();
  for (size_t k = 0; k < objects.size(); ++k)
    liquid_poses[objects[k].name] = bodies.moved[k] ? bodies.end[k] : bodies.start[k];
  if (!active.particles.empty()) step_active_liquid(active, bodies, dt);
}

void World::add_liquid(const std::string& container, double fraction) {
  Impl& m = *impl_;
  m.entry(container);  // throws naming an unknown object
  fill_container(m.liquid, model(), object(container), fraction);
}

LiquidState World::liquid() const {
  return impl_->liquid;
}

int World::liquid_elsewhere() const {
  const LiquidState& s = impl_->liquid;
  return fluid::count(s.positions, s.ml_per_particle(), impl_->containers()).elsewhere;
}

void World::Impl::restore_liquid(const LiquidState& s) {
  liquid = s;
}

}  // namespace cutpour
