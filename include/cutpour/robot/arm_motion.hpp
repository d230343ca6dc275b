#pragma once
/// Cartesian arm motions: the tool frame moves through a sequence of poses in the robot's root
/// frame; between two poses it follows the straight line (position lerp, orientation slerp) in
/// small steps, each solved by IK seeded with the previous step, so joint positions change
/// continuously. Used by the plans' move-arms-in-sequence.
#include <string>
#include <vector>

#include "cutpour/errors.hpp"
#include "cutpour/robot/body_ik.hpp"

namespace cutpour {

struct ArmMotionOptions {
  /// The leg from the start to the first pose: a straight line (true) or a joint-space move
  /// to the IK solution nearest the start (false), for free-space moves from any posture.
  bool first_leg_straight = true;
  double max_step = 0.02;        ///< largest Cartesian step between IK solves (m)
  double max_step_angle = 0.1;   ///< largest rotation step (rad)
  double max_joint_jump = 0.5;   ///< largest change of any arm joint between two steps (rad)
  double max_joint_step = 0.05;  ///< joint-space legs: largest change of any joint per step (rad)
  BodyIkOptions ik;              ///< per step; ik.use_torso lets the motion move the torso
};

/// manipulation-goal-not-reached because the joints would have to jump between two steps of a
/// straight line (the IK's nearest solution is on another branch there).
class JointJump : public Failure {
 public:
  using Failure::Failure;
};

struct ArmMotion {
  std::vector<JointPositions> path;    ///< whole-robot positions, one per step (start excluded)
  std::vector<size_t> waypoint_steps;  ///< index into path where each given pose is reached
};

/// Plans the motion of `arm` from `start` through `root_T_tips` (tool poses in the root frame);
/// legs after the first are always straight lines.
/// @throws Failure manipulation-pose-unreachable naming the waypoint (or the step between two
/// waypoints) that has no IK solution, and JointJump (manipulation-goal-not-reached) when the
/// joints would have to jump (more than max_joint_jump) between two steps. InputError for
/// non-finite input.
ArmMotion plan_arm_motion(const BodyIk& ik, Arm arm, const JointPositions& start,
                          const std::vector<Pose>& root_T_tips,
                          const ArmMotionOptions& options = {});

/// Where a free move of `arm` into `root_T_tip` may end: the IK solution nearest each seed
/// (duplicates dropped, in seed order, each seed's other joints kept), keeping only those from
/// which the tool can go on in straight legs through `root_T_then` (the legs that follow the
/// free move: a grasp and a lift, a placing and a retreat) without a joint jump or a pose out of
/// reach, as `legs` solves them (its accept test says which positions count). When no solution
/// can follow them all solutions are returned, and the legs then fail by name. Empty when no seed
/// gives a solution accepted by `goal_ik`.
std::vector<JointPositions> free_move_goals(const BodyIk& ik, Arm arm,
                                            const std::vector<JointPositions>& seeds,
                                            const Pose& root_T_tip,
                                            const std::vector<Pose>& root_T_then,
                                            const BodyIkOptions& goal_ik,
                                            const ArmMotionOptions& legs);

/// Interpolated pose a fraction t in [0, 1] of the way from a to b (lerp + slerp).
Pose interpolate(const Pose& a, const Pose& b, double t);

}  // namespace cutpour
