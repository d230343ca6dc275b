#include "resolve_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "cutpour/world/world_files.hpp"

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
    const auto start = std::chrono::steady_clock::now();
    alternatives = resolve(action, view).size();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(us.begin(), us.end());
  const auto round = [](double v) { return std::round(v * 10) / 10; };
  const size_t n = us.size();
  return {{"samples", n},
          {"median_us", round(n % 2 ? us[n / 2] : (us[n / 2 - 1] + us[n / 2]) / 2)},
          {"mean_us", round(std::accumulate(us.begin(), us.end(), 0.0) / n)},
          {"p95_us", round(us[std::min(n - 1, n * 95 / 100)])},
          {"alternatives", alternatives}};
}

}  // namespace cutpour::bench
