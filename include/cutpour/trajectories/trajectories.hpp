#pragma once
/// Action trajectories: object-frame knowledge turned into gripper (tool frame) poses in map.
///
/// Knowledge offsets are expressed in an object's *work frame* (docs/trajectories.md): origin at
/// the object's centre, z up, and x, y chosen from the object's actual pose relative to the
/// robot. For elongated objects y runs along the long axis, signed toward the robot's left, and
/// x = y x z points away from the robot; for other objects x is the object's own horizontal
/// axis (+-x or +-y) nearest the direction from the robot to the object, so that a hand meets a
/// face. So "left end", "front side" etc. mean what they mean from the robot, whatever the
/// object's yaw: the thesis' offsets worked for one orientation only.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cutpour/enum_names.hpp"
#include "cutpour/geometry/pose.hpp"
#include "cutpour/robot/arm_ik.hpp"

namespace cutpour {

/// What a segment's motion does. The plans make each phase's motion the same way and give it
/// the same collision rule, whether it is projected or executed (docs/plans.md).
enum class Phase {
  PreGrasp,
  Grasp,
  Lift,  ///< taking an object up
  PreHold,
  Hold,
  Release,  ///< holding food still for the knife, and letting go
  SliceUp,
  SliceDown,  ///< the knife over a cut plane, and down through it
  Approach,
  Tilt,
  TiltBack,
  Retract,  ///< pouring
  PrePlace,
  Place,
  Retreat,  ///< putting an object down
  Atomic    ///< an atomic action's poses, in the designator's collision mode
};
/// "pre-grasp", "slice-down", ...
std::string_view phase_name(Phase phase);

/// Whose segment it is: the action's own (its object's), or the tool's (the knife) or the
/// source's (a pour's) that the action takes up first and puts back.
enum class SegmentRole { Own, Tool, Source };
/// "own", "tool", "source"
std::string_view segment_role_name(SegmentRole role);
/// A segment's label: the phase's name, after its role's unless its own ("tool-grasp",
/// "slice-down").
std::string segment_label(SegmentRole role, Phase phase);

/// One labelled list of tool-frame poses in map for one arm, e.g. "slice-down". A resolved
/// action has at most one segment of a phase and role (ResolvedAction::segment).
struct TrajectorySegment {
  std::string label;  ///< segment_label(role, phase), or the name of a motion of its own
  Arm arm = Arm::Right;
  std::vector<Pose> poses;
  Phase phase = Phase::Atomic;
  std::string object;  ///< the object the phase acts on (grasped, held, cut, poured into)
  SegmentRole role = SegmentRole::Own;
};

/// True when the object's footprint is markedly longer along its x than its y (1.3 times).
bool is_elongated(const Vec3& size);

/// map_T_work of an object at map_T_object with intrinsic `size`, seen from a robot base at
/// map_T_base. `along_x`: its x is its long axis (the work frame's y) whatever its size.
Pose work_frame(const Pose& map_T_object, const Vec3& size, const Pose& map_T_base,
                bool along_x = false);

/// The object's extents along the work frame's axes (x, y, z).
Vec3 work_size(const Pose& map_T_object, const Vec3& size, const Pose& map_T_work);

/// The sign (+1 or -1) of the work frame's y side an arm works on: +1 (the robot's left) for
/// the left arm.
inline double side_sign(Arm arm) {
  return arm == Arm::Left ? 1.0 : -1.0;
}

/// Where the cuts go along a food's long axis.
struct CutRequest {
  double length = 0;         ///< food extent along the work frame's y (m)
  double thickness = 0.02;   ///< wanted slice thickness d (m)
  std::optional<int> count;  ///< wanted number of slices (cuts), at most what fits
  double hold_offset = 0;    ///< |y| of the holding gripper's centre (m)
  double clearance =
      0.05;  ///< minimum distance of a cut plane from the holding gripper's centre (m)
  /// The thesis' rule instead of the clearance: N equal slices of L = length / N, the first
  /// cut one slice in from the free end, then N - 3 more (thesis 5.5.1, listing 5.8), N - 2 in
  /// all.
  bool thesis_rule = false;
};

struct CutPlan {
  int thesis_n = 0;              ///< N = round(length / d) of the thesis (slices the length holds)
  double thickness = 0;          ///< d as asked (L = length / N by the thesis' rule)
  std::vector<double> planes_y;  ///< work-frame y of each cut, in cutting order (free end first)
  int dropped_near_holder = 0;   ///< cut planes left out because they were too close to the holder
};

/// Slices of the thickness asked, d, with a geometric clearance instead of the thesis' "three
/// left out": cuts start d in from the free end, one every d, and stop where the knife would
/// come within `clearance` of the holding gripper; the heel is what remains. With
/// `thesis_rule`, the thesis' N - 2 cuts of L = length / N. `holding_arm`
/// holds the end on its side. Returns no planes when none fits; a `count` larger than what fits
/// is cut down to what fits (the caller reports it).
CutPlan plan_cuts(const CutRequest& request, Arm holding_arm);
/// The cuts that part the food into `pieces` pieces of equal length (2: one cut through the
/// middle; 4: the middle and each half's, the free end's first); the plan's thickness is a
/// piece's. No planes when one would come within `clearance` of the holding gripper's centre
/// (or lie beyond it).
CutPlan plan_equal_pieces(const CutRequest& request, int pieces, Arm holding_arm);

/// Gripper poses for cutting: for each plane the knife's cutting edge goes to `above` over the
/// food's top ("slice-up") and down to `stop` over its bottom ("slice-down").
struct SliceGeometry {
  Pose map_T_work;       ///< the food's work frame
  Vec3 work_size;        ///< food extents along the work axes
  Pose gripper_T_edge;   ///< the knife's cutting-edge frame in the cutting gripper's frame
  bool tip_away = true;  ///< blade tip pointing away from the robot (else toward it)
  double lean = 0.0;     ///< blade lean from vertical (rad), the spine toward the hand's side
  double above = 0.03;   ///< edge height over the top at slice-up (m)
  double stop = 0.003;   ///< edge height over the bottom at slice-down (m)
};
/// Two segments: "slice-up" and "slice-down", one pose per cut plane each.
std::vector<TrajectorySegment> slicing_trajectory(const SliceGeometry& g, const CutPlan& plan,
                                                  Arm arm);

/// How a stroke goes down: straight (amplitude 0, a press-chop), or sawing, the blade moving
/// `amplitude` each way along `along` (map, the blade's direction) from where it goes straight
/// down, `passes` times, then back to the middle at the bottom.
struct SawStroke {
  Vec3 along = Vec3::UnitX();
  double amplitude = 0;
  int passes = 0;
};
/// The gripper poses of one stroke from over the cut (`over`, not included) down to `down`: `down`
/// alone for a press, the sawing passes' ends evenly spaced in height, then `down`.
std::vector<Pose> stroke_down(const Pose& over, const Pose& down, const SawStroke& saw);

/// The edge frame a slice targets: x along the blade (toward its tip), z from the edge up to the
/// spine (leaning by g.lean about x, the hand's side up), at work-frame point (0, y, z).
Pose edge_target(const SliceGeometry& g, double y, double z);

/// Pouring: where the lip of the held source goes and how it turns.
enum class PourSide { Left, Right, Front, Back };
inline constexpr auto kPourSideNames = enum_names<PourSide::Back>({
    {PourSide::Left, "left"},
    {PourSide::Right, "right"},
    {PourSide::Front, "front"},
    {PourSide::Back, "back"},
});
static_assert(kPourSideNames.complete());
inline std::string_view pour_side_name(PourSide value) {
  return kPourSideNames.name(value);
}
/// @throws InputError for an unknown name.
PourSide parse_pour_side(std::string_view name);
/// Unit vector in the work frame from the target's centre toward the side ("left" = +y, "front" =
/// -x: the side facing the robot).
Vec3 side_direction(PourSide side);

/// How low the source's lip may be over the target at a tilt (heights in the target's work
/// frame): the source's wall, leaning away from the target by the tilt below the lip, passes over
/// the rim's edge `to_rim` (horizontally) from the lip at least `above_edge` above it and
/// `from_wall` from it, and the lip is never below `least_z`. The default never binds.
struct LipClearance {
  double rim_z = 0;       ///< the rim's top
  double to_rim = 0;      ///< metres from the lip to the rim's edge below the source's wall
  double above_edge = 0;  ///< metres, vertically
  double from_wall = 0;   ///< metres, square to the wall
  double least_z = -std::numeric_limits<double>::infinity();
  /// The lowest lip height at `tilt` radians (past upright the wall no longer leans below the
  /// lip).
  double lip_z(double tilt) const;
};

struct PourGeometry {
  Pose map_T_target_work;  ///< the target container's work frame
  Vec3 lip_offset;         ///< where the source's lip goes, in the target's work frame (knowledge)
  /// how far the lip may come down as the source tilts past the pre-tilt (it keeps the height
  /// it has at the pre-tilt above `clearance.lip_z`)
  LipClearance clearance;
  Pose gripper_T_source;  ///< the held source in the gripper's frame (from the grasp)
  Mat3 work_R_gripper = Mat3::Identity();  ///< gripper orientation in the target's work frame
                                           ///< at approach (the grasp's, relative to the robot)
  Vec3 source_size;       ///< the source's intrinsic size (its lip is on the rim of its top)
  double lip_drop = 0;    ///< how far below the rim the lip is (m): a spout's depth
  double tilt_angle = 0;  ///< radians
  double pre_tilt = 0;    ///< radians: the source's tilt as it comes over the target
  int tilt_steps = 10;    ///< waypoints of the tilt segment
  double retract = 0.08;  ///< how far above the approach pose to come from and go back to (m)
};

/// What the source turns about while pouring: the gripper pose at the approach (source
/// upright), the lip's place in map at the pre-tilt and the horizontal tilt axis through it
/// (map). Past the pre-tilt the lip comes down as far as its clearance over the rim allows: the
/// more the source leans, the lower its wall passes over the rim, and the shorter the stream
/// falls.
struct PourPivot {
  Pose approach = Pose::Identity();
  Vec3 lip = Vec3::Zero(), axis = Vec3::UnitY();
  double pre_tilt = 0;  ///< radians
  LipClearance clearance;
  /// How far (m) the lip is below `lip` at `angle` radians of tilt (never faster than 0.5 m per
  /// radian).
  double descent(double angle) const;
  /// The gripper pose with the source tilted `angle` radians from upright.
  Pose tilted(double angle) const;
};
PourPivot pour_pivot(const PourGeometry& g, PourSide side);

/// Segments "approach" (above, then the lip at its place, the source pre-tilted), "tilt"
/// (tilt_steps poses turning about the lip to tilt_angle), "tilt-back" (the reverse, back to the
/// pre-tilt) and "retract" (above).
/// The source, held upright at approach, turns its top toward the target's centre.
std::vector<TrajectorySegment> pouring_trajectory(const PourGeometry& g, PourSide side, Arm arm);

/// The lip of a held upright source in map when the gripper is at map_T_gripper: the point of
/// the source's top rim furthest along `toward` (a horizontal unit vector in map), `drop` below
/// it (a spout's notch).
Vec3 source_lip(const Pose& map_T_gripper, const Pose& gripper_T_source, const Vec3& source_size,
                const Vec3& toward, double drop = 0);

/// Putting back what a grasp at map_T_grasp took up: "pre-place" (`lift_height` straight above),
/// "place", "retreat" (back along the approach by `pregrasp_distance`, as the grasp came in).
std::vector<TrajectorySegment> put_back_trajectory(const Pose& map_T_grasp,
                                                   double pregrasp_distance, double lift_height,
                                                   Arm arm);
/// `segments` as those of `role` acting on `object`: each labelled segment_label(role, phase).
std::vector<TrajectorySegment> in_role(std::vector<TrajectorySegment> segments, SegmentRole role,
                                       const std::string& object);

/// Picking up: "pre-grasp" (offset back along the approach), "grasp", "lift" (straight up).
std::vector<TrajectorySegment> grasp_trajectory(const Pose& map_T_grasp, double pregrasp_distance,
                                                double lift_height, Arm arm);

/// A tool-frame orientation for a grasp: the gripper's x (approach direction) and z, in the
/// frame they are given in. @throws InputError if they are not orthogonal unit-ish vectors.
Mat3 gripper_orientation(const Vec3& approach_x, const Vec3& up_z);

}  // namespace cutpour
