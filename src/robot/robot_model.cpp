#include "cutpour/robot/robot_model.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include "cutpour/errors.hpp"
#include "cutpour/text_file.hpp"

namespace cutpour {
namespace {

/// Collects urdfdom's console messages so that a parse error can be reported in one line.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

urdf::ModelInterfaceSharedPtr parse_with_captured_errors(const std::string& xml,
                                                         std::string* error) {
  static std::mutex console_mutex;  // console_bridge's handler is process-global
  std::lock_guard lock(console_mutex);
  CapturingOutput out;
  console_bridge::useOutputHandler(&out);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    out.first_error = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  *error = out.first_error;
  return model;
}

Pose to_pose(const urdf::Pose& p) {
  return make_pose(Vec3(p.position.x, p.position.y, p.position.z),
                   Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
}

}  // namespace

Pose Joint::transform(double q) const {
  switch (type) {
    case JointType::Fixed:
      return origin;
    case JointType::Prismatic:
      return origin * Eigen::Translation3d(axis * q);
    case JointType::Revolute:
    case JointType::Continuous:
      return origin * Eigen::AngleAxisd(q, axis);
  }
  return origin;
}

RobotModel RobotModel::from_urdf_file(const std::string& path) {
  return from_urdf_string(read_text_file(path, "the robot description"), path);
}

namespace {

/// A collision primitive of the link named `link`; none for a mesh (cutpour collides with
/// primitives only, docs/robot.md). @throws InputError for a bad size or origin.
std::optional<CollisionShape> collision_shape(const urdf::Collision& c, const std::string& link,
                                              const std::string& source) {
  CollisionShape shape;
  shape.origin = to_pose(c.origin);
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      shape.kind = CollisionShape::Kind::Box;
      shape.box_size = Vec3(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      shape.kind = CollisionShape::Kind::Cylinder;
      shape.radius = cy.radius;
      shape.length = cy.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      shape.kind = CollisionShape::Kind::Sphere;
      shape.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    default:
      return std::nullopt;
  }
  if (!shape.origin.matrix().allFinite() || !shape.box_size.allFinite() ||
      !std::isfinite(shape.radius) || !std::isfinite(shape.length) ||
      shape.box_size.minCoeff() < 0 || shape.radius < 0 || shape.length < 0) {
    throw InputError(
        fmt::format("{}: link '{}' has a collision shape with a bad size or origin", source, link));
  }
  return shape;
}

/// The joint `uj` from the link numbered `parent` to the link numbered `child`.
/// @throws InputError for an unsupported type, a zero axis, missing or bad limits or origin.
Joint joint_of(const urdf::Joint& uj, int parent, int child, const std::string& source) {
  Joint j;
  j.name = uj.name;
  j.parent_link = parent;
  j.child_link = child;
  j.origin = to_pose(uj.parent_to_joint_origin_transform);
  j.axis = Vec3(uj.axis.x, uj.axis.y, uj.axis.z);
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
      j.type = JointType::Revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      j.type = JointType::Continuous;
      break;
    case urdf::Joint::PRISMATIC:
      j.type = JointType::Prismatic;
      break;
    case urdf::Joint::FIXED:
      j.type = JointType::Fixed;
      break;
    default:
      throw InputError(
          fmt::format("{}: joint '{}' has an unsupported type (floating/planar)", source, uj.name));
  }
  if (j.moves()) {
    if (!(j.axis.norm() > 1e-9) || !j.axis.allFinite())
      throw InputError(
          fmt::format("{}: joint '{}' has a zero or non-finite axis", source, uj.name));
    j.axis.normalize();
  }
  if (j.type == JointType::Continuous) {
    j.lower = -std::numeric_limits<double>::infinity();
    j.upper = std::numeric_limits<double>::infinity();
  } else if (j.moves()) {
    if (!uj.limits) throw InputError(fmt::format("{}: joint '{}' has no limits", source, uj.name));
    j.lower = uj.limits->lower;
    j.upper = uj.limits->upper;
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper) {
      throw InputError(
          fmt::format("{}: joint '{}' has bad limits [{}, {}]", source, uj.name, j.lower, j.upper));
    }
  }
  if (uj.limits) j.velocity = uj.limits->velocity;
  if (!j.origin.matrix().allFinite())
    throw InputError(fmt::format("{}: joint '{}' has a non-finite origin", source, uj.name));
  return j;
}

}  // namespace

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& source) {
  std::string error;
  const urdf::ModelInterfaceSharedPtr urdf = parse_with_captured_errors(xml, &error);
  if (!urdf) {
    throw InputError(fmt::format("{}: malformed robot description: {}", source,
                                 error.empty() ? "parse failed" : error));
  }
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw InputError(fmt::format("{}: robot description has no root link", source));

  RobotModel model;
  model.name_ = urdf->getName();
  std::unordered_map<std::string, int> link_ids;
  // Breadth-first from the root gives the topological order.
  std::vector<urdf::LinkConstSharedPtr> queue{root};
  for (size_t head = 0; head < queue.size(); ++head) {
    const urdf::LinkConstSharedPtr& ul = queue[head];
    Link link;
    link.name = ul->name;
    for (const urdf::CollisionSharedPtr& c : ul->collision_array) {
      if (!c || !c->geometry) continue;
      if (const std::optional<CollisionShape> shape = collision_shape(*c, ul->name, source))
        link.shapes.push_back(*shape);
    }
    if (ul->parent_joint) {
      const urdf::Joint& uj = *ul->parent_joint;
      const Joint j = joint_of(uj, link_ids.at(uj.parent_link_name),
                               static_cast<int>(model.links_.size()), source);
      link.parent_joint = static_cast<int>(model.joints_.size());
      model.joints_.push_back(j);
    }
    link_ids[link.name] = static_cast<int>(model.links_.size());
    model.links_.push_back(std::move(link));
    for (const urdf::LinkSharedPtr& child : ul->child_links) queue.push_back(child);
  }
  // Actuated joints and mimic references (second pass: mimicked joints may come later).
  for (size_t i = 0; i < model.joints_.size(); ++i) {
    Joint& j = model.joints_[i];
    const urdf::JointConstSharedPtr uj = urdf->getJoint(j.name);
    if (j.moves() && uj->mimic && !uj->mimic->joint_name.empty()) continue;
    if (j.moves()) {
      j.index = static_cast<int>(model.actuated_.size());
      model.actuated_.push_back(static_cast<int>(i));
    }
  }
  for (Joint& j : model.joints_) {
    const urdf::JointConstSharedPtr uj = urdf->getJoint(j.name);
    if (!j.moves() || !uj->mimic || uj->mimic->joint_name.empty()) continue;
    const int master = model.joint_index(uj->mimic->joint_name);
    if (model.joints_[master].index < 0)
      throw InputError(fmt::format("{}: joint '{}' mimics '{}', which is not actuated", source,
                                   j.name, uj->mimic->joint_name));
    j.mimic_of = model.joints_[master].index;
    j.mimic_multiplier = uj->mimic->multiplier;
    j.mimic_offset = uj->mimic->offset;
  }
  return model;
}

std::optional<int> RobotModel::find_link(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

int RobotModel::link_index(const std::string& name) const {
  if (auto i = find_link(name)) return *i;
  throw InputError(fmt::format("robot '{}': unknown link '{}'", name_, name));
}

int RobotModel::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  throw InputError(fmt::format("robot '{}': unknown joint '{}'", name_, name));
}

int RobotModel::position_index(const std::string& joint_name) const {
  const int index = joints_[joint_index(joint_name)].index;
  if (index < 0)
    throw InputError(fmt::format("robot '{}': joint '{}' is not actuated", name_, joint_name));
  return index;
}

JointPositions RobotModel::neutral_positions() const {
  return clamped(JointPositions::Zero(dof()));
}

JointPositions RobotModel::mid_limit_positions() const {
  JointPositions q(dof());
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = actuated_joint(i);
    q[i] = j.type == JointType::Continuous ? 0.0 : (j.lower + j.upper) / 2;
  }
  return q;
}

JointPositions RobotModel::clamped(const JointPositions& q) const {
  check_size(q);
  JointPositions out = q;
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = actuated_joint(i);
    if (j.type != JointType::Continuous) out[i] = std::clamp(q[i], j.lower, j.upper);
  }
  return out;
}

bool RobotModel::within_limits(const JointPositions& q, double tolerance) const {
  check_size(q);
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = actuated_joint(i);
    if (!std::isfinite(q[i])) return false;
    if (j.type != JointType::Continuous &&
        (q[i] < j.lower - tolerance || q[i] > j.upper + tolerance))
      return false;
  }
  return true;
}

double RobotModel::joint_value(const Joint& j, const JointPositions& q) const {
  if (!j.moves()) return 0.0;
  if (j.mimic_of >= 0) return j.mimic_multiplier * q[j.mimic_of] + j.mimic_offset;
  return q[j.index];
}

void RobotModel::check_size(const JointPositions& q) const {
  if (q.size() != dof())
    throw InputError(
        fmt::format("robot '{}': {} joint positions given, {} expected", name_, q.size(), dof()));
}

std::vector<Pose> RobotModel::forward_kinematics(const JointPositions& q) const {
  check_size(q);
  std::vector<Pose> poses(links_.size(), Pose::Identity());
  for (size_t i = 1; i < links_.size(); ++i) {
    const Joint& j = joints_[links_[i].parent_joint];
    poses[i] = poses[j.parent_link] * j.transform(joint_value(j, q));
  }
  return poses;
}

Pose RobotModel::link_pose(const JointPositions& q, const std::string& link) const {
  check_size(q);
  return chain_pose(chain(root().name, link), q);
}

std::vector<int> RobotModel::chain(const std::string& base, const std::string& tip) const {
  const int base_id = link_index(base);
  std::vector<int> reversed;
  for (int l = link_index(tip); l != base_id; l = joints_[links_[l].parent_joint].parent_link) {
    if (links_[l].parent_joint < 0)
      throw InputError(fmt::format("robot '{}': link '{}' is not below '{}'", name_, tip, base));
    reversed.push_back(links_[l].parent_joint);
  }
  return {reversed.rbegin(), reversed.rend()};
}

Pose RobotModel::chain_pose(const std::vector<int>& chain, const JointPositions& q) const {
  Pose p = Pose::Identity();
  for (int ji : chain) p = p * joints_[ji].transform(joint_value(joints_[ji], q));
  return p;
}

}  // namespace cutpour
