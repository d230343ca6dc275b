// Choosing where to stand (docs/plans.md, "Choosing where to stand"): the base poses and torso
// heights tried in a projection, the first that reaches every pose of an alternative and sees
// what the plan detects.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/designators/sexpr.hpp"
#include "steps.hpp"

namespace cutpour {
namespace {

/// Base poses farther away than the search around `here` from which the action's work (the
/// centre of the first alternative's gripper poses) is straight ahead, or 0.1 or 0.2 m to a
/// side, at the distance the robot stands from the food in the thesis' setups: first with
/// here's heading (the robot moves along a counter: the second board of a task, a place to put
/// something down), then facing the work along each of the kitchen's axes (the robot comes from
/// anywhere; the counters are axis-aligned, so one of these faces the counter's free side), and
/// for a cut also across the food's length.
/// None when the action does not resolve.
/// The alternatives of an action as the robot would stand at a base pose (ResolveOptions::base).
using Resolver =
    std::function<std::vector<ResolvedAction>(const WorldView&, const ResolveOptions&)>;

std::vector<Pose> bases_facing_the_work(const Resolver& resolve_at, const WorldView& view,
                                        const Pose& here, double reach_ahead) {
  std::vector<ResolvedAction> alternatives;
  try {
    ResolveOptions ro;
    ro.base = here;
    alternatives = resolve_at(view, ro);
  } catch (const Failure&) {
    return {};
  }
  Vec3 sum = Vec3::Zero();
  int count = 0;
  if (!alternatives.empty())
    for (const TrajectorySegment& s : alternatives.front().segments)
      for (const Pose& p : s.poses) sum += p.translation(), ++count;
  if (count == 0) return {};
  const Vec3 work = sum / count;
  const double here_yaw = yaw_of(here);
  std::vector<double> yaws{here_yaw, 0.0, std::numbers::pi / 2, std::numbers::pi,
                           -std::numbers::pi / 2};
  // Long food is cut and held along its length, one hand at each end: facing it across its
  // length keeps both ends within reach, where facing it along its length puts one end far.
  const ResolvedAction& first = alternatives.front();
  if (first.type == ActionType::Cutting && view.has_object(first.object)) {
    const ObjectState& food = view.object(first.object);
    const Vec3 along = food.pose.linear().col(0);
    if (is_elongated(food.size) && std::hypot(along.x(), along.y()) > 1e-9) {
      const double across = std::atan2(along.y(), along.x()) + std::numbers::pi / 2;
      yaws.push_back(wrap_angle(across));
      yaws.push_back(wrap_angle(across + std::numbers::pi));
    }
  }
  std::vector<Pose> out;
  for (auto it = yaws.begin(); it != yaws.end(); ++it) {
    const double yaw = *it;
    if (std::any_of(yaws.begin(), it,
                    [&](double seen) { return std::abs(wrap_angle(yaw - seen)) < 1e-6; }))
      continue;
    const Pose heading = planar_pose(here.translation().x(), here.translation().y(), yaw);
    const Vec3 at = heading.inverse() * work;
    // From another heading the first alternative's poses (its arms chosen for `here`) may lie
    // farther in: stand back a little more when the nearest place collides.
    for (const double back : yaw == here_yaw ? std::vector{0.0} : std::vector{0.0, 0.1, 0.2})
      for (const double side : {0.0, 0.1, -0.1, 0.2, -0.2}) {
        const Vec3 shift(at.x() - reach_ahead - back, at.y() - side, 0);
        if (yaw != here_yaw || std::max(std::abs(shift.x()), std::abs(shift.y())) > 0.2 + 1e-9)
          out.push_back(heading * make_pose(shift));
      }
  }
  return out;
}

/// The base poses the placement tries, in order: the current one, those 0.1 and 0.2 m around it
/// and those facing the work (none but the current when the base is not to be chosen).
std::vector<Pose> candidate_bases(const Resolver& resolve_at, const WorldView& view,
                                  const Pose& here, const PerformOptions& options) {
  std::vector<Pose> bases{here};
  if (!options.choose_base) return bases;
  const double step = options.plan.base_search_step;
  for (double r : {step, 2 * step})
    for (double dx : {0.0, r, -r})
      for (double dy : {0.0, r, -r})
        if (std::max(std::abs(dx), std::abs(dy)) == r)
          bases.push_back(here * make_pose(Vec3(dx, dy, 0)));
  for (const Pose& b : bases_facing_the_work(resolve_at, view, here, options.plan.reach_ahead))
    bases.push_back(b);
  return bases;
}

/// The torso heights tried: the current one, then every step from the top, the nearest to the
/// current first (the torso is the slowest joint, 13 mm/s).
std::vector<double> candidate_torsos(const Joint& torso, double torso_now, double step) {
  std::vector<double> torsos;
  for (double t = torso.upper; t >= torso.lower - 1e-9; t -= step)
    torsos.push_back(std::max(t, torso.lower));
  std::stable_sort(torsos.begin(), torsos.end(), [&](double a, double b) {
    return std::abs(a - torso_now) < std::abs(b - torso_now);
  });
  torsos.insert(torsos.begin(), torso_now);
  return torsos;
}

/// The search over places: the first that reaches every pose and from which the camera sees
/// what the plan detects; else the first that reaches every pose, taken when none of the next
/// kSeeingSearch probes does both (the detection's retries may still see it from there).
class PlacementSearch {
 public:
  PlacementSearch(RobotInterface& robot, EpisodeLog& log) : robot_(robot), log_(log) {}
  /// The placement at `base` (projected at `as_reached`) if one of its alternatives and torso
  /// heights is the one to take; probes counted.
  std::optional<Placement> at(const Pose& base, const std::vector<ResolvedAction>& alternatives,
                              const std::vector<double>& torsos, Projection& projection,
                              int max_alternatives) {
    constexpr int kSeeingSearch = 100;
    for (size_t i = 0; i < alternatives.size() && static_cast<int>(i) < max_alternatives; ++i) {
      for (double t : torsos) {
        if (unseen_ && probed_ - unseen_probed_ >= kSeeingSearch) return best_unseen();
        ++probed_;
        if (!projection.reachable(alternatives[i], t)) continue;
        const bool seen = projection.sees(alternatives[i], t);
        if (!seen && unseen_) continue;
        std::vector<ResolvedAction> first = alternatives;
        std::rotate(first.begin(), first.begin() + i, first.begin() + i + 1);
        if (seen) return chosen({base, t, first}, i, true);
        unseen_ = Placement{base, t, first};
        unseen_index_ = i, unseen_probed_ = probed_;
      }
    }
    return std::nullopt;
  }
  /// The first place that reaches everything, unseen, if any.
  std::optional<Placement> best_unseen() {
    if (!unseen_) return std::nullopt;
    return chosen(*unseen_, unseen_index_, false);
  }
  int probed() const { return probed_; }

 private:
  Placement chosen(Placement p, size_t i, bool seen) {
    const std::array<double, 7> base = to_array(p.base);
    events::write(log_, robot_.time(),
                  events::PlacementChosen{
                      {base.begin(), base.end()}, p.torso, static_cast<int>(i), probed_, seen});
    return p;
  }

  RobotInterface& robot_;
  EpisodeLog& log_;
  int probed_ = 0;
  std::optional<Placement> unseen_;
  size_t unseen_index_ = 0;
  int unseen_probed_ = 0;
};

/// The placement search of both choose_placement()s; `what` names the action in the failure.
Placement choose_placement_of(const Resolver& resolve_at, const std::string& what,
                              RobotInterface& robot, EpisodeLog& log,
                              const PerformOptions& options) {
  const World& world = robot.belief();
  const WorldState now = world.state();
  const WorldView view(world.model(), now);
  Projection projection(world);  // what-if: the belief never moves
  const Pose here = robot.base();
  const std::vector<Pose> bases = candidate_bases(resolve_at, view, here, options);
  // Each is projected as the world will have it once the base is there, to the last bit: the
  // robot keeps x, y and yaw_of(base) and rebuilds its pose from them, and where it stands already
  // it keeps `here`. (A yaw one rounding apart, from planarising twice, turned a marginal pose's
  // IK from reachable in the projection to unreachable on arrival: campaign trial 937.)
  const auto as_reached = [&](const Pose& b) {
    return &b == &bases.front() ? here
                                : planar_pose(b.translation().x(), b.translation().y(), yaw_of(b));
  };
  const std::vector<double> torsos =
      candidate_torsos(world.robot_model().actuated_joint(robot.ik().torso_index()), robot.torso(),
                       options.plan.torso_step);
  std::optional<Failure> first_failure;
  PlacementSearch search(robot, log);
  for (const Pose& base : bases) {
    ResolveOptions ro;
    ro.base = as_reached(base);
    std::vector<ResolvedAction> alternatives;
    try {
      alternatives = resolve_at(view, ro);
    } catch (const Failure& f) {
      if (!first_failure) first_failure = f;
      continue;
    }
    if (!base.isApprox(here) && !projection.base_fits(*ro.base)) continue;
    if (std::optional<Placement> p =
            search.at(base, alternatives, torsos, projection, options.max_alternatives))
      return *p;
  }
  if (std::optional<Placement> p = search.best_unseen()) return *p;
  if (first_failure && search.probed() == 0) throw *first_failure;
  throw Failure(
      FailureKind::ObjectUnreachable,
      fmt::format("no base pose within 0.2 m or facing the work and no torso height reaches every "
                  "pose of {} ({} tried)",
                  what, search.probed()));
}

}  // namespace

Placement choose_placement(const Designator& d, RobotInterface& robot, EpisodeLog& log,
                           const PerformOptions& options) {
  return choose_placement_of(
      [&](const WorldView& view, const ResolveOptions& ro) { return resolve(d, view, ro); },
      to_sexpr(d), robot, log, options);
}

Placement choose_placement(const ResolvedAction& motions, RobotInterface& robot, EpisodeLog& log,
                           const PerformOptions& options) {
  return choose_placement_of(
      [&](const WorldView&, const ResolveOptions& ro) {
        ResolvedAction a = motions;
        a.map_T_base = *ro.base;
        return std::vector{a};
      },
      fmt::format("the motions of {}", motions.object), robot, log, options);
}

namespace steps {

namespace {
void go_to(const Placement& p, RobotInterface& robot, EpisodeLog& log) {
  if (!p.base.isApprox(robot.base())) {
    robot.park_arms();  // a hand left over the counter (something just put back) moves with it
    robot.move_base(p.base);
    events::write(log, robot.time(),
                  events::Recovery{"navigated to a base pose that reaches every pose"});
  }
  robot.move_torso(p.torso);
}
}  // namespace

void go_to_placement(const Designator& d, RobotInterface& robot, EpisodeLog& log,
                     const PerformOptions& options) {
  go_to(choose_placement(d, robot, log, options), robot, log);
}

void go_to_placement(const ResolvedAction& motions, RobotInterface& robot, EpisodeLog& log,
                     const PerformOptions& options) {
  go_to(choose_placement(motions, robot, log, options), robot, log);
}

}  // namespace steps
}  // namespace cutpour
