#pragma once
/// The robot interface ("process modules" in CRAM): what plans may ask of a robot. The
/// simulation implements it on the World (SimulatedRobot); a real robot could implement it
/// later without touching the plans. Every call either does what it says or throws a Failure.
#include <optional>
#include <string>
#include <vector>

#include "cutpour/geometry/pose.hpp"
#include "cutpour/robot/arm_ik.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

struct ArmMoveRequest {
  std::string label;  ///< e.g. "slice-down", for the log
  CollisionMode collision = CollisionMode::AvoidAll;
  bool straight = true;  ///< straight line from where the tool is now
  /// Objects or kitchen bodies the arm and what it holds may touch in this motion (the object
  /// grasped, the surface a held object is set down on); everything else is avoided as `collision`
  /// says.
  std::vector<std::string> may_touch;
  /// Seconds the move takes at least, at an even pace and without speeding up or slowing down
  /// (a caller that moves on at once, as the pour's flow control does); 0: at the robot's own
  /// limits, from rest to rest.
  double pace = 0;
  /// Map poses the tool goes on to in straight legs after a free move (its grasp and lift, its
  /// placing and retreat): the free move ends on an IK solution from which they can be followed.
  std::vector<Pose> then{};
  /// A straight motion whose joints would jump on the way is made a free move instead (motions
  /// away from the work, the retract and the retreat, where the line itself does not matter).
  bool free_if_jump = false;
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  /// Moves the arm's tool frame through `map_T_tools`. @throws Failure
  /// manipulation-pose-unreachable, manipulation-goal-not-reached, manipulation-low-level-failure
  /// (a collision the mode does not allow; the arm stops before it).
  virtual void move_arm(Arm arm, const std::vector<Pose>& map_T_tools,
                        const ArmMoveRequest& request) = 0;
  /// Moves both arms together, pose by pose: the k-th poses of the two lists are reached at the
  /// same time (an arm whose list is shorter stays at its last pose). Straight legs only.
  /// @throws Failure as move_arm.
  virtual void move_arms(const std::vector<Pose>& left, const std::vector<Pose>& right,
                         const ArmMoveRequest& request) = 0;
  /// Moves one arm, or both, to the parking posture without touching anything (first up
  /// from where the hand is, when the direct way collides). @throws Failure
  /// manipulation-low-level-failure when every route collides.
  virtual void park_arms(std::optional<Arm> only = std::nullopt) = 0;
  /// Opens the gripper to `opening` (m); what it held is let go.
  virtual void open_gripper(Arm arm, double opening) = 0;
  /// Closes the gripper with `effort` until it holds something; returns the object's name.
  /// @throws Failure gripper-closed-completely when nothing is between the fingers.
  virtual std::string close_gripper(Arm arm, double effort) = 0;
  /// @throws Failure torso-goal-not-reached outside the torso's range.
  virtual void move_torso(double height) = 0;
  /// Points the head's camera at a map point.
  virtual void look_at(const Vec3& point) = 0;
  /// @throws Failure navigation-pose-unreachable when the base would collide there.
  virtual void move_base(const Pose& map_T_base) = 0;
  /// @throws Failure perception-object-not-found.
  virtual std::vector<Detection> detect(const PerceptionQuery& query) = 0;
  /// Waits (the world goes on).
  virtual void wait(double seconds) = 0;
  /// Simulated (or robot) time in seconds.
  virtual double time() const = 0;
};

}  // namespace cutpour
