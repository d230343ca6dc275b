#include "cutpour/trajectories/trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

Vec3 horizontal(const Vec3& v) {
  return Vec3(v.x(), v.y(), 0);
}

/// The pose turned by `angle` about the axis through `point` along `axis` (map).
Pose turned_about(const Pose& pose, const Vec3& point, const Vec3& axis, double angle) {
  const Pose turn = Eigen::Translation3d(point) * Eigen::AngleAxisd(angle, axis.normalized()) *
                    Eigen::Translation3d(-point);
  return turn * pose;
}

}  // namespace

constexpr auto kPhaseNames = enum_names<Phase::Atomic>({
    {Phase::PreGrasp, "pre-grasp"},
    {Phase::Grasp, "grasp"},
    {Phase::Lift, "lift"},
    {Phase::PreHold, "pre-hold"},
    {Phase::Hold, "hold"},
    {Phase::Release, "release"},
    {Phase::SliceUp, "slice-up"},
    {Phase::SliceDown, "slice-down"},
    {Phase::Approach, "approach"},
    {Phase::Tilt, "tilt"},
    {Phase::TiltBack, "tilt-back"},
    {Phase::Retract, "retract"},
    {Phase::PrePlace, "pre-place"},
    {Phase::Place, "place"},
    {Phase::Retreat, "retreat"},
    {Phase::Atomic, "atomic"},
});
static_assert(kPhaseNames.complete());

std::string_view phase_name(Phase phase) {
  return kPhaseNames.name(phase);
}

constexpr auto kSegmentRoleNames = enum_names<SegmentRole::Source>({
    {SegmentRole::Own, "own"},
    {SegmentRole::Tool, "tool"},
    {SegmentRole::Source, "source"},
});
static_assert(kSegmentRoleNames.complete());

std::string_view segment_role_name(SegmentRole role) {
  return kSegmentRoleNames.name(role);
}

std::string segment_label(SegmentRole role, Phase phase) {
  if (role == SegmentRole::Own) return std::string(phase_name(phase));
  return fmt::format("{}-{}", segment_role_name(role), phase_name(phase));
}

bool is_elongated(const Vec3& size) {
  return size.x() > 1.3 * size.y();
}

Pose work_frame(const Pose& map_T_object, const Vec3& size, const Pose& map_T_base, bool along_x) {
  const Vec3 centre = map_T_object.translation();
  const Vec3 up = Vec3::UnitZ();
  const Vec3 base_left = horizontal(map_T_base.linear().col(1));
  if (along_x || is_elongated(size)) {
    Vec3 y = horizontal(map_T_object.linear().col(0));
    if (y.norm() < 1e-9) y = base_left;  // long axis vertical: fall back to the robot's left
    if (y.dot(base_left) < 0) y = -y;
    y.normalize();
    return frame_from_xz(centre, y.cross(up), up);
  }
  Vec3 away = horizontal(centre - map_T_base.translation());
  if (away.norm() < 1e-9) away = horizontal(map_T_base.linear().col(0));
  // Snapped to the object's own side axis nearest the robot's view: the hand meets a face.
  Vec3 best = away;
  double best_dot = -INFINITY;
  for (int axis = 0; axis < 2; ++axis) {
    const Vec3 a = horizontal(map_T_object.linear().col(axis));
    if (a.norm() < 1e-9) continue;
    for (double sign : {1.0, -1.0}) {
      const double d = sign * a.normalized().dot(away.normalized());
      if (d > best_dot) best_dot = d, best = sign * a;
    }
  }
  return frame_from_xz(centre, best, up);
}

Vec3 work_size(const Pose& map_T_object, const Vec3& size, const Pose& map_T_work) {
  const Mat3 r = map_T_work.linear().transpose() * map_T_object.linear();
  return r.cwiseAbs() * size;
}

namespace {
/// Whether a cut plane at work-frame y comes within the clearance of the holding gripper's
/// centre (at +s * hold_offset) or lies beyond it; `slack` lets a plane at the clearance exactly
/// pass despite the rounding.
bool near_holder(double y, double s, const CutRequest& request, double slack = 0) {
  return std::abs(y - s * request.hold_offset) < request.clearance - slack ||
         s * y > request.hold_offset;
}
}  // namespace

CutPlan plan_cuts(const CutRequest& request, Arm holding_arm) {
  CutPlan plan;
  if (!(request.length > 0) || !(request.thickness > 0)) return plan;
  plan.thesis_n = std::max(1, static_cast<int>(std::lround(request.length / request.thickness)));
  // The thesis divides the length into N equal slices; otherwise each slice is as thick as asked
  // and the heel is what remains.
  plan.thickness = request.thesis_rule ? request.length / plan.thesis_n : request.thickness;
  const double s = side_sign(holding_arm);  // the holder is at +s * hold_offset
  const double half = request.length / 2;
  // Plane k sits k slices in from the free end (-s * half): the first slice is on the food.
  const int last = request.thesis_rule
                       ? plan.thesis_n - 2
                       : static_cast<int>(std::ceil(request.length / plan.thickness - 1e-9)) - 1;
  for (int k = 1; k <= last; ++k) {
    const double y = -s * (half - k * plan.thickness);
    if (!request.thesis_rule && near_holder(y, s, request)) {
      ++plan.dropped_near_holder;
      continue;
    }
    if (request.count && static_cast<int>(plan.planes_y.size()) >= *request.count) break;
    plan.planes_y.push_back(y);
  }
  if (request.thesis_rule) plan.dropped_near_holder = std::max(0, plan.thesis_n - 1 - last);
  return plan;
}

CutPlan plan_equal_pieces(const CutRequest& request, int pieces, Arm holding_arm) {
  CutPlan plan;
  if (!(request.length > 0) || pieces < 2) return plan;
  plan.thickness = request.length / pieces;
  plan.thesis_n = pieces;
  const double s = side_sign(holding_arm), half = request.length / 2;
  for (int k = 1; k < pieces; ++k) {
    const double y = -s * (half - k * plan.thickness);
    // Quartering places the hold at the clearance from the quarter cut exactly.
    if (near_holder(y, s, request, 1e-9))
      ++plan.dropped_near_holder;
    else
      plan.planes_y.push_back(y);
  }
  if (plan.dropped_near_holder > 0) plan.planes_y.clear();  // unequal pieces are no halves
  return plan;
}

Pose edge_target(const SliceGeometry& g, double y, double z) {
  const Vec3 x(g.tip_away ? 1.0 : -1.0, 0, 0);
  return g.map_T_work * frame_from_xz(Vec3(0, y, z), x, Vec3::UnitZ()) *
         Eigen::AngleAxisd(-g.lean, Vec3::UnitX());
}

std::vector<TrajectorySegment> slicing_trajectory(const SliceGeometry& g, const CutPlan& plan,
                                                  Arm arm) {
  TrajectorySegment up{"slice-up", arm, {}, Phase::SliceUp, ""},
      down{"slice-down", arm, {}, Phase::SliceDown, ""};
  const Pose edge_T_gripper = g.gripper_T_edge.inverse();
  const double top = g.work_size.z() / 2, bottom = -g.work_size.z() / 2;
  for (double y : plan.planes_y) {
    up.poses.push_back(edge_target(g, y, top + g.above) * edge_T_gripper);
    down.poses.push_back(edge_target(g, y, bottom + g.stop) * edge_T_gripper);
  }
  return {up, down};
}

std::vector<Pose> stroke_down(const Pose& over, const Pose& down, const SawStroke& saw) {
  if (!(saw.amplitude > 0) || saw.passes < 1) return {down};
  std::vector<Pose> poses;
  const Vec3 along = saw.along.normalized();
  for (int i = 1; i <= saw.passes; ++i) {
    Pose p = down;
    const double t = static_cast<double>(i) / (saw.passes + 1);
    p.translation() = over.translation() + t * (down.translation() - over.translation()) +
                      (i % 2 == 1 ? 1.0 : -1.0) * saw.amplitude * along;
    poses.push_back(p);
  }
  poses.push_back(down);
  return poses;
}

PourSide parse_pour_side(std::string_view name) {
  if (const auto side = kPourSideNames.value(name)) return *side;
  throw InputError(fmt::format("unknown side '{}' ({})", name, kPourSideNames.list()));
}

Vec3 side_direction(PourSide side) {
  switch (side) {
    case PourSide::Left:
      return Vec3(0, 1, 0);
    case PourSide::Right:
      return Vec3(0, -1, 0);
    case PourSide::Front:
      return Vec3(-1, 0, 0);
    case PourSide::Back:
      return Vec3(1, 0, 0);
  }
  return Vec3(0, 1, 0);
}

Vec3 source_lip(const Pose& map_T_gripper, const Pose& gripper_T_source, const Vec3& source_size,
                const Vec3& toward, double drop) {
  const Pose map_T_source = map_T_gripper * gripper_T_source;
  const double rim = std::min(source_size.x(), source_size.y()) / 2;
  return map_T_source.translation() + map_T_source.linear().col(2) * (source_size.z() / 2 - drop) +
         horizontal(toward).normalized() * rim;
}

PourPivot pour_pivot(const PourGeometry& g, PourSide side) {
  const Mat3& work_R = g.map_T_target_work.linear();
  PourPivot p;
  p.lip = g.map_T_target_work * g.lip_offset;
  const Vec3 toward = -(work_R * side_direction(side));  // from the source toward the target
  // Approach: the upright source's lip at the lip target.
  p.approach.linear() = work_R * g.work_R_gripper;
  p.approach.translation() = Vec3::Zero();
  const Vec3 lip_at_origin =
      source_lip(p.approach, g.gripper_T_source, g.source_size, toward, g.lip_drop);
  p.approach.translation() = p.lip - lip_at_origin;
  // Tilt about the horizontal axis through the lip that turns the source's top toward `toward`.
  p.axis = Vec3::UnitZ().cross(toward).normalized();
  p.pre_tilt = g.pre_tilt;
  p.clearance = g.clearance;
  return p;
}

double LipClearance::lip_z(double tilt) const {
  const double lean = std::clamp(tilt, 1e-3, std::numbers::pi / 2);  // no division by 0
  const double wall = to_rim / std::tan(lean) + std::max(above_edge, from_wall / std::sin(lean));
  return std::max(least_z, rim_z + wall);
}

double PourPivot::descent(double angle) const {
  if (angle <= pre_tilt) return 0;
  // At most kMostDescentPerRad: a source coming in at a small pre-tilt would otherwise drop by
  // more than a metre per radian at first; at the flow control's 5 deg/s it now comes down at
  // most 4.4 cm/s, which one 1/30 s control step reaches at 1.3 m/s^2 (the carrying pace
  // accelerates at 1.5).
  constexpr double kMostDescentPerRad = 0.5;
  return std::max(0.0, std::min(clearance.lip_z(pre_tilt) - clearance.lip_z(angle),
                                kMostDescentPerRad * (angle - pre_tilt)));
}

Pose PourPivot::tilted(double angle) const {
  Pose p = turned_about(approach, lip, axis, angle);
  p.translation().z() -= descent(angle);
  return p;
}

std::vector<TrajectorySegment> pouring_trajectory(const PourGeometry& g, PourSide side, Arm arm) {
  const PourPivot p = pour_pivot(g, side);
  const Pose start = p.tilted(g.pre_tilt);
  Pose above = start;
  above.translation().z() += g.retract;
  TrajectorySegment tilt{"tilt", arm, {}, Phase::Tilt, ""},
      back{"tilt-back", arm, {}, Phase::TiltBack, ""};
  const int steps = std::max(1, g.tilt_steps);
  auto angle = [&](int i) { return g.pre_tilt + (g.tilt_angle - g.pre_tilt) * i / steps; };
  for (int i = 1; i <= steps; ++i) tilt.poses.push_back(p.tilted(angle(i)));
  for (int i = steps - 1; i >= 0; --i) back.poses.push_back(p.tilted(angle(i)));
  return {TrajectorySegment{"approach", arm, {above, start}, Phase::Approach, ""}, tilt, back,
          TrajectorySegment{"retract", arm, {above}, Phase::Retract, ""}};
}

std::vector<TrajectorySegment> grasp_trajectory(const Pose& map_T_grasp, double pregrasp_distance,
                                                double lift_height, Arm arm) {
  Pose pre = map_T_grasp;
  pre.translation() -= map_T_grasp.linear().col(0) * pregrasp_distance;  // back along the approach
  Pose lift = map_T_grasp;
  lift.translation().z() += lift_height;
  return {TrajectorySegment{"pre-grasp", arm, {pre}, Phase::PreGrasp, ""},
          TrajectorySegment{"grasp", arm, {map_T_grasp}, Phase::Grasp, ""},
          TrajectorySegment{"lift", arm, {lift}, Phase::Lift, ""}};
}

std::vector<TrajectorySegment> put_back_trajectory(const Pose& map_T_grasp,
                                                   double pregrasp_distance, double lift_height,
                                                   Arm arm) {
  Pose above = map_T_grasp;
  above.translation().z() += lift_height;
  Pose retreat = map_T_grasp;
  retreat.translation() -= map_T_grasp.linear().col(0) * pregrasp_distance;
  return {TrajectorySegment{"pre-place", arm, {above}, Phase::PrePlace, ""},
          TrajectorySegment{"place", arm, {map_T_grasp}, Phase::Place, ""},
          TrajectorySegment{"retreat", arm, {retreat}, Phase::Retreat, ""}};
}

std::vector<TrajectorySegment> in_role(std::vector<TrajectorySegment> segments, SegmentRole role,
                                       const std::string& object) {
  for (TrajectorySegment& s : segments) {
    s.role = role;
    s.label = segment_label(role, s.phase);
    s.object = object;
  }
  return segments;
}

Mat3 gripper_orientation(const Vec3& approach_x, const Vec3& up_z) {
  if (!approach_x.allFinite() || !up_z.allFinite() || approach_x.norm() < 1e-9 ||
      up_z.norm() < 1e-9 || std::abs(approach_x.normalized().dot(up_z.normalized())) > 1e-6) {
    throw InputError(
        fmt::format("gripper orientation: x ({}, {}, {}) and z ({}, {}, {}) must be orthogonal",
                    approach_x.x(), approach_x.y(), approach_x.z(), up_z.x(), up_z.y(), up_z.z()));
  }
  return frame_from_xz(Vec3::Zero(), approach_x, up_z).linear();
}

}  // namespace cutpour
