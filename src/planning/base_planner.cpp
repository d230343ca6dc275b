#include "cutpour/planning/base_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "cutpour/errors.hpp"
#include "ompl_support.hpp"

namespace cutpour {
namespace {

using namespace planning_detail;

/// OMPL's SE(2) with the motion-check resolution in metres and radians: a motion is checked in
/// as many equal steps as it takes for neither the xy move nor the turn of a step to exceed it.
class BaseSpace : public ob::SE2StateSpace {
 public:
  BaseSpace(double resolution, double yaw_resolution)
      : resolution_(resolution), yaw_resolution_(yaw_resolution) {}

  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    const auto* s = a->as<StateType>();
    const auto* t = b->as<StateType>();
    const double xy = std::hypot(t->getX() - s->getX(), t->getY() - s->getY());
    const double turn = std::abs(wrap(t->getYaw() - s->getYaw()));
    const double steps = std::max(xy / resolution_, turn / yaw_resolution_);
    return std::max(1u, static_cast<unsigned int>(std::ceil(steps)));
  }

 private:
  double resolution_, yaw_resolution_;
};

void require_finite(const Se2& p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
    throw InputError(
        fmt::format("BasePlanner: {} ({}, {}, {}) is not finite", what, p.x, p.y, p.yaw));
}

/// The OMPL objects of one query.
struct Query {
  Counters counters;
  ob::SpaceInformationPtr si;
  Eigen::Vector2d lower, upper;

  Query(const Eigen::Vector2d& lo, const Eigen::Vector2d& up, const BaseValidity& valid,
        const BasePlannerOptions& o)
      : lower(lo), upper(up) {
    auto space = std::make_shared<BaseSpace>(o.resolution, o.yaw_resolution);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, lo.x());
    bounds.setLow(1, lo.y());
    bounds.setHigh(0, up.x());
    bounds.setHigh(1, up.y());
    space->setBounds(bounds);
    si = make_space_information(
        space, {lo.x(), lo.y(), -std::numbers::pi}, {up.x(), up.y(), std::numbers::pi},
        [valid](const ob::State* s) {
          const auto* b = s->as<ob::SE2StateSpace::StateType>();
          return valid(b->getX(), b->getY(), b->getYaw());
        },
        &counters, o.seed);
  }

  ob::ScopedState<ob::SE2StateSpace> state(const Se2& p) const {
    ob::ScopedState<ob::SE2StateSpace> s(si);
    s->setXY(p.x, p.y);
    s->setYaw(wrap(p.yaw));
    return s;
  }

  /// Why `p` cannot be an end of the path, or "" if it can.
  std::string invalid(const Se2& p) const {
    const bool inside =
        p.x >= lower.x() && p.x <= upper.x() && p.y >= lower.y() && p.y <= upper.y();
    if (!inside)
      return fmt::format("({:.3f}, {:.3f}, {:.3f}) is outside the bounds x {}..{}, y {}..{}", p.x,
                         p.y, p.yaw, lower.x(), upper.x(), lower.y(), upper.y());
    if (!si->isValid(state(p).get()))
      return fmt::format("({:.3f}, {:.3f}, {:.3f}) is rejected by the validity check", p.x, p.y,
                         p.yaw);
    return "";
  }
};

Se2 se2_of(const std::vector<double>& reals) {
  return {reals[0], reals[1], reals[2]};
}

}  // namespace

BasePlanner::BasePlanner(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                         BaseValidity valid, BasePlannerOptions options)
    : lower_(lower), upper_(upper), valid_(std::move(valid)), options_(std::move(options)) {
  if (!lower.allFinite() || !upper.allFinite() || !(lower.array() < upper.array()).all())
    throw InputError(fmt::format("BasePlanner: bounds x {}..{}, y {}..{} are empty or not finite",
                                 lower.x(), upper.x(), lower.y(), upper.y()));
  if (!valid_) throw InputError("BasePlanner: no validity callback");
  const BasePlannerOptions& o = options_;
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.resolution) || !positive(o.yaw_resolution))
    throw InputError(fmt::format("BasePlanner: resolution {} m / {} rad must be positive",
                                 o.resolution, o.yaw_resolution));
  if (!(o.step >= o.resolution) || !(o.yaw_step >= o.yaw_resolution) || !std::isfinite(o.step) ||
      !std::isfinite(o.yaw_step))
    throw InputError(fmt::format("BasePlanner: step {} m / {} rad must be at least the resolution",
                                 o.step, o.yaw_step));
  if (!(o.range >= 0) || !std::isfinite(o.range) || o.budget.max_iterations <= 0 ||
      o.budget.max_checks <= 0 || o.budget.searches <= 0 || o.budget.shortcut_attempts < 0)
    throw InputError("BasePlanner: range must be >= 0, the budget's limits positive");
}

bool BasePlanner::straight_line_valid(const Se2& from, const Se2& to) const {
  require_finite(from, "from");
  require_finite(to, "to");
  Query q(lower_, upper_, valid_, options_);
  return q.invalid(from).empty() && q.invalid(to).empty() &&
         q.si->checkMotion(q.state(from).get(), q.state(to).get());
}

PlanResult<Se2> BasePlanner::plan(const Se2& start, const Se2& goal) const {
  require_finite(start, "start");
  require_finite(goal, "goal");
  Query q(lower_, upper_, valid_, options_);
  PlanResult<Se2> result;
  auto finish = [&] {
    result.stats.iterations = q.counters.iterations;
    result.stats.checks = q.counters.checks;
    return result;
  };
  if (const std::string why = q.invalid(start); !why.empty()) {
    result.reason = "start invalid: " + why;
    return finish();
  }
  if (const std::string why = q.invalid(goal); !why.empty()) {
    result.reason = "goal invalid: " + why;
    return finish();
  }
  const auto from = q.state(start), to = q.state(goal);
  const SearchOptions search_options{options_.budget, options_.range, options_.smooth,
                                     options_.seed};
  const Search found = search(q.si, from.get(), {to.get()}, search_options, q.counters);
  result.stats.straight = found.straight;
  if (!found.path) {
    result.reason = found.reason;
    return finish();
  }
  PlannedPath<Se2> path;
  for (const auto& c : corners(*found.path)) path.corners.push_back(se2_of(c));
  const int stride = std::min(stride_of(options_.step, options_.resolution),
                              stride_of(options_.yaw_step, options_.yaw_resolution));
  for (const auto& w : densified(*found.path, stride)) path.waypoints.push_back(se2_of(w));
  // The ends exactly as given (the planner wrapped their yaws).
  path.corners.front() = path.waypoints.front() = start;
  path.corners.back() = path.waypoints.back() = goal;
  result.path = std::move(path);
  return finish();
}

}  // namespace cutpour
