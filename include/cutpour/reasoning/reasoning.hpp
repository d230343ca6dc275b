#pragma once
/// Grounding: a partial action designator resolved against the world and the object knowledge
/// into fully specified, ranked alternatives, each with the reason for every inferred property
/// (docs/reasoning.md). Pure: reads a model and a state (a WorldView), changes nothing, needs
/// no physics.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/designators/designator.hpp"
#include "cutpour/trajectories/trajectories.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

/// One fully specified action. Which fields are set depends on the type (docs/reasoning.md).
struct ResolvedAction {
  std::string type;    ///< canonical action type (cutting, pouring, picking-up, ...)
  std::string object;  ///< the object acted on: food, pour target, object picked/held/...
  std::string object_type;
  std::string tool;  ///< cutting: the knife; pouring: the source poured from
  std::string tool_type;
  std::optional<Arm> arm;          ///< the acting arm: the knife's, the source's, the picking one
  std::optional<Arm> holding_arm;  ///< cutting: the arm holding the food
  std::string grasp;               ///< grasp of the tool, source or picked object
  bool grasp_turned = false;  ///< the grasp with the hand rolled half a turn about its approach
  std::string hold;           ///< cutting: "press" or "grasp"
  bool tool_held = false;     ///< the tool / source / object is already in the acting hand
  // cutting
  double slice_thickness = 0;  ///< L (m)
  int slice_count = 0;         ///< cuts planned (each makes one slice)
  int thesis_slices = 0;       ///< N of the thesis: slices the food's length holds
  bool tip_away = true;        ///< knife tip pointing away from the robot
  // pouring
  std::optional<PourSide> side;
  double tilt_angle_deg = 0;
  double duration = 0;  ///< seconds held tilted
  // grippers
  double gripper_opening = 0;  ///< before grasping the tool / source / object (m)
  double effort = 0;           ///< gripping effort (N)
  double hold_opening = 0;     ///< cutting: the holding gripper's opening (m)
  // navigating, looking
  std::optional<Pose> target_pose;            ///< map
  std::optional<Vec3> look_point;             ///< map
  std::optional<std::string> collision_mode;  ///< atomic actions

  Pose map_T_base = Pose::Identity();               ///< where the robot stands for the poses below
  std::vector<TrajectorySegment> segments;          ///< tool-frame poses in map, per label and arm
  std::map<std::string, std::string> explanations;  ///< property -> why it was chosen

  /// The poses of the segment with `label` (and arm, if given); empty if none.
  const TrajectorySegment* segment(const std::string& label) const;
  /// {"type", "object", ..., "segments": [{"label", "arm", "poses": [[x y z qx qy qz qw]]}]}
  nlohmann::json to_json(bool with_poses = true) const;
};

struct ResolveOptions {
  int max_alternatives = 32;
  std::optional<Pose> base;  ///< resolve as if the robot stood here (map); default: where it is
};

/// The ranked alternatives for `action` (validated first), best first.
/// @throws InputError for an invalid designator (syntax and validation have exit code 2);
/// Failure when this world has no solution: object-nowhere-to-be-found (no object matches),
/// no-suitable-tool, no-free-hand, designator-unresolvable (e.g. the food cannot be cut, no
/// slice fits).
std::vector<ResolvedAction> resolve(const Designator& action, const WorldView& world,
                                    const ResolveOptions& options = {});
/// resolve() of the world's current state.
std::vector<ResolvedAction> resolve(const Designator& action, const World& world,
                                    const ResolveOptions& options = {});

/// The world objects an object designator describes, nearest the robot first; empty if none.
/// Every property constrains the match (docs/designators.md): type (with its subtypes), name,
/// pose (the point lies in the object's box grown by 5 cm), location (its pose likewise, or
/// `on`: resting on what that object designator describes, a kitchen body or an object,
/// directly or on something resting on it) and colour (the nearest colour name).
/// @throws InputError for an unknown type.
std::vector<ObjectState> matching_objects(const Designator& object, const WorldView& world);

/// The `name` of a designator, given as a symbol or a string.
std::optional<std::string> designated_name(const Designator& d);

/// The object held in an arm's gripper, if any.
std::optional<std::string> held_object(const WorldView& world, Arm arm);

}  // namespace cutpour
