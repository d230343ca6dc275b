#pragma once
/// Campaigns: randomized situations drawn from a seed (which action, which food or container,
/// where on which counter, at what yaw and size, where the robot starts, which other objects
/// are there), each performed in a fresh world and judged by the whole-world verdict and the
/// measured outcome, summarised as a success rate with its 95 % interval (docs/campaigns.md).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/plans/faults.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/render/image.hpp"
#include "cutpour/world/world_model.hpp"

namespace cutpour {

/// One drawn situation.
struct CampaignTrial {
  int index = 0;           ///< 0-based, the trial's place in the campaign
  std::string kind;        ///< cut-bread, cut-weisswurst, pour-cup or pour-bottle
  std::string location;    ///< island or sink
  nlohmann::json factors;  ///< every drawn value, by name
  std::string scene;       ///< the scene, YAML text
  std::string designator;  ///< S-expression
};

/// The trial `index` of the campaign `seed` in `kitchen` (where the robot may start): the same
/// arguments give the same trial on every machine (its own generator, splitmix64 of seed and
/// index; no std distributions).
CampaignTrial draw_trial(std::uint64_t seed, int index, const Kitchen& kitchen);

/// Performs the trial in a fresh world of `model` and returns its record: {"trial", "kind",
/// "location", "factors", "designator", "scene" (the YAML text, to rerun it with `perform`),
/// "success", "failure", "detail", "result": the perform record (Outcome::to_json(), with the
/// world's start and end)}. No wall time: the record is the same for the same trial. A scene the
/// world refuses is a failure named "scene-refused". `faults` are injected (their stream seeded
/// by the trial's index too), and it is performed with `options`.
nlohmann::json run_trial(const CampaignTrial& trial, const WorldModelPtr& model,
                         const FaultSettings& faults = {}, const PerformOptions& options = {});

/// The trial indices of shard `shard` (1-based) of `shards`: i with i % shards == shard - 1.
/// @throws InputError unless 1 <= shard <= shards and trials >= 0.
std::vector<int> shard_indices(int trials, int shard, int shards);

/// The 95 % Wilson score interval of k successes in n trials ([0, 1] for n = 0).
std::array<double, 2> wilson_interval(int k, int n);

/// {"trials", "succeeded", "success_rate", "ci95": [lo, hi], "failures": {name: count},
/// "wall_time_s", "by": {"kind": {"cut-bread": {"trials", "succeeded"}, ...}, "location": ...,
/// "yaw": ..., "start": ...}} of trial records (in any order).
nlohmann::json campaign_summary(const std::vector<nlohmann::json>& records, double wall_time_s);

/// The summary as a text table (success by factor, failures by name).
std::string summary_table(const nlohmann::json& summary);

/// The success rate of cutting and of pouring trials as bars against the food's or containers'
/// yaw (12 bins of 30 degrees) and against the work's place along the counter (6 bins of 5 cm),
/// each bar labelled with its trials; a bin tried without success shows a thin line.
Image campaign_plot(const std::vector<nlohmann::json>& records);

}  // namespace cutpour
