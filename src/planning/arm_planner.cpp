#include "cutpour/planning/arm_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "cutpour/errors.hpp"
#include "ompl_support.hpp"

namespace cutpour {
namespace {

using namespace planning_detail;
constexpr double kPi = std::numbers::pi;
constexpr double kLimitTolerance = 1e-9;  // rad or m beyond a limit that still counts as within

/// Joint space: a box for bounded joints, a circle ([-pi, pi), wrapping) for continuous ones.
/// Distance is Euclidean over the (shorter-way) differences; a motion is checked in as many
/// equal steps as it takes for no joint to move more than the resolution in one.
class JointSpace : public ob::RealVectorStateSpace {
 public:
  JointSpace(const std::vector<JointBounds>& joints, double resolution)
      : RealVectorStateSpace(0), resolution_(resolution) {
    for (const JointBounds& j : joints) {
      continuous_.push_back(j.continuous);
      if (j.continuous)
        addDimension(-kPi, kPi);
      else
        addDimension(j.lower, j.upper);
    }
  }

  double difference(unsigned int i, const double* a, const double* b) const {
    return continuous_[i] ? wrap(b[i] - a[i]) : b[i] - a[i];
  }

  double distance(const ob::State* a, const ob::State* b) const override {
    const double* s = values(a);
    const double* t = values(b);
    double sum = 0;
    for (unsigned int i = 0; i < dimension_; ++i) sum += std::pow(difference(i, s, t), 2);
    return std::sqrt(sum);
  }

  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    const double* a = values(from);
    const double* b = values(to);
    double* out = state->as<StateType>()->values;
    for (unsigned int i = 0; i < dimension_; ++i) {
      const double v = a[i] + t * difference(i, a, b);
      out[i] = continuous_[i] ? wrap(v) : v;
    }
  }

  void enforceBounds(ob::State* state) const override {
    double* v = state->as<StateType>()->values;
    for (unsigned int i = 0; i < dimension_; ++i)
      v[i] = continuous_[i] ? wrap(v[i]) : std::clamp(v[i], bounds_.low[i], bounds_.high[i]);
  }

  double getMaximumExtent() const override {
    double sum = 0;
    for (unsigned int i = 0; i < dimension_; ++i)
      sum += std::pow(continuous_[i] ? kPi : bounds_.high[i] - bounds_.low[i], 2);
    return std::sqrt(sum);
  }

  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    const double* s = values(a);
    const double* t = values(b);
    double largest = 0;
    for (unsigned int i = 0; i < dimension_; ++i)
      largest = std::max(largest, std::abs(difference(i, s, t)));
    return std::max(1u, static_cast<unsigned int>(std::ceil(largest / resolution_)));
  }

 private:
  static const double* values(const ob::State* s) { return s->as<StateType>()->values; }

  std::vector<bool> continuous_;
  double resolution_;
};

std::string to_text(const Eigen::VectorXd& q) {
  std::string s = "(";
  for (int i = 0; i < q.size(); ++i) s += fmt::format("{}{:.3f}", i ? ", " : "", q[i]);
  return s + ")";
}

/// The OMPL objects of one query.
struct Query {
  Counters counters;
  ob::SpaceInformationPtr si;
  const std::vector<JointBounds>& joints;

  Query(const std::vector<JointBounds>& js, const ArmValidity& valid, const ArmPlannerOptions& o)
      : joints(js) {
    auto space = std::make_shared<JointSpace>(joints, o.resolution);
    std::vector<double> lower, upper;
    for (const JointBounds& j : joints) {
      lower.push_back(j.continuous ? -kPi : j.lower);
      upper.push_back(j.continuous ? kPi : j.upper);
    }
    const int n = static_cast<int>(joints.size());
    si = make_space_information(
        space, lower, upper,
        [valid, q = Eigen::VectorXd(n), n](const ob::State* s) mutable {
          q = Eigen::Map<const Eigen::VectorXd>(s->as<JointSpace::StateType>()->values, n);
          return valid(q);
        },
        &counters, o.seed);
  }

  /// The planning state of q: continuous joints wrapped, the others clamped by at most the
  /// tolerance.
  ob::ScopedState<> state(const Eigen::VectorXd& q) const {
    ob::ScopedState<> s(si);
    for (std::size_t i = 0; i < joints.size(); ++i)
      s[i] = joints[i].continuous ? wrap(q[i]) : std::clamp(q[i], joints[i].lower, joints[i].upper);
    return s;
  }

  /// Why q cannot be an end of the path, or "" if it can.
  std::string invalid(const Eigen::VectorXd& q) const {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const JointBounds& j = joints[i];
      if (!j.continuous && (q[i] < j.lower - kLimitTolerance || q[i] > j.upper + kLimitTolerance))
        return fmt::format("{} is outside the limits: joint {} at {:.4f}, limits {:.4f}..{:.4f}",
                           to_text(q), i, q[i], j.lower, j.upper);
    }
    if (!si->isValid(state(q).get()))
      return fmt::format("{} is rejected by the validity check", to_text(q));
    return "";
  }
};

}  // namespace

std::vector<JointBounds> joint_bounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() != upper.size())
    throw InputError(
        fmt::format("joint_bounds: {} lower but {} upper limits", lower.size(), upper.size()));
  std::vector<JointBounds> out;
  for (int i = 0; i < lower.size(); ++i) {
    const bool continuous = std::isinf(lower[i]) || std::isinf(upper[i]);
    out.push_back({continuous ? 0.0 : lower[i], continuous ? 0.0 : upper[i], continuous});
  }
  return out;
}

ArmPlanner::ArmPlanner(std::vector<JointBounds> joints, ArmValidity valid,
                       ArmPlannerOptions options)
    : joints_(std::move(joints)), valid_(std::move(valid)), options_(std::move(options)) {
  if (joints_.empty()) throw InputError("ArmPlanner: no joints");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointBounds& j = joints_[i];
    if (!j.continuous &&
        (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.lower <= j.upper)))
      throw InputError(fmt::format("ArmPlanner: joint {} limits {}..{} are empty or not finite", i,
                                   j.lower, j.upper));
  }
  if (!valid_) throw InputError("ArmPlanner: no validity callback");
  const ArmPlannerOptions& o = options_;
  if (!std::isfinite(o.resolution) || !(o.resolution > 0))
    throw InputError(fmt::format("ArmPlanner: resolution {} must be positive", o.resolution));
  if (!std::isfinite(o.step) || !(o.step >= o.resolution))
    throw InputError(fmt::format("ArmPlanner: step {} must be at least the resolution {}", o.step,
                                 o.resolution));
  if (!(o.range >= 0) || !std::isfinite(o.range) || o.budget.max_iterations <= 0 ||
      o.budget.max_checks <= 0 || o.budget.searches <= 0 || o.budget.shortcut_attempts < 0)
    throw InputError("ArmPlanner: range must be >= 0, the budget's limits positive");
}

namespace {
void require_configuration(const Eigen::VectorXd& q, int dof, const char* what) {
  if (q.size() != dof)
    throw InputError(fmt::format("ArmPlanner: {} has {} entries, not {}", what, q.size(), dof));
  if (!q.allFinite())
    throw InputError(fmt::format("ArmPlanner: {} {} is not finite", what, to_text(q)));
}
}  // namespace

bool ArmPlanner::straight_line_valid(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
  require_configuration(from, dof(), "from");
  require_configuration(to, dof(), "to");
  Query q(joints_, valid_, options_);
  return q.invalid(from).empty() && q.invalid(to).empty() &&
         q.si->checkMotion(q.state(from).get(), q.state(to).get());
}

PlanResult<Eigen::VectorXd> ArmPlanner::plan(const Eigen::VectorXd& start,
                                             const Eigen::VectorXd& goal) const {
  return plan_to_any(start, {goal});
}

PlanResult<Eigen::VectorXd> ArmPlanner::plan_to_any(
    const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals) const {
  require_configuration(start, dof(), "start");
  if (goals.empty()) throw InputError("ArmPlanner: no goal");
  for (const Eigen::VectorXd& g : goals) require_configuration(g, dof(), "goal");
  Query q(joints_, valid_, options_);
  PlanResult<Eigen::VectorXd> result;
  auto finish = [&] {
    result.stats.iterations = q.counters.iterations;
    result.stats.checks = q.counters.checks;
    return result;
  };
  if (const std::string why = q.invalid(start); !why.empty()) {
    result.reason = "start invalid: " + why;
    return finish();
  }
  std::vector<ob::ScopedState<>> goal_states;
  std::vector<std::size_t> goal_index;  // into `goals`
  std::string why_not;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (const std::string why = q.invalid(goals[i]); !why.empty()) {
      if (why_not.empty()) why_not = why;
    } else {
      goal_states.push_back(q.state(goals[i]));
      goal_index.push_back(i);
    }
  }
  if (goal_states.empty()) {
    result.reason = goals.size() == 1
                        ? "goal invalid: " + why_not
                        : fmt::format("goal invalid: all {} goals, e.g. {}", goals.size(), why_not);
    return finish();
  }
  std::vector<const ob::State*> ends;
  for (const auto& g : goal_states) ends.push_back(g.get());
  const auto from = q.state(start);
  const SearchOptions search_options{options_.budget, options_.range, options_.smooth,
                                     options_.seed};
  const Search found = search(q.si, from.get(), ends, search_options, q.counters);
  result.stats.straight = found.straight;
  if (!found.path) {
    result.reason = found.reason;
    return finish();
  }
  result.goal = goal_index[found.goal];
  const Eigen::VectorXd& goal = goals[result.goal];

  // Unwrap the continuous joints along the path from the exact start; end on the goal (up to
  // whole turns of the continuous joints).
  auto unwrapped = [&](const std::vector<std::vector<double>>& reals) {
    std::vector<Eigen::VectorXd> out{start};
    for (std::size_t k = 1; k < reals.size(); ++k) {
      Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(reals[k].data(), dof());
      for (int i = 0; i < dof(); ++i)
        if (joints_[i].continuous) v[i] = out.back()[i] + wrap(v[i] - out.back()[i]);
      out.push_back(v);
    }
    Eigen::VectorXd& last = out.back();
    for (int i = 0; i < dof(); ++i)
      last[i] = joints_[i].continuous
                    ? goal[i] + 2 * kPi * std::round((last[i] - goal[i]) / (2 * kPi))
                    : goal[i];
    return out;
  };
  PlannedPath<Eigen::VectorXd> path;
  path.corners = unwrapped(corners(*found.path));
  path.waypoints = unwrapped(densified(*found.path, stride_of(options_.step, options_.resolution)));
  result.path = std::move(path);
  return finish();
}

}  // namespace cutpour
