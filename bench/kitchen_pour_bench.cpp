#include "kitchen_pour_bench.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/fluid/fluid.hpp"
#include "cutpour/log/episode_log.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/world/world_files.hpp"
#include "stats.hpp"

namespace cutpour::bench {
namespace {

// scenes/pour-sink.yaml without the bottle: only the source holds liquid.
constexpr const char* kScene = R"(
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [1.40, 0.40]}
  - {name: cup-2, type: cup, position: [1.40, 0.60], yaw: 1.5707963, fill: 0}
)";

}  // namespace

nlohmann::json run_kitchen_pour_bench(const KitchenPourBenchOptions& options) {
  const ModelFiles files = [&] {
    ModelFiles f = default_model_files();
    f.robot = options.robot;
    return f;
  }();
  const WorldModelPtr shipped = WorldModel::load(files);
  const Designator pour = parse_designator(
      "(an action (type pouring) (object (an object (type cup) (name cup-2))) "
      "(source (an object (type cup) (name cup-1))) (side front))");
  nlohmann::json runs = nlohmann::json::array();
  for (int n : options.particles) {
    if (n < 10 || n > 100000)
      throw InputError(fmt::format("bench pour: particle count {} is not in [10, 100000]", n));
    // The spacing for n particles in the source's liquid (its fill of its cavity).
    const Knowledge& k = shipped->knowledge();
    const ObjectType& cup_type = k.type("cup");
    const fluid::Container cup{cup_type.size.value(), cup_type.wall_thickness};
    const double ml = cup_type.manipulation.pour->fill * cup.inner_volume_ml();
    Kitchen kitchen = shipped->kitchen();
    kitchen.physics.liquid_spacing = std::cbrt(ml * 1e-6 / n);
    const auto model =
        std::make_shared<const WorldModel>(shipped->robot(), shipped->config(), k, kitchen);
    // Each repetition runs the same episode (deterministic); the wall clock of a shared machine
    // varies by 20 %, so the median and the best repetition are reported, and the CPU time.
    std::vector<double> walls, cpus;
    double setup_wall = 0;
    std::optional<Outcome> first;
    size_t particles = 0;
    for (int r = 0; r < options.repeat; ++r) {
      const Stopwatch setup_clock;  // filling the source and settling the world, not timed below
      World world = World::from_scene(model, Scene::from_yaml_string(kScene, "bench pour scene"));
      world.settle();
      setup_wall = setup_clock.us() * 1e-6;
      particles = world.liquid().positions.size();  // all in the source at the start
      const Stopwatch clock;  // the pour episode, whose simulated time is o.sim_time
      const std::clock_t cpu_start = std::clock();
      EpisodeLog log(EpisodeLog::Sink{});
      SimulatedRobot robot(world, log);
      Outcome o = perform(pour, robot, log);
      cpus.push_back(static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
      walls.push_back(clock.us() * 1e-6);
      if (first && o.to_json() != first->to_json())
        throw std::logic_error("bench pour: a repetition gave another outcome");
      if (!first) first = std::move(o);
    }
    const Outcome& o = *first;
    std::sort(walls.begin(), walls.end());
    std::sort(cpus.begin(), cpus.end());
    const double wall = walls[walls.size() / 2];
    const PourOutcome& p = *o.checks.pour_outcome;
    const double ideal = fluid::ideal_onset_angle(cup.inner_size().x(), cup.inner_size().z(),
                                                  p.liquid_ml / cup.inner_volume_ml());
    const auto round = [](double v, double per) { return std::round(v * per) / per; };
    const nlohmann::json onset = o.checks.pour && o.checks.pour->onset_deg
                                     ? nlohmann::json(round(*o.checks.pour->onset_deg, 10))
                                     : nlohmann::json();
    runs.push_back({{"particles", particles},
                    {"real_time_factor", round(o.sim_time / wall, 10)},
                    {"best_real_time_factor", round(o.sim_time / walls.front(), 10)},
                    {"cpu_real_time_factor", round(o.sim_time / cpus[cpus.size() / 2], 10)},
                    {"repeat", options.repeat},
                    {"poured_fraction", round(p.poured_ml / p.liquid_ml, 1000)},
                    {"spilled_fraction", round(p.spilled_ml / p.liquid_ml, 1000)},
                    {"onset_angle_deg", onset},
                    {"ideal_onset_angle_deg", round(ideal * 180 / M_PI, 10)},
                    {"success", o.success},
                    {"sim_time_s", round(o.sim_time, 100)},
                    {"wall_time_s", round(wall, 1000)},
                    {"setup_wall_time_s", round(setup_wall, 1000)}});
  }
  return {{"runs", runs}};
}

}  // namespace cutpour::bench
