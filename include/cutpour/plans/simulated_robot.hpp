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

/// Arm motion options for plans: no wall-clock deadline on the IK, whose search is bounded by
/// its samples anyway, so that what a plan does never depends on how busy the machine is.
ArmMotionOptions plan_motion_options();

class SimulatedRobot : public RobotInterface {
 public:
  SimulatedRobot(World& world, EpisodeLog& log);

  void move_arm(Arm arm, const std::vector<Pose>& map_T_tools,
                const ArmMoveRequest& request) override;
  void park_arms(std::optional<Arm> only = std::nullopt) override;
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
  /// The deepest collision of the moving arm (its links and what its hand holds) that `mode`
  /// does not allow, if any, in the world's current state.
  std::optional<CollisionPair> collision(Arm arm, CollisionMode mode) const;
  /// An IK acceptance test: the whole-robot positions leave the arm free of collisions that
  /// `mode` forbids (tried in the world, which is put back). Empty for allow-all.
  std::function<bool(const JointPositions&)> collision_free(Arm arm, CollisionMode mode);

 private:
  /// Sets each position in turn, checking collisions (mode, arm) and stepping the physics by
  /// the time the step takes. @throws Failure manipulation-low-level-failure on a collision.
  void follow(const std::vector<JointPositions>& path, Arm arm, CollisionMode mode,
              const std::string& label);
  /// The first collision along a path, trying it without moving anything for good.
  std::optional<CollisionPair> first_collision(const std::vector<JointPositions>& path, Arm arm,
                                               CollisionMode mode);
  /// Joint positions for a move (free moves try routes until one is collision-free).
  std::vector<JointPositions> plan_route(Arm arm, const std::vector<Pose>& root_T_tips,
                                         const ArmMoveRequest& request, size_t* legs);
  /// Seconds a change of joint positions takes at the velocity limits.
  double duration(const JointPositions& from, const JointPositions& to) const;

  World& world_;
  EpisodeLog& log_;
  BodyIk ik_;
};

}  // namespace cutpour
