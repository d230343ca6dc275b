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

constexpr double kReach = 0.15;      // m around the liquid within which bodies collide with it
constexpr double kRestSpeed = 0.05;  // m/s: slower than this everywhere, the liquid sleeps
constexpr double kFillSettle = 1.0;  // s a new filling settles in its container

fluid::Container container_of(const Knowledge& k, const std::string& type, const Vec3& size) {
  return {size, k.type(type).wall_thickness};
}

AABB box_around(const Vec3& size, const Pose& pose) {
  return AABB::from_center_size(Vec3::Zero(), size).transformed(pose);
}

fluid::Fluid make_fluid(const LiquidState& s) {
  fluid::Fluid f(s.spacing);
  f.add_particles(s.positions, s.velocities);
  return f;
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
  const fluid::FluidCount c = fluid::count(make_fluid(liquid), placed);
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

void World::Impl::step_liquid() {
  if (!liquid || liquid->size() == 0 || time - liquid_time < physics.liquid_step - 1e-12) return;
  const double dt = time - liquid_time;
  AABB region{liquid->positions()[0], liquid->positions()[0]};
  for (const Vec3& p : liquid->positions()) region = region.merged({p, p});
  region = {region.min - Vec3::Constant(kReach), region.max + Vec3::Constant(kReach)};
  std::vector<fluid::Collider> colliders;
  bool moved = false;
  std::map<std::string, Pose> now;
  for (const ObjectEntry& e : objects) {
    const Pose end = from_bt(e.body->body->getWorldTransform());
    now[e.name] = end;
    const auto before = liquid_poses.find(e.name);
    const Pose start = before == liquid_poses.end() ? end : before->second;
    if (!region.intersects(box_around(e.size, end))) continue;
    moved = moved || !start.isApprox(end, 1e-9);
    if (e.shape == ShapeKind::Container)
      colliders.push_back(
          fluid::Collider::container(container_of(knowledge, e.type, e.size), start, end));
    else
      colliders.push_back(fluid::Collider::box(e.size, start, end));
  }
  for (const KitchenBody& kb : kitchen.bodies)
    if (region.intersects(kb.box)) {
      Pose p = Pose::Identity();
      p.translation() = kb.box.center();
      colliders.push_back(fluid::Collider::box(kb.box.size(), p));
    }
  liquid_poses = std::move(now);
  liquid_time = time;
  const auto& v = liquid->velocities();
  const bool at_rest =
      std::all_of(v.begin(), v.end(), [](const Vec3& x) { return x.norm() < kRestSpeed; });
  if (!moved && at_rest) return;
  liquid->step(dt, colliders);
}

void World::add_liquid(const std::string& container, double fraction) {
  Impl& m = *impl_;
  m.entry(container);  // throws naming an unknown object
  LiquidState s = liquid();
  fill_container(s, model(), object(container), fraction);
  m.liquid = make_fluid(s);
}

LiquidState World::liquid() const {
  const Impl& m = *impl_;
  if (!m.liquid) return {};
  return {m.liquid->spacing(), m.liquid->positions(), m.liquid->velocities()};
}

int World::liquid_elsewhere() const {
  if (!impl_->liquid) return 0;
  return fluid::count(*impl_->liquid, impl_->containers()).elsewhere;
}

void World::Impl::restore_liquid(const LiquidState& s) {
  liquid.reset();
  if (s.spacing > 0) liquid = make_fluid(s);
}

}  // namespace cutpour
