// Grounding pouring: which target, source, arm, side and grasp; the lip's place and the tilt.
#include <algorithm>
#include <cmath>
#include <optional>

#include "cutpour/fluid/fluid.hpp"
#include "cutpour/knowledge/shapes.hpp"
#include "cutpour/reasoning/choices.hpp"
#include "grounding.hpp"

namespace cutpour {

using namespace grounding;

namespace {

/// A grasp of a pour's source and how good it is (less is better): the source's handle where
/// the tilt is then a wrist roll, the hand pointing along the tilt axis (a mug is taken by its
/// handle) 0; the body grasp whose tilt is a wrist roll (from the front for a pour to the side,
/// from the arm's own side for a pour forward or back) 1; a handle whose tilt is not a roll 2.
struct RankedGrasp {
  std::string name;
  int rank = 0;
};

/// The grasps tried for a pour, best first: the designator's, else as RankedGrasp says.
std::vector<RankedGrasp> grasps_for(const Designator& d, const std::vector<ObjectGrasp>& grasps,
                                    PourSide side, const Vec3& tilt_axis, Arm arm) {
  if (auto g = d.find_symbol("grasp")) return {{std::string(*g), 0}};
  const bool lateral = side == PourSide::Left || side == PourSide::Right;
  std::vector<RankedGrasp> ranked{{lateral ? "front" : std::string(arm_name(arm)), 1}};
  for (const ObjectGrasp& g : grasps) {
    if (!g.of_handle) continue;
    const Vec3 approach = g.map_T_tool.linear().col(0);
    const bool rolls = std::abs(approach.dot(tilt_axis)) >= std::cos(kPi / 4) * approach.norm();
    ranked.push_back({g.name, rolls ? 0 : 2});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const RankedGrasp& a, const RankedGrasp& b) { return a.rank < b.rank; });
  return ranked;
}

/// A held source may hang tilted in the hand (a parked cup leans 25 deg) and stand beside the
/// robot: its frame is taken upright (turned by the rotation that takes its axis to the
/// vertical) and as if it stood at the target, so that its faces are chosen as for a source in
/// front. The rotation (identity for a source not held), and the pose so seen.
Mat3 uprighting_of(const ObjectState& source) {
  return source.held_by ? Mat3(Quat::FromTwoVectors(source.pose.linear().col(2), Vec3::UnitZ()))
                        : Mat3::Identity();
}
Pose source_as_seen(const ObjectState& source, const ObjectState& target) {
  Pose seen = source.pose;
  if (source.held_by) {
    seen.linear() = uprighting_of(source) * source.pose.linear();
    seen.translation() = target.pose.translation();
  }
  return seen;
}

/// The quarter turns about the vertical (0 to 3) by which the source is turned in the hand's way
/// to the target, against its work frame: so that its spout points toward the target (the
/// liquid leaves by it); else so that none of its handles does, over the edge the liquid leaves
/// by: none if it can, then a quarter either way, then a half turn. A source without handles or
/// spout is not turned.
int source_turn(const WorldView& w, const ObjectState& source, const ObjectState& target,
                const Pose& base, PourSide side) {
  const ObjectType& type = w.knowledge().type(source.type);
  const std::vector<Handle>& handles = type.handles;
  const Pose seen = source_as_seen(source, target);
  const Mat3 work_R_source =
      work_frame(seen, source.size, base).linear().transpose() * seen.linear();
  const Vec3 toward_target = -side_direction(side);
  for (int turn : {0, 1, 3, 2}) {
    const Mat3 turned = Eigen::AngleAxisd(-turn * kPi / 2, Vec3::UnitZ()).toRotationMatrix();
    if (type.spout.present()) {
      if ((turned * work_R_source * type.spout.side).dot(toward_target) > 0.5) return turn;
      continue;
    }
    if (std::none_of(handles.begin(), handles.end(), [&](const Handle& h) {
          return (turned * work_R_source * h.side).dot(toward_target) > 0.5;
        }))
      return turn;
  }
  return 0;
}

/// The source's work frame turned by `turn` quarter turns: the frame the pour lines up with the
/// target's.
Mat3 turned_work_frame(const Pose& source, const Vec3& size, const Pose& base, int turn) {
  return work_frame(source, size, base).linear() *
         Eigen::AngleAxisd(turn * kPi / 2, Vec3::UnitZ()).toRotationMatrix();
}

/// Whether the target's knowledge says where a source's lip goes poured from `side`; else the
/// reason is noted.
bool has_lip_for(const ObjectState& target, const std::string& side, const WorldView& w, Why& why) {
  if (manipulation_of(w, target.type).pour->lip.count(side)) return true;
  why.note(FailureKind::DesignatorUnresolvable,
           fmt::format("{} knowledge has no lip offset for pouring from the {} side", target.type,
                       side));
  return false;
}

/// Both hands on the source rank after every grasp of one (RankedGrasp): a source one hand can
/// pour from is taken first, leaving the other hand free.
constexpr int kTwoHandedRank = 3;

/// The ways to pour from `source` with both hands, each taking one of its two handles
/// (PourSpec::hands 2): the right arm leads, the left hand holds the other handle. The handles
/// must be to the robot's left and right as it stands (each hand on its own side) and stay
/// there: the source is not turned, and it pours forward or back over the edge between them.
void add_two_handed_choices(const Designator& d, const WorldView& w, const Pose& base,
                            const ObjectState& target, const ObjectState& source, size_t targets,
                            Why& why, std::vector<PourChoice>& out) {
  if (const auto given = d.find_symbol("arm"); given && *given != "both") {
    why.note(FailureKind::DesignatorUnresolvable,
             fmt::format("{} ({}) is poured with both hands, one on each handle: (arm both)",
                         source.name, source.type));
    return;
  }
  if (source.held_by) {
    why.note(FailureKind::DesignatorUnresolvable,
             fmt::format("{} is taken up with both hands, not poured from the {} hand holding it",
                         source.name, arm_name(*source.held_by)));
    return;
  }
  for (Arm arm : {Arm::Left, Arm::Right})
    if (!hand_free_for(w, arm, source.name)) {
      why.note(FailureKind::NoFreeHand,
               fmt::format("the {} hand holds something, and {} is poured with both hands",
                           arm_name(arm), source.name));
      return;
    }
  // Each arm's handle: the one on its side of the robot.
  std::vector<ObjectGrasp> handles;
  for (const ObjectGrasp& g : grasps_of(w, source, base))
    if (g.of_handle) handles.push_back(g);
  CUTPOUR_ASSERT(handles.size() == 2);  // the knowledge checks it
  const auto leftward = [&](const ObjectGrasp& g) {
    return (base.inverse() * g.map_T_tool.translation()).y();
  };
  if (leftward(handles[0]) < leftward(handles[1])) std::swap(handles[0], handles[1]);
  const double apart = leftward(handles[0]) - leftward(handles[1]);
  const double span =
      (handles[0].map_T_tool.translation() - handles[1].map_T_tool.translation()).head<2>().norm();
  if (apart < span * std::cos(kPi / 4)) {
    why.note(FailureKind::DesignatorUnresolvable,
             fmt::format("{}'s handles are not to the robot's left and right as it stands, one "
                         "for each hand",
                         source.name));
    return;
  }
  std::vector<std::string> sides = {"front", "back"};
  if (auto given = d.find_symbol("side")) sides = {std::string(*given)};
  for (const std::string& side_name : sides) {
    PourChoice c;
    c.target = target, c.source = source, c.targets = targets, c.sides_tried = sides;
    c.side = parse_pour_side(side_name);
    if (!has_lip_for(target, side_name, w, why)) continue;
    if (source_turn(w, source, target, base, c.side) != 0) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("poured from the {} side, {} would face away from {}: held by "
                           "both handles, it cannot be turned",
                           side_name,
                           w.knowledge().type(source.type).spout.present()
                               ? fmt::format("{}'s spout", source.name)
                               : fmt::format("a handle of {}", source.name),
                           target.name));
      continue;
    }
    if (!grasp_is_physical(w, source, handles[1].map_T_tool, handles[1].name, why) ||
        !grasp_is_physical(w, source, handles[0].map_T_tool, handles[0].name, why))
      continue;
    c.arm = Arm::Right, c.second_arm = Arm::Left;
    c.grasp = handles[1].name, c.map_T_grasp = handles[1].map_T_tool;
    c.second_grasp = handles[0].name, c.map_T_second_grasp = handles[0].map_T_tool;
    c.grasp_of_handle = true;
    c.grasp_rank = kTwoHandedRank;
    out.push_back(c);
  }
}

}  // namespace

std::vector<PourChoice> pour_choices(const Designator& d, const WorldView& w, const Pose& base,
                                     std::optional<Failure>& failure) {
  Why why;
  std::vector<PourChoice> out;
  const std::vector<ObjectState> targets = ground(d.designator("object"), w);
  for (const ObjectState& target : targets) {
    const Manipulation& target_m = manipulation_of(w, target.type);
    if (!target_m.pour || !target_m.pour->into) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} ({}) cannot be poured into", target.name, target.type));
      continue;
    }
    std::vector<ObjectState> sources;
    std::vector<std::string> not_sources;  // what the designator's source names but cannot be
    const std::optional<Designator> named = d.find_designator("source");
    for (const ObjectState& o : named ? ground(*named, w) : w.objects()) {
      if (o.name == target.name) continue;
      const Manipulation& m = manipulation_of(w, o.type);
      if (m.pour && m.pour->from &&
          !(m.grasps.empty() && w.knowledge().type(o.type).handles.empty()))
        sources.push_back(o);
      else if (named)
        not_sources.push_back(fmt::format("{} ({})", o.name, o.type));
    }
    std::stable_partition(sources.begin(), sources.end(),
                          [](const ObjectState& o) { return o.held_by.has_value(); });
    if (sources.empty()) {
      if (!not_sources.empty())
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("{} cannot be poured from: the knowledge has no pour from it",
                             fmt::join(not_sources, ", ")));
      else
        why.note(FailureKind::ObjectNowhereToBeFound,
                 fmt::format("nothing to pour from into {}", target.name));
      continue;
    }
    for (const ObjectState& source : sources) {
      if (manipulation_of(w, source.type).pour->hands == 2) {
        add_two_handed_choices(d, w, base, target, source, targets.size(), why, out);
        continue;
      }
      if (d.find_symbol("arm") == "both") {
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("{} ({}) is poured with one hand: both arms pour from a source with "
                             "two handles",
                             source.name, source.type));
        continue;
      }
      std::vector<Arm> preferred;
      if (source.held_by) {
        preferred = {*source.held_by};
      } else {  // the arm on the source's side first
        const double left = (base.inverse() * source.pose.translation()).y() -
                            (base.inverse() * target.pose.translation()).y();
        preferred = left >= 0 ? std::vector<Arm>{Arm::Left, Arm::Right}
                              : std::vector<Arm>{Arm::Right, Arm::Left};
      }
      for (Arm arm : arms_to_try(d, "arm", preferred)) {
        if (!hand_free_for(w, arm, source.name)) {
          why.note(FailureKind::NoFreeHand, fmt::format("the {} hand holds something other than {}",
                                                        arm_name(arm), source.name));
          continue;
        }
        const std::string own(arm_name(arm)), other(arm_name(other_arm(arm)));
        std::vector<std::string> sides = {own, "front", "back", other};
        if (auto given = d.find_symbol("side")) sides = {std::string(*given)};
        for (const std::string& side_name : sides) {
          PourChoice c;
          c.target = target, c.source = source, c.arm = arm;
          c.targets = targets.size();
          c.sides_tried = sides;
          c.side = parse_pour_side(side_name);
          if (!has_lip_for(target, side_name, w, why)) continue;
          c.gripper_T_source = held_pose(w, arm, source.name);
          c.source_turn = source_turn(w, source, target, base, c.side);
          if (c.gripper_T_source) {
            c.grasp = "held";
            c.map_T_grasp = w.link_pose(w.model().config().arm(arm).tool_frame);
            out.push_back(c);
            continue;
          }
          const std::vector<ObjectGrasp> grasps = grasps_of(w, source, base);
          // The tilt axis as the source stands now (the pour lines its turned work frame up
          // with the target's).
          const Vec3 tilt_axis = turned_work_frame(source.pose, source.size, base, c.source_turn) *
                                 Vec3::UnitZ().cross(side_direction(c.side));
          for (const RankedGrasp& ranked : grasps_for(d, grasps, c.side, tilt_axis, arm)) {
            const std::string& name = ranked.name;
            const auto grasp = std::find_if(grasps.begin(), grasps.end(),
                                            [&](const ObjectGrasp& g) { return g.name == name; });
            if (grasp == grasps.end()) {
              why.note(FailureKind::DesignatorUnresolvable,
                       fmt::format("{} has no grasp '{}'", source.type, name));
              continue;
            }
            if (!grasp_is_physical(w, source, grasp->map_T_tool, name, why)) continue;
            c.grasp = name;
            c.grasp_of_handle = grasp->of_handle;
            c.grasp_rank = ranked.rank;
            c.map_T_grasp = grasp->map_T_tool;
            out.push_back(c);
          }
        }
      }
    }
  }
  if (out.empty()) failure = why.failure;
  // A source with a handle is taken by it wherever the pour can be a wrist roll from it.
  std::stable_sort(out.begin(), out.end(), [](const PourChoice& a, const PourChoice& b) {
    return a.grasp_rank < b.grasp_rank;
  });
  return out;
}

namespace {

constexpr double kPreTiltMargin = 5 * kPi / 180;  // below the ideal liquid's onset
constexpr double kLeastPreTilt = 5 * kPi / 180;   // the knowledge's least pre-tilt
constexpr double kWallClearance = 0.0024;         // m from the source's wall to the rim's edge

/// The tilt (radians) at which an ideal liquid of the source's content starts to leave it,
/// tilted along the longer side of its cavity (the earlier); none while it is empty.
std::optional<double> ideal_onset_of(const WorldView& w, const ObjectState& source) {
  if (source.liquid_ml <= 0) return std::nullopt;
  const ObjectType& type = w.knowledge().type(source.type);
  const fluid::Container cavity{source.size, type.wall_thickness, type.spout};
  const Vec3 inner = cavity.inner_size();
  return fluid::ideal_onset_of(cavity, source.liquid_ml, std::max(inner.x(), inner.y()));
}

/// The source's tilt as it comes over the target (radians): the knowledge's pre-tilt, but
/// kPreTiltMargin below the ideal onset of its content, so that nothing flows before the lip is
/// over the target; at least kLeastPreTilt (a nearly full source spills at any tilt).
double pour_pre_tilt(const WorldView& w, const ObjectState& source) {
  const double knowledge = manipulation_of(w, source.type).pour->pre_tilt_deg * kPi / 180;
  const std::optional<double> onset = ideal_onset_of(w, source);
  return onset ? std::clamp(*onset - kPreTiltMargin, kLeastPreTilt, knowledge) : knowledge;
}

/// How low the source's lip may come over the target's rim on the pouring side: the wall below
/// the lip leans away by the tilt and passes over the rim's edge kRimClearance / 2 above it, and
/// kWallClearance from it at a small tilt, where that vertical gap leaves less (the collision
/// checks' margin is 2 mm); never below `lip`, the knowledge's place (inside the opening, low
/// over the rim).
LipClearance lip_clearance(const Vec3& lip, PourSide side, const Vec3& target_extent) {
  const Vec3 toward_side = side_direction(side);
  LipClearance c;
  c.rim_z = target_extent.z() / 2;
  c.to_rim = toward_side.cwiseAbs().dot(target_extent / 2) - toward_side.dot(lip);
  c.above_edge = kRimClearance / 2;
  c.from_wall = kWallClearance;
  c.least_z = lip.z();
  return c;
}

/// Points on a box's surface: on its edges 2 mm apart (where the box crosses the edge of what is
/// below it, its lowest point there is on an edge), and 9 by 9 on each face (a face over a
/// corner).
void add_surface_points(const BoxPart& part, std::vector<Vec3>& points) {
  const Vec3 half = part.extent / 2;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const int along = static_cast<int>(std::ceil(part.extent[axis] / 0.002));
    for (double sa : {-1.0, 1.0})
      for (double sb : {-1.0, 1.0})
        for (int i = 0; i <= along; ++i) {
          Vec3 u;
          u[axis] = (double(i) / along - 0.5) * part.extent[axis];
          u[a] = sa * half[a];
          u[b] = sb * half[b];
          points.push_back(part.centre + u);
        }
    constexpr int kGrid = 8;
    for (double face : {-1.0, 1.0})
      for (int i = 0; i <= kGrid; ++i)
        for (int j = 0; j <= kGrid; ++j) {
          Vec3 u;
          u[axis] = face * half[axis];
          u[a] = (double(i) / kGrid - 0.5) * part.extent[a];
          u[b] = (double(j) / kGrid - 0.5) * part.extent[b];
          points.push_back(part.centre + u);
        }
  }
}

/// How far the lip must rise so that, at every tilt from the pre-tilt to the most, the hand
/// (finger pads and palm) stays kRimClearance above the target where it is over it (the pads
/// hold the source on its lip side: the tilt is a wrist roll), and the source and the hand stay
/// that far above the other objects and the surface the target stands on (a tall source's
/// bottom swings low at a small tilt; the rolled palm dips toward what stands beside it).
double lip_rise(const PourGeometry& g, PourSide side, const PourChoice& c, const WorldView& w) {
  struct Obstacle {
    Pose inverse;          // map to the obstacle's frame
    Vec3 half;             // its half size there
    bool source_may_pass;  // the source over it: the target (lip_clearance keeps its rim clear)
  };
  std::vector<Obstacle> obstacles;
  for (const ObjectState& o : w.objects()) {
    if (o.name == c.source.name || o.held_by) continue;
    const std::vector<BoxPart> parts = grip_parts(o.size, w.knowledge().type(o.type).handles);
    for (size_t i = 0; i < parts.size(); ++i)  // the body, then its handles
      obstacles.push_back({(o.pose * Eigen::Translation3d(parts[i].centre)).inverse(),
                           parts[i].extent / 2, i == 0 && o.name == c.target.name});
  }
  if (const std::optional<Surface> below = w.surface_below(c.target.pose.translation())) {
    Pose top = Pose::Identity();
    top.translation() = Vec3((below->x_min + below->x_max) / 2, (below->y_min + below->y_max) / 2,
                             below->top - 0.5);
    obstacles.push_back(
        {top.inverse(),
         Vec3((below->x_max - below->x_min) / 2, (below->y_max - below->y_min) / 2, 0.5), false});
  }
  std::vector<Vec3> source_points;  // on the source and its handles, in its frame
  for (const BoxPart& part : grip_parts(g.source_size, w.knowledge().type(c.source.type).handles))
    add_surface_points(part, source_points);
  const PourPivot p = pour_pivot(g, side);
  const double width = width_across_fingers(w, c.source, c.map_T_grasp);
  const double second_width =
      c.second_arm ? width_across_fingers(w, c.source, c.map_T_second_grasp) : 0;
  double rise = 0;
  auto clear = [&](const Vec3& point, bool of_source) {
    for (const Obstacle& o : obstacles) {
      if (of_source && o.source_may_pass) continue;
      const Vec3 q = o.inverse * point;
      if (std::abs(q.x()) < o.half.x() + kRimClearance &&
          std::abs(q.y()) < o.half.y() + kRimClearance && q.z() < o.half.z() + kRimClearance)
        rise = std::max(rise, o.half.z() + kRimClearance - q.z());
    }
  };
  constexpr int kChecks = 10;
  for (int i = 0; i <= kChecks; ++i) {
    const Pose gripper = p.tilted(g.pre_tilt + (g.tilt_angle - g.pre_tilt) * i / kChecks);
    for (const Vec3& corner : hand_corners(w, c.arm, gripper, width)) clear(corner, false);
    if (c.second_arm)
      for (const Vec3& corner :
           hand_corners(w, *c.second_arm, gripper * c.map_T_grasp.inverse() * c.map_T_second_grasp,
                        second_width))
        clear(corner, false);
    const Pose source = gripper * g.gripper_T_source;
    for (const Vec3& point : source_points) clear(source * point, true);
  }
  return rise;
}

/// The other hand's segments of a pour with both hands: its own way to its handle and back from
/// it, and in between the acting hand's poses carried over to it (it keeps its place to them).
void add_second_hand_segments(ResolvedAction& a, const PourChoice& c, const Manipulation& sm) {
  const Arm second = *c.second_arm;
  std::vector<TrajectorySegment> added =
      in_role(grasp_trajectory(c.map_T_second_grasp, sm.pregrasp, sm.lift, second),
              SegmentRole::Source, c.source.name);
  for (TrajectorySegment s : a.segments) {
    if (s.role != SegmentRole::Own) continue;
    s.arm = second;
    for (Pose& p : s.poses) p = p * a.pour().tool_T_second;
    added.push_back(s);
  }
  for (const TrajectorySegment& s :
       in_role(put_back_trajectory(c.map_T_second_grasp, sm.pregrasp, sm.lift, second),
               SegmentRole::Source, c.source.name))
    added.push_back(s);
  a.segments.insert(a.segments.end(), added.begin(), added.end());
}

}  // namespace

ResolvedAction pour_action(const PourChoice& c, const Designator& d, const WorldView& w,
                           const Pose& base) {
  const Manipulation& sm = manipulation_of(w, c.source.type);
  const bool held = c.gripper_T_source.has_value();
  ResolvedAction a;
  a.type = ActionType::Pouring;
  a.object = c.target.name, a.object_type = c.target.type;
  a.tool = c.source.name, a.tool_type = c.source.type;
  a.arm = c.arm;
  a.grasp = c.grasp;
  a.tool_held = held;
  a.gripper_opening = std::min(sm.opening, max_opening(w));
  a.effort = sm.effort;
  a.map_T_base = base;
  PourDetails details;
  details.side = c.side;
  details.tilt_angle_deg = d.find_number("tilt-angle").value_or(sm.pour->tilt_angle_deg);
  details.duration = d.find_number("duration").value_or(sm.pour->duration);
  if (c.second_arm) {
    details.second_arm = c.second_arm;
    details.tool_T_second = c.map_T_grasp.inverse() * c.map_T_second_grasp;
  }
  a.details = details;
  if (!held)
    for (const TrajectorySegment& s :
         in_role(grasp_trajectory(c.map_T_grasp, sm.pregrasp, sm.lift, c.arm), SegmentRole::Source,
                 c.source.name))
      a.segments.push_back(s);
  PourGeometry g;
  g.map_T_target_work = work_frame(c.target.pose, c.target.size, base);
  const double pre_tilt = pour_pre_tilt(w, c.source);
  const Vec3 target_extent = work_size(c.target.pose, c.target.size, g.map_T_target_work);
  // The source comes in at the knowledge's lip place, raised until its wall clears the rim.
  g.lip_offset =
      manipulation_of(w, c.target.type).pour->lip.at(std::string(pour_side_name(c.side)));
  g.clearance = lip_clearance(g.lip_offset, c.side, target_extent);
  g.lip_offset.z() = g.clearance.lip_z(pre_tilt);
  g.gripper_T_source = held ? *c.gripper_T_source : c.map_T_grasp.inverse() * c.source.pose;
  // The hand holds the source as its grasp does relative to the source's (turned) work frame.
  const Mat3 uprighting = uprighting_of(c.source);
  const Mat3 map_R_work =
      turned_work_frame(source_as_seen(c.source, c.target), c.source.size, base, c.source_turn);
  g.work_R_gripper = map_R_work.transpose() * uprighting * c.map_T_grasp.linear();
  g.source_size = c.source.size;
  g.lip_drop = w.knowledge().type(c.source.type).spout.depth;
  g.tilt_angle = details.tilt_angle_deg * kPi / 180;
  g.pre_tilt = std::min(pre_tilt, g.tilt_angle);
  details.pre_tilt_deg = g.pre_tilt * 180 / kPi;
  details.lip_rise = lip_rise(g, c.side, c, w);
  g.lip_offset.z() += details.lip_rise;
  if (details.lip_rise > kHighLip) {
    // Raised over what stands by the target, the stream falls farther and from the lip near
    // the wall it splashes onto the rim (campaign pours beside the bottle, docs/results.md):
    // halfway to the opening's middle it lands clear of it. The rise is checked from there.
    const Vec3 side = side_direction(c.side);
    g.lip_offset -= side * side.dot(g.lip_offset) / 2;
    Vec3 knowledge_height = g.lip_offset;
    knowledge_height.z() = g.clearance.least_z;
    g.clearance = lip_clearance(knowledge_height, c.side, target_extent);
    g.lip_offset.z() = std::max(g.lip_offset.z(), g.clearance.lip_z(pre_tilt));
    g.lip_offset.z() += lip_rise(g, c.side, c, w);
  }
  details.pivot = pour_pivot(g, c.side);
  details.amount_ml = d.find_number("amount");
  a.details = details;
  for (TrajectorySegment s : pouring_trajectory(g, c.side, c.arm)) {
    s.object = c.target.name;
    a.segments.push_back(s);
  }
  if (!held)
    for (const TrajectorySegment& s :
         in_role(put_back_trajectory(c.map_T_grasp, sm.pregrasp, sm.lift, c.arm),
                 SegmentRole::Source, c.source.name))
      a.segments.push_back(s);
  if (c.second_arm) add_second_hand_segments(a, c, sm);
  return a;
}

namespace {

/// The name of a handle of the source that points down at the most tilt (more than 30 degrees
/// below level, on the edge the liquid leaves over), "" when none does.
std::string handle_under_the_stream(const PourChoice& c, const ResolvedAction& a,
                                    const WorldView& w) {
  const Pose gripper_T_source =
      c.gripper_T_source ? *c.gripper_T_source : c.map_T_grasp.inverse() * c.source.pose;
  const Mat3 tilted =
      (a.pour().pivot.tilted(a.pour().tilt_angle_deg * kPi / 180) * gripper_T_source).linear();
  for (const Handle& h : w.knowledge().type(c.source.type).handles) {
    if ((tilted * h.side).z() < -0.5) return h.name;
  }
  return "";
}

}  // namespace

void explain_pour(const PourChoice& c, const Designator& d, const WorldView& w, ResolvedAction& a) {
  const bool held = c.gripper_T_source.has_value();
  const std::string own(arm_name(c.arm));
  const bool lateral = c.side == PourSide::Left || c.side == PourSide::Right;
  const Vec3 lip =
      work_frame(c.target.pose, c.target.size, a.map_T_base).inverse() * a.pour().pivot.lip;
  auto& e = a.explanations;
  e["object"] = fmt::format("{}: the nearest of {} matching {}", c.target.name,
                            count_phrase(c.targets, "object"), describe(d.designator("object")));
  e["source"] = d.has("source")
                    ? fmt::format("{}: given", c.source.name)
                    : fmt::format("{} ({}): {}", c.source.name, c.source.type,
                                  held ? "already in the hand"
                                       : "the nearest object knowledge says can be poured from");
  e["arm"] = c.second_arm ? fmt::format(
                                "both{}: {} knowledge says it is poured with both hands; the {} "
                                "hand takes {}, the {} hand {}, each on its own side, and they "
                                "lift, carry and tilt it together",
                                d.has("arm") ? " (given)" : "", c.source.type, own, c.grasp,
                                arm_name(*c.second_arm), c.second_grasp)
             : d.has("arm") ? "given"
             : held         ? fmt::format("the {} hand already holds {}", own, c.source.name)
                            : fmt::format("{}: the hand on the source's side first", own);
  e["side"] = d.has("side")
                  ? "given"
                  : fmt::format("{}: sides tried in the order {}, {}", pour_side_name(c.side),
                                fmt::join(c.sides_tried, ", "),
                                c.second_arm ? "the edge between the hands (held in both, the "
                                               "source is not turned)"
                                             : "the arm's own side first");
  e["grasp"] = held             ? "the source is already held"
               : d.has("grasp") ? "given"
               : c.grasp_of_handle
                   ? fmt::format("{}: {} is taken by its handle", c.grasp, c.source.name)
                   : fmt::format("{}: {} the tilt is a roll of the wrist", c.grasp,
                                 lateral ? "from the front, so that tilting to the side"
                                         : "from the arm's side, so that tilting forward or back");
  e["tilt_angle"] = d.has("tilt-angle")
                        ? "given"
                        : fmt::format("{} degrees: {} knowledge (thesis default 100)",
                                      a.pour().tilt_angle_deg, c.source.type);
  const double knowledge_pre_tilt = manipulation_of(w, c.source.type).pour->pre_tilt_deg;
  e["pre_tilt"] =
      a.pour().pre_tilt_deg < std::min(knowledge_pre_tilt, a.pour().tilt_angle_deg) - 1e-9
          ? fmt::format(
                "{:.1f} degrees: {} knowledge says {}, but its {:.1f} ml would start to "
                "flow at {:.1f} (an ideal liquid)",
                a.pour().pre_tilt_deg, c.source.type, knowledge_pre_tilt, c.source.liquid_ml,
                ideal_onset_of(w, c.source).value_or(0) * 180 / kPi)
          : fmt::format("{:.1f} degrees: {} knowledge", a.pour().pre_tilt_deg, c.source.type);
  e["lip"] = fmt::format(
      "the source's lip goes to ({:.3f}, {:.3f}, {:.3f}) in {}'s work frame ({} knowledge, {} "
      "side; raised until the source and the fingers holding it clear the rim and the surface{}); "
      "it comes down {} as the source leans to {} degrees, its wall still clear of the rim",
      lip.x(), lip.y(), lip.z(), c.target.name, c.target.type, pour_side_name(c.side),
      a.pour().lip_rise > kHighLip
          ? fmt::format(", {} over what stands around it, and so moved halfway to the opening's "
                        "middle",
                        fmt_m(a.pour().lip_rise))
          : "",
      fmt_m(a.pour().pivot.descent(a.pour().tilt_angle_deg * kPi / 180)), a.pour().tilt_angle_deg);
}

namespace grounding {

void resolve_pouring(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  std::optional<Failure> failure;
  for (const PourChoice& c : pour_choices(d, w, base, failure)) {
    ResolvedAction a = pour_action(c, d, w, base);
    if (const std::string handle = handle_under_the_stream(c, a, w); !handle.empty()) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("poured from its {} side by the {} grasp, {}'s {} would hang under "
                           "the stream",
                           pour_side_name(c.side), c.grasp, c.source.name, handle));
      continue;
    }
    explain_pour(c, d, w, a);
    out.push_back(std::move(a));
  }
  if (failure) why.failure = failure;
}

}  // namespace grounding
}  // namespace cutpour
