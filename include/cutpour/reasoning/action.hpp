#pragma once
/// A resolved action: the type, what every action has (objects, arm, grasp, base, trajectory
/// segments, explanations), and what only its type has (ActionDetails).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/trajectories/trajectories.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

/// Every action the language knows (docs/designators.md); atomic ones are arm motions.
enum class ActionType {
  Cutting,
  Pouring,
  PickingUp,
  Placing,
  Holding,
  Detecting,
  Looking,
  Navigating,
  Parking,
  Approaching,
  Slicing,
  Tilting,
  TiltingBack,
  Retracting,
};
/// "cutting", "picking-up", "tilting-back", ... (the designator's type).
std::string_view action_type_name(ActionType type);
/// The type of a validated designator's `(type ...)`. @throws InputError for an unknown one.
ActionType parse_action_type(std::string_view name);
bool is_atomic(ActionType type);

/// How a hand holds food still: pressing on it with closed fingers, or grasping across it.
/// How the other hand holds the food: pressing down on it, grasping it, or not at all (a half
/// lying on its back, cut again).
enum class HoldMode { Press, Grasp, None };
std::string_view hold_mode_name(HoldMode mode);

struct CutDetails {
  CutTechnique technique = CutTechnique::Slicing;
  Arm holding_arm = Arm::Left;  ///< the arm holding the food
  HoldMode hold = HoldMode::Press;
  double hold_opening = 0;     ///< the holding gripper's opening (m)
  double slice_thickness = 0;  ///< L (m)
  int slice_count = 0;         ///< cuts planned (each makes one slice)
  int thesis_slices = 0;       ///< N of the thesis: slices the food's length holds
  bool tip_away = true;        ///< knife tip pointing away from the robot
  CutStroke stroke = CutStroke::Press;
  SawStroke saw;  ///< how each stroke goes down (amplitude 0 for a press)
  /// Quartering a round food: this cut halves it, then each half, lying cut face up where it
  /// came to rest, is halved again (2 more cuts).
  bool halves_again = false;
  /// Every cut the action makes, those of the halves included.
  int cuts_in_all() const { return slice_count + (halves_again ? 2 : 0); }
};
struct PourDetails {
  PourSide side = PourSide::Front;
  double tilt_angle_deg = 0;        ///< the most the source is tilted
  double duration = 0;              ///< seconds held tilted (the thesis' open-loop pour)
  std::optional<double> amount_ml;  ///< (amount ml); else until the source is empty
  PourPivot pivot;                  ///< what the source turns about
  double lip_rise = 0;  ///< m the lip is raised above the knowledge's to clear what is around
  /// The source's tilt as it comes over the target (deg): the knowledge's, or lower when its
  /// liquid would flow at that tilt.
  double pre_tilt_deg = 0;
  /// Poured with both hands: the other arm, and its tool frame in the acting arm's, fixed while
  /// both hold the source (a closed chain: the other hand's pose is the acting hand's times it).
  std::optional<Arm> second_arm;
  Pose tool_T_second = Pose::Identity();
};
struct HoldDetails {
  HoldMode hold = HoldMode::Press;
  double hold_opening = 0;
};
struct LookDetails {
  Vec3 look_point = Vec3::Zero();  ///< map
};
struct NavigateDetails {
  Pose target = Pose::Identity();  ///< map, planar
  std::optional<double> torso;     ///< the torso height to take there (reachable-for)
  /// Objects the head camera must see from there (visible-for): the plan skips a target from
  /// which a projection does not see them, and checks that it sees them on arrival.
  std::vector<std::string> sees;
};
struct AtomicDetails {
  CollisionMode collision = CollisionMode::AllowAll;
};
using ActionDetails = std::variant<std::monostate, CutDetails, PourDetails, HoldDetails,
                                   LookDetails, NavigateDetails, AtomicDetails>;

/// One fully specified action.
struct ResolvedAction {
  ActionType type = ActionType::Parking;
  std::string object;  ///< the object acted on: food, pour target, object picked/held/...
  std::string object_type;
  std::string tool;  ///< cutting: the knife; pouring: the source poured from
  std::string tool_type;
  std::optional<Arm> arm;      ///< the acting arm: the knife's, the source's, the picking one
  std::string grasp;           ///< grasp of the tool, source or picked object ("held" if held)
  bool grasp_turned = false;   ///< the grasp with the hand rolled half a turn about its approach
  bool tool_held = false;      ///< the tool / source is already in the acting hand
  double gripper_opening = 0;  ///< before grasping the tool / source / object (m)
  double effort = 0;           ///< gripping effort (N)
  Pose map_T_base = Pose::Identity();               ///< where the robot stands for the poses below
  std::vector<TrajectorySegment> segments;          ///< tool-frame poses in map, per label and arm
  std::map<std::string, std::string> explanations;  ///< property -> why it was chosen
  ActionDetails details;

  /// The details of this action's type. Programmer bug (assertion) for another type's.
  const CutDetails& cut() const;
  const PourDetails& pour() const;
  const HoldDetails& holding() const;
  const LookDetails& look() const;
  const NavigateDetails& navigate() const;
  const AtomicDetails& atomic() const;
  /// The segment of `phase` and `role` (of `of_arm`, when given: a pour with both hands has one
  /// for each arm); nullptr if it has none.
  const TrajectorySegment* segment(Phase phase, SegmentRole role = SegmentRole::Own,
                                   std::optional<Arm> of_arm = std::nullopt) const;
  /// {"type", "object", ..., "segments": [{"label", "arm", "poses": [[x y z qx qy qz qw]]}]}
  nlohmann::json to_json(bool with_poses = true) const;
};

}  // namespace cutpour
