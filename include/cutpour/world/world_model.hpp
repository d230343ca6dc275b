#pragma once
/// The world's model: everything that does not change while the robot acts (Pinocchio's Model,
/// as opposed to the WorldState, its Data): the robot's description and configuration, the
/// object knowledge, the kitchen and the physics parameters. Loaded once and shared, immutable,
/// by every world, state and reasoning call that uses it (docs/concepts.md).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/robot/arm_ik.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "cutpour/world/kitchen.hpp"
#include "cutpour/world/scene.hpp"

namespace cutpour {

struct ReachabilityMaps;  // cutpour/robot/reachability.hpp

/// One arm's frames and joints (data/robots/pr2.yaml).
struct ArmConfig {
  std::string tool_frame, gripper_joint, palm_link;
};

/// What the plans need to know about the robot beyond its URDF, like an SRDF: which frames and
/// joints make up the arms, the torso and the head, named postures and the start state
/// (data/robots/pr2.yaml, docs/formats.md "Robot files").
struct RobotConfig {
  std::string urdf;  ///< path of the URDF (relative paths are relative to the robot file)
  /// path of the arms' reachability map (relative to the robot file); empty: none
  std::string reachability;
  std::string torso_joint = "torso_lift_joint";
  std::string head_pan_joint = "head_pan_joint", head_tilt_joint = "head_tilt_joint";
  std::string camera_frame = "head_camera_optical_frame";
  ArmConfig left, right;
  /// Named postures: joint -> position (rad or m).
  std::map<std::string, std::map<std::string, double>> postures;
  BasePose start_base;
  double start_torso = 0.3;
  std::string start_posture = "park";

  const ArmConfig& arm(Arm a) const { return a == Arm::Left ? left : right; }

  /// @throws InputError "file:line: ..." naming the offending key or value.
  static RobotConfig from_yaml_string(const std::string& text, const std::string& source);
  static RobotConfig from_yaml_file(const std::string& path);
};

/// Where a model's files are.
struct ModelFiles {
  std::string robot;      ///< the robot file (data/robots/pr2.yaml), which names its URDF
  std::string kitchen;    ///< data/kitchens/iai_kitchen.yaml
  std::string knowledge;  ///< data/knowledge/objects.yaml
  std::vector<std::string> extra_knowledge;  ///< files adding types at run time
};

/// The model files shipped in the data directory.
ModelFiles default_model_files();

class WorldModel {
 public:
  /// @throws InputError for a posture or frame that names what the URDF does not have, or a
  /// kitchen body whose type the knowledge does not know.
  WorldModel(RobotModel robot, RobotConfig config, Knowledge knowledge, Kitchen kitchen);
  /// @throws InputError naming the file, line and value of anything malformed.
  static std::shared_ptr<const WorldModel> load(const ModelFiles& files = default_model_files());

  const RobotModel& robot() const { return robot_; }
  const RobotConfig& config() const { return config_; }
  const Knowledge& knowledge() const { return knowledge_; }
  const Kitchen& kitchen() const { return kitchen_; }
  const PhysicsParams& physics() const { return kitchen_.physics; }
  const std::vector<Surface>& surfaces() const { return surfaces_; }
  /// The arms' reachability map the robot file names, or nullptr when it names none.
  const ReachabilityMaps* reachability() const { return reachability_.get(); }

  /// A named posture applied to `q` (joints it does not name keep their values).
  /// @throws InputError for an unknown posture.
  JointPositions with_posture(const JointPositions& q, const std::string& posture) const;
  /// The start state's joints: neutral, the start torso height, the start posture.
  JointPositions start_joints() const;
  /// The widest opening of an arm's gripper (the URDF's limit of its gripper joint), m.
  double max_gripper_opening(Arm arm) const;
  /// The highest work surface whose top is at or below `point` and whose extents cover it.
  std::optional<Surface> surface_below(const Vec3& point) const;

 private:
  RobotModel robot_;
  RobotConfig config_;
  Knowledge knowledge_;
  Kitchen kitchen_;
  std::vector<Surface> surfaces_;
  std::shared_ptr<const ReachabilityMaps> reachability_;
};

using WorldModelPtr = std::shared_ptr<const WorldModel>;

}  // namespace cutpour
