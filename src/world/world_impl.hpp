#pragma once
// World internals shared by world.cpp, world_collision.cpp and world_perception.cpp.
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "cutpour/fluid/fluid.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

btTransform to_bt(const Pose& p);
Pose from_bt(const btTransform& t);
inline btVector3 to_bt(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
inline Vec3 from_bt(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

enum class BodyKind { Kitchen, Object, RobotLink };

/// One Bullet body with its shapes; the user pointer of the body points at this.
struct Body {
  BodyKind kind = BodyKind::Kitchen;
  std::string name;  ///< kitchen body, object or link name
  int link = -1;     ///< RobotLink: index into RobotModel::links()
  Pose link_T_shape = Pose::Identity();
  bool attached = false;                                  ///< Object: held by the robot
  std::vector<std::unique_ptr<btCollisionShape>> shapes;  ///< the root shape first
  std::unique_ptr<btRigidBody> body;
};

/// A body with its axis-aligned box where it is now.
struct BodyBox {
  const Body* body;
  btVector3 lo, hi;
};
BodyBox box_of(const Body& b);

struct ObjectEntry {
  std::string name, type;
  Vec3 size = Vec3::Zero();
  ShapeKind shape = ShapeKind::Box;
  std::optional<EllipsoidPiece> piece;  ///< shape ellipsoid
  double mass = 0.2;
  std::unique_ptr<Body> body;
  std::optional<Attachment> attachment;
};

struct World::Impl {
  explicit Impl(WorldModelPtr m);
  ~Impl();

  WorldModelPtr model_ptr;
  const WorldModel& wm;  ///< *model_ptr
  const RobotModel& model;
  const Knowledge& knowledge;
  const Kitchen& kitchen;
  const PhysicsParams& physics;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<Body>> kitchen_bodies;
  std::vector<std::unique_ptr<Body>> link_bodies;
  std::vector<ObjectEntry> objects;
  std::vector<bool> hand_link[2];  ///< per Arm: link index -> is in that arm's hand
  std::vector<int> arm_of_link;    ///< link index -> 0 left, 1 right, -1 neither

  std::set<RobotContact> contacts;  ///< journal of drain_contacts()
  /// Object pairs that pass through each other (set_contacts_enabled), names in order.
  std::set<std::pair<std::string, std::string>> contacts_off;
  std::function<void(const World&)> observer;
  const World* owner = nullptr;

  LiquidState liquid;                           ///< its particles (spacing 0: none)
  std::unique_ptr<fluid::Fluid> liquid_solver;  ///< steps them (kept for its buffers)
  double liquid_time = 0;                       ///< sim time of the liquid's last step
  std::map<std::string, Pose> liquid_poses;     ///< the objects' poses at that step

  RobotState state;
  std::vector<Pose> map_T_link;
  std::vector<Pose> fk;          ///< root_T_link of every link for fk_joints
  JointPositions fk_joints;      ///< the joints fk and map_T_link are of (empty: none yet)
  BasePose fk_base;              ///< the base map_T_link is of
  std::vector<bool> link_moved;  ///< scratch of update_robot()
  double time = 0.0, carry = 0.0;

  ObjectEntry& entry(const std::string& name);
  /// Adds the entry's body to the physics, with its contacts_off pairs.
  void add_entry(ObjectEntry e);
  void set_ignored(btRigidBody* a, btRigidBody* b, bool ignored);
  const ObjectEntry& entry(const std::string& name) const;
  /// The bodies' shapes and masses built from the model's physics parameters.
  std::unique_ptr<Body> make_body(BodyKind kind, std::string name,
                                  std::vector<std::unique_ptr<btCollisionShape>> shapes,
                                  double mass, const Pose& pose) const;
  std::unique_ptr<btCollisionShape> box_shape(const Vec3& size) const;
  /// The collision shapes of an object; shapes[0] is the root.
  std::vector<std::unique_ptr<btCollisionShape>> object_shapes(const ObjectEntry& e,
                                                               const ObjectType& type) const;
  /// Moves robot bodies and attached objects to `state` (teleport: no velocity imparted).
  void update_robot();
  /// Brings the broadphase's boxes of the robot's bodies up to date (before a step or a ray).
  void sync_robot_aabbs() const;
  mutable bool robot_aabbs_stale = true;
  void wake_all();
  /// One physics step; robot contacts go to the journal.
  void step_once();
  /// Steps the liquid when PhysicsParams::liquid_step has passed, the objects and kitchen
  /// bodies near it as colliders moving from their poses at its last step; at rest it sleeps.
  void step_liquid();
  /// Per object: where it was when the liquid last saw it move, where it is, whether it moved.
  struct BodyMotion {
    std::vector<Pose> start, end;
    std::vector<bool> moved;
  };
  BodyMotion liquid_body_motion() const;
  /// The particles of the islands that step (not at rest, or near a body that moved), and the
  /// objects and kitchen bodies near them.
  struct ActiveLiquid {
    std::vector<int> particles;
    std::vector<bool> objects, kitchen;
  };
  ActiveLiquid active_liquid(const BodyMotion& bodies) const;
  /// Steps the active particles by `dt`, colliding with the bodies near them.
  void step_active_liquid(const ActiveLiquid& active, const BodyMotion& bodies, double dt);
  void restore_liquid(const LiquidState& s);
  /// Every container object, where it is now.
  std::vector<fluid::PlacedContainer> containers() const;
  /// The entry's state, without supported_by (fill_supports does that for all at once).
  ObjectState state_of(const ObjectEntry& e) const;
  /// Signed distance of the closest contact between two bodies, if within `margin`.
  std::optional<double> contact_distance(const Body& a, const Body& b, double margin);
  /// The same with the bodies' boxes computed beforehand (a query tests each body many times).
  std::optional<double> contact_distance(const BodyBox& a, const BodyBox& b, double margin);
};

/// Places `body` at `pose` and zeroes its velocities; the next step sees no motion.
void teleport(btRigidBody& body, const Pose& pose);

}  // namespace cutpour
