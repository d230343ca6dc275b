#include "placement_bench.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/report/demo.hpp"
#include "cutpour/world/world_files.hpp"
#include "stats.hpp"

namespace cutpour::bench {

nlohmann::json run_placement_bench(const PlacementBenchOptions& options) {
  if (options.repeat < 1 || options.repeat > 1000)
    throw InputError(fmt::format("bench place: --repeat {} is not in [1, 1000]", options.repeat));
  ModelFiles files = default_model_files();
  files.robot = options.robot;
  const WorldModelPtr model = WorldModel::load(files);
  std::vector<double> all;
  nlohmann::json per_setup = nlohmann::json::array();
  int failed = 0;
  const auto round = [](double v) { return std::round(v * 100) / 100; };
  for (const DemoSetup& setup : load_demo_setups(options.setups)) {
    World world = load_world(model, setup.scene);
    std::vector<double> ms;
    int probed = 0;
    for (int r = 0; r < options.repeat; ++r) {
      EpisodeLog log;
      SimulatedRobot robot(world, log);
      const Stopwatch clock;
      try {
        choose_placement(setup.designator, robot, log);
      } catch (const Failure&) {
        ++failed;
      }
      ms.push_back(clock.ms());
      for (const nlohmann::json& e : log.of_kind("event"))
        if (e.value("event", "") == "placement") probed = e.value("probed", 0);
    }
    all.insert(all.end(), ms.begin(), ms.end());
    per_setup.push_back(
        {{"name", setup.name}, {"median_ms", round(summarize(ms).median)}, {"probed", probed}});
  }
  const Summary s = summarize(all);
  return {{"placements", all.size()}, {"median_ms", round(s.median)}, {"mean_ms", round(s.mean)},
          {"p95_ms", round(s.p95)},   {"max_ms", round(s.max)},       {"failed", failed},
          {"setups", per_setup}};
}

}  // namespace cutpour::bench
