#include "cutpour/world/world.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/shapes.hpp"
#include "world_impl.hpp"

namespace cutpour {
namespace {

std::unique_ptr<btCollisionShape> link_shape(const CollisionShape& s, double margin) {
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
  out->setMargin(margin);
  return out;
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

std::vector<std::unique_ptr<btCollisionShape>> World::Impl::object_shapes(
    const ObjectEntry& e, const ObjectType& type) const {
  const double margin = physics.shape_margin, wall = type.wall_thickness;
  const ShapeKind kind = e.shape;
  const Vec3& size = e.size;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  switch (kind) {
    case ShapeKind::Box:
      shapes.push_back(box_shape(size));
      break;
    case ShapeKind::Cylinder: {
      const double r = std::max(size.x(), size.y()) / 2;
      auto c = std::make_unique<btCylinderShapeZ>(btVector3(r, r, size.z() / 2));
      c->setMargin(margin);
      shapes.push_back(std::move(c));
      break;
    }
    case ShapeKind::Container:
    case ShapeKind::Slotted: {
      auto compound = std::make_unique<btCompoundShape>();
      shapes.push_back(nullptr);
      std::vector<BoxPart> parts = kind == ShapeKind::Container
                                       ? container_parts(size, wall, type.spout)
                                       : slotted_parts(size, type.slots, wall);
      for (const BoxPart& handle : handle_parts(size, type.handles)) parts.push_back(handle);
      for (const BoxPart& part : parts) {
        shapes.push_back(box_shape(part.extent));
        btTransform t;
        t.setIdentity();
        t.setOrigin(to_bt(part.centre));
        compound->addChildShape(t, shapes.back().get());
      }
      compound->setMargin(margin);
      shapes[0] = std::move(compound);
      break;
    }
    case ShapeKind::Ellipsoid: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Vec3& p : e.piece->hull(margin)) hull->addPoint(to_bt(p), false);
      hull->recalcLocalAabb();
      hull->setMargin(margin);
      shapes.push_back(std::move(hull));
      break;
    }
  }
  return shapes;
}

std::unique_ptr<btCollisionShape> World::Impl::box_shape(const Vec3& size) const {
  auto s = std::make_unique<btBoxShape>(to_bt(Vec3(size / 2)));
  s->setMargin(physics.shape_margin);
  return s;
}

std::unique_ptr<Body> World::Impl::make_body(BodyKind kind, std::string name,
                                             std::vector<std::unique_ptr<btCollisionShape>> shapes,
                                             double mass, const Pose& pose) const {
  auto b = std::make_unique<Body>();
  b->kind = kind;
  b->name = std::move(name);
  b->shapes = std::move(shapes);
  btVector3 inertia(0, 0, 0);
  if (mass > 0) b->shapes[0]->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, b->shapes[0].get(), inertia);
  info.m_startWorldTransform = to_bt(pose);
  info.m_friction = physics.friction;
  info.m_rollingFriction = physics.rolling_friction;
  info.m_spinningFriction = physics.spinning_friction;
  info.m_linearDamping = physics.linear_damping;
  info.m_angularDamping = physics.angular_damping;
  b->body = std::make_unique<btRigidBody>(info);
  b->body->setUserPointer(b.get());
  if (kind == BodyKind::RobotLink) {
    b->body->setCollisionFlags(b->body->getCollisionFlags() |
                               btCollisionObject::CF_KINEMATIC_OBJECT);
    b->body->setActivationState(DISABLE_DEACTIVATION);
  }
  return b;
}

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

CollisionMode parse_collision_mode(std::string_view text) {
  if (const auto mode = kCollisionModeNames.value(text)) return *mode;
  throw InputError(
      fmt::format("unknown collision mode '{}' ({})", text, kCollisionModeNames.list()));
}

std::string CollisionReport::first() const {
  return pairs.empty() ? "" : pairs.front().a + " vs " + pairs.front().b;
}

// ---------------------------------------------------------------------------------------------

World::Impl::Impl(WorldModelPtr m)
    : model_ptr(std::move(m)),
      wm(*model_ptr),
      model(wm.robot()),
      knowledge(wm.knowledge()),
      kitchen(wm.kitchen()),
      physics(wm.physics()) {
  world.setGravity(btVector3(0, 0, -physics.gravity));
  world.getSolverInfo().m_numIterations = physics.solver_iterations;
  for (const KitchenBody& kb : kitchen.bodies) {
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
    const auto palm = model.find_link(wm.config().arm(arm).palm_link);
    hand_link[a].assign(links.size(), false);
    for (size_t i = 0; i < links.size(); ++i) {
      if (palm && descends_from(model, static_cast<int>(i), *palm)) hand_link[a][i] = true;
      if (links[i].name.rfind(prefix + "_", 0) == 0) arm_of_link[i] = a;
    }
  }
  for (size_t i = 0; i < links.size(); ++i)
    for (const CollisionShape& s : links[i].shapes) {
      std::vector<std::unique_ptr<btCollisionShape>> shapes;
      shapes.push_back(link_shape(s, physics.shape_margin));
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
  for (const ObjectEntry& e : objects)
    if (e.name == name) return e;
  throw InputError(fmt::format("unknown object '{}'", name));
}

void World::Impl::update_robot() {
  // Only the links below a joint that moved are computed again, by the same products as
  // forward_kinematics, so the poses are the same to the bit: an arm's IK candidate moves one
  // arm's dozen links of the 36.
  const std::vector<Link>& links = model.links();
  const bool all = fk_joints.size() != state.joints.size();
  const bool base_moved = all || state.base.x != fk_base.x || state.base.y != fk_base.y ||
                          state.base.yaw != fk_base.yaw;
  link_moved.assign(links.size(), all);
  if (all) {
    fk = model.forward_kinematics(state.joints);
  } else {
    for (size_t i = 1; i < links.size(); ++i) {
      const Joint& j = model.joints()[links[i].parent_joint];
      const double value = model.joint_value(j, state.joints);
      if (!link_moved[j.parent_link] && value == model.joint_value(j, fk_joints)) continue;
      fk[i] = fk[j.parent_link] * j.transform(value);
      link_moved[i] = true;
    }
  }
  fk_joints = state.joints;
  fk_base = state.base;
  const Pose map_T_base = planar_pose(state.base.x, state.base.y, state.base.yaw);
  map_T_link.resize(fk.size());
  for (size_t i = 0; i < fk.size(); ++i)
    if (base_moved || link_moved[i]) map_T_link[i] = map_T_base * fk[i];
  for (auto& b : link_bodies)
    if (base_moved || link_moved[b->link])
      teleport(*b->body, map_T_link[b->link] * b->link_T_shape);
  for (ObjectEntry& e : objects)
    if (e.attachment) {
      const Pose pose =
          map_T_link[model.link_index(e.attachment->link)] * e.attachment->link_T_object;
      teleport(*e.body->body, pose);
    }
  // The broadphase learns the new places lazily: a projection moves the robot thousands of times
  // and only tests pairs directly (contact_distance), which needs no broadphase.
  robot_aabbs_stale = true;
}

void World::Impl::sync_robot_aabbs() const {
  if (!robot_aabbs_stale) return;
  // Only the broadphase's copy of the robot's boxes changes: the world seen from outside does not.
  auto& w = const_cast<btDiscreteDynamicsWorld&>(world);
  for (const auto& b : link_bodies) w.updateSingleAabb(b->body.get());
  for (const ObjectEntry& e : objects)
    if (e.attachment) w.updateSingleAabb(e.body->body.get());
  robot_aabbs_stale = false;
}

void World::Impl::step_once() {
  world.stepSimulation(physics.time_step, 0, physics.time_step);
  robot_aabbs_stale = false;  // a step updates every body's box (Bullet's forceUpdateAllAabbs)
  time += physics.time_step;
  const int n = dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    bool touching = false;
    for (int k = 0; k < m->getNumContacts() && !touching; ++k)
      touching = m->getContactPoint(k).getDistance() < physics.touching;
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
  step_liquid();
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
  const btRigidBody& b = *e.body->body;
  s.pose = from_bt(b.getWorldTransform());
  s.size = e.size;
  s.shape = e.shape;
  s.piece = e.piece;
  s.mass = e.mass;
  if (e.attachment) {
    s.attached_to = e.attachment->link;
    s.link_T_object = e.attachment->link_T_object;
    const int arm = arm_of_link[model.link_index(e.attachment->link)];
    if (arm >= 0) s.held_by = static_cast<Arm>(arm);
  } else {
    s.linear_velocity = from_bt(b.getLinearVelocity());
    s.angular_velocity = from_bt(b.getAngularVelocity());
  }
  return s;
}

BodyBox box_of(const Body& b) {
  BodyBox x{&b, {}, {}};
  b.body->getCollisionShape()->getAabb(b.body->getWorldTransform(), x.lo, x.hi);
  return x;
}

std::optional<double> World::Impl::contact_distance(const Body& a, const Body& b, double margin) {
  return contact_distance(box_of(a), box_of(b), margin);
}

std::optional<double> World::Impl::contact_distance(const BodyBox& a, const BodyBox& b,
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
  const btVector3 m(margin, margin, margin);
  if (!TestAabbAgainstAabb2(a.lo - m, a.hi + m, b.lo, b.hi)) return std::nullopt;
  world.contactPairTest(a.body->body.get(), b.body->body.get(), cb);
  if (cb.distance && *cb.distance < margin) return cb.distance;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------

World::World(WorldModelPtr model) : impl_(std::make_unique<Impl>(std::move(model))) {
  impl_->owner = this;
  impl_->state = start_robot_state();
  impl_->update_robot();
}

World::World(WorldModelPtr model, const WorldState& state) : World(std::move(model)) {
  set_robot_state(state.robot);
  for (const ObjectState& o : state.objects) {
    add_object({o.name, o.type, o.pose, o.size, o.piece, false});
    ObjectEntry& e = impl_->entry(o.name);
    if (!o.attached_to.empty()) {
      attach(o.name, o.attached_to);  // at o.pose exactly; how it is held comes from the state
      e.attachment->link_T_object = o.link_T_object;
    } else {
      e.body->body->setLinearVelocity(to_bt(o.linear_velocity));
      e.body->body->setAngularVelocity(to_bt(o.angular_velocity));
    }
  }
  impl_->time = state.time;
  impl_->liquid_time = state.time;
  impl_->restore_liquid(state.liquid);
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

World World::from_scene(WorldModelPtr model, const Scene& scene) {
  const WorldState state = state_from_scene(*model, scene);
  World w(std::move(model));
  w.set_robot_state(state.robot);
  for (size_t i = 0; i < state.objects.size(); ++i) {
    const ObjectState& o = state.objects[i];
    try {
      w.add_object({o.name, o.type, o.pose, o.size, o.piece});
      if (!o.attached_to.empty()) w.attach(o.name, o.attached_to);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", scene.objects[i].where, e.what()));
    }
  }
  w.impl_->restore_liquid(state.liquid);
  return w;
}

const WorldModel& World::model() const {
  return impl_->wm;
}

const WorldModelPtr& World::model_ptr() const {
  return impl_->model_ptr;
}

WorldState World::state() const {
  WorldState s;
  s.robot = impl_->state;
  for (const ObjectEntry& e : impl_->objects) s.objects.push_back(impl_->state_of(e));
  s.time = impl_->time;
  s.liquid = liquid();
  return s;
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
  e.mass = t.mass_at(e.size);
  if (e.shape == ShapeKind::Ellipsoid) {
    e.piece = spec.piece ? *spec.piece : EllipsoidPiece::of_whole(e.size);
    e.size = e.piece->box();
    e.mass = t.mass_at(*e.piece);
  } else if (spec.piece) {
    throw InputError(
        fmt::format("'{}' is not an ellipsoid and cannot be a piece of one", spec.name));
  }
  if (e.shape == ShapeKind::Container &&
      (2 * t.wall_thickness >= std::min(e.size.x(), e.size.y()) || t.wall_thickness >= e.size.z()))
    throw InputError(fmt::format("container '{}' is too small for its walls", spec.name));
  if (e.shape == ShapeKind::Container)
    if (const std::string problem = spout_problem(e.size, t.wall_thickness, t.spout);
        !problem.empty())
      throw InputError(fmt::format("'{}': {}", spec.name, problem));
  if (e.shape == ShapeKind::Slotted)
    if (const std::string problem = slots_problem(e.size, t.slots, t.wall_thickness);
        !problem.empty())
      throw InputError(fmt::format("'{}': {}", spec.name, problem));
  e.body = m.make_body(BodyKind::Object, e.name, m.object_shapes(e, t), e.mass, spec.pose);
  if (t.rolling_friction) {
    e.body->body->setRollingFriction(*t.rolling_friction);
    e.body->body->setSpinningFriction(*t.rolling_friction);
  }
  auto check = [&](const Body& other) {
    if (auto d = m.contact_distance(*e.body, other, 0.0); d && *d < -m.physics.overlap_tolerance)
      throw InputError(fmt::format("'{}' overlaps '{}' by {:.4f} m", e.name, other.name, -*d));
  };
  if (spec.check_overlaps) {
    for (const auto& b : m.kitchen_bodies) check(*b);
    for (const auto& o : m.objects) check(*o.body);
    for (const auto& b : m.link_bodies) check(*b);
  }
  m.add_entry(std::move(e));
}

void World::Impl::add_entry(ObjectEntry e) {
  world.addRigidBody(e.body->body.get());
  objects.push_back(std::move(e));
  const std::string& name = objects.back().name;
  for (const auto& [a, b] : contacts_off)
    if (a == name || b == name)
      set_ignored(entry(a).body->body.get(), entry(b).body->body.get(), true);
}

void World::Impl::set_ignored(btRigidBody* a, btRigidBody* b, bool ignored) {
  a->setIgnoreCollisionCheck(b, ignored);
  b->setIgnoreCollisionCheck(a, ignored);
}

void World::remove_object(const std::string& name) {
  Impl& m = *impl_;
  ObjectEntry& e = m.entry(name);
  btRigidBody* body = e.body->body.get();
  // No other body may keep a pointer to this one in its list of bodies it passes through.
  for (auto& o : m.objects)
    if (&o != &e) m.set_ignored(body, o.body->body.get(), false);
  m.world.removeRigidBody(body);
  std::erase_if(m.contacts_off, [&](const auto& p) { return p.first == name || p.second == name; });
  m.objects.erase(m.objects.begin() + (&e - m.objects.data()));
  m.wake_all();
}

void World::split_object(const std::string& name, const Vec3& point, const Vec3& normal,
                         const std::string& piece) {
  Impl& m = *impl_;
  const ObjectEntry& e = m.entry(name);
  if (e.shape != ShapeKind::Box && e.shape != ShapeKind::Ellipsoid)
    throw InputError(fmt::format("'{}' is not a box or an ellipsoid and cannot be split", name));
  if (has_object(piece)) throw InputError(fmt::format("duplicate object name '{}'", piece));
  const btRigidBody& body = *e.body->body;
  const ObjectState before = m.state_of(e);
  const Pose pose = cut_pose(before, normal);
  const Vec3 axis = pose.linear().col(0), centre = pose.translation();
  const double along = normal.normalized().dot(axis);
  if (!cuts_across(pose, normal))
    throw InputError(fmt::format("the cut through '{}' does not cross its long axis", name));
  const bool square_to_z = cuts_square_to_z(before, normal);
  const Vec3 size = cut_size(before, normal);
  // The plane meets the x axis at x = cut (object frame); the piece is the part beyond it.
  const double half = size.x() / 2, cut = normal.normalized().dot(point - centre) / along;
  const double piece_length = along > 0 ? half - cut : half + cut;
  const double rest_length = size.x() - piece_length;
  if (piece_length < 1e-3 || rest_length < 1e-3)
    throw InputError(
        fmt::format("the cut through '{}' at {:.4f} m from its centre leaves a part "
                    "thinner than 1 mm",
                    name, cut));
  const double sign = along > 0 ? 1 : -1;
  const Vec3 linear = from_bt(body.getLinearVelocity()),
             angular = from_bt(body.getAngularVelocity());
  const std::string type = e.type;
  // An ellipsoid's parts are its pieces either side of the cut (in its whole's frame); cut
  // square to z, they keep its own axes.
  std::optional<std::pair<EllipsoidPiece, EllipsoidPiece>> pieces;
  if (e.piece)
    pieces = square_to_z ? e.piece->split_at_z(e.piece->centre().z() + cut)
                         : e.piece->split_at(e.piece->middle() + cut);
  Pose parts_pose = pose;
  if (square_to_z) parts_pose.linear() = before.pose.linear();
  // A held object stays held by the part that keeps its name (the part in the hand).
  const std::optional<std::string> held_at =
      e.attachment ? std::optional(e.attachment->link) : std::nullopt;
  // Both parts pass through what the whole passed through (the knife that made the cut).
  std::vector<std::pair<std::string, std::string>> off;
  for (const auto& [a, b] : m.contacts_off)
    if (a == name || b == name) {
      const std::string& other = a == name ? b : a;
      off.emplace_back(std::minmax(name, other));
      off.emplace_back(std::minmax(piece, other));
    }
  remove_object(name);
  m.contacts_off.insert(off.begin(), off.end());
  auto part = [&](const std::string& part_name, double length, double offset, bool beyond) {
    ObjectSpec spec{part_name, type, parts_pose, Vec3(length, size.y(), size.z()), {}, false};
    if (pieces) {
      spec.piece = (sign > 0) == beyond ? pieces->second : pieces->first;
      spec.size = spec.piece->box();
    }
    spec.pose.translation() = centre + sign * offset * axis;
    add_object(spec);
    btRigidBody& b = *m.objects.back().body->body;
    b.setLinearVelocity(to_bt(Vec3(linear + angular.cross(sign * offset * axis))));
    b.setAngularVelocity(to_bt(angular));
  };
  part(name, rest_length, -piece_length / 2, false);
  part(piece, piece_length, rest_length / 2, true);
  if (held_at) attach(name, *held_at);
}

bool World::has_object(const std::string& name) const {
  return std::any_of(impl_->objects.begin(), impl_->objects.end(),
                     [&](const ObjectEntry& e) { return e.name == name; });
}

std::vector<ObjectState> World::objects() const {
  std::vector<ObjectState> out;
  for (const ObjectEntry& e : impl_->objects) out.push_back(impl_->state_of(e));
  fill_supports(impl_->wm, out);
  count_liquid(impl_->wm, liquid(), out);
  return out;
}

ObjectState World::object(const std::string& name) const {
  impl_->entry(name);  // throws naming an unknown object
  for (ObjectState& o : objects())
    if (o.name == name) return o;
  CUTPOUR_ASSERT(false);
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

RobotState World::start_robot_state() const {
  return {model().config().start_base, model().start_joints()};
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
  const double h = m.physics.time_step;
  const long n = static_cast<long>(std::floor(m.carry / h + 1e-9));
  m.carry = std::max(0.0, m.carry - n * h);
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
  const int rest_steps_needed = static_cast<int>(std::lround(0.1 / m.physics.time_step));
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

double World::time_step() const {
  return impl_->physics.time_step;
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
  Impl& m = *impl_;
  m.set_ignored(m.entry(a).body->body.get(), m.entry(b).body->body.get(), !enabled);
  if (enabled)
    m.contacts_off.erase(std::minmax(a, b));
  else
    m.contacts_off.insert(std::minmax(a, b));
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

std::optional<ObjectState> object_below(const std::vector<ObjectState>& objects, const Vec3& p,
                                        const std::string& except) {
  const ObjectState* best = nullptr;
  for (const ObjectState& o : objects) {
    if (o.name == except || o.held_by) continue;
    if (footprint_margin(o, p) >= 0 && top_of(o) <= p.z() && (!best || top_of(o) > top_of(*best)))
      best = &o;
  }
  return best ? std::optional(*best) : std::nullopt;
}

std::optional<ObjectState> standing_in(const std::vector<ObjectState>& objects,
                                       const ObjectState& o, const Pose& pose) {
  const Vec3 half = 0.5 * (pose.linear().cwiseAbs() * o.size);
  const Vec3 bottom = pose.translation() - Vec3(0, 0, half.z());
  for (const ObjectState& u : objects)
    if (u.name != o.name && !u.held_by && u.shape == ShapeKind::Slotted &&
        AABB::from_center_size(Vec3::Zero(), u.size).transformed(u.pose).contains(bottom))
      return u;
  return std::nullopt;
}

TakeUpDistances take_up_distances(const std::vector<ObjectState>& objects, const ObjectState& o,
                                  const Pose& pose, const TakeUpDistances& knowledge) {
  constexpr double kOutBy = 0.03;         // m its lowest point ends above the slot's top
  constexpr double kSlotPregrasp = 0.10;  // m the hand stands back over a slot, at most
  const std::optional<ObjectState> holder = standing_in(objects, o, pose);
  if (!holder) return knowledge;
  const double top =
      AABB::from_center_size(Vec3::Zero(), holder->size).transformed(holder->pose).max.z();
  const double bottom = pose.translation().z() - 0.5 * (pose.linear().cwiseAbs() * o.size).z();
  return {std::min(knowledge.pregrasp, kSlotPregrasp),
          std::max(knowledge.lift, top - bottom + kOutBy)};
}

}  // namespace cutpour
