#pragma once
/// Whole-robot IK for one arm: the target is given in the robot's root frame (base_footprint),
/// and the torso lift may be used as an extra degree of freedom.
#include <functional>
#include <optional>

#include "cutpour/robot/arm_ik.hpp"
#include "cutpour/robot/robot_model.hpp"

namespace cutpour {

struct BodyIkOptions {
  IkOptions arm;             ///< per arm solve (its timeout is the budget of the whole call)
  bool use_torso = false;    ///< false: keep the seed's torso height
  double torso_step = 0.02;  ///< torso samples outward from the seed's height (m)
  /// Optional extra test on the whole-robot positions of a solution (e.g. collision-free).
  std::function<bool(const JointPositions&)> accept;
};

class BodyIk {
 public:
  /// The analytic solvers of both arms for their tip links (e.g. "l_gripper_tool_frame" and
  /// "r_gripper_tool_frame"). @throws InputError if the model has no PR2-like arms.
  BodyIk(const RobotModel& model, const std::string& left_tip, const std::string& right_tip);

  /// The whole-robot positions (the seed with the arm's seven joints and perhaps the torso
  /// changed) that put the arm's tip at root_T_tip, or nullopt when unreachable.
  /// @throws InputError for non-finite input or a seed of the wrong size.
  std::optional<JointPositions> solve(Arm arm, const Pose& root_T_tip, const JointPositions& seed,
                                      const BodyIkOptions& options = {}) const;

  const ArmIk& arm(Arm a) const { return a == Arm::Left ? left_ : right_; }
  /// root_T_torso_lift_link at the given positions (depends on the torso joint only).
  Pose root_T_torso(const JointPositions& q) const { return model_->chain_pose(to_torso_, q); }
  int torso_index() const { return torso_index_; }

 private:
  const RobotModel* model_;
  ArmIk left_, right_;
  std::vector<int> to_torso_;
  int torso_index_;
};

}  // namespace cutpour
