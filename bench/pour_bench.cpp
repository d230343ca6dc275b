#include "pour_bench.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour::bench {

using fluid::Collider;
using fluid::Container;

namespace {

constexpr double kCounterHeight = 0.85;
constexpr double kPi = 3.14159265358979323846;

Pose translation(const Vec3& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

}  // namespace

PourOutcome run_pour(const PourScenario& s) {
  if (!(s.frame > 0 && s.frame <= 0.1) || !(s.carry_time > 0) || !(s.hold_time >= 0) ||
      !(s.max_pour_time > 0))
    throw InputError("pour scenario: frame, carry, hold and pour times must be positive");
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  s.source.validate();
  s.target.validate();
  // The world: a floor (top at z = 0), a counter box, the target standing on it; the source's
  // lip `beyond_lip` before the target's centre (-x) and `lip_over_rim` above its rim.
  const Collider floor = Collider::box(Vec3(3, 3, 0.1), translation(Vec3(0, 0, -0.05)));
  const Collider counter =
      Collider::box(Vec3(0.6, 0.6, kCounterHeight), translation(Vec3(0, 0, kCounterHeight / 2)));
  const Pose target_pose = translation(Vec3(0, 0, kCounterHeight + s.target.size.z() / 2));
  const Collider target = Collider::container(s.target, target_pose);
  const Vec3 lip(-s.beyond_lip, 0, kCounterHeight + s.target.size.z() + s.lip_over_rim);
  const Vec3 lip_local(s.source.size.x() / 2, 0, s.source.size.z() / 2);  // +x rim's outer edge
  const Vec3 carry(-s.carry_distance, 0, 0.1);
  // Tilting about +y lowers the +x wall: the liquid leaves over that wall's rim towards +x.
  const auto source_pose = [&](double tilt, double carried) {
    Pose p = translation(lip + (1 - carried) * carry);
    p.rotate(Eigen::AngleAxisd(tilt, Vec3::UnitY()));
    p.translate(-lip_local);
    return p;
  };

  fluid::Fluid liquid = fluid::fill(s.source, source_pose(0, 0), s.particles, s.fill, s.params,
                                    s.settle_time, {floor, counter, target});
  const auto placed = [&](const Pose& source) {
    return std::vector<fluid::PlacedContainer>{{s.source, source}, {s.target, target_pose}};
  };
  PourOutcome out;
  out.particles = static_cast<int>(liquid.size());
  out.initial_ml = fluid::count(liquid, placed(source_pose(0, 0))).ml_in(0);
  out.ideal_onset_angle =
      fluid::ideal_onset_angle(s.source.inner_size().x(), s.source.inner_size().z(), s.fill);
  out.particle_onset_angle =
      fluid::particle_onset_angle(s.source.inner_size().x(), s.source.inner_size().z(), s.fill,
                                  liquid.spacing(), liquid.particle_radius());
  double t = 0;
  const auto step = [&](const Pose& from, const Pose& to) {
    liquid.step(s.frame, {floor, counter, target, Collider::container(s.source, from, to)});
    t += s.frame;
  };

  // Carry the source over the target (a cosine speed profile, 0.1 m down on the way).
  for (double c = 0; c < s.carry_time - 1e-9; c += s.frame) {
    const auto at = [&](double time) {
      return (1 - std::cos(kPi * std::min(1.0, time / s.carry_time))) / 2;
    };
    step(source_pose(0, at(c)), source_pose(0, at(c + s.frame)));
  }

  // Pour under the flow controller.
  fluid::PourGoal goal = s.goal;
  if (s.goal_fraction_of_content > 0)
    goal = fluid::PourGoal::amount(s.goal_fraction_of_content * out.initial_ml);
  if (goal.kind == fluid::PourGoal::Kind::UntilFull)
    goal = fluid::PourGoal::until_full(
        s.target_capacity_ml > 0 ? s.target_capacity_ml : 0.8 * s.target.inner_volume_ml(),
        fluid::count(liquid, placed(source_pose(0, 1))).ml_in(1));
  out.goal_ml = goal.ml;
  fluid::FlowControllerParams control = s.control;
  if (s.slow_before_ideal >= 0)
    control.slow_from = std::max(0.0, out.ideal_onset_angle - s.slow_before_ideal);
  fluid::FlowController controller(goal, control);
  fluid::FlowMeter meter;
  // The onset: each particle's tilt when its centre last left the source's cavity (tolerance 0:
  // the rim plane itself) while the controller tilts; -1 while it is inside.
  std::vector<double> left_at(liquid.size(), -1);
  bool pouring = true;
  const auto track = [&](double tilt_now) {
    const Pose inverse = source_pose(tilt_now, 1).inverse();
    for (size_t i = 0; i < liquid.size(); ++i) {
      if (fluid::in_cavity(s.source, Pose::Identity(), inverse * liquid.positions()[i], 0))
        left_at[i] = -1;
      else if (left_at[i] < 0 && pouring)
        left_at[i] = tilt_now;
    }
  };
  double tilt = 0, pour_time = 0;
  while (!controller.done() && pour_time < s.max_pour_time) {
    const fluid::FluidCount n = fluid::count(liquid, placed(source_pose(tilt, 1)));
    const double poured = out.initial_ml - n.ml_in(0);
    track(tilt);
    if (out.onset_1pct_angle < 0 && poured >= 0.01 * out.initial_ml) out.onset_1pct_angle = tilt;
    const fluid::PourState state{tilt, meter.update(pour_time, poured), poured, n.ml_in(0)};
    const double next = tilt + s.frame * controller.tilt_rate(state, s.frame);
    step(source_pose(tilt, 1), source_pose(next, 1));
    tilt = next;
    out.max_tilt = std::max(out.max_tilt, tilt);
    pour_time += s.frame;
  }
  out.controller_done = controller.done();
  // Upright again (if the controller ran out of time), then hold; a particle back in the source
  // by the end does not count for the onset.
  pouring = false;
  while (tilt > 0) {
    const double next = std::max(0.0, tilt - s.frame * s.control.back_rate);
    step(source_pose(tilt, 1), source_pose(next, 1));
    tilt = next;
    track(tilt);
  }
  for (double h = 0; h < s.hold_time - 1e-9; h += s.frame) {
    step(source_pose(0, 1), source_pose(0, 1));
    track(0);
  }
  std::vector<double> departures;
  for (double a : left_at)
    if (a >= 0) departures.push_back(a);
  out.onset_angle = fluid::pour_onset(
      departures,
      std::max(1, static_cast<int>(std::lround(0.01 * static_cast<double>(liquid.size())))),
      5 * kPi / 180);

  const fluid::FluidCount n = fluid::count(liquid, placed(source_pose(0, 1)));
  out.in_source_ml = n.ml_in(0);
  out.in_target_ml = n.ml_in(1);
  out.elsewhere_ml = n.ml_elsewhere();
  out.left_source_ml = out.initial_ml - out.in_source_ml;
  out.sim_time = s.settle_time + t;
  out.cpu_time = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  out.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

nlohmann::json pour_benchmark(const std::vector<int>& particle_counts) {
  nlohmann::json runs = nlohmann::json::array();
  const auto round = [](double v, double unit) { return std::round(v / unit) / (1 / unit); };
  for (int particles : particle_counts) {
    PourScenario s;
    s.particles = particles;
    const PourOutcome o = run_pour(s);
    const double deg = 180 / kPi;
    runs.push_back(
        {{"particles", o.particles},
         {"real_time_factor", round(o.sim_time / o.wall_time, 0.1)},
         {"cpu_real_time_factor", round(o.sim_time / o.cpu_time, 0.1)},
         {"poured_fraction", round(o.in_target_ml / o.initial_ml, 0.001)},
         {"spilled_fraction", round(o.elsewhere_ml / o.initial_ml, 0.001)},
         {"left_fraction", round(o.left_source_ml / o.initial_ml, 0.001)},
         {"onset_angle_deg", o.onset_angle < 0 ? nlohmann::json(nullptr)
                                               : nlohmann::json(round(o.onset_angle * deg, 0.1))},
         {"onset_1pct_angle_deg", o.onset_1pct_angle < 0
                                      ? nlohmann::json(nullptr)
                                      : nlohmann::json(round(o.onset_1pct_angle * deg, 0.1))},
         {"ideal_onset_angle_deg", round(o.ideal_onset_angle * deg, 0.1)},
         {"particle_onset_angle_deg", round(o.particle_onset_angle * deg, 0.1)},
         {"sim_time_s", round(o.sim_time, 0.01)},
         {"wall_time_s", round(o.wall_time, 0.001)}});
  }
  return {{"runs", runs}};
}

}  // namespace cutpour::bench
