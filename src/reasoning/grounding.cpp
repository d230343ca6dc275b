#include "grounding.hpp"

#include <algorithm>
#include <cmath>

#include "cutpour/knowledge/shapes.hpp"

namespace cutpour::grounding {

double width_across_fingers(const WorldView& w, const ObjectState& o, const Pose& map_T_tool) {
  const std::vector<BoxPart> parts = grip_parts(o.size, w.knowledge().type(o.type).handles);
  const BoxPart& part = part_at(parts, o.pose.inverse() * map_T_tool.translation());
  return width_along(part, o.pose.linear(), map_T_tool.linear().col(1));
}

constexpr double kHandlePitch = 20 * kPi / 180;

std::vector<ObjectGrasp> grasps_of(const WorldView& w, const ObjectState& o, const Pose& base) {
  const ObjectType& type = w.knowledge().type(o.type);
  std::vector<ObjectGrasp> out;
  const std::vector<BoxPart> parts = handle_parts(o.size, type.handles);
  for (size_t i = 0; i < parts.size(); ++i) {
    const Vec3 toward_wall = -type.handles[i].side, along = Vec3::UnitZ().cross(toward_wall);
    const bool fingers_level = along.cwiseAbs().dot(parts[i].extent) <= parts[i].extent.z();
    Mat3 object_R_tool;
    object_R_tool.col(0) = toward_wall;
    object_R_tool.col(1) = fingers_level ? along : Vec3::UnitZ();
    object_R_tool.col(2) = toward_wall.cross(object_R_tool.col(1));
    Pose object_T_tool = Pose::Identity();
    // Level fingers: the hand pitched down as for a container's grasps (the forearm rises clear
    // of the counter); the pads still close across the handle.
    object_T_tool.linear() =
        fingers_level ? Mat3(object_R_tool *
                             Eigen::AngleAxisd(kHandlePitch, Vec3::UnitY()).toRotationMatrix())
                      : object_R_tool;
    object_T_tool.translation() = parts[i].centre;
    out.push_back({type.handles[i].name, o.pose * object_T_tool, true});
  }
  for (const GraspSpec& g : type.manipulation.grasps)
    out.push_back({g.name, grasp_frame(o, type.manipulation, base) * g.pose()});
  return out;
}

Pose base_pose(const WorldView& w) {
  const BasePose& b = w.robot_state().base;
  return planar_pose(b.x, b.y, b.yaw);
}

const Manipulation& manipulation_of(const WorldView& w, const std::string& type) {
  return w.knowledge().type(type).manipulation;
}

Pose turned_over(Pose p) {
  p.linear() = p.linear() * Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix();
  return p;
}

Pose grasp_pose(const GraspSpec& g, bool turned) {
  return turned ? turned_over(g.pose()) : g.pose();
}

Pose grasp_frame(const ObjectState& o, const Manipulation& m, const Pose& base) {
  return m.grasp_in_object_frame ? o.pose : work_frame(o.pose, o.size, base);
}

std::optional<Pose> held_pose(const WorldView& w, Arm arm, const std::string& object) {
  if (held_object(w, arm) != object) return std::nullopt;
  return w.link_pose(w.model().config().arm(arm).tool_frame).inverse() * w.object_pose(object);
}

double max_opening(const WorldView& w) {
  return std::min(w.model().max_gripper_opening(Arm::Left),
                  w.model().max_gripper_opening(Arm::Right));
}

std::vector<Vec3> pad_corners(const Pose& map_T_tool, double width) {
  std::vector<Vec3> corners;
  for (double x : {-kPadLength + kPadReach, kPadReach})
    for (double y : {width / 2, width / 2 + kPadThickness})
      for (double side : {-1.0, 1.0})
        for (double z : {-kPadHalfLength, kPadHalfLength})
          corners.push_back(map_T_tool * Vec3(x, side * y, z));
  return corners;
}

std::vector<Vec3> hand_corners(const WorldView& w, Arm arm, const Pose& map_T_tool, double width) {
  std::vector<Vec3> corners = pad_corners(map_T_tool, width);
  const RobotModel& robot = w.robot_model();
  const Link& tool = robot.links()[robot.link_index(w.model().config().arm(arm).tool_frame)];
  if (tool.parent_joint < 0) return corners;
  const Joint& fixed = robot.joints()[tool.parent_joint];
  const Pose map_T_palm = map_T_tool * fixed.transform(0).inverse();
  for (const CollisionShape& s : robot.links()[fixed.parent_link].shapes) {
    const Vec3 half =
        s.kind == CollisionShape::Kind::Box
            ? Vec3(s.box_size / 2)
            : Vec3(s.radius, s.radius,
                   s.kind == CollisionShape::Kind::Cylinder ? s.length / 2 : s.radius);
    for (int k = 0; k < 8; ++k)
      corners.push_back(map_T_palm * s.origin *
                        Vec3(k & 1 ? half.x() : -half.x(), k & 2 ? half.y() : -half.y(),
                             k & 4 ? half.z() : -half.z()));
  }
  return corners;
}

bool grasp_is_physical(const WorldView& w, const ObjectState& o, const Pose& map_T_tool,
                       const std::string& grasp, Why& why) {
  const double width = width_across_fingers(w, o, map_T_tool);
  if (width > max_opening(w)) {
    why.note(
        FailureKind::DesignatorUnresolvable,
        fmt::format("{} is {} across the fingers of the {} grasp, but the gripper opens only {}",
                    o.name, fmt_m(width), grasp, fmt_m(max_opening(w))));
    return false;
  }
  if (o.held_by) return true;
  const std::vector<Vec3> pads = pad_corners(map_T_tool, width);
  auto refuse = [&](double depth, const std::string& into) {
    why.note(FailureKind::DesignatorUnresolvable,
             fmt::format("the {} grasp of {} would put a finger {} into {}", grasp, o.name,
                         fmt_m(depth), into));
    return false;
  };
  // A counter top over or under a pad corner (a corner beyond the counter's edge is in the air).
  for (const Surface& s : w.model().surfaces()) {
    double lowest = INFINITY;
    for (const Vec3& c : pads)
      if (s.covers(c.x(), c.y())) lowest = std::min(lowest, c.z());
    if (lowest < s.top - 0.001 && lowest > s.top - 0.2) return refuse(s.top - lowest, s.name);
  }
  // An object the grasped one lies on (a knife on a cutting board): a pad corner over its box
  // must not be under its top.
  for (const ObjectState& under : w.objects()) {
    if (under.name == o.name || under.held_by) continue;
    const Vec3 half = 0.5 * (under.pose.linear().cwiseAbs() * under.size);
    const double top = under.pose.translation().z() + half.z();
    if (top > o.pose.translation().z() + 0.001) continue;  // not below the object
    double lowest = INFINITY;
    for (const Vec3& c : pads) {
      const Vec3 local = under.pose.inverse() * c;
      if (std::abs(local.x()) <= under.size.x() / 2 && std::abs(local.y()) <= under.size.y() / 2)
        lowest = std::min(lowest, c.z());
    }
    if (lowest < top - 0.001) return refuse(top - lowest, under.name);
  }
  return true;
}

std::vector<Arm> arms_to_try(const Designator& d, std::string_view key,
                             std::vector<Arm> preferred) {
  if (auto a = d.find_symbol(key)) return {arm_from(*a)};
  return preferred;
}

bool hand_free_for(const WorldView& w, Arm arm, const std::string& object) {
  const auto held = held_object(w, arm);
  return !held || *held == object;
}

std::vector<ObjectState> ground(const Designator& object, const WorldView& w) {
  std::vector<ObjectState> found = matching_objects(object, w);
  if (found.empty())
    throw Failure(FailureKind::ObjectNowhereToBeFound,
                  fmt::format("nothing in the world matches {}", describe(object)));
  return found;
}

double hold_offset(const HoldSpec& hold, const ObjectType& type, double length,
                   std::optional<double> given) {
  // The knowledge's offset is made for the type's own length: scaled to this food's. Given or
  // not, it is kept so that the pads lie on the food; on a round one, whose top falls away
  // toward its rim, half of them may reach past it (they bear down with their inner half, and a
  // small tomato is still held as far from its middle's cut as the knife needs).
  const double nominal = type.size ? std::max(type.size->x(), type.size->y()) : length;
  const double on_food = type.shape == ShapeKind::Ellipsoid ? kPadHalfLength / 2 : kPadHalfLength;
  return std::clamp(given.value_or(hold.offset * length / nominal), 0.0,
                    std::max(0.0, length / 2 - on_food));
}

Pose food_work_frame(const ObjectState& food, const Pose& map_T_base) {
  if (lies_on_its_back(food)) {  // cut across its z, which lies about level
    const Vec3 across = food.pose.linear().col(2);
    return work_frame(cut_pose(food, across), cut_size(food, across), map_T_base, true);
  }
  if (food.piece && food.piece->turns_freely()) {
    // Any horizontal axis can be its x (World::cut_pose): the one facing the robot, so that its
    // halves fall to the robot's left and right, where they are cut again when quartered.
    const Vec3 away = food.pose.translation() - map_T_base.translation();
    Pose facing = food.pose;
    facing.linear() =
        Eigen::AngleAxisd(std::atan2(away.y(), away.x()), Vec3::UnitZ()).toRotationMatrix();
    return work_frame(facing, food.size, map_T_base);
  }
  return work_frame(food.pose, food.size, map_T_base, food.piece && !food.piece->turns_freely());
}

Vec3 food_work_size(const ObjectState& food, const Pose& map_T_work) {
  if (food.piece && food.piece->turns_freely()) return food.size;
  return work_size(food.pose, food.size, map_T_work);
}

Pose hold_pose(const ObjectState& food, const Pose& map_T_work, const Vec3& work_size,
               const HoldSpec& hold, double offset, Arm arm) {
  const double s = side_sign(arm);
  double top = work_size.z() / 2;
  if (food.piece) {  // the top under the pads, along the food's own x
    const Vec3 at = food.pose.inverse() * map_T_work * Vec3(0, s * offset, 0);
    const double x = food.piece->turns_freely() ? at.head<2>().norm() : at.x();
    top = food.piece->top_over(x - kPadHalfLength, x + kPadHalfLength);
  }
  // From above, the fingers across the food. Pressing puts the pads on the top (the hand is
  // kinematic: deeper would shove the food); grasping goes hold.depth below it.
  const Vec3 at(0, s * offset, hold.press ? top + kPadReach : top - hold.depth);
  return map_T_work * frame_from_xz(at, Vec3(0, 0, -1), Vec3(0, s, 0));
}

Pose pose_of(const Value& v) {
  std::vector<double> n;
  for (const Value& x : v.as_list()) n.push_back(x.as_number());
  if (n.size() == 3) return make_pose(Vec3(n[0], n[1], n[2]));
  return make_pose(Vec3(n[0], n[1], n[2]), Quat(n[6], n[3], n[4], n[5]));
}

}  // namespace cutpour::grounding
