#pragma once
/// The demo: the thesis' evaluation setups (data/demo/setups.yaml), each performed in a fresh
/// world, and the report of what happened (docs/results.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/designators/designator.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/report/replay.hpp"

namespace cutpour {

/// One setup: an action designator performed in a scene.
struct DemoSetup {
  std::string name;      ///< unique, e.g. cut-bread-island-right
  std::string location;  ///< island or sink
  std::string scene;     ///< path of the scene file (resolved against the data directory)
  Designator designator;
};

/// The setups listed in YAML `text` (`source` names it in messages); scene paths are taken
/// relative to `data_root`.
/// @throws InputError "source:line: ..." on an unknown key, a missing field, a duplicate name,
/// an unknown location, a scene file that does not exist or a bad designator (syntax or
/// validation).
std::vector<DemoSetup> read_demo_setups(const std::string& text, const std::string& source,
                                        const std::string& data_root = data_dir());
/// read_demo_setups() of the file at `path`. @throws InputError as read_demo_setups(), or
/// naming the path if it cannot be read.
std::vector<DemoSetup> load_demo_setups(const std::string& path,
                                        const std::string& data_root = data_dir());

/// The setups whose names are in `names` (all of them if `names` is empty), in file order.
/// @throws InputError naming a name that no setup has.
std::vector<DemoSetup> select_demo_setups(const std::vector<DemoSetup>& setups,
                                          const std::vector<std::string>& names);

/// What one setup gave.
struct DemoResult {
  DemoSetup setup;
  Outcome outcome;
  double wall_time_s = 0;  ///< loading the world and performing, steady clock
  Episode episode;         ///< the episode's replay, for pictures (not in to_json())
  /// Outcome::to_json() with "name", "location" and "wall_time_s".
  nlohmann::json to_json() const;
};

/// Performs `setup` in a fresh world of `model` (loaded once for every setup) with the setup's
/// scene, injecting `faults` (their stream seeded by the setup's name too), performed with
/// `options`. With a non-empty `out_dir` the episode log goes to out_dir/<name>/episode.jsonl
/// (directories created).
/// @throws InputError for a malformed scene or an unwritable `out_dir`.
DemoResult run_setup(const DemoSetup& setup, const std::string& out_dir, const WorldModelPtr& model,
                     const FaultSettings& faults = {}, const PerformOptions& options = {});

/// {"setups": `setups`, "summary": {"setups", "succeeded", "failed": [names], "jobs",
/// "wall_time_s", "setups_wall_time_s", "sim_time_s", "real_time_factor"}} of the setups'
/// records (DemoResult::to_json()), run in `jobs` processes in `wall_time_s` (the demo's
/// elapsed time; setups_wall_time_s sums the setups' own; real_time_factor: simulated seconds
/// per elapsed second).
nlohmann::json demo_report(const std::vector<nlohmann::json>& setups, double wall_time_s,
                           int jobs = 1);

}  // namespace cutpour
