// The pouring flow controller (Yamaguchi and Atkeson) and the flow meter.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/fluid/fluid.hpp"

namespace cutpour::fluid {

PourGoal PourGoal::amount(double ml) {
  if (!std::isfinite(ml) || ml < 0) throw InputError(fmt::format("pour goal {} ml", ml));
  return {Kind::Amount, ml};
}

PourGoal PourGoal::until_full(double capacity_ml, double content_ml) {
  if (!std::isfinite(capacity_ml) || !std::isfinite(content_ml) || capacity_ml < 0 ||
      content_ml < 0)
    throw InputError(
        fmt::format("pour goal: capacity {} ml, content {} ml", capacity_ml, content_ml));
  return {Kind::UntilFull, std::max(0.0, capacity_ml - content_ml)};
}

FlowController::FlowController(const PourGoal& goal, const FlowControllerParams& params)
    : goal_(goal), params_(params) {
  if (!std::isfinite(goal.ml) || goal.ml < 0)
    throw InputError(fmt::format("pour goal {} ml", goal.ml));
  const FlowControllerParams& p = params_;
  for (double v :
       {p.fast_rate, p.slow_rate, p.target_flow, p.gain, p.max_rate, p.back_rate, p.max_tilt})
    if (!std::isfinite(v) || v <= 0)
      throw InputError(fmt::format("flow controller: parameter {} is not positive", v));
  for (double v : {p.slow_from, p.flow_start_ml, p.tilt_back_lag, p.empty_ml, p.dry_flow})
    if (!std::isfinite(v) || v < 0)
      throw InputError(fmt::format("flow controller: parameter {} is negative", v));
  if (!std::isfinite(p.min_tilt) || p.min_tilt < 0 || p.min_tilt >= p.max_tilt)
    throw InputError(fmt::format("flow controller: min_tilt {} is not in [0, max_tilt {})",
                                 p.min_tilt, p.max_tilt));
}

double FlowController::tilt_rate(const PourState& s, double dt) {
  if (!std::isfinite(dt) || dt <= 0) throw InputError(fmt::format("flow controller: dt {}", dt));
  const FlowControllerParams& p = params_;
  if (phase_ == Phase::Approach || phase_ == Phase::Regulate) {
    const bool dry = s.tilt >= p.max_tilt - 1e-9 && s.flow < p.dry_flow;
    const bool reached = goal_.kind == PourGoal::Kind::UntilEmpty
                             ? s.source_ml <= p.empty_ml
                             : s.poured + std::max(0.0, s.flow) * p.tilt_back_lag >= goal_.ml;
    if (reached || dry)
      phase_ = Phase::TiltBack;
    else if (phase_ == Phase::Approach && s.poured >= p.flow_start_ml)
      phase_ = Phase::Regulate;
  }
  if (phase_ == Phase::TiltBack && s.tilt <= p.min_tilt + 1e-9) phase_ = Phase::Done;
  double rate = 0;
  switch (phase_) {
    case Phase::Approach:
      // Fast up to slow_from (not past it within this step), then slowly.
      rate = s.tilt >= p.slow_from
                 ? p.slow_rate
                 : std::min(p.fast_rate, std::max((p.slow_from - s.tilt) / dt, p.slow_rate));
      break;
    case Phase::Regulate:
      rate = std::clamp(p.gain * (p.target_flow - s.flow), -p.max_rate, p.max_rate);
      break;
    case Phase::TiltBack:
      rate = -p.back_rate;
      break;
    case Phase::Done:
      return 0;
  }
  return std::clamp(rate, -std::max(0.0, s.tilt - p.min_tilt) / dt,
                    std::max(0.0, p.max_tilt - s.tilt) / dt);
}

double FlowMeter::update(double t, double poured_ml) {
  samples_.emplace_back(t, poured_ml);
  while (samples_.size() > 2 && samples_[1].first <= t - window_) samples_.erase(samples_.begin());
  const auto& [t0, v0] = samples_.front();
  return t > t0 ? (poured_ml - v0) / (t - t0) : 0;
}

}  // namespace cutpour::fluid
