#pragma once
/// A robot that moves only kinematically, to check a plan in milliseconds (`perform --dry-run`):
/// every arm pose is solved by the same IK along the same straight lines as the simulated robot,
/// and the joints, base, torso and head are set there at once; a closing gripper takes what is
/// between its fingers, a stroke through the food splits it. There are no physics (nothing falls,
/// settles or pours; time passes only by what the motions would take) and no collision checks,
/// so a dry run says whether a plan can be carried out as far as reach and kinematics go, not
/// what it does: its world is not judged (Outcome::judged is false). Recorded for replay like the
/// simulated robot's episodes, a sample at the end of every motion.
#include <map>

#include "cutpour/log/episode_log.hpp"
#include "cutpour/plans/episode_recorder.hpp"
#include "cutpour/plans/robot_interface.hpp"

namespace cutpour {

class DryRunRobot : public RobotInterface {
 public:
  DryRunRobot(World& world, EpisodeLog& log);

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
  /// What the container held when the episode began: the liquid does not move in a dry run (the
  /// particles stay where they were), so a pour tilts to its most and holds it there.
  double sensed_liquid_ml(const std::string& container) override;
  double time() const override { return time_; }
  void begin_episode() override;
  /// Not bounded: a dry run's motions take no time to compute worth a watchdog.
  void set_watchdog(double sim_seconds, double wall_seconds) override;
  const World& truth() const override { return world_; }
  bool physical() const override { return false; }
  const std::map<std::string, std::string>& disturbances() const override { return none_; }

 private:
  /// Sets the joints to `q`, the time advanced by how long the change takes at the joints'
  /// velocity limits; the motion's record and a sample.
  template <class Motion>
  void go_to(const JointPositions& q, const Motion& motion);

  World& world_;
  EpisodeLog& log_;
  BodyIk ik_;
  EpisodeRecorder recorder_;
  double time_ = 0;
  std::map<std::string, std::string> none_;
  std::map<std::string, double> liquid_ml_;  ///< each object's liquid at the episode's start
};

}  // namespace cutpour
