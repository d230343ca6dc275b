#pragma once
/// The simulated kitchen world (docs/world.md): the kitchen as static bodies, the objects as
/// dynamic rigid bodies, the robot as kinematic bodies (one per link collision shape), all in
/// one Bullet world (double precision). Frames: everything in `map` unless stated.
///
/// Model and state are apart (docs/concepts.md): a World shares an immutable WorldModel and
/// simulates a WorldState, a copyable value (robot, objects, attachments, time) that it is built
/// from and gives back with state(). "What if" questions are asked of a copy: a World built
/// from state(), or a WorldView of it, never of the live world. A World is an independent
/// value: no global state, so separate worlds can run in separate threads. One World is not
/// thread-safe. It is movable, not copyable.
#include <algorithm>
#include <cmath>
#include <compare>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cutpour/enum_names.hpp"
#include "cutpour/geometry/transform_tree.hpp"
#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/robot/arm_ik.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "cutpour/world/kitchen.hpp"
#include "cutpour/world/scene.hpp"
#include "cutpour/world/world_model.hpp"

namespace cutpour {

/// An object to add: pose of its frame (box centre, x = long side, z = up) in map.
struct ObjectSpec {
  std::string name, type;
  Pose pose = Pose::Identity();
  std::optional<Vec3> size;  ///< overrides the type's size
  /// Shape ellipsoid: which piece of which whole it is (its size is then the piece's box); the
  /// whole ellipsoid of `size` when not given.
  std::optional<EllipsoidPiece> piece = std::nullopt;
  /// Refuse the object where it overlaps a body (off for a state copied from a world: where it
  /// is, it is, a knife in the fingers included).
  bool check_overlaps = true;
};

/// One object: what it is, where, how fast and whether the robot holds it.
struct ObjectState {
  std::string name, type;
  Pose pose = Pose::Identity();  ///< map_T_object
  Vec3 size = Vec3::Zero();      ///< metres, in the object frame
  ShapeKind shape = ShapeKind::Box;
  std::optional<EllipsoidPiece> piece =
      std::nullopt;  ///< shape ellipsoid: the piece of the whole it is
  /// kg: the type's mass scaled by volume (its density), so a slice weighs its share. Derived
  /// from type and size, not state.
  double mass = 0;
  Vec3 linear_velocity = Vec3::Zero();   ///< map, m/s (zero while held)
  Vec3 angular_velocity = Vec3::Zero();  ///< map, rad/s
  /// Derived, not state: ml of the world's liquid in its cavity (containers), else 0 (filled in
  /// by World::objects() and WorldView).
  double liquid_ml = 0;
  std::string attached_to;                ///< robot link holding it, "" if none
  Pose link_T_object = Pose::Identity();  ///< how it is held (when attached)
  std::optional<Arm> held_by;             ///< the arm whose link holds it
  /// Derived, not state: the kitchen body or object it rests on, "" if none (filled in by
  /// World::objects() and WorldView from the poses).
  std::string supported_by;
};

/// A robot part (a link, or an object the robot holds) touching a free object.
struct RobotContact {
  std::string part, object;
  auto operator<=>(const RobotContact&) const = default;
};

struct RobotState {
  BasePose base;
  JointPositions joints;  ///< one entry per actuated joint of the RobotModel
};

/// The world's liquid (docs/fluid.md): equal particles `spacing` apart at rest density.
struct LiquidState {
  double spacing = 0;  ///< m; 0 while there is no liquid
  std::vector<Vec3> positions, velocities;
  double ml_per_particle() const { return spacing * spacing * spacing * 1e6; }
  bool operator==(const LiquidState&) const = default;
};

/// Everything that changes while the robot acts: a value, copied freely, compared bit for bit,
/// written as a scene (to_scene) and read back (the liquid as each container's fill).
struct WorldState {
  RobotState robot;
  std::vector<ObjectState> objects;  ///< in the order they were added
  LiquidState liquid;
  double time = 0;  ///< simulated seconds
  bool operator==(const WorldState& other) const;
};

/// The start state of a scene: its robot pose (else the model's start) and its objects where
/// the scene puts them (on the surface below unless given a height).
/// @throws InputError "scene:line: message" for an unknown or abstract type, a bad size, an
/// object with no surface below or in the air (overlaps are checked when a World is built).
WorldState state_from_scene(const WorldModel& model, const Scene& scene);
/// A scene that state_from_scene() turns back into `state` (poses with full orientations,
/// joints, attachments; velocities and time are not part of a scene). @throws InputError for a
/// piece of a cut ellipsoid (a scene holds whole objects).
Scene to_scene(const WorldState& state, const WorldModel& model);

/// Whether a plane with `normal` crosses an object posed `map_T_object` across its length (its
/// x axis) rather than running along it: only such a plane can split it (World::split_object).
inline bool cuts_across(const Pose& map_T_object, const Vec3& normal) {
  return std::abs(normal.normalized().dot(map_T_object.linear().col(0))) >= 0.1;
}

/// Whether a cut with `normal` splits a piece of a round food square to its own z rather than
/// to its x: a half lying on its side, cut face up, cut again across (EllipsoidPiece, a wedge).
inline bool cuts_square_to_z(const ObjectState& o, const Vec3& normal) {
  if (!o.piece || o.piece->turns_freely()) return false;
  const Vec3 n = normal.normalized();
  return std::abs(n.dot(o.pose.linear().col(2))) > std::abs(n.dot(o.pose.linear().col(0)));
}

/// Whether `o` is a piece of a round food lying on its back, its x within 45 degrees of upright
/// (a half rolled onto its curved side, cut face up, resting on a facet of its hull): cut again
/// across its z, into wedges (cuts_square_to_z).
inline bool lies_on_its_back(const ObjectState& o) {
  return o.piece && !o.piece->turns_freely() && std::abs(o.pose.linear().col(0).z()) >= 0.7;
}

/// The pose a cut with `normal` sees `o` in, x across the cut: its own, but a whole round food
/// of round footprint (EllipsoidPiece::turns_freely) turned about its z so that its x follows
/// the normal (it is cut across whatever way it lies), and a piece cut square to its z
/// (cuts_square_to_z) turned so that that z is x (World::split_object). The object's size in
/// that pose is cut_size().
inline Pose cut_pose(const ObjectState& o, const Vec3& normal) {
  Pose pose = o.pose;
  if (cuts_square_to_z(o, normal)) {  // its z as x, and of its x, the way up as z
    const Eigen::Matrix3d& r = o.pose.linear();
    const double up = r.col(0).z() >= 0 ? 1 : -1;
    pose.linear().col(0) = r.col(2);
    pose.linear().col(1) = -up * r.col(1);
    pose.linear().col(2) = up * r.col(0);
  } else if (o.piece && o.piece->turns_freely()) {
    const Vec3 local = pose.linear().transpose() * normal;
    pose.linear() =
        pose.linear() *
        Eigen::AngleAxisd(std::atan2(local.y(), local.x()), Vec3::UnitZ()).toRotationMatrix();
  }
  return pose;
}

/// The size of `o`'s box in its cut_pose(): its own, x and z swapped for a cut square to z.
inline Vec3 cut_size(const ObjectState& o, const Vec3& normal) {
  return cuts_square_to_z(o, normal) ? Vec3(o.size.z(), o.size.y(), o.size.x()) : o.size;
}

/// The height of the top of an object's box (upright boxes: what rests on it rests there).
inline double top_of(const ObjectState& o) {
  return o.pose.translation().z() + o.size.z() / 2;
}

/// How far inside an object's box `p` lies seen from above, negative beyond its edge.
inline double footprint_margin(const ObjectState& o, const Vec3& p) {
  const Vec3 local = o.pose.inverse() * p;
  return std::min(o.size.x() / 2 - std::abs(local.x()), o.size.y() / 2 - std::abs(local.y()));
}

/// What something put down at `p` comes to rest on when not the work surface: the highest of
/// `objects` (not `except`, not held) whose box top is below `p` and under it seen from above, a
/// cutting board say; none when there is none.
std::optional<ObjectState> object_below(const std::vector<ObjectState>& objects, const Vec3& p,
                                        const std::string& except);

/// The slotted object (a knife block) that `o`, posed `pose`, stands in: the one whose box holds
/// its lowest point; none when it stands in none.
std::optional<ObjectState> standing_in(const std::vector<ObjectState>& objects,
                                       const ObjectState& o, const Pose& pose);

/// How far a hand's pre-grasp stands back along the approach and how high it lifts to take up
/// `o`, posed `pose`: the knowledge's distances, but out of a slotted object it stands in (a knife
/// out of its block) it lifts until its lowest point is 3 cm above that object's top, and it comes
/// from at most 0.1 m back (a long knife's handle stands 1.2 m high in its block: 0.2 m over it
/// the PR2's hand cannot point down). Putting it back moves the same distances.
struct TakeUpDistances {
  double pregrasp = 0, lift = 0;
};
TakeUpDistances take_up_distances(const std::vector<ObjectState>& objects, const ObjectState& o,
                                  const Pose& pose, const TakeUpDistances& knowledge);

/// Read-only questions about a state, answered from the model and the state alone (no physics):
/// what reasoning needs. Link poses are computed once, by forward kinematics.
class WorldView {
 public:
  WorldView(const WorldModel& model, const WorldState& state);

  const WorldModel& model() const { return *model_; }
  const RobotModel& robot_model() const { return model_->robot(); }
  const Knowledge& knowledge() const { return model_->knowledge(); }
  const Kitchen& kitchen() const { return model_->kitchen(); }
  const RobotState& robot_state() const { return state_->robot; }
  std::optional<Surface> surface_below(const Vec3& p) const { return model_->surface_below(p); }
  /// Every object with what it rests on.
  const std::vector<ObjectState>& objects() const { return objects_; }
  bool has_object(const std::string& name) const;
  /// @throws InputError naming the object if unknown.
  const ObjectState& object(const std::string& name) const;
  Pose object_pose(const std::string& name) const { return object(name).pose; }
  /// map_T_link. @throws InputError naming the link if unknown.
  Pose link_pose(const std::string& link) const;

 private:
  const WorldModel* model_;
  const WorldState* state_;
  std::vector<ObjectState> objects_;
  std::vector<Pose> map_T_link_;
};

/// Adds to `liquid` the particles that fill `fraction` (0, 1] of the cavity of `container` at
/// rest (settled for 1 s), PhysicsParams::liquid_spacing apart unless `liquid` has a spacing.
/// @throws InputError naming the object if it is not a container, or the bad fraction.
void fill_container(LiquidState& liquid, const WorldModel& model, const ObjectState& container,
                    double fraction);

/// Sets ObjectState::liquid_ml of the containers among `objects` from where `liquid` is.
void count_liquid(const WorldModel& model, const LiquidState& liquid,
                  std::vector<ObjectState>& objects);
/// The cavity's volume of a container object (ml).
double inner_volume_ml(const WorldModel& model, const ObjectState& container);

/// What `objects` rest on (ObjectState::supported_by), from their boxes and the kitchen's.
void fill_supports(const WorldModel& model, std::vector<ObjectState>& objects);

/// Collision modes of arm motions (FACTS.md section 6, docs/world.md).
enum class CollisionMode {
  AvoidAll,       ///< the robot and what it holds touch nothing
  AllowHand,      ///< the given arm's hand links may touch anything
  AllowAttached,  ///< objects attached to the given arm's hand may touch anything
  AllowAll        ///< nothing is checked
};
inline constexpr auto kCollisionModeNames = enum_names<CollisionMode::AllowAll>({
    {CollisionMode::AvoidAll, "avoid-all"},
    {CollisionMode::AllowHand, "allow-hand"},
    {CollisionMode::AllowAttached, "allow-attached"},
    {CollisionMode::AllowAll, "allow-all"},
});
static_assert(kCollisionModeNames.complete());
inline std::string_view collision_mode_name(CollisionMode value) {
  return kCollisionModeNames.name(value);
}
/// @throws InputError naming the text for an unknown mode ("avoid-all", "allow-hand", ...).
CollisionMode parse_collision_mode(std::string_view text);

struct CollisionPair {
  std::string a;          ///< robot link, or an object held by the robot
  std::string b;          ///< object, kitchen body or (self-collision) robot link
  double distance = 0.0;  ///< signed, metres; negative is penetration
};

struct CollisionReport {
  std::vector<CollisionPair> pairs;  ///< sorted by distance, deepest first
  bool colliding() const { return !pairs.empty(); }
  /// "a vs b" of the deepest pair, or "".
  std::string first() const;
};

struct CollisionOptions {
  /// Bodies closer than this count as colliding (metres).
  double margin = 0.002;
  /// Objects the robot holds may touch the robot's own links (an arm tucked away with them).
  bool held_may_touch_robot = false;
  /// Bodies (objects or kitchen bodies) that the hands and what they hold may touch: the object
  /// a hand grasps, the surface a held object is set down on. The arms touch none of them.
  std::vector<std::string> may_touch;
  /// Only what involves the query's arm: its links, what it holds, and what touches them (the
  /// other arm included). The same pairs as filtering the whole report, without testing the rest.
  bool only_arm = false;
  /// Stop at the first pair found (a yes/no question; the report is not the closest pair).
  bool first_only = false;
};

struct Attachment {
  std::string object, link;
  Pose link_T_object = Pose::Identity();
};

struct PerceptionQuery {
  std::optional<std::string> type;  ///< matches the type and everything below it
  std::optional<std::string> name;
};

struct PerceptionOptions {
  double fov_x_deg = 58.0, fov_y_deg = 45.0;
  double min_visible = 0.9;  ///< fraction of sample points that must be visible
  int samples_per_axis = 5;  ///< sample grid per object axis (5 -> 125 rays)
  double max_range = 5.0;    ///< metres
  std::string camera_frame = "head_camera_optical_frame";
};

struct Detection {
  std::string name, type;
  Pose pose = Pose::Identity();  ///< map_T_object
  Vec3 size = Vec3::Zero();
  double visible_fraction = 0.0;
};

struct HeadAngles {
  double pan = 0.0, tilt = 0.0;
  bool within_limits = true;  ///< false: clamped, the camera does not point at the target
};

class World {
 public:
  /// A world with the kitchen and the robot at the model's start state and no objects.
  explicit World(WorldModelPtr model);
  /// A world simulating `state` (objects added in order, attachments restored).
  /// @throws InputError as add_object() for an object that overlaps a body.
  World(WorldModelPtr model, const WorldState& state);
  /// A world with the scene's robot pose and objects (not settled yet).
  /// @throws InputError "scene:line: message" for an unknown type, an object with no surface
  /// below, in the air or overlapping another body at spawn.
  static World from_scene(WorldModelPtr model, const Scene& scene);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const WorldModel& model() const;
  const WorldModelPtr& model_ptr() const;
  /// The state now: a value to copy, compare, or build another World from.
  WorldState state() const;
  const RobotModel& robot_model() const { return model().robot(); }
  const Knowledge& knowledge() const { return model().knowledge(); }
  const Kitchen& kitchen() const { return model().kitchen(); }
  const std::vector<Surface>& surfaces() const { return model().surfaces(); }
  /// The highest work surface whose top is at or below `point` and whose extents cover it.
  std::optional<Surface> surface_below(const Vec3& p) const { return model().surface_below(p); }

  // Objects --------------------------------------------------------------------------------
  /// Adds a dynamic object. @throws InputError for a duplicate name, an unknown or abstract
  /// type (no size), a non-finite pose, or a body it overlaps by more than 1 mm.
  void add_object(const ObjectSpec& spec);
  /// @throws InputError if unknown.
  void remove_object(const std::string& name);
  /// Cuts a box or an ellipsoid (a piece of one) in two across its x axis where the plane through
  /// `point` with normal `normal` (map) crosses that axis: the part the normal points to becomes a
  /// new object `piece` (same type, its own size and mass, the velocity of that part of the body),
  /// the rest keeps the name. Both keep the object's contacts switched off by
  /// set_contacts_enabled(); a held object stays held by the part that keeps the name.
  /// @throws InputError for an unknown object or one of another shape, a
  /// duplicate `piece` name, a plane parallel to the x axis or one that leaves a part thinner
  /// than 1 mm.
  void split_object(const std::string& name, const Vec3& point, const Vec3& normal,
                    const std::string& piece);
  bool has_object(const std::string& name) const;
  /// Every object, in the order they were added.
  std::vector<ObjectState> objects() const;
  /// @throws InputError naming the object if unknown.
  ObjectState object(const std::string& name) const;
  Pose object_pose(const std::string& name) const;
  // Liquid ---------------------------------------------------------------------------------
  /// Fills `fraction` (0, 1] of the container's cavity with liquid at rest, particles
  /// PhysicsParams::liquid_spacing apart (settled for 1 s in the container as it stands). The
  /// liquid then moves with the containers and rests on the objects and the kitchen.
  /// @throws InputError for an unknown object, one that is not a container, or a bad fraction.
  void add_liquid(const std::string& container, double fraction);
  LiquidState liquid() const;
  /// Particles of the liquid in no container's cavity (spilled, or in the air).
  int liquid_elsewhere() const;

  /// Teleports an object (velocities zeroed). @throws InputError if unknown or attached.
  void set_object_pose(const std::string& name, const Pose& pose);

  // Robot ----------------------------------------------------------------------------------
  /// The model's start state: its base pose, torso height and posture (data/robots/pr2.yaml).
  RobotState start_robot_state() const;
  const RobotState& robot_state() const;
  /// Moves the robot's bodies and every attached object. @throws InputError for a wrong
  /// joint count or non-finite values. Joint positions are clamped into their limits.
  void set_robot_state(const RobotState& state);
  void set_base(const BasePose& base);
  void set_joints(const JointPositions& q);
  /// @throws InputError naming the joint if unknown.
  void set_joint(const std::string& joint, double position);
  /// map_T_link. @throws InputError naming the link if unknown.
  Pose link_pose(const std::string& link) const;
  /// Head pan/tilt that point the camera's optical axis at `target` (map).
  HeadAngles look_at(const Vec3& target) const;
  /// Sets the head joints to look_at(target) and returns them.
  HeadAngles point_head_at(const Vec3& target);

  /// Frames: map (root), base_footprint, every robot link (under its parent link), every
  /// object (under map).
  TransformTree transform_tree() const;

  // Physics --------------------------------------------------------------------------------
  /// Fixed internal step (seconds). Deterministic: the same calls give the same poses.
  /// The model's physics time step (PhysicsParams::time_step).
  double time_step() const;
  /// Advances by `dt` seconds in whole internal steps; the remainder carries to the next call.
  void step(double dt);
  /// Steps until every free object is at rest (0.1 s below 5 mm/s and 0.05 rad/s) or
  /// `max_time` has passed. Returns the simulated time it took.
  double settle(double max_time = 3.0);
  double sim_time() const;
  /// Every pair of a robot part and a free object that touched during a physics step since
  /// the last call, sorted; the journal is emptied.
  std::vector<RobotContact> drain_contacts();
  /// Called after every internal physics step (e.g. to record replay samples); empty to stop.
  void set_step_observer(std::function<void(const World&)> observer);

  // Collisions -----------------------------------------------------------------------------
  /// Contacts of the robot (and what it holds) with objects, the kitchen and the other arm,
  /// filtered by `mode` for `arm`. Links adjacent in the kinematic tree never count.
  /// Not const: the query runs through Bullet's collision world.
  CollisionReport check_collisions(CollisionMode mode, Arm arm,
                                   const CollisionOptions& options = {});

  // Attachments ----------------------------------------------------------------------------
  /// The object keeps its current pose relative to `link`, becomes kinematic and follows it.
  /// @throws InputError for an unknown object or link, or an object already attached.
  void attach(const std::string& object, const std::string& link);
  /// Hands the object back to physics (at rest). @throws InputError if not attached.
  void detach(const std::string& object);
  std::vector<Attachment> attachments() const;
  /// Lets two objects pass through each other (enabled = false) or touch again, in the physics
  /// and in check_collisions(): a knife while its cut is not simulated. @throws InputError
  /// naming an unknown object.
  void set_contacts_enabled(const std::string& a, const std::string& b, bool enabled);

  // Perception -----------------------------------------------------------------------------
  /// The objects matching `query` that are in the camera's field of view and at least
  /// `min_visible` visible, ordered by name. @throws Failure(PerceptionObjectNotFound) if
  /// none; InputError for a type unknown to the knowledge.
  std::vector<Detection> detect(const PerceptionQuery& query,
                                const PerceptionOptions& options = {}) const;
  /// Fraction of the object's sample points visible from the camera (0 .. 1).
  double visible_fraction(const std::string& object, const PerceptionOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cutpour
