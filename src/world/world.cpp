#include "cutpour/world/world.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "world_impl.hpp"

namespace cutpour {
namespace {

constexpr double kOverlapTolerance = 0.001;  // m of penetration tolerated at spawn
constexpr double kSupportTolerance = 0.01;   // m between a bottom and the top below it
constexpr double kFriction = 0.8;
constexpr double kTouching = 0.0005;  // m: bodies this close touch (contact journal)

std::unique_ptr<btCollisionShape> box_shape(const Vec3& size) {
  auto s = std::make_unique<btBoxShape>(to_bt(Vec3(size / 2)));
  s->setMargin(kShapeMargin);
  return s;
}

/// The collision shapes of an object; shapes[0] is the root.
std::vector<std::unique_ptr<btCollisionShape>> object_shapes(ShapeKind kind, const Vec3& size,
                                                             double wall) {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  switch (kind) {
    case ShapeKind::Box:
      shapes.push_back(box_shape(size));
      break;
    case ShapeKind::Cylinder: {
      const double r = std::max(size.x(), size.y()) / 2;
      auto c = std::make_unique<btCylinderShapeZ>(btVector3(r, r, size.z() / 2));
      c->setMargin(kShapeMargin);
      shapes.push_back(std::move(c));
      break;
    }
    case ShapeKind::Container: {
      auto compound = std::make_unique<btCompoundShape>();
      const Vec3 h = size / 2;
      // bottom, then walls at -x, +x (full depth) and -y, +y (between the x walls)
      const std::vector<std::pair<Vec3, Vec3>> parts = {
          {{0, 0, -h.z() + wall / 2}, {size.x(), size.y(), wall}},
          {{-h.x() + wall / 2, 0, 0}, {wall, size.y(), size.z()}},
          {{h.x() - wall / 2, 0, 0}, {wall, size.y(), size.z()}},
          {{0, -h.y() + wall / 2, 0}, {size.x() - 2 * wall, wall, size.z()}},
          {{0, h.y() - wall / 2, 0}, {size.x() - 2 * wall, wall, size.z()}}};
      shapes.push_back(nullptr);
      for (const auto& [center, extent] : parts) {
        shapes.push_back(box_shape(extent));
        btTransform t;
        t.setIdentity();
        t.setOrigin(to_bt(center));
        compound->addChildShape(t, shapes.back().get());
      }
      compound->setMargin(kShapeMargin);
      shapes[0] = std::move(compound);
      break;
    }
  }
  return shapes;
}

std::unique_ptr<btCollisionShape> link_shape(const CollisionShape& s) {
  std::unique_ptr<btConvexInternalShape> out;
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      out = std::make_unique<btBoxShape>(to_bt(Vec3(s.box_size / 2)));
      break;
    case CollisionShape::Kind::Cylinder:
      out = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length / 2));
      break;
    case CollisionShape::Kind::Sphere:
      out = std::make_unique<btSphereShape>(s.radius);
      break;
  }
  out->setMargin(kShapeMargin);
  return out;
}

std::unique_ptr<Body> make_body(BodyKind kind, std::string name,
                                std::vector<std::unique_ptr<btCollisionShape>> shapes, double mass,
                                const Pose& pose) {
  auto b = std::make_unique<Body>();
  b->kind = kind;
  b->name = std::move(name);
  b->shapes = std::move(shapes);
  btVector3 inertia(0, 0, 0);
  if (mass > 0) b->shapes[0]->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, b->shapes[0].get(), inertia);
  info.m_startWorldTransform = to_bt(pose);
  info.m_friction = kFriction;
  info.m_rollingFriction = 0.001;
  info.m_spinningFriction = 0.001;
  info.m_linearDamping = 0.05;
  info.m_angularDamping = 0.1;
  b->body = std::make_unique<btRigidBody>(info);
  b->body->setUserPointer(b.get());
  if (kind == BodyKind::RobotLink) {
    b->body->setCollisionFlags(b->body->getCollisionFlags() |
                               btCollisionObject::CF_KINEMATIC_OBJECT);
    b->body->setActivationState(DISABLE_DEACTIVATION);
  }
  return b;
}

bool descends_from(const RobotModel& m, int link, int ancestor) {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int j = m.links()[l].parent_joint;
    l = j < 0 ? -1 : m.joints()[j].parent_link;
  }
  return false;
}

}  // namespace

btTransform to_bt(const Pose& p) {
  const Mat3& r = p.linear();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      to_bt(Vec3(p.translation())));
}

Pose from_bt(const btTransform& t) {
  Pose p = Pose::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.linear()(i, j) = b[i][j];
  p.translation() = from_bt(t.getOrigin());
  return p;
}

void teleport(btRigidBody& body, const Pose& pose) {
  const btTransform t = to_bt(pose);
  body.setWorldTransform(t);
  body.setInterpolationWorldTransform(t);
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  body.setInterpolationAngularVelocity(btVector3(0, 0, 0));
}

std::string_view collision_mode_name(CollisionMode mode) {
  switch (mode) {
    case CollisionMode::AvoidAll:
      return "avoid-all";
    case CollisionMode::AllowHand:
      return "allow-hand";
    case CollisionMode::AllowAttached:
      return "allow-attached";
    case CollisionMode::AllowAll:
      return "allow-all";
  }
  return "avoid-all";
}

CollisionMode parse_collision_mode(std::string_view text) {
  for (CollisionMode m : {CollisionMode::AvoidAll, CollisionMode::AllowHand,
                          CollisionMode::AllowAttached, CollisionMode::AllowAll})
    if (collision_mode_name(m) == text) return m;
  throw InputError(
      fmt::format("unknown collision mode '{}' (avoid-all, allow-hand, "
                  "allow-attached, allow-all)",
                  text));
}

std::string CollisionReport::first() const {
  return pairs.empty() ? "" : pairs.front().a + " vs " + pairs.front().b;
}

// ---------------------------------------------------------------------------------------------

World::Impl::Impl(RobotModel m, Knowledge k, Kitchen kit)
    : model(std::move(m)), knowledge(std::move(k)), kitchen(std::move(kit)) {
  surfaces = kitchen.surfaces();
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = 20;
  for (const KitchenBody& kb : kitchen.bodies) {
    if (!knowledge.has(kb.type))
      throw InputError(fmt::format("{}{}kitchen body '{}' has type '{}', which the knowledge "
                                   "does not know",
                                   kb.where, kb.where.empty() ? "" : ": ", kb.name, kb.type));
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    shapes.push_back(box_shape(kb.box.size()));
    Pose pose = Pose::Identity();
    pose.translation() = kb.box.center();
    kitchen_bodies.push_back(make_body(BodyKind::Kitchen, kb.name, std::move(shapes), 0.0, pose));
    world.addRigidBody(kitchen_bodies.back()->body.get());
  }
  const auto& links = model.links();
  arm_of_link.assign(links.size(), -1);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const int a = static_cast<int>(arm);
    const std::string prefix(arm_prefix(arm));
    const auto palm = model.find_link(prefix + "_gripper_palm_link");
    hand_link[a].assign(links.size(), false);
    for (size_t i = 0; i < links.size(); ++i) {
      if (palm && descends_from(model, static_cast<int>(i), *palm)) hand_link[a][i] = true;
      if (links[i].name.rfind(prefix + "_", 0) == 0) arm_of_link[i] = a;
    }
  }
  for (size_t i = 0; i < links.size(); ++i)
    for (const CollisionShape& s : links[i].shapes) {
      std::vector<std::unique_ptr<btCollisionShape>> shapes;
      shapes.push_back(link_shape(s));
      auto b =
          make_body(BodyKind::RobotLink, links[i].name, std::move(shapes), 0.0, Pose::Identity());
      b->link = static_cast<int>(i);
      b->link_T_shape = s.origin;
      world.addRigidBody(b->body.get());
      link_bodies.push_back(std::move(b));
    }
}

World::Impl::~Impl() {
  for (auto& o : objects) world.removeRigidBody(o.body->body.get());
  for (auto& b : link_bodies) world.removeRigidBody(b->body.get());
  for (auto& b : kitchen_bodies) world.removeRigidBody(b->body.get());
}

ObjectEntry& World::Impl::entry(const std::string& name) {
  for (ObjectEntry& e : objects)
    if (e.name == name) return e;
  throw InputError(fmt::format("unknown object '{}'", name));
}

const ObjectEntry& World::Impl::entry(const std::string& name) const {
  return const_cast<Impl*>(this)->entry(name);
}

void World::Impl::update_robot() {
  const std::vector<Pose> fk = model.forward_kinematics(state.joints);
  const Pose map_T_base = planar_pose(state.base.x, state.base.y, state.base.yaw);
  map_T_link.resize(fk.size());
  for (size_t i = 0; i < fk.size(); ++i) map_T_link[i] = map_T_base * fk[i];
  for (auto& b : link_bodies) {
    teleport(*b->body, map_T_link[b->link] * b->link_T_shape);
    world.updateSingleAabb(b->body.get());
  }
  for (ObjectEntry& e : objects)
    if (e.attachment) {
      const Pose pose =
          map_T_link[model.link_index(e.attachment->link)] * e.attachment->link_T_object;
      teleport(*e.body->body, pose);
      world.updateSingleAabb(e.body->body.get());
    }
  wake_all();
}

void World::Impl::step_once() {
  world.stepSimulation(kTimeStep, 0, kTimeStep);
  time += kTimeStep;
  const int n = dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    bool touching = false;
    for (int k = 0; k < m->getNumContacts() && !touching; ++k)
      touching = m->getContactPoint(k).getDistance() < kTouching;
    if (!touching) continue;
    const auto* a = static_cast<const Body*>(m->getBody0()->getUserPointer());
    const auto* b = static_cast<const Body*>(m->getBody1()->getUserPointer());
    auto robot_part = [](const Body* x) {
      return x->kind == BodyKind::RobotLink || (x->kind == BodyKind::Object && x->attached);
    };
    auto free_object = [](const Body* x) { return x->kind == BodyKind::Object && !x->attached; };
    if (robot_part(a) && free_object(b)) contacts.insert({a->name, b->name});
    if (robot_part(b) && free_object(a)) contacts.insert({b->name, a->name});
  }
  if (observer) observer(*owner);
}

void World::Impl::wake_all() {
  for (ObjectEntry& e : objects)
    if (!e.attachment) e.body->body->activate(true);
}

ObjectState World::Impl::state_of(const ObjectEntry& e) const {
  ObjectState s;
  s.name = e.name;
  s.type = e.type;
  s.pose = from_bt(e.body->body->getWorldTransform());
  s.size = e.size;
  s.shape = e.shape;
  if (e.attachment) {
    s.attached_to = e.attachment->link;
    const int arm = arm_of_link[model.link_index(e.attachment->link)];
    if (arm >= 0) s.held_by = static_cast<Arm>(arm);
  }
  const AABB box = AABB::from_center_size(Vec3::Zero(), e.size).transformed(s.pose);
  const Vec3 c = box.center();
  double best = kSupportTolerance;
  auto consider = [&](const std::string& name, const AABB& below) {
    const double gap = std::abs(box.min.z() - below.max.z());
    const bool under = c.x() >= below.min.x() && c.x() <= below.max.x() && c.y() >= below.min.y() &&
                       c.y() <= below.max.y();
    if (under && gap < best) {
      best = gap;
      s.supported_by = name;
    }
  };
  for (const KitchenBody& kb : kitchen.bodies) consider(kb.name, kb.box);
  for (const ObjectEntry& o : objects)
    if (&o != &e)
      consider(o.name, AABB::from_center_size(Vec3::Zero(), o.size)
                           .transformed(from_bt(o.body->body->getWorldTransform())));
  if (e.attachment) s.supported_by.clear();
  return s;
}

std::optional<double> World::Impl::contact_distance(btCollisionObject* a, btCollisionObject* b,
                                                    double margin) {
  struct Closest : btCollisionWorld::ContactResultCallback {
    std::optional<double> distance;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      const double d = cp.getDistance();
      if (!distance || d < *distance) distance = d;
      return 0;
    }
  } cb;
  cb.m_closestDistanceThreshold = margin;
  btVector3 amin, amax, bmin, bmax;
  a->getCollisionShape()->getAabb(a->getWorldTransform(), amin, amax);
  b->getCollisionShape()->getAabb(b->getWorldTransform(), bmin, bmax);
  const btVector3 m(margin, margin, margin);
  if (!TestAabbAgainstAabb2(amin - m, amax + m, bmin, bmax)) return std::nullopt;
  world.contactPairTest(a, b, cb);
  if (cb.distance && *cb.distance < margin) return cb.distance;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------

World::World(RobotModel robot, Knowledge knowledge, Kitchen kitchen)
    : impl_(std::make_unique<Impl>(std::move(robot), std::move(knowledge), std::move(kitchen))) {
  impl_->owner = this;
  impl_->state = default_robot_state();
  impl_->update_robot();
}

World::~World() = default;
World::World(World&& other) noexcept : impl_(std::move(other.impl_)) {
  if (impl_) impl_->owner = this;
}
World& World::operator=(World&& other) noexcept {
  impl_ = std::move(other.impl_);
  if (impl_) impl_->owner = this;
  return *this;
}

World World::from_scene(RobotModel robot, Knowledge knowledge, Kitchen kitchen,
                        const Scene& scene) {
  World w(std::move(robot), std::move(knowledge), std::move(kitchen));
  RobotState rs = w.robot_state();
  if (scene.base) rs.base = *scene.base;
  if (scene.torso) rs.joints[w.robot_model().position_index("torso_lift_joint")] = *scene.torso;
  w.set_robot_state(rs);
  for (const SceneObject& o : scene.objects) {
    try {
      ObjectSpec spec{o.name, o.type, planar_pose(o.x, o.y, o.yaw), o.size};
      const Vec3 size = o.size ? *o.size : w.knowledge().type(o.type).size.value_or(Vec3::Zero());
      if (!w.knowledge().type(o.type).size && !o.size)
        throw InputError(
            fmt::format("type '{}' of '{}' has no size (an abstract type)", o.type, o.name));
      const auto surface = w.surface_below({o.x, o.y, 1e9});
      if (o.z) {
        if (!surface && *o.z - size.z() / 2 > kSupportTolerance)
          throw InputError(fmt::format("'{}' at ({}, {}, {}) is in the air above no surface",
                                       o.name, o.x, o.y, *o.z));
        spec.pose.translation().z() = *o.z;
      } else {
        if (!surface)
          throw InputError(
              fmt::format("'{}' at ({}, {}) has no surface below it", o.name, o.x, o.y));
        spec.pose.translation().z() = surface->top + size.z() / 2;
      }
      w.add_object(spec);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", o.where, e.what()));
    }
  }
  return w;
}

const RobotModel& World::robot_model() const {
  return impl_->model;
}
const Knowledge& World::knowledge() const {
  return impl_->knowledge;
}
const Kitchen& World::kitchen() const {
  return impl_->kitchen;
}
const std::vector<Surface>& World::surfaces() const {
  return impl_->surfaces;
}

std::optional<Surface> World::surface_below(const Vec3& point) const {
  std::optional<Surface> best;
  for (const Surface& s : impl_->surfaces)
    if (s.covers(point.x(), point.y()) && s.top <= point.z() + 1e-9 && (!best || s.top > best->top))
      best = s;
  return best;
}

void World::add_object(const ObjectSpec& spec) {
  Impl& m = *impl_;
  if (spec.name.empty()) throw InputError("an object needs a name");
  if (has_object(spec.name)) throw InputError(fmt::format("duplicate object name '{}'", spec.name));
  const ObjectType& t = m.knowledge.type(spec.type);
  if (!spec.size && !t.size)
    throw InputError(fmt::format("type '{}' has no size (an abstract type)", spec.type));
  require_finite(spec.pose, "pose of " + spec.name);
  ObjectEntry e;
  e.name = spec.name;
  e.type = spec.type;
  e.size = spec.size ? *spec.size : *t.size;
  if (!(e.size.array() > 0).all() || !(e.size.array() <= 5.0).all())
    throw InputError(fmt::format("size of '{}' must be in (0, 5] m", spec.name));
  e.shape = t.shape;
  e.mass = t.mass;
  if (e.shape == ShapeKind::Container &&
      (2 * t.wall_thickness >= std::min(e.size.x(), e.size.y()) || t.wall_thickness >= e.size.z()))
    throw InputError(fmt::format("container '{}' is too small for its walls", spec.name));
  e.body = make_body(BodyKind::Object, e.name, object_shapes(e.shape, e.size, t.wall_thickness),
                     e.mass, spec.pose);
  btRigidBody* body = e.body->body.get();
  auto check = [&](const Body& other) {
    if (auto d = m.contact_distance(body, other.body.get(), 0.0); d && *d < -kOverlapTolerance)
      throw InputError(fmt::format("'{}' overlaps '{}' by {:.4f} m", e.name, other.name, -*d));
  };
  for (const auto& b : m.kitchen_bodies) check(*b);
  for (const auto& o : m.objects) check(*o.body);
  for (const auto& b : m.link_bodies) check(*b);
  m.world.addRigidBody(body);
  m.objects.push_back(std::move(e));
}

void World::remove_object(const std::string& name) {
  ObjectEntry& e = impl_->entry(name);
  impl_->world.removeRigidBody(e.body->body.get());
  impl_->objects.erase(impl_->objects.begin() + (&e - impl_->objects.data()));
  impl_->wake_all();
}

bool World::has_object(const std::string& name) const {
  return std::any_of(impl_->objects.begin(), impl_->objects.end(),
                     [&](const ObjectEntry& e) { return e.name == name; });
}

std::vector<ObjectState> World::objects() const {
  std::vector<ObjectState> out;
  for (const ObjectEntry& e : impl_->objects) out.push_back(impl_->state_of(e));
  return out;
}

ObjectState World::object(const std::string& name) const {
  return impl_->state_of(impl_->entry(name));
}

Pose World::object_pose(const std::string& name) const {
  return from_bt(impl_->entry(name).body->body->getWorldTransform());
}

void World::set_object_pose(const std::string& name, const Pose& pose) {
  ObjectEntry& e = impl_->entry(name);
  if (e.attachment)
    throw InputError(fmt::format("'{}' is attached to {}", name, e.attachment->link));
  require_finite(pose, "pose of " + name);
  teleport(*e.body->body, pose);
  impl_->world.updateSingleAabb(e.body->body.get());
  impl_->wake_all();
}

RobotState World::default_robot_state() const {
  const RobotModel& m = impl_->model;
  RobotState s;
  s.base = {0.73, 0.60, 0.0};
  s.joints = m.neutral_positions();
  auto set = [&](const std::string& joint, double v) { s.joints[m.position_index(joint)] = v; };
  set("torso_lift_joint", 0.3);
  // Arms parked beside the body, forearms up (the PR2's usual park pose).
  const double right[7] = {-1.7126, -0.2567, -1.4634, -2.1222, 1.7663, -0.0794, 0.0511};
  const double left[7] = {1.9653, -0.2650, 1.3838, -2.1225, -1.8531, -0.0735, 0.0};
  const char* names[7] = {"shoulder_pan", "shoulder_lift", "upper_arm_roll", "elbow_flex",
                          "forearm_roll", "wrist_flex",    "wrist_roll"};
  for (int i = 0; i < 7; ++i) {
    set(fmt::format("r_{}_joint", names[i]), right[i]);
    set(fmt::format("l_{}_joint", names[i]), left[i]);
  }
  s.joints = m.clamped(s.joints);
  return s;
}

const RobotState& World::robot_state() const {
  return impl_->state;
}

void World::set_robot_state(const RobotState& state) {
  const RobotModel& m = impl_->model;
  if (state.joints.size() != m.dof())
    throw InputError(fmt::format("robot state has {} joint positions, the robot has {}",
                                 state.joints.size(), m.dof()));
  if (!std::isfinite(state.base.x) || !std::isfinite(state.base.y) ||
      !std::isfinite(state.base.yaw) || !state.joints.allFinite())
    throw InputError("robot state has a non-finite value");
  impl_->state = {state.base, m.clamped(state.joints)};
  impl_->update_robot();
}

void World::set_base(const BasePose& base) {
  set_robot_state({base, impl_->state.joints});
}

void World::set_joints(const JointPositions& q) {
  set_robot_state({impl_->state.base, q});
}

void World::set_joint(const std::string& joint, double position) {
  JointPositions q = impl_->state.joints;
  q[impl_->model.position_index(joint)] = position;
  set_joints(q);
}

Pose World::link_pose(const std::string& link) const {
  return impl_->map_T_link[impl_->model.link_index(link)];
}

TransformTree World::transform_tree() const {
  const Impl& m = *impl_;
  TransformTree tree;
  const auto& links = m.model.links();
  tree.set(links[0].name, "map", m.map_T_link[0]);
  for (size_t i = 1; i < links.size(); ++i) {
    const int parent = m.model.joints()[links[i].parent_joint].parent_link;
    tree.set(links[i].name, links[parent].name, m.map_T_link[parent].inverse() * m.map_T_link[i]);
  }
  for (const ObjectEntry& e : m.objects)
    tree.set(e.name, "map", from_bt(e.body->body->getWorldTransform()));
  return tree;
}

// Physics --------------------------------------------------------------------------------------

void World::step(double dt) {
  if (!std::isfinite(dt) || dt < 0 || dt > 1e4)
    throw InputError(fmt::format("time step {} s is out of range [0, 1e4]", dt));
  Impl& m = *impl_;
  m.carry += dt;
  const long n = static_cast<long>(std::floor(m.carry / kTimeStep + 1e-9));
  m.carry = std::max(0.0, m.carry - n * kTimeStep);
  for (long i = 0; i < n; ++i) m.step_once();
}

void World::set_step_observer(std::function<void(const World&)> observer) {
  impl_->observer = std::move(observer);
}

std::vector<RobotContact> World::drain_contacts() {
  std::vector<RobotContact> out(impl_->contacts.begin(), impl_->contacts.end());
  impl_->contacts.clear();
  return out;
}

double World::settle(double max_time) {
  if (!std::isfinite(max_time) || max_time < 0 || max_time > 1e4)
    throw InputError(fmt::format("settle time {} s is out of range [0, 1e4]", max_time));
  Impl& m = *impl_;
  const double start = m.time;
  const int rest_steps_needed = static_cast<int>(std::lround(0.1 / kTimeStep));
  int rest_steps = 0;
  while (m.time - start < max_time - 1e-12 && rest_steps < rest_steps_needed) {
    m.step_once();
    const bool at_rest = std::all_of(m.objects.begin(), m.objects.end(), [](const ObjectEntry& e) {
      const btRigidBody& b = *e.body->body;
      return e.attachment || !b.isActive() ||
             (b.getLinearVelocity().length() < 0.005 && b.getAngularVelocity().length() < 0.05);
    });
    rest_steps = at_rest ? rest_steps + 1 : 0;
  }
  return m.time - start;
}

double World::sim_time() const {
  return impl_->time;
}

// Attachments ----------------------------------------------------------------------------------

void World::attach(const std::string& object, const std::string& link) {
  Impl& m = *impl_;
  ObjectEntry& e = m.entry(object);
  const int li = m.model.link_index(link);
  if (e.attachment)
    throw InputError(fmt::format("'{}' is already attached to {}", object, e.attachment->link));
  btRigidBody* b = e.body->body.get();
  const Pose pose = from_bt(b->getWorldTransform());
  m.world.removeRigidBody(b);
  b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  b->setMassProps(0, btVector3(0, 0, 0));
  b->updateInertiaTensor();
  b->setActivationState(DISABLE_DEACTIVATION);
  teleport(*b, pose);
  m.world.addRigidBody(b);
  e.body->attached = true;
  e.attachment = Attachment{object, link, m.map_T_link[li].inverse() * pose};
}

void World::set_contacts_enabled(const std::string& a, const std::string& b, bool enabled) {
  btRigidBody* ba = impl_->entry(a).body->body.get();
  btRigidBody* bb = impl_->entry(b).body->body.get();
  ba->setIgnoreCollisionCheck(bb, !enabled);
  bb->setIgnoreCollisionCheck(ba, !enabled);
}

void World::detach(const std::string& object) {
  Impl& m = *impl_;
  ObjectEntry& e = m.entry(object);
  if (!e.attachment) throw InputError(fmt::format("'{}' is not attached", object));
  btRigidBody* b = e.body->body.get();
  m.world.removeRigidBody(b);
  b->setCollisionFlags(b->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  btVector3 inertia(0, 0, 0);
  e.body->shapes[0]->calculateLocalInertia(e.mass, inertia);
  b->setMassProps(e.mass, inertia);
  b->updateInertiaTensor();
  b->forceActivationState(ACTIVE_TAG);
  teleport(*b, from_bt(b->getWorldTransform()));
  m.world.addRigidBody(b);
  e.body->attached = false;
  e.attachment.reset();
  m.wake_all();
}

std::vector<Attachment> World::attachments() const {
  std::vector<Attachment> out;
  for (const ObjectEntry& e : impl_->objects)
    if (e.attachment) out.push_back(*e.attachment);
  return out;
}

}  // namespace cutpour
