#pragma once
// What the grounding rules of every action type share (src/reasoning/*.cpp).
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "cutpour/robot/finger_pads.hpp"
#include "cutpour/robot/reachability.hpp"

namespace cutpour::grounding {

inline constexpr double kPi = std::numbers::pi;
inline constexpr int kMaxCuts = 100;             // cuts one cutting plan may make (docs)
inline constexpr double kApproachHeight = 0.10;  // pre-hold / pre-place height over the target
inline constexpr double kRimClearance = 0.01;    // an upright source's bottom over the rim (m)
inline constexpr double kHighLip = 0.02;  // a lip raised more than this pours toward the middle

/// A failure remembered while searching, reported when no alternative is left.
struct Why {
  std::optional<Failure> failure;
  void note(FailureKind kind, const std::string& detail) {
    if (!failure) failure.emplace(kind, detail);
  }
  [[noreturn]] void raise(FailureKind fallback, const std::string& detail) const {
    if (failure) throw *failure;
    throw Failure(fallback, detail);
  }
};

inline std::string describe(const Designator& d) {
  return to_sexpr(d);
}
inline std::string fmt_m(double v) {
  return fmt::format("{:.4g} m", v);
}
inline std::string count_phrase(size_t n, const std::string& what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}
inline Arm arm_from(std::string_view name) {
  return name == "left" ? Arm::Left : Arm::Right;
}
inline Pose with_z_offset(Pose p, double dz) {
  p.translation().z() += dz;
  return p;
}

Pose base_pose(const WorldView& w);
const Manipulation& manipulation_of(const WorldView& w, const std::string& type);
/// A tool-frame pose rolled half a turn about its x (the hand turned over).
Pose turned_over(Pose p);
/// The tool-frame pose of a grasp in its grasp frame, perhaps rolled half a turn about x.
Pose grasp_pose(const GraspSpec& g, bool turned);
/// map_T_grasp_frame of an object: its own frame or its work frame (knowledge decides).
Pose grasp_frame(const ObjectState& o, const Manipulation& m, const Pose& base);
/// gripper_T_object of an object held in an arm's hand.
std::optional<Pose> held_pose(const WorldView& w, Arm arm, const std::string& object);
/// The narrower of the two grippers' widest openings.
double max_opening(const WorldView& w);
/// How wide `o` is across the fingers of a gripper at map_T_tool (the fingers close along the
/// tool frame's y): the part of it they close on (its box, or the handle the tool frame is at).
double width_across_fingers(const WorldView& w, const ObjectState& o, const Pose& map_T_tool);

/// One way to take an object: the tool frame's pose in the map.
struct ObjectGrasp {
  std::string name;
  Pose map_T_tool;
  bool of_handle = false;
};
/// The object's grasps: one per handle of its type first (a mug is taken by its handle), named
/// as the handle, then its knowledge's (in its grasp frame). A handle's grasp: the tool frame at
/// the handle's centre, the hand coming toward the wall, the fingers closing across the
/// handle's thinner side (level fingers pitched down as the container grasps are).
std::vector<ObjectGrasp> grasps_of(const WorldView& w, const ObjectState& o, const Pose& base);

/// The corners of the two finger pads' boxes of a gripper at map_T_tool closed on something
/// `width` across: along the fingers from their tips back, across from its faces outward, and
/// their width (map).
std::vector<Vec3> pad_corners(const Pose& map_T_tool, double width);

/// pad_corners and the corners of the palm's collision boxes (the link the tool frame is
/// fixed to) of `arm`'s gripper at map_T_tool.
std::vector<Vec3> hand_corners(const WorldView& w, Arm arm, const Pose& map_T_tool, double width);

/// True when the grasp can physically be made (the object fits the opening, no finger goes into
/// the surface below); else the reason is noted.
bool grasp_is_physical(const WorldView& w, const ObjectState& o, const Pose& map_T_tool,
                       const std::string& grasp, Why& why);
/// Arms to try: the designator's `key` if given, else the preferred order.
std::vector<Arm> arms_to_try(const Designator& d, std::string_view key, std::vector<Arm> preferred);
/// The hand is empty or already holds exactly this object.
bool hand_free_for(const WorldView& w, Arm arm, const std::string& object);
/// The objects `object` describes; none is object-nowhere-to-be-found.
std::vector<ObjectState> ground(const Designator& object, const WorldView& w);
/// Where along the food's long axis the holding hand goes (|y| in the work frame): `given`
/// (the designator's hold-offset) or the knowledge's offset scaled to the food's length, the
/// pads on the food (half of them, on a round one).
double hold_offset(const HoldSpec& hold, const ObjectType& type, double length,
                   std::optional<double> given = std::nullopt);
/// The food's work frame (trajectories.hpp): a round food's (an ellipsoid's) long axis is its
/// own x, the axis its pieces are cut across, whatever its size; a whole one of round footprint
/// is cut square to the robot's line of sight to it; a half lying on its back, across its z.
Pose food_work_frame(const ObjectState& food, const Pose& map_T_base);
/// The food's extents along its work frame's axes: a whole round food's are its own size,
/// whatever way the frame turns in its round footprint.
Vec3 food_work_size(const ObjectState& food, const Pose& map_T_work);
/// The holding hand's tool pose at `offset` toward the hand's own end of `food` (seen in
/// `map_T_work`, its box there `work_size`): pressing, the pads rest on the food's top where
/// they lie (a round food's is lower off its middle).
Pose hold_pose(const ObjectState& food, const Pose& map_T_work, const Vec3& work_size,
               const HoldSpec& hold, double offset, Arm arm);
inline constexpr double kNearDistance = 0.3;  // m: near, when a location gives no distance
/// How far `point` lies from the footprint of `name` (an object or kitchen body), m; 0 inside.
double footprint_distance(const WorldView& w, const std::string& name, const Vec3& point);
/// The pose value (x y z) or (x y z qx qy qz qw) of a validated designator.
Pose pose_of(const Value& v);

// ---- Reach, by the robot's reachability map (reach.cpp) ----
inline constexpr double kTorsoStep = 0.03;  // m between the torso heights a reach is looked up at
inline constexpr int kMinReach = 4;  // of the map's orientations: well inside the arm's workspace
inline constexpr double kReachWeight = 0.5;  // m of driving worth all orientations reached

/// How well an arm reaches a point from a base pose: the most of the map's sampled tool
/// orientations (ReachabilityMap::orientations) any torso height gives, with that arm and height.
struct Reach {
  int orientations = 0;
  Arm arm = Arm::Right;
  double torso = 0;
};
/// What a reach costs in a ranking: kReachWeight for the share of the map's orientations
/// not reached.
inline double reach_penalty(const Reach& r) {
  const double all = static_cast<double>(ReachabilityMap::orientations().size());
  return kReachWeight * (all - r.orientations) / all;
}
/// The places a location is `near` and how near (its `distance`, else kNearDistance); none
/// without `near`. @throws InputError for a distance without near.
struct Nearness {
  std::set<std::string> places;
  double within = kNearDistance;
};
std::optional<Nearness> nearness_of(const Designator& location, const WorldView& w);
/// The robot's reachability map. @throws InputError naming the location when it has none.
const ReachabilityMaps& reachability_of(const WorldView& w, const Designator& location);
/// The arm a location's `reachable-for` names, or nullopt for the robot (either arm).
/// @throws InputError naming the value when it is neither the robot's name nor an arm.
std::optional<Arm> reaching_arm(const WorldView& w, const Designator& location);
/// @throws InputError when the location's `key` (e.g. visible-for) is not the robot's name.
void require_robot(const WorldView& w, const Designator& location, const std::string& key);
/// The best reach of `point` (map) from a base at map_T_base: right arm first, torso from the
/// top down; only `arm` when given.
Reach best_reach(const WorldView& w, const Pose& map_T_base, const Vec3& point,
                 std::optional<Arm> arm, const ReachabilityMaps& maps);

// One resolver per action type (registry in reasoning.cpp).
void resolve_cutting(const Designator&, const WorldView&, const Pose&, Why&,
                     std::vector<ResolvedAction>&);
void resolve_pouring(const Designator&, const WorldView&, const Pose&, Why&,
                     std::vector<ResolvedAction>&);
void resolve_picking_up(const Designator&, const WorldView&, const Pose&, Why&,
                        std::vector<ResolvedAction>&);
void resolve_placing(const Designator&, const WorldView&, const Pose&, Why&,
                     std::vector<ResolvedAction>&);
void resolve_holding(const Designator&, const WorldView&, const Pose&, Why&,
                     std::vector<ResolvedAction>&);
void resolve_detecting(const Designator&, const WorldView&, const Pose&, Why&,
                       std::vector<ResolvedAction>&);
void resolve_looking(const Designator&, const WorldView&, const Pose&, Why&,
                     std::vector<ResolvedAction>&);
void resolve_navigating(const Designator&, const WorldView&, const Pose&, Why&,
                        std::vector<ResolvedAction>&);
void resolve_parking(const Designator&, const WorldView&, const Pose&, Why&,
                     std::vector<ResolvedAction>&);
void resolve_atomic(const Designator&, const WorldView&, const Pose&, Why&,
                    std::vector<ResolvedAction>&);

}  // namespace cutpour::grounding
