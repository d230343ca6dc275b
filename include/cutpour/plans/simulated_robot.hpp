#pragma once
/// The robot interface on the simulated World: arm motions by IK per Cartesian step with the
/// joints set directly and collisions checked at every step, grippers that take hold of what
/// is between their fingers (attachments), torso, head, base and perception. Simulated time
/// advances by how long each motion takes at the joints' velocity limits, and the physics
/// steps along with it.
#include "cutpour/plans/robot_interface.hpp"
#include "cutpour/report/episode_log.hpp"
#include "cutpour/robot/arm_motion.hpp"
#include "cutpour/robot/body_ik.hpp"

namespace cutpour {

/// The parking posture of one arm (7 joints, shoulder pan first): upper arm down at the side,
/// forearm up, gripper pointing forward (docs/plans.md).
ArmJoints park_posture(Arm arm);

class SimulatedRobot : public RobotInterface {
 public:
  SimulatedRobot(World& world, EpisodeLog& log);

  void move_arm(Arm arm, const std::vector<Pose>& map_T_tools, const ArmMoveRequest& request) override;
  void park_arms() override;
  void open_gripper(Arm arm, double opening) override;
  std::string close_gripper(Arm arm, double effort) override;
  void move_torso(double height) override;
  void look_at(const Vec3& point) override;
  void move_base(const Pose& map_T_base) override;
  std::vector<Detection> detect(const PerceptionQuery& query) override;
  void wait(double seconds) override;
  double time() const override { return world_.sim_time(); }

  const BodyIk& ik() const { return ik_; }
  Pose base() const;
  World& world() { return world_; }

 private:
  /// Sets each position in turn, checking collisions (mode, arm) and stepping the physics by
  /// the time the step takes. @throws Failure manipulation-low-level-failure on a collision.
  void follow(const std::vector<JointPositions>& path, Arm arm, CollisionMode mode, const std::string& label);
  /// Seconds a change of joint positions takes at the velocity limits.
  double duration(const JointPositions& from, const JointPositions& to) const;

  World& world_;
  EpisodeLog& log_;
  BodyIk ik_;
};

}  // namespace cutpour
