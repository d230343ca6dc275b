#pragma once
/// The robot's kinematic model, loaded from URDF with urdfdom. Immutable after loading: joint
/// positions live in a JointPositions vector (one entry per actuated joint) owned by the caller.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

using JointPositions = Eigen::VectorXd;

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Pose origin = Pose::Identity();   ///< parent_link_T_joint at zero position
  Vec3 axis = Vec3::UnitX();        ///< unit axis in the joint frame
  double lower = 0.0, upper = 0.0;  ///< limits (m or rad); +-inf for continuous joints
  double velocity = 0.0;            ///< velocity limit (m/s or rad/s)
  int index = -1;                   ///< entry in JointPositions; -1 for fixed and mimic joints
  int mimic_of = -1;                ///< joint index this one follows, or -1
  double mimic_multiplier = 1.0, mimic_offset = 0.0;

  bool moves() const { return type != JointType::Fixed; }
  /// parent_link_T_child_link at joint position q.
  Pose transform(double q) const;
};

/// A primitive collision shape in its link's frame (URDF conventions: cylinders along z).
struct CollisionShape {
  enum class Kind { Box, Cylinder, Sphere };
  Kind kind = Kind::Box;
  Vec3 box_size = Vec3::Zero();
  double radius = 0.0, length = 0.0;
  Pose origin = Pose::Identity();  ///< link_T_shape
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root
  std::vector<CollisionShape> shapes;
};

class RobotModel {
 public:
  /// @throws InputError naming the file for a missing file or a malformed description.
  static RobotModel from_urdf_file(const std::string& path);
  /// `source` names the text in error messages.
  static RobotModel from_urdf_string(const std::string& xml, const std::string& source = "<urdf>");

  const std::string& name() const { return name_; }
  /// Links in topological order: every link comes after its parent. Link 0 is the root.
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Link& root() const { return links_.front(); }
  /// Number of actuated (independent) joints: the size of a JointPositions vector.
  int dof() const { return static_cast<int>(actuated_.size()); }
  /// The joint (index into joints()) behind JointPositions entry i.
  const Joint& actuated_joint(int i) const { return joints_[actuated_[i]]; }

  /// @throws InputError naming the link / joint if unknown.
  int link_index(const std::string& name) const;
  int joint_index(const std::string& name) const;
  std::optional<int> find_link(const std::string& name) const;
  /// The JointPositions entry of an actuated joint. @throws InputError if unknown or not actuated.
  int position_index(const std::string& joint_name) const;

  /// Every joint at 0, clamped into its limits.
  JointPositions neutral_positions() const;
  /// Midpoint of the limits (0 for continuous joints): the "nominal" seed.
  JointPositions mid_limit_positions() const;
  /// Positions clamped into the limits (continuous joints unchanged).
  JointPositions clamped(const JointPositions& q) const;
  /// True when every position is within limits (plus `tolerance`).
  bool within_limits(const JointPositions& q, double tolerance = 1e-9) const;

  /// The value of any joint (actuated, mimic or fixed = 0) given the positions.
  double joint_value(const Joint& j, const JointPositions& q) const;
  /// root_T_link of every link (indexed like links()). @throws InputError on a wrong size.
  std::vector<Pose> forward_kinematics(const JointPositions& q) const;
  /// root_T_link of one link.
  Pose link_pose(const JointPositions& q, const std::string& link) const;
  /// The joints (indices into joints()) from `base` down to `tip`, in order.
  /// @throws InputError if `tip` is not below `base`.
  std::vector<int> chain(const std::string& base, const std::string& tip) const;
  /// base_T_tip through a chain at the given positions.
  Pose chain_pose(const std::vector<int>& chain, const JointPositions& q) const;

 private:
  void check_size(const JointPositions& q) const;

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> actuated_;  // JointPositions entry -> joint
};

}  // namespace cutpour
