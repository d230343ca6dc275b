#pragma once
/// The reasoning benchmark of `cutpour bench resolve`: resolving the bread cutting designator
/// (trajectories included) in the sink scene, many times on one world loaded once.
#include <string>

#include <nlohmann/json.hpp>

#include "cutpour/paths.hpp"

namespace cutpour::bench {

struct ResolveBenchOptions {
  int samples = 2000;
  std::string robot = default_robot_path();
};

/// Runs the benchmark and returns {"samples", "median_us", "mean_us", "p95_us",
/// "alternatives"}: wall-clock microseconds per resolve() (steady clock).
/// @throws InputError for a sample count outside [1, 10^7].
nlohmann::json run_resolve_bench(const ResolveBenchOptions& options);

}  // namespace cutpour::bench
