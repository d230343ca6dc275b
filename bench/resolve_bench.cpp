#include "resolve_bench.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "cutpour/world/world_files.hpp"
#include "stats.hpp"

namespace cutpour::bench {

nlohmann::json run_resolve_bench(const ResolveBenchOptions& options) {
  if (options.samples < 1 || options.samples > 10'000'000)
    throw InputError(
        fmt::format("bench resolve: --samples {} is not in [1, 10000000]", options.samples));
  WorldFiles files;
  files.scene = data_dir() + "/scenes/cut-bread-sink.yaml";
  files.model.robot = options.robot;
  const World world = load_world(files);
  const WorldState state = world.state();
  const WorldView view(world.model(), state);  // reasoning reads a model and a state
  const Designator action =
      parse_designator("(an action (type cutting) (object (an object (type bread))))");
  std::vector<double> us;
  us.reserve(options.samples);
  size_t alternatives = 0;
  for (int i = 0; i < options.samples; ++i) {
    const Stopwatch clock;
    alternatives = resolve(action, view).size();
    us.push_back(clock.us());
  }
  const Summary s = summarize(us);
  const auto round = [](double v) { return std::round(v * 10) / 10; };
  return {{"samples", us.size()},
          {"median_us", round(s.median)},
          {"mean_us", round(s.mean)},
          {"p95_us", round(s.p95)},
          {"alternatives", alternatives}};
}

}  // namespace cutpour::bench
