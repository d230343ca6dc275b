#pragma once
/// The placement benchmark of `cutpour bench place`: choosing where to stand (base pose and
/// torso height, docs/plans.md) for every setup of the demo, in its world as loaded.
#include <string>

#include <nlohmann/json.hpp>

#include "cutpour/paths.hpp"

namespace cutpour::bench {

struct PlacementBenchOptions {
  int repeat = 3;  ///< placements per setup
  std::string robot = default_robot_path();
  std::string setups = data_dir() + "/demo/setups.yaml";
};

/// {"placements", "median_ms", "mean_ms", "p95_ms", "max_ms", "failed", "setups": [{"name",
/// "median_ms", "probed"}]}: wall-clock milliseconds per choose_placement() (steady clock).
/// @throws InputError for a repeat outside [1, 1000] or a bad setups file.
nlohmann::json run_placement_bench(const PlacementBenchOptions& options);

}  // namespace cutpour::bench
