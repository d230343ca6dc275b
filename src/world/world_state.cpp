// World states: the value, its scene form, and read-only questions about it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/knowledge/shapes.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {
namespace {

bool same(const Pose& a, const Pose& b) {
  return a.matrix() == b.matrix();
}

bool same_object(const ObjectState& a, const ObjectState& b) {
  return a.name == b.name && a.type == b.type && same(a.pose, b.pose) && a.size == b.size &&
         a.shape == b.shape && a.linear_velocity == b.linear_velocity &&
         a.angular_velocity == b.angular_velocity && a.attached_to == b.attached_to &&
         same(a.link_T_object, b.link_T_object) && a.held_by == b.held_by && a.piece == b.piece;
}

/// Half the height of the object's box as it stands in map.
double half_height(const Mat3& map_R_object, const Vec3& size) {
  return (map_R_object.cwiseAbs() * (size / 2)).z();
}

/// The top of what a two-number position puts `o` on: the highest of the kitchen's surfaces
/// below its centre and the objects placed before whose footprint holds all of its own (a food
/// on a board) or, for what is not a container, its centre (a baguette longer than the board lies
/// on it, its ends over the counter; a loaf over a cup is not on the cup but in it, an overlap).
std::optional<double> top_below(const WorldModel& model, const std::vector<ObjectState>& placed,
                                const ObjectState& o) {
  const Vec3 centre = o.pose.translation();
  std::optional<double> top;
  if (const auto surface = model.surface_below({centre.x(), centre.y(), 1e9})) top = surface->top;
  for (const ObjectState& under : placed) {
    const auto holds = [&](const Vec3& corner) {
      const Vec3 local = under.pose.inverse() * (o.pose * corner);
      return std::abs(local.x()) <= under.size.x() / 2 && std::abs(local.y()) <= under.size.y() / 2;
    };
    bool all = !under.held_by;
    for (int k = 0; k < 8 && all; ++k)
      all = holds(
          Vec3(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5).cwiseProduct(o.size));
    const bool centre_on =
        !under.held_by && under.shape != ShapeKind::Container && holds(Vec3::Zero());
    if (all || centre_on)
      top = std::max(top.value_or(-INFINITY),
                     under.pose.translation().z() + half_height(under.pose.linear(), under.size));
  }
  return top;
}

Pose map_T_base(const BasePose& b) {
  return planar_pose(b.x, b.y, b.yaw);
}

/// How deep the box of `size` at `pose` reaches into `box`: the least overlap of the two
/// boxes' projections on their 15 separating axes (<= 0: apart).
double box_overlap(const Pose& pose, const Vec3& size, const AABB& box) {
  const Mat3 r = pose.linear();
  const Vec3 d = pose.translation() - box.center();
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(Vec3::Unit(i));
    axes.push_back(r.col(i));
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = Vec3::Unit(i).cross(r.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  double least = std::numeric_limits<double>::infinity();
  for (const Vec3& n : axes) {
    const double reach = (r.transpose() * n).cwiseAbs().dot(size / 2) +
                         n.cwiseAbs().dot(box.half_extents()) - std::abs(n.dot(d));
    least = std::min(least, reach);
  }
  return least;
}

/// Refuses a robot that starts inside a kitchen body (its base in a counter, an arm in a wall):
/// no box of its links, nor the box inside any of its cylinders and spheres, may reach more
/// than the overlap tolerance into a body. `where` names the scene's robot entry.
void require_robot_clear(const WorldModel& model, const RobotState& robot,
                         const std::vector<Pose>& fk, const std::string& where) {
  const Pose base = map_T_base(robot.base);
  const std::vector<Link>& links = model.robot().links();
  for (std::size_t i = 0; i < links.size(); ++i)
    for (const CollisionShape& s : links[i].shapes) {
      Vec3 size = s.box_size;
      if (s.kind == CollisionShape::Kind::Cylinder)
        size = Vec3(M_SQRT2 * s.radius, M_SQRT2 * s.radius, s.length);
      if (s.kind == CollisionShape::Kind::Sphere)
        size = Vec3::Constant(2 * s.radius / std::sqrt(3));
      const Pose pose = base * fk[i] * s.origin;
      for (const KitchenBody& kb : model.kitchen().bodies) {
        const double depth = box_overlap(pose, size, kb.box);
        if (depth > model.physics().overlap_tolerance)
          throw InputError(fmt::format(
              "{}: the robot at (x {}, y {}, yaw {}) is inside kitchen body '{}': its {} reaches "
              "{:.3f} m into it",
              where, robot.base.x, robot.base.y, robot.base.yaw, kb.name, links[i].name, depth));
      }
    }
}

}  // namespace

bool WorldState::operator==(const WorldState& other) const {
  if (robot.base.x != other.robot.base.x || robot.base.y != other.robot.base.y ||
      robot.base.yaw != other.robot.base.yaw || robot.joints.size() != other.robot.joints.size() ||
      robot.joints != other.robot.joints || time != other.time ||
      objects.size() != other.objects.size() || !(liquid == other.liquid))
    return false;
  for (size_t i = 0; i < objects.size(); ++i)
    if (!same_object(objects[i], other.objects[i])) return false;
  return true;
}

void fill_supports(const WorldModel& model, std::vector<ObjectState>& objects) {
  const double tolerance = model.physics().support_tolerance;
  std::vector<AABB> boxes;
  for (const ObjectState& o : objects) {
    boxes.push_back(AABB::from_center_size(Vec3::Zero(), o.size).transformed(o.pose));
    if (o.piece) {  // a round piece turned over: what bounds its surface, not its box
      boxes.back() = {Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
      for (const Vec3& p : o.piece->hull()) {
        boxes.back().min = boxes.back().min.cwiseMin(o.pose * p);
        boxes.back().max = boxes.back().max.cwiseMax(o.pose * p);
      }
    }
  }
  for (size_t i = 0; i < objects.size(); ++i) {
    ObjectState& o = objects[i];
    o.supported_by.clear();
    if (!o.attached_to.empty()) continue;
    const AABB& box = boxes[i];
    const Vec3 c = box.center();
    double best = tolerance;
    auto consider = [&](const std::string& name, const AABB& below) {
      const double gap = std::abs(box.min.z() - below.max.z());
      const bool under = c.x() >= below.min.x() && c.x() <= below.max.x() &&
                         c.y() >= below.min.y() && c.y() <= below.max.y();
      if (under && gap < best) {
        best = gap;
        o.supported_by = name;
      }
    };
    for (const KitchenBody& kb : model.kitchen().bodies) consider(kb.name, kb.box);
    for (size_t j = 0; j < objects.size(); ++j)
      if (j != i && objects[j].attached_to.empty()) consider(objects[j].name, boxes[j]);
    // Standing in a slot (a knife in its block): the slotted body holds it.
    for (size_t j = 0; j < objects.size(); ++j)
      if (j != i && objects[j].attached_to.empty() && objects[j].shape == ShapeKind::Slotted &&
          boxes[j].contains(Vec3(c.x(), c.y(), box.min.z())))
        o.supported_by = objects[j].name;
  }
}

namespace {

/// The pose of `o` standing in a free slot of `holder` (an object before it), its tip on the
/// slot's floor, its length (x) pointing down and its width (y) along the slot: of the free
/// slots its thickness fits (with 1 mm either side) and its width (2 mm), the deepest that leaves
/// at least 30 % of its length above the top. The slot is marked taken.
Pose in_a_slot(const WorldModel& model, const std::vector<ObjectState>& before,
               const ObjectState& o, const std::string& holder, std::set<size_t>& taken) {
  const auto h = std::find_if(before.begin(), before.end(),
                              [&](const ObjectState& b) { return b.name == holder; });
  if (h == before.end())
    throw InputError(
        fmt::format("'{}' is in '{}', which is not an object listed before it", o.name, holder));
  const ObjectType& t = model.knowledge().type(h->type);
  if (h->shape != ShapeKind::Slotted)
    throw InputError(fmt::format("'{}' is in '{}', which has no slots ({} is {})", o.name, holder,
                                 h->type, shape_name(h->shape)));
  std::optional<size_t> best;
  for (size_t i = 0; i < t.slots.size(); ++i) {
    const Slot& slot = t.slots[i];
    const bool fits = o.size.z() + 0.002 <= slot.width &&
                      o.size.y() + 0.002 <= slot_length(h->size, t.wall_thickness) &&
                      slot.depth <= 0.7 * o.size.x();
    if (!taken.count(i) && fits && (!best || slot.depth > t.slots[*best].depth)) best = i;
  }
  if (!best)
    throw InputError(
        fmt::format("'{}' ({} x {} x {} m) fits no free slot of '{}' ({} slots, {} taken)", o.name,
                    o.size.x(), o.size.y(), o.size.z(), holder, t.slots.size(), taken.size()));
  taken.insert(*best);
  // Its x down, its y along the slot, its z across it toward the block's -x (the front): a top
  // pinch (along -z) comes from there.
  Mat3 standing;
  standing.col(0) = -Vec3::UnitZ();
  standing.col(1) = -Vec3::UnitY();
  standing.col(2) = -Vec3::UnitX();
  const Vec3 floor = slot_floor(h->size, t.slots, *best);
  return h->pose * make_pose(floor + Vec3(0, 0, o.size.x() / 2), Quat(standing));
}

}  // namespace

WorldState state_from_scene(const WorldModel& model, const Scene& scene) {
  const RobotModel& robot = model.robot();
  WorldState s;
  s.robot = {model.config().start_base, model.start_joints()};
  if (scene.base) s.robot.base = *scene.base;
  if (scene.torso) s.robot.joints[robot.position_index(model.config().torso_joint)] = *scene.torso;
  const std::string robot_where = !scene.robot_where.empty() ? scene.robot_where
                                  : scene.source.empty()     ? std::string("scene")
                                                             : scene.source + " (the start pose)";
  for (const auto& [joint, value] : scene.joints) {
    try {
      s.robot.joints[robot.position_index(joint)] = value;
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: robot joints: {}", robot_where, e.what()));
    }
  }
  s.robot.joints = robot.clamped(s.robot.joints);
  const std::vector<Pose> fk = robot.forward_kinematics(s.robot.joints);
  require_robot_clear(model, s.robot, fk, robot_where);
  std::map<std::string, std::set<size_t>> slots_taken;  // per slotted object
  for (const SceneObject& o : scene.objects) {
    try {
      for (const KitchenBody& kb : model.kitchen().bodies)
        if (kb.name == o.name)
          throw InputError(fmt::format("object name '{}' is the name of a kitchen body", o.name));
      const ObjectType& type = model.knowledge().type(o.type);
      if (!type.size && !o.size)
        throw InputError(
            fmt::format("type '{}' of '{}' has no size (an abstract type)", o.type, o.name));
      ObjectState obj;
      obj.name = o.name;
      obj.type = o.type;
      obj.size = o.size ? *o.size : *type.size;
      obj.shape = type.shape;
      if (const std::string problem = shape_size_problem(obj.shape, obj.size); !problem.empty())
        throw InputError(fmt::format("size of '{}' ({}): {}", o.name, o.type, problem));
      obj.mass = type.mass_at(obj.size);
      if (obj.shape == ShapeKind::Ellipsoid) obj.piece = EllipsoidPiece::of_whole(obj.size);
      obj.pose = o.orientation ? make_pose(Vec3(o.x, o.y, 0), *o.orientation)
                               : planar_pose(o.x, o.y, o.yaw);
      const double half = half_height(obj.pose.linear(), obj.size);
      const auto surface = model.surface_below({o.x, o.y, 1e9});
      if (!o.in.empty()) {
        obj.pose = in_a_slot(model, s.objects, obj, o.in, slots_taken[o.in]);
      } else if (o.z) {
        if (!surface && o.held_by.empty() && *o.z - half > model.physics().support_tolerance)
          throw InputError(fmt::format("'{}' at ({}, {}, {}) is in the air above no surface",
                                       o.name, o.x, o.y, *o.z));
        obj.pose.translation().z() = *o.z;
      } else {
        const std::optional<double> top = top_below(model, s.objects, obj);
        if (!top)
          throw InputError(
              fmt::format("'{}' at ({}, {}) has no surface below it", o.name, o.x, o.y));
        obj.pose.translation().z() = *top + half;
      }
      if (!o.held_by.empty()) {
        const Arm arm = o.held_by == "left" ? Arm::Left : Arm::Right;
        obj.attached_to = model.config().arm(arm).tool_frame;
        obj.held_by = arm;
        const Pose map_T_link = map_T_base(s.robot.base) * fk[robot.link_index(obj.attached_to)];
        obj.link_T_object = map_T_link.inverse() * obj.pose;
      }
      s.objects.push_back(obj);
      const Manipulation& m = type.manipulation;
      const double fill = o.fill.value_or(m.pour && m.pour->from ? m.pour->fill : 0.0);
      if (fill > 0) fill_container(s.liquid, model, obj, fill);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", o.where, e.what()));
    }
  }
  return s;
}

Scene to_scene(const WorldState& state, const WorldModel& model) {
  Scene scene;
  scene.base = state.robot.base;
  const RobotModel& robot = model.robot();
  for (int i = 0; i < robot.dof(); ++i)
    scene.joints[robot.actuated_joint(i).name] = state.robot.joints[i];
  for (const ObjectState& o : state.objects) {
    SceneObject so;
    so.name = o.name;
    so.type = o.type;
    so.x = o.pose.translation().x();
    so.y = o.pose.translation().y();
    so.z = o.pose.translation().z();
    so.orientation = Quat(o.pose.linear());
    so.size = o.size;
    if (o.piece && *o.piece != EllipsoidPiece::of_whole(o.piece->whole))
      throw InputError(
          fmt::format("'{}' is a piece of a cut {}, which a scene cannot hold", o.name, o.type));
    if (o.held_by) so.held_by = std::string(arm_name(*o.held_by));
    scene.objects.push_back(so);
  }
  std::vector<ObjectState> objects = state.objects;
  count_liquid(model, state.liquid, objects);
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].shape == ShapeKind::Container)
      scene.objects[i].fill = objects[i].liquid_ml / inner_volume_ml(model, objects[i]);
  return scene;
}

WorldView::WorldView(const WorldModel& model, const WorldState& state)
    : model_(&model), state_(&state), objects_(state.objects) {
  const std::vector<Pose> fk = model.robot().forward_kinematics(state.robot.joints);
  const Pose base = map_T_base(state.robot.base);
  for (const Pose& p : fk) map_T_link_.push_back(base * p);
  fill_supports(model, objects_);
  count_liquid(model, state.liquid, objects_);
}

bool WorldView::has_object(const std::string& name) const {
  return std::any_of(objects_.begin(), objects_.end(),
                     [&](const ObjectState& o) { return o.name == name; });
}

const ObjectState& WorldView::object(const std::string& name) const {
  for (const ObjectState& o : objects_)
    if (o.name == name) return o;
  throw InputError(fmt::format("unknown object '{}'", name));
}

Pose WorldView::link_pose(const std::string& link) const {
  return map_T_link_[model_->robot().link_index(link)];
}

}  // namespace cutpour
