#include "cutpour/reasoning/reasoning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/knowledge/colours.hpp"

namespace cutpour {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPadReach = 0.01;        // finger pads reach this far past the tool frame
constexpr double kPadHalfLength = 0.012;  // the pads' half extent across the fingers' closing
constexpr double kPadThickness = 0.01;    // a finger pad's thickness, outside the object
constexpr double kPadLength = 0.03;       // how far the pads reach back from their tips
constexpr int kMaxCuts = 100;             // cuts one cutting plan may make (docs/reasoning.md)
constexpr double kApproachHeight = 0.10;  // pre-hold / pre-place height over the target (m)
constexpr double kRimClearance = 0.01;    // an upright source's bottom over the target's rim (m)

Pose base_pose(const WorldView& w) {
  const BasePose& b = w.robot_state().base;
  return planar_pose(b.x, b.y, b.yaw);
}

const Manipulation& manipulation_of(const WorldView& w, const std::string& type) {
  return w.knowledge().type(type).manipulation;
}

Arm arm_from(std::string_view name) {
  return name == "left" ? Arm::Left : Arm::Right;
}

/// The tool-frame pose of a grasp in its grasp frame, perhaps rolled half a turn about x.
Pose grasp_pose(const GraspSpec& g, bool turned) {
  Pose p = g.pose();
  if (turned) p.linear() = p.linear() * Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix();
  return p;
}

/// map_T_grasp_frame of an object: its own frame or its work frame (knowledge decides).
Pose grasp_frame(const ObjectState& o, const Manipulation& m, const Pose& base) {
  return m.grasp_in_object_frame ? o.pose : work_frame(o.pose, o.size, base);
}

/// gripper_T_object of an object attached to an arm's hand.
std::optional<Pose> held_pose(const WorldView& w, Arm arm, const std::string& object) {
  if (held_object(w, arm) != object) return std::nullopt;
  return w.link_pose(w.model().config().arm(arm).tool_frame).inverse() * w.object_pose(object);
}

Pose with_z_offset(Pose p, double dz) {
  p.translation().z() += dz;
  return p;
}

/// The gripper's widest opening, from the robot description (both grippers open alike).
double max_opening(const WorldView& w) {
  return std::min(w.model().max_gripper_opening(Arm::Left),
                  w.model().max_gripper_opening(Arm::Right));
}

/// How wide `o` is across the fingers of a gripper at map_T_tool (the fingers close along the
/// tool frame's y).
double width_across_fingers(const ObjectState& o, const Pose& map_T_tool) {
  return (o.pose.linear().transpose() * map_T_tool.linear().col(1)).cwiseAbs().dot(o.size);
}

/// Where along the food's long axis the holding hand goes (|y| in the work frame): the
/// knowledge's offset, made for the type's own length, scaled to this food's length and kept
/// so that the pads lie on the food.
double hold_offset(const HoldSpec& hold, const ObjectType& type, double length) {
  const double nominal = type.size ? std::max(type.size->x(), type.size->y()) : length;
  return std::clamp(hold.offset * length / nominal, 0.0,
                    std::max(0.0, length / 2 - kPadHalfLength));
}

/// The holding hand's tool pose: from above at `offset` toward the hand's own end of the food,
/// the fingers across it, grasping below its top or pressing on it with the pads just touching.
Pose hold_pose(const Pose& map_T_work, const Vec3& work_size, const HoldSpec& hold, double offset,
               Arm arm) {
  const double s = side_sign(arm), top = work_size.z() / 2;
  // Pressing: the pads on the top (the hand is kinematic: deeper would shove the food).
  const Vec3 at(0, s * offset, hold.press ? top + kPadReach : top - hold.depth);
  return map_T_work * frame_from_xz(at, Vec3(0, 0, -1), Vec3(0, s, 0));
}

std::string describe(const Designator& d) {
  return to_sexpr(d);
}

std::string fmt_m(double v) {
  return fmt::format("{:.4g} m", v);
}

/// Arms to try: the designator's `key` if given, else the preferred order.
std::vector<Arm> arms_to_try(const Designator& d, std::string_view key,
                             std::vector<Arm> preferred) {
  if (auto a = d.find_symbol(key)) return {arm_from(*a)};
  return preferred;
}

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

/// True when a grasp of `o` with the tool frame at map_T_tool can physically be made: the object
/// fits the gripper's opening, and neither finger goes into what the object rests on (a front
/// grasp of a knife lying flat would need its lower finger under the blade). Else the reason is
/// noted.
bool grasp_is_physical(const WorldView& w, const ObjectState& o, const Pose& map_T_tool,
                       const std::string& grasp, Why& why) {
  const double width = width_across_fingers(o, map_T_tool);
  if (width > max_opening(w)) {
    why.note(
        FailureKind::DesignatorUnresolvable,
        fmt::format("{} is {} across the fingers of the {} grasp, but the gripper opens only {}",
                    o.name, fmt_m(width), grasp, fmt_m(max_opening(w))));
    return false;
  }
  if (!o.held_by) {
    const std::optional<Surface> below = w.surface_below(o.pose.translation());
    if (!below) return true;
    // The lowest corner of the two pads' boxes: along the fingers from their tips back, across
    // from the object's faces outward, and their width.
    double lowest = INFINITY;
    for (double x : {-kPadLength + kPadReach, kPadReach})
      for (double y : {width / 2, width / 2 + kPadThickness})
        for (double side : {-1.0, 1.0})
          for (double z : {-kPadHalfLength, kPadHalfLength})
            lowest = std::min(lowest, (map_T_tool * Vec3(x, side * y, z)).z());
    if (lowest < below->top - 0.001) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("the {} grasp of {} would put a finger {} into {}", grasp, o.name,
                           fmt_m(below->top - lowest), below->name));
      return false;
    }
  }
  return true;
}

/// The arm that the thesis' slicing position names, `(grasp left-top)` or `(grasp right-top)`.
std::optional<Arm> slice_position_arm(const Designator& d) {
  const std::optional<std::string_view> g = d.find_symbol("grasp");
  if (g == "left-top") return Arm::Right;
  if (g == "right-top") return Arm::Left;
  return std::nullopt;
}

/// Is the hand free for an object (empty, or already holding exactly this object)?
bool hand_free_for(const WorldView& w, Arm arm, const std::string& object) {
  const auto held = held_object(w, arm);
  return !held || *held == object;
}

std::vector<ObjectState> ground(const Designator& object, const WorldView& w) {
  std::vector<ObjectState> found = matching_objects(object, w);
  if (found.empty())
    throw Failure(FailureKind::ObjectNowhereToBeFound,
                  fmt::format("nothing in the world matches {}", describe(object)));
  return found;
}

std::string count_phrase(size_t n, const std::string& what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

// ---- cutting ----------------------------------------------------------------------------

/// The tools that can cut `food`: the designator's, or the knowledge's tool types in order of
/// preference; a tool already in a hand comes first.
std::vector<ObjectState> cutting_tools(const Designator& d, const WorldView& w, const CutSpec& cut,
                                       std::string* why) {
  std::vector<ObjectState> tools;
  auto add = [&](const ObjectState& o) {
    if (!manipulation_of(w, o.type).edge) return;
    for (const auto& t : tools)
      if (t.name == o.name) return;
    tools.push_back(o);
  };
  if (auto given = d.find_designator("tool")) {
    for (const auto& o : ground(*given, w)) add(o);
    *why = fmt::format("given: {}", describe(*given));
  } else {
    const std::vector<ObjectState> all = w.objects();
    for (const std::string& type : cut.tools)
      for (const auto& o : all)
        if (w.knowledge().has(type) && w.knowledge().is_a(o.type, type)) add(o);
    *why = fmt::format("knowledge: cut with {}", fmt::join(cut.tools, ", then "));
  }
  std::stable_partition(tools.begin(), tools.end(),
                        [&](const ObjectState& t) { return !t.attached_to.empty(); });
  return tools;
}

void resolve_cutting(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  const std::vector<ObjectState> foods = ground(d.designator("object"), w);
  for (const ObjectState& food : foods) {
    const Manipulation& fm = manipulation_of(w, food.type);
    if (!fm.cut || !fm.hold) {
      why.note(
          FailureKind::DesignatorUnresolvable,
          fmt::format("{} ({}) cannot be cut: the knowledge has no cut and hold entries for it",
                      food.name, food.type));
      continue;
    }
    const CutSpec& cut = *fm.cut;
    const HoldSpec& hold = *fm.hold;
    std::string tool_why;
    const std::vector<ObjectState> tools = cutting_tools(d, w, cut, &tool_why);
    if (tools.empty()) {
      why.note(FailureKind::NoSuitableTool, fmt::format("no tool in the world cuts {} ({}; {})",
                                                        food.name, food.type, tool_why));
      continue;
    }
    const Pose fw = work_frame(food.pose, food.size, base);
    const Vec3 fsize = work_size(food.pose, food.size, fw);
    const double thickness = d.find_number("slice-thickness").value_or(cut.thickness);
    const std::optional<double> count = d.find_number("slice-count");
    // The thesis' slicing positions: `(grasp left-top)` is where its listing 5.1 puts the knife,
    // at +x of its object frame, which (y away from the robot, z up) is the robot's right: the
    // right arm cuts there and the left holds; right-top is the mirror.
    const std::optional<Arm> slicing_arm = slice_position_arm(d);
    const std::optional<std::string_view> knife_grasp =
        slicing_arm ? std::nullopt : d.find_symbol("grasp");
    for (const ObjectState& tool : tools) {
      const Manipulation& tm = manipulation_of(w, tool.type);
      std::vector<Arm> preferred{Arm::Right, Arm::Left};
      if (tool.held_by) preferred = {*tool.held_by};
      if (auto h = d.find_symbol("holding-arm"); h && !d.has("arm"))
        preferred = {other_arm(arm_from(*h))};
      if (slicing_arm && !d.has("arm")) preferred = {*slicing_arm};
      for (Arm arm : arms_to_try(d, "arm", preferred)) {
        const Arm holder =
            d.find_symbol("holding-arm") ? arm_from(*d.find_symbol("holding-arm")) : other_arm(arm);
        if (holder == arm) continue;  // validate() refuses this; kept for safety
        if (slicing_arm && arm != *slicing_arm) {
          why.note(FailureKind::DesignatorUnresolvable,
                   fmt::format("the slicing position {} is at the food's {} end (the thesis' "
                               "object frame): the {} hand cannot cut there while the {} hand "
                               "holds the other end",
                               *d.find_symbol("grasp"), arm_name(*slicing_arm), arm_name(arm),
                               arm_name(holder)));
          continue;
        }
        if (!hand_free_for(w, arm, tool.name) || !hand_free_for(w, holder, food.name)) {
          why.note(
              FailureKind::NoFreeHand,
              fmt::format(
                  "the {} hand must take {} and the {} hand hold {}, but one holds something else",
                  arm_name(arm), tool.name, arm_name(holder), food.name));
          continue;
        }
        const double offset = hold_offset(hold, w.knowledge().type(food.type), fsize.y());
        CutRequest request;
        request.length = fsize.y();
        request.thickness = thickness;
        if (count) request.count = static_cast<int>(*count);
        request.hold_offset = offset;
        request.clearance = cut.clearance;
        request.thesis_rule = cut.thesis_rule;
        const CutPlan plan = plan_cuts(request, holder);
        if (plan.planes_y.empty() || (count && static_cast<int>(plan.planes_y.size()) < *count)) {
          why.note(FailureKind::DesignatorUnresolvable,
                   fmt::format("{} slices of {} fit on {} ({} long) with the {} hand holding it {} "
                               "from the centre",
                               plan.planes_y.size(), fmt_m(plan.thickness), food.name,
                               fmt_m(fsize.y()), arm_name(holder), fmt_m(offset)));
          continue;
        }
        if (static_cast<int>(plan.planes_y.size()) > kMaxCuts) {
          why.note(FailureKind::DesignatorUnresolvable,
                   fmt::format("{} cuts of {} on {} ({} long): a plan has at most {} cuts",
                               plan.planes_y.size(), fmt_m(plan.thickness), food.name,
                               fmt_m(fsize.y()), kMaxCuts));
          continue;
        }
        const std::optional<Pose> held = held_pose(w, arm, tool.name);
        std::vector<std::pair<const GraspSpec*, bool>> grasps;
        if (!held) {
          for (const GraspSpec& g : tm.grasps) {
            if (knife_grasp && *knife_grasp != g.name) continue;
            if (!grasp_is_physical(w, tool, grasp_frame(tool, tm, base) * g.pose(), g.name, why))
              continue;
            grasps.emplace_back(&g, false);
            grasps.emplace_back(&g, true);
          }
          if (grasps.empty()) {
            why.note(FailureKind::DesignatorUnresolvable,
                     fmt::format("{} has no grasp {}", tool.type, knife_grasp.value_or("")));
            continue;
          }
        } else {
          grasps.emplace_back(nullptr, false);
        }
        for (const auto& [grasp, turned] : grasps) {
          // knife_T_tool: from the grasp knowledge, or from how the knife is held now.
          const Pose knife_T_tool = held ? held->inverse() : grasp_pose(*grasp, turned);
          // The hand's palm trails the fingertips: the right hand holds the knife tip-away
          // (fingers pointing left, arm coming from the right), the left hand tip-toward.
          const bool natural_tip_away = arm == Arm::Right;
          for (bool tip_away : {natural_tip_away, !natural_tip_away}) {
            ResolvedAction a;
            a.type = "cutting";
            a.object = food.name, a.object_type = food.type;
            a.tool = tool.name, a.tool_type = tool.type;
            a.arm = arm, a.holding_arm = holder;
            a.grasp = held ? "held" : grasp->name;
            a.grasp_turned = turned;
            a.tool_held = held.has_value();
            a.tip_away = tip_away;
            a.hold = hold.press ? "press" : "grasp";
            a.slice_thickness = plan.thickness;
            a.slice_count = static_cast<int>(plan.planes_y.size());
            a.thesis_slices = plan.thesis_n;
            a.gripper_opening = std::min(tm.opening, max_opening(w));
            a.effort = tm.effort;
            a.hold_opening = hold.press ? 0.0 : std::min(fm.opening, max_opening(w));
            a.map_T_base = base;
            // Picking the knife up.
            if (!held) {
              const Pose map_T_grasp = grasp_frame(tool, tm, base) * knife_T_tool;
              for (TrajectorySegment s : grasp_trajectory(map_T_grasp, tm.pregrasp, tm.lift, arm)) {
                s.label = "tool-" + s.label;
                s.object = tool.name;
                a.segments.push_back(s);
              }
            }
            const Pose map_T_hold = hold_pose(fw, fsize, hold, offset, holder);
            a.segments.push_back({"pre-hold",
                                  holder,
                                  {with_z_offset(map_T_hold, kApproachHeight)},
                                  Phase::PreHold,
                                  food.name});
            a.segments.push_back({"hold", holder, {map_T_hold}, Phase::Hold, food.name});
            // The slices.
            SliceGeometry g;
            g.map_T_work = fw;
            g.work_size = fsize;
            g.gripper_T_edge = knife_T_tool.inverse() * tm.edge->pose();
            g.tip_away = tip_away;
            g.lean = tm.edge->lean_deg * kPi / 180;
            g.above = cut.above;
            g.stop = cut.stop;
            for (TrajectorySegment seg : slicing_trajectory(g, plan, arm)) {
              seg.object = food.name;
              a.segments.push_back(seg);
            }
            // Letting go of the food, then putting the knife back where it lay (the order the
            // plan follows: the free arms can then cross).
            a.segments.push_back({"release",
                                  holder,
                                  {with_z_offset(map_T_hold, kApproachHeight)},
                                  Phase::Release,
                                  food.name});
            if (!held) {
              const Pose map_T_place = grasp_frame(tool, tm, base) * knife_T_tool;
              a.segments.push_back({"tool-pre-place",
                                    arm,
                                    {with_z_offset(map_T_place, tm.lift)},
                                    Phase::PrePlace,
                                    tool.name});
              a.segments.push_back({"tool-place", arm, {map_T_place}, Phase::Place, tool.name});
              a.segments.push_back({"tool-retreat",
                                    arm,
                                    {with_z_offset(map_T_place, tm.pregrasp)},
                                    Phase::Retreat,
                                    tool.name});
            }

            a.explanations["object"] =
                fmt::format("{}: the nearest of {} matching {}", food.name,
                            count_phrase(foods.size(), "object"), describe(d.designator("object")));
            a.explanations["tool"] = fmt::format("{} ({}): {}{}", tool.name, tool.type, tool_why,
                                                 held ? "; already in the hand" : "");
            a.explanations["arm"] =
                d.has("arm") ? "given"
                : held       ? fmt::format("the {} hand already holds {}", arm_name(arm), tool.name)
                             : fmt::format(
                                   "{}: both assignments are alternatives; the right hand cuts first, as "
                                         "in most "
                                         "cutting in the MPII cooking data (thesis table 4.1)",
                                   arm_name(arm));
            a.explanations["holding_arm"] =
                fmt::format("{}: the free hand holds the food at its {} end", arm_name(holder),
                            arm_name(holder));
            a.explanations["grasp"] =
                held ? "the knife is already held: its current pose in the hand is used"
                     : fmt::format("{}{}: {} knowledge", grasp->name,
                                   turned ? " (hand turned)" : "", tool.type);
            a.explanations["hold"] =
                hold.press
                    ? fmt::format("press: {} ({} across) is wider than the gripper opens ({})",
                                  food.type, fmt_m(fsize.x()), fmt_m(max_opening(w)))
                    : fmt::format("grasp across {} ({}) {} below its top", food.type,
                                  fmt_m(fsize.x()), fmt_m(hold.depth));
            a.explanations["hold_position"] = fmt::format(
                "{} from the centre toward the {} end: {} knowledge says {} for its own length, "
                "scaled to this one's {}, the pads kept on the food",
                fmt_m(offset), arm_name(holder), food.type, fmt_m(hold.offset), fmt_m(fsize.y()));
            a.explanations["slice_thickness"] = fmt::format(
                "{}: L = length / N with N = round({} / {}) = {} (thesis 5.5.1), d from {}",
                fmt_m(plan.thickness), fmt_m(fsize.y()), fmt_m(thickness), plan.thesis_n,
                d.has("slice-thickness") ? "the designator" : food.type + " knowledge");
            a.explanations["slice_count"] =
                cut.thesis_rule
                    ? fmt::format(
                          "{}: {}the thesis' rule (knowledge: cut rule thesis): the first "
                          "cut one slice in from the free end, then N - 3 = {} more",
                          count_phrase(plan.planes_y.size(), "cut"),
                          count ? "the designator's count, at most " : "", plan.thesis_n - 3)
                    : fmt::format(
                          "{}: {}cut planes from one slice in at the free end toward the "
                          "holder, none within {} of the holding gripper ({} left out; "
                          "the thesis left out 3)",
                          count_phrase(plan.planes_y.size(), "cut"),
                          count ? "the designator's count of " : "", fmt_m(cut.clearance),
                          plan.dropped_near_holder);
            a.explanations["tip"] = fmt::format(
                "knife tip {} the robot{}", tip_away ? "away from" : "toward",
                tip_away == natural_tip_away ? ": the hand's arm then comes from its own side"
                                             : "");
            a.explanations["frame"] =
                "sides from the food's pose relative to the robot (work frame), so any yaw works";
            if (slicing_arm)
              a.explanations["slice_position"] = fmt::format(
                  "{} (given): the thesis' slicing position at +x of its object frame, the "
                  "robot's {}: the {} hand cuts, the {} holds",
                  *d.find_symbol("grasp"), arm_name(*slicing_arm), arm_name(arm), arm_name(holder));
            out.push_back(std::move(a));
          }
        }
      }
    }
  }
}

// ---- pouring ----------------------------------------------------------------------------

void resolve_pouring(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  const std::vector<ObjectState> targets = ground(d.designator("object"), w);
  for (const ObjectState& target : targets) {
    const Manipulation& target_m = manipulation_of(w, target.type);
    if (!target_m.pour || !target_m.pour->into) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} ({}) cannot be poured into", target.name, target.type));
      continue;
    }
    std::vector<ObjectState> sources;
    for (const ObjectState& o :
         d.find_designator("source") ? ground(*d.find_designator("source"), w) : w.objects()) {
      const Manipulation& m = manipulation_of(w, o.type);
      if (o.name != target.name && m.pour && m.pour->from && !m.grasps.empty())
        sources.push_back(o);
    }
    std::stable_partition(sources.begin(), sources.end(),
                          [](const ObjectState& o) { return !o.attached_to.empty(); });
    if (sources.empty()) {
      why.note(FailureKind::ObjectNowhereToBeFound,
               fmt::format("nothing to pour from into {}", target.name));
      continue;
    }
    const Pose tw = work_frame(target.pose, target.size, base);
    for (const ObjectState& source : sources) {
      const Manipulation& sm = manipulation_of(w, source.type);
      std::vector<Arm> preferred;
      if (!source.attached_to.empty()) {
        preferred = {source.attached_to[0] == 'l' ? Arm::Left : Arm::Right};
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
        const std::string own = std::string(arm_name(arm)),
                          other = std::string(arm_name(other_arm(arm)));
        std::vector<std::string> sides = {own, "front", "back", other};
        if (auto given = d.find_symbol("side")) sides = {std::string(*given)};
        for (const std::string& side_name : sides) {
          const PourSide side = parse_pour_side(side_name);
          if (!target_m.pour->lip.count(side_name)) {
            why.note(FailureKind::DesignatorUnresolvable,
                     fmt::format("{} knowledge has no lip offset for pouring from the {} side",
                                 target.type, side_name));
            continue;
          }
          const bool lateral = side == PourSide::Left || side == PourSide::Right;
          // Tilting is a wrist roll when the hand points along the tilt axis.
          const std::string grasp_name = d.find_symbol("grasp")
                                             ? std::string(*d.find_symbol("grasp"))
                                         : lateral ? "front"
                                                   : own;
          const std::optional<Pose> held = held_pose(w, arm, source.name);
          const GraspSpec* grasp = sm.grasp(grasp_name);
          if (!held && !grasp) {
            why.note(FailureKind::DesignatorUnresolvable,
                     fmt::format("{} has no grasp '{}'", source.type, grasp_name));
            continue;
          }
          const Pose sw = work_frame(source.pose, source.size, base);
          const Pose map_T_grasp = held ? w.link_pose(w.model().config().arm(arm).tool_frame)
                                        : grasp_frame(source, sm, base) * grasp->pose();
          if (!held && !grasp_is_physical(w, source, map_T_grasp, grasp_name, why)) continue;
          ResolvedAction a;
          a.type = "pouring";
          a.object = target.name, a.object_type = target.type;
          a.tool = source.name, a.tool_type = source.type;
          a.arm = arm;
          a.grasp = held ? "held" : grasp_name;
          a.tool_held = held.has_value();
          a.side = side;
          a.tilt_angle_deg = d.find_number("tilt-angle").value_or(sm.pour->tilt_angle_deg);
          a.duration = d.find_number("duration").value_or(sm.pour->duration);
          a.gripper_opening = std::min(sm.opening, max_opening(w));
          a.effort = sm.effort;
          a.map_T_base = base;
          if (!held) {
            for (TrajectorySegment s : grasp_trajectory(map_T_grasp, sm.pregrasp, sm.lift, arm)) {
              s.label = "source-" + s.label;
              s.object = source.name;
              a.segments.push_back(s);
            }
          }
          PourGeometry g;
          g.map_T_target_work = tw;
          // The knowledge's lip height, raised so that the upright source clears the target's rim.
          g.lip_offset = target_m.pour->lip.at(side_name);
          const Vec3 target_extent = work_size(target.pose, target.size, tw);
          g.lip_offset.z() =
              std::max(g.lip_offset.z(), target_extent.z() / 2 + source.size.z() + kRimClearance);
          g.gripper_T_source = held ? *held : map_T_grasp.inverse() * source.pose;
          g.work_R_gripper = held ? tw.linear().transpose() * map_T_grasp.linear()
                                  : sw.linear().transpose() * map_T_grasp.linear();
          g.source_size = source.size;
          g.tilt_angle = a.tilt_angle_deg * kPi / 180;
          for (TrajectorySegment s : pouring_trajectory(g, side, arm)) {
            s.object = target.name;
            a.segments.push_back(s);
          }
          if (!held) {
            a.segments.push_back({"source-pre-place",
                                  arm,
                                  {with_z_offset(map_T_grasp, sm.lift)},
                                  Phase::PrePlace,
                                  source.name});
            a.segments.push_back({"source-place", arm, {map_T_grasp}, Phase::Place, source.name});
            Pose retreat = map_T_grasp;
            retreat.translation() -= map_T_grasp.linear().col(0) * sm.pregrasp;
            a.segments.push_back({"source-retreat", arm, {retreat}, Phase::Retreat, source.name});
          }
          a.explanations["object"] =
              fmt::format("{}: the nearest of {} matching {}", target.name,
                          count_phrase(targets.size(), "object"), describe(d.designator("object")));
          a.explanations["source"] =
              d.has("source")
                  ? fmt::format("{}: given", source.name)
                  : fmt::format("{} ({}): {}", source.name, source.type,
                                held ? "already in the hand"
                                     : "the nearest object knowledge says can be poured from");
          a.explanations["arm"] =
              d.has("arm") ? "given"
              : held       ? fmt::format("the {} hand already holds {}", own, source.name)
                           : fmt::format("{}: the hand on the source's side first", own);
          a.explanations["side"] =
              d.has("side")
                  ? "given"
                  : fmt::format("{}: sides tried in the order {}, the arm's own side first",
                                side_name, fmt::join(sides, ", "));
          a.explanations["grasp"] =
              held ? "the source is already held"
              : d.has("grasp")
                  ? "given"
                  : fmt::format("{}: {} the tilt is a roll of the wrist", grasp_name,
                                lateral ? "from the front, so that tilting to the side"
                                        : "from the arm's side, so that tilting forward or back");
          a.explanations["tilt_angle"] =
              d.has("tilt-angle") ? "given"
                                  : fmt::format("{} degrees: {} knowledge (thesis default 100)",
                                                a.tilt_angle_deg, source.type);
          a.explanations["lip"] = fmt::format(
              "the source's lip goes to ({:.3f}, {:.3f}, {:.3f}) in {}'s work frame ({} knowledge, "
              "{} side)",
              g.lip_offset.x(), g.lip_offset.y(), g.lip_offset.z(), target.name, target.type,
              side_name);
          out.push_back(std::move(a));
        }
      }
    }
  }
}

// ---- picking up, placing, holding ---------------------------------------------------------

void resolve_picking_up(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                        std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    const Manipulation& m = manipulation_of(w, o.type);
    const double left = (base.inverse() * o.pose.translation()).y();
    for (Arm arm : arms_to_try(d, "arm",
                               left >= 0 ? std::vector<Arm>{Arm::Left, Arm::Right}
                                         : std::vector<Arm>{Arm::Right, Arm::Left})) {
      if (!hand_free_for(w, arm, o.name) || held_object(w, arm) == o.name) {
        why.note(FailureKind::NoFreeHand,
                 fmt::format("the {} hand is not free for {}", arm_name(arm), o.name));
        continue;
      }
      for (const GraspSpec& g : m.grasps) {
        if (auto want = d.find_symbol("grasp"); want && *want != g.name) continue;
        const Pose map_T_grasp = grasp_frame(o, m, base) * grasp_pose(g, false);
        if (!grasp_is_physical(w, o, map_T_grasp, g.name, why)) continue;
        for (bool turned : {false, true}) {
          ResolvedAction a;
          a.type = "picking-up";
          a.object = o.name, a.object_type = o.type;
          a.arm = arm;
          a.grasp = g.name;
          a.grasp_turned = turned;
          a.gripper_opening = std::min(m.opening, max_opening(w));
          a.effort = m.effort;
          a.map_T_base = base;
          a.segments = grasp_trajectory(grasp_frame(o, m, base) * grasp_pose(g, turned), m.pregrasp,
                                        m.lift, arm);
          for (TrajectorySegment& s : a.segments) s.object = o.name;
          a.explanations["arm"] =
              d.has("arm") ? "given"
                           : fmt::format("{}: the hand on the object's side first", arm_name(arm));
          a.explanations["grasp"] = d.has("grasp")
                                        ? "given"
                                        : fmt::format("{}{}: {} knowledge", g.name,
                                                      turned ? " (hand turned)" : "", o.type);
          out.push_back(std::move(a));
        }
      }
      if (m.grasps.empty())
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("{} has no grasps in the knowledge", o.type));
    }
  }
}

/// A validated pose value: (x y z) or (x y z qx qy qz qw).
Pose pose_of(const Value& v) {
  const ValueList& l = v.as_list();
  std::vector<double> n;
  for (const Value& x : l) n.push_back(x.as_number());
  if (n.size() == 3) return make_pose(Vec3(n[0], n[1], n[2]));
  return make_pose(Vec3(n[0], n[1], n[2]), Quat(n[6], n[3], n[4], n[5]));
}

void resolve_placing(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    for (Arm arm : arms_to_try(d, "arm", {Arm::Right, Arm::Left})) {
      const std::optional<Pose> gripper_T_object = held_pose(w, arm, o.name);
      if (!gripper_T_object) {
        why.note(FailureKind::DesignatorUnresolvable,
                 d.has("arm") ? fmt::format("{} is not in the {} hand", o.name, arm_name(arm))
                              : fmt::format("{} is in neither hand", o.name));
        continue;
      }
      // Where: the location's pose, else straight below where it is now, on the surface.
      Vec3 spot = o.pose.translation();
      std::string where = "straight below, on the surface under it";
      if (auto loc = d.find_designator("location")) {
        const Value* p = loc->find("pose");
        if (!p)
          throw Failure(
              FailureKind::DesignatorUnresolvable,
              fmt::format("cannot ground {}: a placing location needs a pose", describe(*loc)));
        spot = pose_of(*p).translation();
        where = "the location's pose";
      }
      const std::optional<Surface> surface = w.surface_below(spot);
      if (!surface) {
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("no surface below ({:.2f}, {:.2f})", spot.x(), spot.y()));
        continue;
      }
      Pose map_T_object = o.pose;
      map_T_object.translation() =
          Vec3(spot.x(), spot.y(), surface->top + w.object(o.name).size.z() / 2 + 0.002);
      const Pose place = map_T_object * gripper_T_object->inverse();
      ResolvedAction a;
      a.type = "placing";
      a.object = o.name, a.object_type = o.type;
      a.arm = arm;
      a.map_T_base = base;
      const Manipulation& m = manipulation_of(w, o.type);
      Pose retreat = place;
      retreat.translation() -= place.linear().col(0) * m.pregrasp;
      a.segments = {{"pre-place", arm, {with_z_offset(place, m.lift)}, Phase::PrePlace, o.name},
                    {"place", arm, {place}, Phase::Place, o.name},
                    {"retreat", arm, {retreat}, Phase::Retreat, o.name}};
      a.gripper_opening = std::min(m.opening, max_opening(w));
      a.explanations["arm"] = fmt::format("{}: the hand holding {}", arm_name(arm), o.name);
      a.explanations["location"] = fmt::format("{} ({})", where, surface->name);
      out.push_back(std::move(a));
    }
  }
}

void resolve_holding(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    const Manipulation& m = manipulation_of(w, o.type);
    if (!m.hold) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} has no hold knowledge", o.type));
      continue;
    }
    const Pose fw = work_frame(o.pose, o.size, base);
    const Vec3 size = work_size(o.pose, o.size, fw);
    for (Arm arm : arms_to_try(d, "arm", {Arm::Left, Arm::Right})) {
      if (held_object(w, arm)) {
        why.note(FailureKind::NoFreeHand, fmt::format("the {} hand is not free", arm_name(arm)));
        continue;
      }
      const Pose map_T_hold = hold_pose(
          fw, size, *m.hold, hold_offset(*m.hold, w.knowledge().type(o.type), size.y()), arm);
      ResolvedAction a;
      a.type = "holding";
      a.object = o.name, a.object_type = o.type;
      a.arm = arm;
      a.hold = m.hold->press ? "press" : "grasp";
      a.hold_opening = m.hold->press ? 0.0 : std::min(m.opening, max_opening(w));
      a.effort = m.effort;
      a.map_T_base = base;
      a.segments = {
          {"pre-hold", arm, {with_z_offset(map_T_hold, kApproachHeight)}, Phase::PreHold, o.name},
          {"hold", arm, {map_T_hold}, Phase::Hold, o.name}};
      a.explanations["arm"] =
          d.has("arm") ? "given" : fmt::format("{}: holds the end on its own side", arm_name(arm));
      out.push_back(std::move(a));
    }
  }
}

// ---- perception, navigation, head, arms ----------------------------------------------------

Vec3 point_of(const Designator& d, const WorldView& w, std::string* why) {
  if (auto o = d.find_designator("object")) {
    const ObjectState obj = ground(*o, w).front();
    *why = fmt::format("the centre of {}", obj.name);
    return obj.pose.translation();
  }
  const Value* p = d.find("pose");
  if (!p) {
    if (auto loc = d.find_designator("location")) p = loc->find("pose");
  }
  if (!p)
    throw Failure(FailureKind::DesignatorUnresolvable,
                  fmt::format("cannot ground {}: it names no object or pose", describe(d)));
  *why = "the given pose";
  return pose_of(*p).translation();
}

void resolve_other(const Designator& d, const WorldView& w, const Pose& base,
                   std::vector<ResolvedAction>& out) {
  const std::string type(d.type());
  const ActionSpec* spec = find_action_spec(type);
  ResolvedAction a;
  a.type = type;
  a.map_T_base = base;
  if (type == "detecting") {
    const ObjectState o = ground(d.designator("object"), w).front();
    a.object = o.name, a.object_type = o.type;
    a.look_point = o.pose.translation();
    a.explanations["look_point"] = fmt::format("look at {} where the world last saw it", o.name);
  } else if (type == "looking") {
    std::string why;
    a.look_point = point_of(d, w, &why);
    a.explanations["look_point"] = why;
  } else if (type == "navigating") {
    const Value* p = d.find("pose");
    if (!p && d.find_designator("location")) p = d.find_designator("location")->find("pose");
    if (!p)
      throw Failure(FailureKind::DesignatorUnresolvable,
                    fmt::format("cannot ground {}: no target pose", describe(d)));
    const Pose target = pose_of(*p);
    a.target_pose = planar_pose(target.translation().x(), target.translation().y(), yaw_of(target));
    a.explanations["target"] = "the given pose, on the floor";
  } else if (type == "parking") {
    if (auto arm = d.find_symbol("arm")) a.arm = arm_from(*arm);
    a.explanations["arm"] = a.arm ? "given" : "both arms";
  } else if (spec && spec->atomic) {
    for (const char* key : {"left-poses", "right-poses"}) {
      const Value* poses = d.find(key);
      if (!poses) continue;
      TrajectorySegment s{type, key[0] == 'l' ? Arm::Left : Arm::Right, {}, Phase::Atomic, ""};
      for (const Value& p : poses->as_list()) s.poses.push_back(pose_of(p));
      if (!s.poses.empty()) a.segments.push_back(s);  // an empty list: that arm stays
    }
    a.collision_mode = std::string(d.find_symbol("collision-mode").value_or("allow-all"));
    a.explanations["collision_mode"] =
        d.has("collision-mode") ? "given" : "allow-all, as the thesis' atomic actions";
  } else {
    throw Failure(FailureKind::DesignatorUnresolvable,
                  fmt::format("no grounding rule for actions of type '{}'", type));
  }
  out.push_back(std::move(a));
}

nlohmann::json pose_json(const Pose& p) {
  const auto a = to_array(p);
  nlohmann::json j = nlohmann::json::array();
  for (double v : a) j.push_back(std::round(v * 1e6) / 1e6);
  return j;
}

}  // namespace

std::optional<std::string> held_object(const WorldView& world, Arm arm) {
  for (const ObjectState& o : world.objects())
    if (o.held_by == arm) return o.name;
  return std::nullopt;
}

namespace {

constexpr double kPoseTolerance = 0.05;  // m: an object is at a pose within its box grown so much

/// True when `point` lies in the object's box grown by kPoseTolerance.
bool at_point(const ObjectState& o, const Vec3& point) {
  const Vec3 local = o.pose.inverse() * point;
  return ((local.cwiseAbs() - o.size / 2).array() <= kPoseTolerance).all();
}

/// The kitchen bodies and objects that `d` describes (by type, name and, for objects, the
/// rest of what matching_objects() checks).
std::set<std::string> matching_names(const Designator& d, const WorldView& w) {
  std::set<std::string> names;
  const std::string type(d.type());
  const std::optional<std::string> name = designated_name(d);
  if (!d.has("pose") && !d.has("location") && !d.has("colour")) {
    for (const KitchenBody& b : w.kitchen().bodies)
      if ((type.empty() || w.knowledge().is_a(b.type, type)) && (!name || b.name == *name))
        names.insert(b.name);
  }
  for (const ObjectState& o : matching_objects(d, w)) names.insert(o.name);
  return names;
}

/// True when `o` rests on one of `supports`, directly or on something resting on it.
bool rests_on(const WorldView& w, const ObjectState& o, const std::set<std::string>& supports) {
  std::string below = o.supported_by;
  for (int depth = 0; depth < 16 && !below.empty(); ++depth) {
    if (supports.count(below)) return true;
    if (!w.has_object(below)) return false;
    below = w.object(below).supported_by;
  }
  return false;
}

}  // namespace

std::optional<std::string> designated_name(const Designator& d) {
  const Value* v = d.find("name");
  if (!v) return std::nullopt;
  return std::string(v->is_symbol() ? v->as_symbol() : v->as_string());
}

std::vector<ObjectState> matching_objects(const Designator& object, const WorldView& world) {
  const std::string type(object.type());
  if (!type.empty() && !world.knowledge().has(type))
    throw InputError(fmt::format("{}unknown object type '{}'", error_prefix(object.pos()), type));
  const std::optional<std::string> name = designated_name(object);
  std::optional<Vec3> point;
  if (const Value* p = object.find("pose")) point = pose_of(*p).translation();
  std::optional<std::set<std::string>> supports;
  if (auto loc = object.find_designator("location")) {
    if (const Value* p = loc->find("pose")) point = pose_of(*p).translation();
    if (auto on = loc->find_designator("on")) supports = matching_names(*on, world);
  }
  const std::optional<std::string_view> colour = object.find_symbol("colour");
  std::vector<ObjectState> out;
  for (const ObjectState& o : world.objects()) {
    if (!type.empty() && !world.knowledge().is_a(o.type, type)) continue;
    if (name && o.name != *name) continue;
    if (point && !at_point(o, *point)) continue;
    if (supports && !rests_on(world, o, *supports)) continue;
    if (colour) {
      const auto& rgba = world.knowledge().type(o.type).colour;
      if (!rgba || colour_name(*rgba) != *colour) continue;
    }
    out.push_back(o);
  }
  const Vec3 base(world.robot_state().base.x, world.robot_state().base.y, 0);
  std::stable_sort(out.begin(), out.end(), [&](const ObjectState& a, const ObjectState& b) {
    const Vec3 pa(a.pose.translation().x(), a.pose.translation().y(), 0),
        pb(b.pose.translation().x(), b.pose.translation().y(), 0);
    return (pa - base).norm() < (pb - base).norm();
  });
  return out;
}

std::vector<ResolvedAction> resolve(const Designator& action, const World& world,
                                    const ResolveOptions& options) {
  const WorldState state = world.state();
  return resolve(action, WorldView(world.model(), state), options);
}

std::vector<ResolvedAction> resolve(const Designator& action, const WorldView& world,
                                    const ResolveOptions& options) {
  const Designator d = validate(action);
  if (d.kind() != Kind::Action)
    throw InputError(fmt::format("{}an action designator is needed, not {} designator",
                                 error_prefix(d.pos()), kind_name(d.kind())));
  const Pose base = options.base ? *options.base : base_pose(world);
  std::vector<ResolvedAction> out;
  Why why;
  const std::string type(d.type());
  if (type == "cutting")
    resolve_cutting(d, world, base, why, out);
  else if (type == "pouring")
    resolve_pouring(d, world, base, why, out);
  else if (type == "picking-up")
    resolve_picking_up(d, world, base, why, out);
  else if (type == "placing")
    resolve_placing(d, world, base, why, out);
  else if (type == "holding")
    resolve_holding(d, world, base, why, out);
  else
    resolve_other(d, world, base, out);
  if (out.empty())
    why.raise(FailureKind::DesignatorUnresolvable,
              fmt::format("no way to carry out {} in this world", describe(d)));
  if (static_cast<int>(out.size()) > options.max_alternatives) out.resize(options.max_alternatives);
  return out;
}

const TrajectorySegment* ResolvedAction::segment(const std::string& label) const {
  for (const TrajectorySegment& s : segments)
    if (s.label == label) return &s;
  return nullptr;
}

nlohmann::json ResolvedAction::to_json(bool with_poses) const {
  nlohmann::json j;
  j["type"] = type;
  auto opt = [&](const char* key, const std::string& v) {
    j[key] = v.empty() ? nlohmann::json() : nlohmann::json(v);
  };
  opt("object", object);
  opt("object_type", object_type);
  opt("tool", tool);
  opt("grasp", grasp);
  j["arm"] = arm ? nlohmann::json(arm_name(*arm)) : nlohmann::json();
  if (type == "cutting") {
    j["holding_arm"] = arm_name(*holding_arm);
    j["hold"] = hold;
    j["slice_thickness"] = std::round(slice_thickness * 1e6) / 1e6;
    j["slice_count"] = slice_count;
    j["thesis_slices"] = thesis_slices;
    j["tip"] = tip_away ? "away" : "toward";
  }
  if (type == "pouring") {
    j["source"] = tool;
    j["side"] = pour_side_name(*side);
    j["tilt_angle"] = tilt_angle_deg;
    j["duration"] = duration;
  }
  if (look_point) j["look_point"] = {look_point->x(), look_point->y(), look_point->z()};
  if (target_pose) j["target_pose"] = pose_json(*target_pose);
  if (collision_mode) j["collision_mode"] = *collision_mode;
  j["base"] = pose_json(map_T_base);
  nlohmann::json segs = nlohmann::json::array();
  for (const TrajectorySegment& s : segments) {
    nlohmann::json sj = {{"label", s.label}, {"arm", arm_name(s.arm)}};
    if (with_poses) {
      sj["poses"] = nlohmann::json::array();
      for (const Pose& p : s.poses) sj["poses"].push_back(pose_json(p));
    } else {
      sj["pose_count"] = s.poses.size();
    }
    segs.push_back(sj);
  }
  j["segments"] = segs;
  return j;
}

}  // namespace cutpour
