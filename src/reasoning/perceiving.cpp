// Grounding the actions that move the head, the base or the arms without objects: detecting,
// looking, navigating, parking and the atomic arm motions.
#include "grounding.hpp"

namespace cutpour::grounding {
namespace {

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

constexpr double kNavigateGap = 0.55;  // m from a footprint: the thesis' robot from the counter
constexpr double kBaseHalf = 0.35;     // m: half the PR2's base (0.668 m square) and a margin

constexpr double kForDistances[] = {0.45, 0.55, 0.65, 0.75, 0.85};  // m, base from the object
constexpr int kForBearings = 24;                                    // directions around the object
constexpr double kForTurn = 0.35;  // rad the base may turn from facing the object

constexpr double kRobotHeight = 2.0;  // m: what the base and the mast may run into

/// The base's footprint, a square kBaseHalf from its centre turned with the base, stands on the
/// floor at `at` and overlaps no kitchen body below kRobotHeight (separating axes, seen from
/// above: the bodies' axes and the square's).
bool base_clear(const WorldView& w, const Pose& at) {
  const Eigen::Vector2d c = at.translation().head<2>();
  const Eigen::Vector2d u = at.linear().col(0).head<2>(), v = at.linear().col(1).head<2>();
  for (const KitchenBody& b : w.kitchen().bodies) {
    if (b.type == "floor" || b.box.min.z() > kRobotHeight) continue;
    const Eigen::Vector2d d = c - b.box.center().head<2>(), h = b.box.half_extents().head<2>();
    const bool apart =
        std::abs(d.x()) > h.x() + kBaseHalf * (std::abs(u.x()) + std::abs(v.x())) ||
        std::abs(d.y()) > h.y() + kBaseHalf * (std::abs(u.y()) + std::abs(v.y())) ||
        std::abs(d.dot(u)) > kBaseHalf + h.x() * std::abs(u.x()) + h.y() * std::abs(u.y()) ||
        std::abs(d.dot(v)) > kBaseHalf + h.x() * std::abs(v.x()) + h.y() * std::abs(v.y());
    if (!apart) return false;
  }
  return w.kitchen().on_floor(c.x(), c.y());
}

/// Nothing of the kitchen stands between a base at (x, y) and `point`, on the level line to it
/// at its height (a wall between a counter and the floor behind it).
bool nothing_between(const WorldView& w, double x, double y, const Vec3& point) {
  for (const KitchenBody& b : w.kitchen().bodies)
    if (b.type != "floor" && b.box.intersects_segment(Vec3(x, y, point.z()), point)) return false;
  return true;
}

/// A navigation target and what choosing it costs (the drive, m, and more).
struct Candidate {
  ResolvedAction action;
  double cost;
};

void push_cheapest_first(std::vector<Candidate>& found, std::vector<ResolvedAction>& out) {
  std::stable_sort(found.begin(), found.end(),
                   [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  for (Candidate& c : found) out.push_back(std::move(c.action));
}

ResolvedAction action_of(const Designator& d, const Pose& base) {
  ResolvedAction a;
  a.type = parse_action_type(d.type());
  a.map_T_base = base;
  return a;
}

}  // namespace

void resolve_detecting(const Designator& d, const WorldView& w, const Pose& base, Why&,
                       std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  const ObjectState o = ground(d.designator("object"), w).front();
  a.object = o.name, a.object_type = o.type;
  a.details = LookDetails{o.pose.translation()};
  a.explanations["look_point"] = fmt::format("look at {} where the world last saw it", o.name);
  out.push_back(std::move(a));
}

void resolve_looking(const Designator& d, const WorldView& w, const Pose& base, Why&,
                     std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  std::string why;
  a.details = LookDetails{point_of(d, w, &why)};
  a.explanations["look_point"] = why;
  out.push_back(std::move(a));
}

/// Navigating near something: base poses facing it from each of its four sides, `gap` from
/// its footprint (the designator's distance, else kNavigateGap), where the base's own
/// footprint stands on the floor clear of every kitchen body; nearest the robot first.
void resolve_navigating_near(const Designator& d, const Designator& location, const WorldView& w,
                             const Pose& base, std::vector<ResolvedAction>& out) {
  const Designator& near = location.designator("near");
  const std::set<std::string> places = matching_places(near, w);
  if (places.empty())
    throw Failure(FailureKind::ObjectNowhereToBeFound,
                  fmt::format("nothing in the world is {}", describe(near)));
  const Value* given = location.find("distance");
  const double gap = given ? given->as_number() : kNavigateGap;
  std::vector<Candidate> found;
  for (const std::string& place : places) {
    const AABB box = footprint(w, place);
    const Vec3 c = box.center(), half = box.size() / 2;
    const struct {
      Vec3 toward;  // from the base to the place
      const char* side;
    } sides[] = {{Vec3::UnitX(), "-x"},
                 {-Vec3::UnitX(), "+x"},
                 {Vec3::UnitY(), "-y"},
                 {-Vec3::UnitY(), "+y"}};
    for (const auto& s : sides) {
      const double reach = std::abs(s.toward.dot(half)) + gap;
      const double x = c.x() - s.toward.x() * reach, y = c.y() - s.toward.y() * reach;
      const Pose at = planar_pose(x, y, std::atan2(s.toward.y(), s.toward.x()));
      if (!base_clear(w, at)) continue;
      ResolvedAction a = action_of(d, base);
      a.details = NavigateDetails{at, {}, {}};
      a.explanations["target"] = fmt::format(
          "facing {} from its {} side, {:.2f} m from its footprint ({}), where the "
          "base is clear of the kitchen's bodies",
          place, s.side, gap, given ? "given" : "the default");
      found.push_back(
          {std::move(a), std::hypot(x - base.translation().x(), y - base.translation().y())});
    }
  }
  if (found.empty())
    throw Failure(
        FailureKind::NavigationPoseUnreachable,
        fmt::format("no place for the base {:.2f} m from {} on any side", gap, describe(near)));
  push_cheapest_first(found, out);
}

/// Navigating to where the robot reaches (reachable-for) or sees (visible-for) the location's
/// object: base poses around it, kForDistances from its centre at every kForBearings-th of a
/// turn, facing it or turned kForTurn toward one arm, where the base is clear of the kitchen's
/// bodies. reachable-for keeps those from which the reachability map reaches the object's centre
/// in at least kMinReach of its orientations (at the torso height that reaches best, which the
/// robot takes there); visible-for leaves the camera's view to the plan, which skips a place
/// that a projection does not see the object from. Cheapest first: the drive, plus kReachWeight
/// for each share of the orientations not reached.
void resolve_navigating_for(const Designator& d, const Designator& location, const WorldView& w,
                            const Pose& base, std::vector<ResolvedAction>& out) {
  const bool reach = location.has("reachable-for"), see = location.has("visible-for");
  for (const char* other : {"pose", "on", "near", "distance"})
    if (location.has(other))
      throw InputError(
          fmt::format("{}a location reachable-for or visible-for is around its "
                      "object; it cannot also have {}",
                      error_prefix(location.pos()), other));
  const auto target = location.find_designator("object");
  if (!target)
    throw InputError(
        fmt::format("{}a location reachable-for or visible-for needs (object ...): "
                    "reachable or visible for what?",
                    error_prefix(location.pos())));
  if (see) require_robot(w, location, "visible-for");
  const std::optional<Arm> arm = reach ? reaching_arm(w, location) : std::nullopt;
  const ReachabilityMaps* maps = reach ? &reachability_of(w, location) : nullptr;
  const ObjectState o = ground(*target, w).front();
  const Vec3 p = o.pose.translation();
  const int all = static_cast<int>(ReachabilityMap::orientations().size());
  std::vector<Candidate> found;
  for (double distance : kForDistances)
    for (int k = 0; k < kForBearings; ++k) {
      const double bearing = 2 * kPi * k / kForBearings;  // from the object to the base
      const double x = p.x() + distance * std::cos(bearing),
                   y = p.y() + distance * std::sin(bearing);
      if (!nothing_between(w, x, y, p)) continue;
      for (double turn : reach ? std::vector{0.0, kForTurn, -kForTurn} : std::vector{0.0}) {
        const Pose at = planar_pose(x, y, wrap_angle(bearing + kPi + turn));
        if (!base_clear(w, at)) continue;
        Reach r;
        if (reach) {
          r = best_reach(w, at, p, arm, *maps);
          if (r.orientations < kMinReach) continue;
        }
        ResolvedAction a = action_of(d, base);
        a.object = o.name, a.object_type = o.type;
        a.details = NavigateDetails{at, reach ? std::optional(r.torso) : std::nullopt,
                                    see ? std::vector{o.name} : std::vector<std::string>{}};
        std::string why = fmt::format(
            "{:.2f} m from {}'s centre, facing it{}, where the base is "
            "clear of the kitchen's bodies",
            distance, o.name,
            turn == 0  ? ""
            : turn > 0 ? " turned so that it lies to the right"
                       : " turned so that it lies to the left");
        if (reach)
          why += fmt::format(
              "; the {} arm reaches the centre in {} of the reachability map's {} "
              "orientations at torso {:.2f} m",
              arm_name(r.arm), r.orientations, all, r.torso);
        if (see) why += "; the head camera is to see it from there (the plan checks)";
        a.explanations["target"] = why;
        const double travel = std::hypot(x - base.translation().x(), y - base.translation().y());
        found.push_back({std::move(a), travel + (reach ? reach_penalty(r) : 0.0)});
      }
    }
  if (found.empty())
    throw Failure(FailureKind::NavigationPoseUnreachable,
                  fmt::format("no place for the base around {} from which the robot {}", o.name,
                              reach ? "reaches it" : "could see it"));
  push_cheapest_first(found, out);
}

void resolve_navigating(const Designator& d, const WorldView& w, const Pose& base, Why&,
                        std::vector<ResolvedAction>& out) {
  if (auto loc = d.find_designator("location");
      loc && (loc->has("reachable-for") || loc->has("visible-for")))
    return resolve_navigating_for(d, *loc, w, base, out);
  if (auto loc = d.find_designator("location"); loc && loc->find_designator("near"))
    return resolve_navigating_near(d, *loc, w, base, out);
  ResolvedAction a = action_of(d, base);
  const Value* p = d.find("pose");
  if (!p && d.find_designator("location")) p = d.find_designator("location")->find("pose");
  if (!p)
    throw Failure(FailureKind::DesignatorUnresolvable,
                  fmt::format("cannot ground {}: no target pose", describe(d)));
  const Pose target = pose_of(*p);
  a.details = NavigateDetails{
      planar_pose(target.translation().x(), target.translation().y(), yaw_of(target)), {}, {}};
  a.explanations["target"] = "the given pose, on the floor";
  out.push_back(std::move(a));
}

void resolve_parking(const Designator& d, const WorldView&, const Pose& base, Why&,
                     std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  if (auto arm = d.find_symbol("arm")) a.arm = arm_from(*arm);
  a.explanations["arm"] = a.arm ? "given" : "both arms";
  out.push_back(std::move(a));
}

void resolve_atomic(const Designator& d, const WorldView&, const Pose& base, Why&,
                    std::vector<ResolvedAction>& out) {
  ResolvedAction a = action_of(d, base);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const Value* poses = d.find(fmt::format("{}-poses", arm_name(arm)));
    if (!poses) continue;
    TrajectorySegment s{std::string(d.type()), arm, {}, Phase::Atomic, ""};
    for (const Value& p : poses->as_list()) s.poses.push_back(pose_of(p));
    if (!s.poses.empty()) a.segments.push_back(s);  // an empty list: that arm stays
  }
  a.details =
      AtomicDetails{parse_collision_mode(d.find_symbol("collision-mode").value_or("allow-all"))};
  a.explanations["collision_mode"] =
      d.has("collision-mode") ? "given" : "allow-all, as the thesis' atomic actions";
  out.push_back(std::move(a));
}

}  // namespace cutpour::grounding
