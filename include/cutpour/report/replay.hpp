#pragma once
/// Replay of an episode log (docs/render.md, "Pictures of episodes"): the `bodies` and `sample`
/// records read back into frames of the whole world (robot base and joints, every object's
/// name, type, shape, size and pose), and the moments of the episode worth a picture.
/// Parsing is strict: a malformed log is an InputError naming "file:line".
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "cutpour/world/scene.hpp"

namespace cutpour {

/// One object of a frame.
struct ReplayObject {
  std::string name, type;
  ShapeKind shape = ShapeKind::Box;
  Vec3 size = Vec3::Zero();             ///< metres, object frame
  Pose pose = Pose::Identity();         ///< map_T_object (the centre of its size box)
  std::optional<EllipsoidPiece> piece;  ///< ellipsoids
};

/// The world at one sample of the log.
struct ReplayFrame {
  double t = 0;  ///< simulated seconds
  BasePose base;
  JointPositions q;  ///< in the order of Episode::joints
  std::vector<ReplayObject> objects;
};

/// A moment worth a picture.
struct KeyMoment {
  std::string step;       ///< start, picked-up, first-slice, last-slice, full-tilt or end
  std::string caption;    ///< what happened, e.g. "picked up big-knife-1"
  double t = 0;           ///< the time of the record that marks it
  std::size_t frame = 0;  ///< the last frame at or before t
};

struct Episode {
  std::vector<std::string> joints;  ///< the robot's actuated joints, JointPositions order
  std::vector<ReplayFrame> frames;  ///< one per sample, times strictly increasing
  /// In time order: the first frame (start), the tool or source taken up (the first
  /// close-gripper that holds the action's tool), the first and the last slice, the full tilt
  /// and the end of the action; those the episode has.
  std::vector<KeyMoment> moments;
};

/// The episode of log records (JSON objects, record i being line i + 1 of `source`).
/// @throws InputError "source:line: ..." for a record that is not an object, a seq out of
/// order, a time going back, a sample before any bodies record, a sample whose counts do not
/// match the bodies record, a non-finite or malformed number or pose, an unknown shape or key;
/// "source: ..." for a log without samples.
Episode episode_from_records(const std::vector<nlohmann::json>& records, const std::string& source);
/// The episode of JSON lines (`source` names the text). @throws InputError as
/// episode_from_records(), and for a line that is not JSON.
Episode parse_episode(const std::string& text, const std::string& source);
/// parse_episode() of a file. @throws InputError naming the path when it cannot be read.
Episode read_episode(const std::string& path);

/// Checks that the episode's joints are the model's actuated joints, in order.
/// @throws InputError naming `source` and the first joint that differs.
void require_same_joints(const Episode& episode, const RobotModel& model,
                         const std::string& source);

}  // namespace cutpour
