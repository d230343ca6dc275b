#include "cutpour/robot/arm_motion.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

Pose interpolate(const Pose& a, const Pose& b, double t) {
  Pose p = Pose::Identity();
  p.translation() = (1 - t) * a.translation() + t * b.translation();
  p.linear() = Quat(a.linear()).slerp(t, Quat(b.linear())).toRotationMatrix();
  return p;
}

ArmMotion plan_arm_motion(const BodyIk& ik, Arm arm, const JointPositions& start,
                          const std::vector<Pose>& root_T_tips, const ArmMotionOptions& options) {
  if (!(options.max_step > 0) || !(options.max_step_angle > 0) || !(options.max_joint_jump > 0) ||
      !(options.max_joint_step > 0))
    throw InputError("arm motion: step sizes and the joint jump limit must be positive");
  const ArmIk& arm_ik = ik.arm(arm);
  ArmMotion motion;
  JointPositions current = start;
  Pose from = ik.root_T_torso(start) * arm_ik.forward(arm_ik.extract(start));
  for (size_t w = 0; w < root_T_tips.size(); ++w) {
    const Pose& to = root_T_tips[w];
    require_finite(to, fmt::format("arm motion waypoint {}", w));
    if (w == 0 && !options.first_leg_straight) {
      const std::optional<JointPositions> goal = ik.solve(arm, to, current, options.ik);
      if (!goal)
        throw Failure(
            FailureKind::ManipulationPoseUnreachable,
            fmt::format("{} arm cannot reach waypoint 0 {}", arm_name(arm), to_string(to)));
      const double span = (*goal - current).cwiseAbs().maxCoeff();
      const int steps = std::max(1, static_cast<int>(std::ceil(span / options.max_joint_step)));
      for (int s = 1; s <= steps; ++s)
        motion.path.push_back(current + (*goal - current) * (double(s) / steps));
      current = *goal;
      motion.waypoint_steps.push_back(motion.path.size() - 1);
      from = to;
      continue;
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(
                                      translation_distance(from, to) / options.max_step,
                                      rotation_distance(from, to) / options.max_step_angle))));
    for (int s = 1; s <= steps; ++s) {
      const std::optional<JointPositions> q =
          ik.solve(arm, interpolate(from, to, double(s) / steps), current, options.ik);
      if (!q) {
        throw Failure(
            FailureKind::ManipulationPoseUnreachable,
            s == steps
                ? fmt::format("{} arm cannot reach waypoint {} {}", arm_name(arm), w, to_string(to))
                : fmt::format(
                      "{} arm cannot move in a straight line to waypoint {} {} (step {}/{})",
                      arm_name(arm), w, to_string(to), s, steps));
      }
      const double jump = (arm_ik.extract(*q) - arm_ik.extract(current)).cwiseAbs().maxCoeff();
      if (jump > options.max_joint_jump) {
        throw JointJump(FailureKind::ManipulationGoalNotReached,
                        fmt::format("{} arm joints would jump {:.2f} rad on the way to waypoint {}",
                                    arm_name(arm), jump, w));
      }
      current = *q;
      motion.path.push_back(current);
    }
    motion.waypoint_steps.push_back(motion.path.size() - 1);
    from = to;
  }
  return motion;
}

std::vector<JointPositions> free_move_goals(const BodyIk& ik, Arm arm,
                                            const std::vector<JointPositions>& seeds,
                                            const Pose& root_T_tip,
                                            const std::vector<Pose>& root_T_then,
                                            const BodyIkOptions& goal_ik,
                                            const ArmMotionOptions& legs) {
  std::vector<JointPositions> goals, followable;
  ArmMotionOptions straight = legs;
  straight.first_leg_straight = true;
  const auto consider = [&](const JointPositions& seed) {
    const std::optional<JointPositions> goal = ik.solve(arm, root_T_tip, seed, goal_ik);
    if (!goal || std::any_of(goals.begin(), goals.end(), [&](const JointPositions& g) {
          return (g - *goal).cwiseAbs().maxCoeff() < 1e-6;
        }))
      return;
    goals.push_back(*goal);
    if (root_T_then.empty()) return;
    try {
      plan_arm_motion(ik, arm, *goal, root_T_then, straight);
      followable.push_back(*goal);
    } catch (const Failure&) {
    }
  };
  for (const JointPositions& seed : seeds) consider(seed);
  if (root_T_then.empty()) return goals;
  if (followable.empty() && !seeds.empty()) {
    // The arm's other postures at the same pose: the redundancy (shoulder pan) and the upper
    // arm's roll across their ranges.
    const ArmIk& a = ik.arm(arm);
    const ArmJoints lo = a.lower(), hi = a.upper();
    for (int i = 0; i < 8 && followable.empty(); ++i)
      for (const double roll : {0.25, 0.75}) {
        ArmJoints q = a.extract(seeds.front());
        q[0] = lo[0] + (hi[0] - lo[0]) * (i + 0.5) / 8;
        q[2] = lo[2] + (hi[2] - lo[2]) * roll;
        JointPositions seed = seeds.front();
        a.insert(q, &seed);
        consider(seed);
      }
  }
  return followable.empty() ? goals : followable;
}

}  // namespace cutpour
