// Grounding picking up, placing and holding.
#include <algorithm>

#include "grounding.hpp"

namespace cutpour::grounding {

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
      const std::vector<ObjectGrasp> grasps = grasps_of(w, o, base);
      for (const ObjectGrasp& g : grasps) {
        if (auto want = d.find_symbol("grasp"); want && *want != g.name) continue;
        if (!grasp_is_physical(w, o, g.map_T_tool, g.name, why)) continue;
        for (bool turned : {false, true}) {
          ResolvedAction a;
          a.type = ActionType::PickingUp;
          a.object = o.name, a.object_type = o.type;
          a.arm = arm;
          a.grasp = g.name;
          a.grasp_turned = turned;
          // Open 1 cm wider than the object is across the fingers, at least as the knowledge says.
          const double across = width_across_fingers(w, o, g.map_T_tool);
          a.gripper_opening = std::min(std::max(m.opening, across + 0.01), max_opening(w));
          a.effort = m.effort;
          a.map_T_base = base;
          const TakeUpDistances moves =
              take_up_distances(w.objects(), o, o.pose, {m.pregrasp, m.lift});
          a.segments = grasp_trajectory(turned ? turned_over(g.map_T_tool) : g.map_T_tool,
                                        moves.pregrasp, moves.lift, arm);
          for (TrajectorySegment& s : a.segments) s.object = o.name;
          a.explanations["arm"] =
              d.has("arm") ? "given"
                           : fmt::format("{}: the hand on the object's side first", arm_name(arm));
          a.explanations["grasp"] =
              d.has("grasp") ? "given"
                             : fmt::format("{}{}: {}", g.name, turned ? " (hand turned)" : "",
                                           g.of_handle ? fmt::format("the handle of {}", o.name)
                                                       : fmt::format("{} knowledge", o.type));
          out.push_back(std::move(a));
        }
      }
      if (grasps.empty())
        why.note(FailureKind::DesignatorUnresolvable,
                 fmt::format("{} has no grasps in the knowledge", o.type));
    }
  }
}

namespace {

constexpr double kSpotStep = 0.05;       // m between the places tried on a surface
constexpr double kEdgeMargin = 0.03;     // m a placed object stays inside its surface's edge
constexpr double kSpotClearance = 0.02;  // m from every other object's footprint
constexpr size_t kMaxSpots = 8;          // places tried, best first
constexpr double kComfortAhead = 0.55;   // m ahead of the base: where the thesis' objects stand
constexpr double kNearSideWeight = 0.5;  // near: m of nearness worth 1 m toward the robot

/// A free place to put an object down: the point on the support's top under its centre.
struct Spot {
  Vec3 at;
  std::string why;
  double rank;
};

/// The top of a kitchen body or object (what is put on it rests there), and whether `p` lies
/// `margin` inside its footprint seen from above.
double top_of_place(const WorldView& w, const std::string& name) {
  return w.has_object(name) ? top_of(w.object(name)) : footprint(w, name).max.z();
}
bool inside_place(const WorldView& w, const std::string& name, const Vec3& p, double margin) {
  if (w.has_object(name)) return footprint_margin(w.object(name), p) >= margin;
  const AABB box = footprint(w, name);
  return p.x() >= box.min.x() + margin && p.x() <= box.max.x() - margin &&
         p.y() >= box.min.y() + margin && p.y() <= box.max.y() - margin;
}

/// Where `(a location (on X) (near Y) (distance D) (reachable-for R))` (any of them; without
/// `on`, on any work surface) lets `o`, turned as `turn`, be put down: a grid kSpotStep apart
/// over each support's top, the object's footprint kEdgeMargin inside the support's and
/// kSpotClearance from every other object's, within D (default kNearDistance) of Y's footprint,
/// and with reachable-for, a centre the reachability map reaches from where the robot stands.
/// Ranked by the distance from kComfortAhead in front of the robot (with near: the distance
/// from Y plus kNearSideWeight times that), plus kReachWeight for the share of the map's
/// orientations the holding arm does not reach there from here; at most kMaxSpots.
std::vector<Spot> spots_for(const Designator& loc, const WorldView& w, const ObjectState& o,
                            const Mat3& turn, Arm holding) {
  std::set<std::string> supports;
  if (auto on = loc.find_designator("on")) {
    supports = matching_places(*on, w);
  } else {
    for (const Surface& s : w.model().surfaces()) supports.insert(s.name);
  }
  const std::optional<Nearness> near = nearness_of(loc, w);
  // reachable-for keeps the places the map reaches from here; without it the map (when the
  // robot has one) ranks them for the holding hand.
  const bool reachable_for = loc.has("reachable-for");
  const ReachabilityMaps* maps =
      reachable_for ? &reachability_of(w, loc) : w.model().reachability();
  const std::optional<Arm> arm = reachable_for ? reaching_arm(w, loc) : std::optional(holding);
  const Pose base = base_pose(w);
  const Vec3 comfort = base * Vec3(kComfortAhead, 0, 0);
  // The object's corners turned as it will lie, relative to its centre.
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(turn * Vec3((i & 1 ? 0.5 : -0.5) * o.size.x(),
                                  (i & 2 ? 0.5 : -0.5) * o.size.y(),
                                  (i & 4 ? 0.5 : -0.5) * o.size.z()));
  Pose turned = Pose::Identity();
  turned.linear() = turn;
  const AABB extent = AABB{-o.size / 2, o.size / 2}.transformed(turned);
  std::vector<Spot> found;
  for (const std::string& support : supports) {
    if (support == o.name) continue;
    const AABB box = footprint(w, support);
    const double top = top_of_place(w, support);
    for (double x = box.min.x(); x <= box.max.x(); x += kSpotStep)
      for (double y = box.min.y(); y <= box.max.y(); y += kSpotStep) {
        const Vec3 at(x, y, top);
        if (!std::all_of(corners.begin(), corners.end(), [&](const Vec3& c) {
              return inside_place(w, support, at + c, kEdgeMargin);
            }))
          continue;
        const Vec3 centre = at + Vec3(0, 0, -extent.min.z());
        const AABB placed{centre + extent.min - Vec3(kSpotClearance, kSpotClearance, 0),
                          centre + extent.max + Vec3(kSpotClearance, kSpotClearance, 0)};
        const bool crowded = std::any_of(w.objects().begin(), w.objects().end(), [&](auto& other) {
          if (other.name == o.name || other.name == support || other.held_by) return false;
          AABB f = footprint(w, other.name);
          f.min.z() = std::max(f.min.z(), top);  // what stands on the support, not under it
          return f.intersects(placed);
        });
        if (crowded) continue;
        // Without near: nearest where the robot puts things down without moving, kComfortAhead
        // in front of its base (the edge nearest the base is too close for the arm to bend to).
        double rank = std::hypot(x - comfort.x(), y - comfort.y());
        std::string why = fmt::format("on {} at ({:.2f}, {:.2f}), {:.0f} cm from the other objects",
                                      support, x, y, kSpotClearance * 100);
        if (near) {
          double gap = std::numeric_limits<double>::infinity();
          std::string nearest;
          for (const std::string& n : near->places) {
            if (n == o.name || n == support) continue;
            const double d = footprint_distance(w, n, at);
            if (d < gap) gap = d, nearest = n;
          }
          if (!(gap <= near->within)) continue;
          // Nearest Y, and of those the side toward the robot (behind Y, the arm would reach
          // over it, and the far side of a counter is out of reach).
          rank = gap + kNearSideWeight * rank;
          why += fmt::format(", {:.2f} m from {}", gap, nearest);
        }
        if (maps) {
          const Reach r = best_reach(w, base, centre, arm, *maps);
          if (reachable_for && r.orientations < kMinReach) continue;
          const int all = static_cast<int>(ReachabilityMap::orientations().size());
          rank += reach_penalty(r);
          why += fmt::format(
              ", the {} arm reaches it from here in {} of the reachability map's "
              "{} orientations",
              arm_name(r.arm), r.orientations, all);
        }
        found.push_back({at, why, rank});
      }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Spot& a, const Spot& b) { return a.rank < b.rank; });
  if (found.size() > kMaxSpots) found.resize(kMaxSpots);
  return found;
}

/// The placing of `o`, held in `arm`'s hand so, at `spot` turned as `turn`, on the surface or
/// object below it.
void add_placing(const WorldView& w, const ObjectState& o, Arm arm, const Pose& gripper_T_object,
                 const Vec3& spot, const Mat3& turn, const std::string& where, const Pose& base,
                 Why& why, std::vector<ResolvedAction>& out) {
  const std::optional<Surface> surface = w.surface_below(spot);
  if (!surface) {
    why.note(FailureKind::DesignatorUnresolvable,
             fmt::format("no surface below ({:.2f}, {:.2f})", spot.x(), spot.y()));
    return;
  }
  // On the surface, or on an object on it (a cutting board).
  double top = surface->top;
  std::string on = surface->name;
  if (const std::optional<ObjectState> below = object_below(w.objects(), spot, o.name))
    if (top_of(*below) > top) top = top_of(*below), on = below->name;
  Pose map_T_object = o.pose;
  map_T_object.linear() = turn;
  map_T_object.translation() = Vec3(spot.x(), spot.y(), top + o.size.z() / 2 + 0.002);
  const Pose place = map_T_object * gripper_T_object.inverse();
  const Manipulation& m = manipulation_of(w, o.type);
  ResolvedAction a;
  a.type = ActionType::Placing;
  a.object = o.name, a.object_type = o.type;
  a.arm = arm;
  a.map_T_base = base;
  a.segments =
      in_role(put_back_trajectory(place, m.pregrasp, m.lift, arm), SegmentRole::Own, o.name);
  a.gripper_opening = std::min(m.opening, max_opening(w));
  a.explanations["arm"] = fmt::format("{}: the hand holding {}", arm_name(arm), o.name);
  a.explanations["location"] = fmt::format("{} (on {})", where, on);
  out.push_back(std::move(a));
}

}  // namespace

void resolve_placing(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  for (const ObjectState& o : ground(d.designator("object"), w)) {
    for (Arm arm : arms_to_try(d, "arm", {Arm::Right, Arm::Left})) {
      const std::optional<Pose> gripper_T_object = held_pose(w, arm, o.name);
      if (!gripper_T_object) {
        if (d.has("arm") || !o.held_by)  // else the other hand holds it: its failure counts
          why.note(FailureKind::DesignatorUnresolvable,
                   d.has("arm") ? fmt::format("{} is not in the {} hand", o.name, arm_name(arm))
                                : fmt::format("{} is in neither hand", o.name));
        continue;
      }
      // Where: the location's pose (turned as it says when it has an orientation), or the free
      // places it describes (spots_for), else straight below where it is now, on the surface.
      // Upright, heading as it does now, unless the pose turns it: a hand that parked tilts what
      // it holds (a cup of water 20 degrees), and it is not put down so.
      struct Place {
        Vec3 at;
        Mat3 turn;
        std::string why;
      };
      const Mat3 heading = Eigen::AngleAxisd(yaw_of(o.pose), Vec3::UnitZ()).toRotationMatrix();
      std::vector<Place> places{
          {o.pose.translation(), heading, "straight below, on the surface under it"}};
      if (auto loc = d.find_designator("location")) {
        if (const Value* p = loc->find("pose")) {
          const Pose at = pose_of(*p);
          places = {{at.translation(), p->as_list().size() == 7 ? at.linear() : heading,
                     "the location's pose"}};
        } else {
          // Heading as it does now; where that fits nowhere (a loaf longer than a board is
          // wide), turned a quarter in the hand.
          places.clear();
          for (const Mat3& turn :
               {heading, Mat3(heading * Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()))}) {
            for (const Spot& s : spots_for(*loc, w, o, turn, arm))
              places.push_back(
                  {s.at, turn, turn == heading ? s.why : s.why + ", turned a quarter"});
            if (!places.empty()) break;
          }
          if (places.empty())
            why.note(FailureKind::DesignatorUnresolvable,
                     fmt::format("no free place for {} {}", o.name, describe(*loc)));
        }
      }
      for (const Place& p : places)
        add_placing(w, o, arm, *gripper_T_object, p.at, p.turn, p.why, base, why, out);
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
    const Pose fw = food_work_frame(o, base);
    const Vec3 size = food_work_size(o, fw);
    for (Arm arm : arms_to_try(d, "arm", {Arm::Left, Arm::Right})) {
      if (held_object(w, arm)) {
        why.note(FailureKind::NoFreeHand, fmt::format("the {} hand is not free", arm_name(arm)));
        continue;
      }
      const Pose map_T_hold = hold_pose(
          o, fw, size, *m.hold,
          hold_offset(*m.hold, w.knowledge().type(o.type), size.y(), d.find_number("hold-offset")),
          arm);
      ResolvedAction a;
      a.type = ActionType::Holding;
      a.object = o.name, a.object_type = o.type;
      a.arm = arm;
      a.effort = m.effort;
      a.map_T_base = base;
      a.details = HoldDetails{m.hold->press ? HoldMode::Press : HoldMode::Grasp,
                              m.hold->press ? 0.0 : std::min(m.opening, max_opening(w))};
      a.segments = {
          {"pre-hold", arm, {with_z_offset(map_T_hold, kApproachHeight)}, Phase::PreHold, o.name},
          {"hold", arm, {map_T_hold}, Phase::Hold, o.name}};
      a.explanations["arm"] =
          d.has("arm") ? "given" : fmt::format("{}: holds the end on its own side", arm_name(arm));
      out.push_back(std::move(a));
    }
  }
}

}  // namespace cutpour::grounding
