#pragma once
/// The robot interface on the simulated World: arm motions by IK per Cartesian step with the
/// joints set directly and collisions checked at every step, grippers that take hold of what
/// is between their fingers (attachments), torso, head, base and perception. Simulated time
/// advances by how long each motion takes at the joints' velocity limits, and the physics
/// steps along with it. The World is both the robot's belief and the truth (a perfect belief:
/// what is perceived is where it is), and the food splits under the blade as it does in the
/// world (knife_work.cpp).
///
/// It also records the episode for replay and for the verdict (docs/formats.md, "Episode
/// logs"): a `bodies` record naming the joints and objects, a `sample` of the robot's base and
/// joints and every object's pose at a fixed rate of simulated time and at the end of every
/// motion, and a `contact` record for every robot part that touched a free object during a
/// motion. Per object it remembers the first motion that disturbed it.
#include <chrono>
#include <limits>
#include <map>

#include "cutpour/log/episode_log.hpp"
#include "cutpour/log/events.hpp"
#include "cutpour/plans/episode_recorder.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/plans/robot_interface.hpp"
#include "cutpour/robot/arm_motion.hpp"
#include "cutpour/robot/body_ik.hpp"

namespace cutpour {

/// Arm motion options for plans: no wall-clock deadline on the IK, whose search is bounded by
/// its samples anyway, so that what a plan does never depends on how busy the machine is.
ArmMotionOptions plan_motion_options();

/// The deepest collision of an arm's motion (its links and what its hand holds) in `world` as it
/// is now, that `mode` and `options` forbid. Contacts of the other, resting arm are not this
/// motion's. Not const: the query runs through the world's collision engine.
std::optional<CollisionPair> arm_collision(World& world, Arm arm, CollisionMode mode,
                                           const CollisionOptions& options = {});
/// Whether `world`'s joints are put back after each test of collision_free.
enum class AfterTest { PutBack, LeaveThere };
/// An IK acceptance test: the whole-robot positions leave the arm free of collisions that `mode`
/// and `options` forbid, tried in `world`, whose joints are put back unless a scratch world need
/// not be (a projection sets all joints for each test). Empty for allow-all.
std::function<bool(const JointPositions&)> collision_free(World& world, Arm arm, CollisionMode mode,
                                                          const CollisionOptions& options = {},
                                                          AfterTest after = AfterTest::PutBack);

/// How the straight legs after a free move are looked ahead at (free_move_goals): plan motion
/// options whose IK accepts only positions at which the arm's links above the hand touch
/// nothing. The hand and what it holds meet the work in those legs by design, and what they may
/// touch there is checked when the legs are made.
ArmMotionOptions look_ahead_options(World& world, Arm arm);

/// The knife's work on a World (knife_work.cpp), as SimulatedRobot and DryRunRobot do it: the
/// blade passes through the piece it is over; a stroke whose edge reached through the piece,
/// across its length and its whole width, splits it at the blade's plane; afterwards the blade
/// touches every piece again (RobotInterface::begin_stroke, end_stroke, end_strokes).
void begin_stroke_in(World& world, const std::string& knife, const std::string& food);
StrokeResult end_stroke_in(World& world, Arm arm, const std::string& knife, const std::string& food,
                           Arm holder, double cut_through);
void end_strokes_in(World& world, const std::string& knife, const std::string& food);

/// What the fingers of `arm` close on: the first free object whose box the line between the
/// finger pads crosses (within 5 mm) and that fits the gripper's opening, with its width across
/// the fingers; none (object "") when nothing does, `nearest` then saying what is nearest.
struct Grip {
  std::string object;
  double width = 0;
  std::string nearest;
};
Grip grip_of(const World& world, Arm arm);

/// The base pose `map_T_base` stands for, checked to be over the kitchen's floor.
/// @throws Failure navigation-pose-unreachable when it is not.
BasePose base_on_floor(const World& world, const Pose& map_T_base);
/// @throws InputError unless both watchdog limits (s) are positive.
void check_watchdog_limits(double sim_seconds, double wall_seconds);

/// The detected event of what detection found.
events::Detected detected(const std::vector<Detection>& found);

struct RecordingOptions {
  double sample_rate_hz = 30.0;    ///< replay samples per simulated second; 0: motion ends only
  double disturb_distance = 0.01;  ///< m an object moves before its disturbance is attributed
  double disturb_angle_deg = 5.0;  ///< or degrees it turns
};

class SimulatedRobot : public RobotInterface {
 public:
  /// @throws InputError for a negative or non-finite sample rate.
  SimulatedRobot(World& world, EpisodeLog& log, const RecordingOptions& recording = {});
  ~SimulatedRobot() override;
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  void move_arm(Arm arm, const std::vector<Pose>& map_T_tools,
                const ArmMoveRequest& request) override;
  void move_arms(const std::vector<Pose>& left, const std::vector<Pose>& right,
                 const ArmMoveRequest& request) override;
  void park_arms(std::optional<Arm> only = std::nullopt) override;
  void open_gripper(Arm arm, double opening) override;
  std::string close_gripper(Arm arm, double effort) override;
  void bear_down(Arm arm, const std::string& object) override;
  void move_torso(double height) override;
  void look_at(const Vec3& point) override;
  void move_base(const Pose& map_T_base) override;
  std::vector<Detection> detect(const PerceptionQuery& query) override;
  void wait(double seconds) override;
  void begin_stroke(const std::string& knife, const std::string& food) override;
  StrokeResult end_stroke(Arm arm, const std::string& knife, const std::string& food, Arm holder,
                          double cut_through) override;
  void end_strokes(const std::string& knife, const std::string& food) override;
  const World& belief() const override { return world_; }
  const BodyIk& ik() const override { return ik_; }
  /// The world's, with the noise of the injected faults.
  double sensed_liquid_ml(const std::string& container) override;
  double time() const override { return world_.sim_time(); }

  /// Starts an episode: writes the bodies record and a sample, and measures disturbances
  /// against where the objects are now.
  void begin_episode() override;
  void set_watchdog(double sim_seconds, double wall_seconds) override;
  const World& truth() const override { return world_; }
  bool physical() const override { return true; }
  const std::map<std::string, std::string>& disturbances() const override { return disturbed_; }

  /// Injects faults from now on (docs/faults.md), drawn from the settings' seed and
  /// `episode_seed`; each one is logged as a `fault` record.
  void inject_faults(const FaultSettings& settings, std::uint64_t episode_seed);
  /// The simulated world itself, for whoever owns the robot (a task's steps, the demo).
  World& world() { return world_; }

 private:
  /// Sets each position in turn, checking collisions of `arms` and stepping the physics by
  /// the time the step takes. @throws Failure manipulation-low-level-failure on a collision.
  void follow(const std::vector<JointPositions>& path, const std::vector<Arm>& arms,
              CollisionMode mode, const std::string& label, const CollisionOptions& options = {},
              double pace = 0);
  /// One step of a timed path: the joint positions and the seconds it takes to get there.
  struct TimedStep {
    JointPositions q;
    double seconds = 0;
  };
  /// `path` timed: at the joints' velocity limits; while a hand of `arms` holds a container with
  /// liquid, also in fine steps that move it gently (kCarry* below), from rest to rest, or at
  /// an even pace over at least `pace` seconds.
  std::vector<TimedStep> timed_path(const std::vector<JointPositions>& path,
                                    const std::vector<Arm>& arms, double pace);
  /// Held containers with liquid in the hands of `arms`.
  std::vector<std::string> carried_liquid(const std::vector<Arm>& arms) const;
  /// The first collision along a path, trying it without moving anything for good.
  std::optional<CollisionPair> first_collision(const std::vector<JointPositions>& path, Arm arm,
                                               CollisionMode mode,
                                               const CollisionOptions& options = {});
  /// Joint positions for a move (free moves try routes until one is collision-free).
  std::vector<JointPositions> plan_route(Arm arm, const std::vector<Pose>& root_T_tips,
                                         const ArmMoveRequest& request);
  /// A joint-space path of one arm from where it is to one of `goals` (whole-robot positions
  /// of which only the arm's joints count) that touches nothing `mode` and `options` forbid:
  /// the straight line when it is free, else OMPL's RRTConnect, shortened (docs/planning.md).
  /// @throws Failure manipulation-low-level-failure naming why there is none.
  std::vector<JointPositions> joint_path(Arm arm, const std::vector<JointPositions>& goals,
                                         CollisionMode mode, const CollisionOptions& options,
                                         const std::string& label);
  /// The collision-free route of one arm to its park posture (what the hand holds may brush
  /// the robot). @throws Failure manipulation-low-level-failure.
  std::vector<JointPositions> park_route(Arm arm, const JointPositions& park);
  /// The first collision of the base and what the robot holds, standing at `at` (left there),
  /// within `margin` m.
  std::optional<CollisionPair> base_collision(const BasePose& at,
                                              double margin = CollisionOptions{}.margin);
  /// The base's way from `from` to `target`: straight when that is free, else the corners of a
  /// path planned around the furniture (after the start, the goal last); every pose on the way
  /// `clearance` m clear of everything but near the start and the goal.
  /// @throws Failure navigation-pose-unreachable when there is none.
  struct BaseRoute {
    std::vector<BasePose> corners;
    bool planned = false;
  };
  BaseRoute base_route(const BasePose& from, const BasePose& target, double clearance);
  /// The poses the base passes through along `route` from `from` in its checked steps, and
  /// each step's seconds.
  std::vector<std::pair<BasePose, double>> route_steps(const BasePose& from,
                                                       const BaseRoute& route);
  /// Seconds a change of joint positions takes at the velocity limits.
  double duration(const JointPositions& from, const JointPositions& to) const;
  /// Physics steps for `seconds` (samples are taken by the step observer).
  void advance(double seconds);
  /// The end of a motion: a sample, its contacts and the disturbances it caused.
  void end_motion(const std::string& label);
  /// @throws Failure episode-timeout once the episode has run longer than the watchdog allows.
  void check_watchdog(const std::string& label) const;
  /// Whether an injected `fault` happens now; if so it is logged with what it happened during,
  /// the arm ("" for none, "both") and the object ("" for none).
  bool fault(Fault fault, std::string_view during, std::string_view arm = "",
             std::string_view object = "");

  World& world_;
  EpisodeLog& log_;
  BodyIk ik_;
  RecordingOptions recording_;
  EpisodeRecorder recorder_;
  std::map<std::string, Pose> episode_start_;
  std::map<std::string, std::string> disturbed_;
  FaultInjector faults_;
  std::map<Arm, std::string> slipping_;  ///< arm -> the object that slips at its next motion
  double max_sim_ = std::numeric_limits<double>::infinity(), max_wall_ = max_sim_;
  double episode_t0_ = 0;
  std::chrono::steady_clock::time_point episode_wall0_ = std::chrono::steady_clock::now();
};

}  // namespace cutpour
