#pragma once
/// Closed-form inverse kinematics for the PR2's 7-DOF arms.
///
/// The arm is shoulder pan (z), lift (y), upper-arm roll (x), elbow flex (y), then a spherical
/// wrist (forearm roll x, wrist flex y, wrist roll x). With the shoulder pan as the free
/// parameter, the other six joints follow in closed form: the elbow from the shoulder-wrist
/// distance, lift and upper-arm roll from the wrist direction, the wrist from the remaining
/// rotation (x-y-x Euler angles). The pan is searched outward from the seed in small steps;
/// a near miss is refined on a finer grid. Every returned solution is verified by forward
/// kinematics. docs/ik.md has the derivation and the measured numbers.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cutpour/geometry/pose.hpp"
#include "cutpour/robot/robot_model.hpp"

namespace cutpour {

enum class Arm { Left, Right };
/// "left" or "right".
std::string_view arm_name(Arm arm);
/// "l" or "r": the prefix of the arm's link and joint names.
std::string_view arm_prefix(Arm arm);
Arm other_arm(Arm arm);

using ArmJoints = Eigen::Matrix<double, 7, 1>;

struct IkOptions {
  /// Wall-clock budget of one solve. The default is a bound never reached (the pan samples
  /// bound the search), so that what is solved does not depend on the machine's speed or load;
  /// `cutpour bench ik` gives both solvers 5 ms, as TRAC-IK's comparison does.
  double timeout_s = 60;
  /// Optional extra test a solution must pass (e.g. collision-free); the search goes on past
  /// solutions it rejects.
  std::function<bool(const ArmJoints&)> accept;
  double pan_step = 0.01;   ///< search step of the free joint (rad)
  double tolerance = 1e-5;  ///< FK verification of position (m) and rotation (rad)
};

class ArmIk {
 public:
  /// IK of `arm` from torso_lift_link to `tip`, which must be the wrist roll link or a link
  /// fixed to it (palm, tool frame). @throws InputError if the arm is not PR2-like.
  ArmIk(const RobotModel& model, Arm arm, const std::string& tip);

  /// Joint positions of the arm that put the tip at torso_T_tip, or nullopt when no solution
  /// within the joint limits was found in the time budget. Prefers solutions near `seed`.
  /// @throws InputError for a non-finite target or seed.
  std::optional<ArmJoints> solve(const Pose& torso_T_tip, const ArmJoints& seed,
                                 const IkOptions& options = {}) const;

  /// torso_T_tip at the given arm positions.
  Pose forward(const ArmJoints& q) const;
  /// The arm's seven positions taken from / written into a whole-robot vector.
  ArmJoints extract(const JointPositions& q) const;
  void insert(const ArmJoints& arm_q, JointPositions* q) const;
  bool within_limits(const ArmJoints& q, double tolerance = 1e-9) const;

  Arm arm() const { return arm_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }
  const ArmJoints& lower() const { return lower_; }
  const ArmJoints& upper() const { return upper_; }
  /// The shoulder pan axis' origin in torso_lift_link.
  const Vec3& shoulder() const { return shoulder_; }
  /// The farthest the tip can be from the shoulder (the links stretched out), m.
  double reach() const {
    return lift_offset_ + upper_arm_ + forearm_ + wrist_T_tip_.translation().norm();
  }

 private:
  struct Candidate;
  /// Up to two candidates (the upper-arm roll branches) for one pan angle; returns how many.
  int candidates_at(double pan, const Vec3& wrist, const Mat3& rotation, const ArmJoints& seed,
                    Candidate* out) const;
  /// Pan intervals (within the pan limits, sorted) at which the elbow can reach the wrist
  /// centre `w` (relative to the shoulder).
  std::vector<std::pair<double, double>> reachable_pans(const Vec3& w) const;

  Arm arm_;
  std::string base_link_ = "torso_lift_link", tip_link_;
  std::array<int, 7> position_index_{};  // entries in JointPositions
  ArmJoints lower_, upper_;
  std::array<bool, 7> continuous_{};
  Vec3 shoulder_;       // shoulder pan axis origin in the base frame
  double lift_offset_;  // pan axis -> lift axis along x
  double upper_arm_, forearm_;
  Pose wrist_T_tip_;
};

}  // namespace cutpour
