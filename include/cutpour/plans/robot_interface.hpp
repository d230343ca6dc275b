#pragma once
/// The robot interface ("process modules" in CRAM): what plans may ask of a robot, and all they
/// may know of the world. The simulation implements it on the World (SimulatedRobot), a
/// kinematic robot for dry runs implements it without physics (DryRunRobot), and a real robot
/// could implement it without touching the plans. Every motion either does what it says or
/// throws a Failure. Plans reason on the robot's belief (the world model it keeps, as CRAM's
/// belief state) and sense through it; what only a simulator knows (the food splitting under
/// the blade, the liquid's particles) stays behind it, and only the verdict reads the truth.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cutpour/geometry/pose.hpp"
#include "cutpour/robot/arm_ik.hpp"
#include "cutpour/robot/body_ik.hpp"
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

/// What a knife stroke did, as the robot finds it at the stroke's end: where the edge is in the
/// piece of food it was in, and whether it went through (docs/plans.md, "Cutting").
struct StrokeResult {
  std::string piece;            ///< the food piece the blade's plane crosses, "" if none
  double edge_over_bottom = 0;  ///< m, the highest point of the edge across the piece
  double uncovered = 0;         ///< m of the piece's width the edge does not span
  bool knife_in_hand = false;
  /// Through the piece across its length, its whole width and to within the cut-through depth
  /// of its bottom: the part away from the holding hand came off as `slice`.
  bool through = false;
  std::string slice;
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  // Motions ---------------------------------------------------------------------------------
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
  /// The closed fingers, resting on `object`'s top, bear down on it: it is held by their
  /// friction (attached to the hand, as a grasp holds) until the gripper opens. A round food
  /// pressed so does not roll when a slice off it shifts its weight.
  /// @throws Failure manipulation-low-level-failure when the fingers do not touch it.
  virtual void bear_down(Arm arm, const std::string& object) = 0;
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

  // The knife's work ------------------------------------------------------------------------
  /// A stroke of `knife` into `food` begins: the blade may pass through the piece it is over
  /// (the food is not deformed), and touches everything else.
  virtual void begin_stroke(const std::string& knife, const std::string& food) = 0;
  /// The stroke's edge is down: what it did, the food held by `holder` (the slice comes off on
  /// the side away from that hand). `cut_through`: m above a piece's bottom that an edge has cut
  /// through.
  virtual StrokeResult end_stroke(Arm arm, const std::string& knife, const std::string& food,
                                  Arm holder, double cut_through) = 0;
  /// The blade is out of `food` and its slices again: it touches them all.
  virtual void end_strokes(const std::string& knife, const std::string& food) = 0;

  // What the robot knows --------------------------------------------------------------------
  /// The world as the robot believes it to be: its own state (joints, base, what its hands
  /// hold), the objects where it last perceived or put them, the kitchen and the knowledge.
  virtual const World& belief() const = 0;
  /// The robot's kinematics: its arms' and torso's IK.
  virtual const BodyIk& ik() const = 0;
  /// The liquid in `container` (ml) as the robot senses it (the source's weight at the wrist),
  /// with the noise of injected faults.
  virtual double sensed_liquid_ml(const std::string& container) = 0;
  /// Simulated (or robot) time in seconds.
  virtual double time() const = 0;
  /// The base's map pose.
  Pose base() const;
  /// The torso's height (m).
  double torso() const;

  // The episode -----------------------------------------------------------------------------
  /// Starts an episode: what happens from now on is recorded and judged against now.
  virtual void begin_episode() = 0;
  /// Bounds each episode (from begin_episode) to `sim_seconds` of simulated and `wall_seconds`
  /// of wall-clock time: every motion after that throws Failure episode-timeout.
  /// @throws InputError for a limit that is not positive.
  virtual void set_watchdog(double sim_seconds, double wall_seconds) = 0;

  // Measured, never sensed: for the verdict and the checks alone ----------------------------
  /// The world as it really is.
  virtual const World& truth() const = 0;
  /// Whether the truth is physical (false: a dry run, whose objects do not fall, pour or
  /// settle, so that what it did cannot be judged from the world at the end).
  virtual bool physical() const = 0;
  /// Object -> "during <motion>, touched by <parts>": the first motion after which the object
  /// had moved or turned more than the recording thresholds from where the episode started.
  virtual const std::map<std::string, std::string>& disturbances() const = 0;
};

}  // namespace cutpour
