// `cutpour campaign --trials N --seed S [--jobs J] [--shard I/K] [--out DIR] [--json] [--faults F]
// [--plans F]`
// and `cutpour campaign merge DIR... --out DIR [--json]`: randomized trials in worker processes,
// DIR/trials.jsonl and DIR/summary.json (docs/campaigns.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/report/campaign.hpp"
#include "cutpour/text_file.hpp"
#include "workers.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

/// The records of a trials.jsonl (or a worker's part), by line. @throws InputError naming the
/// file and line of one that is not a record.
std::vector<nlohmann::json> read_records(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot be read", path));
  std::vector<nlohmann::json> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("trial") ||
        !j["trial"].is_number_integer())
      throw InputError(fmt::format("{}:{}: not a trial record", path, n));
    out.push_back(std::move(j));
  }
  return out;
}

/// Sorts by trial index and writes DIR/trials.jsonl and DIR/summary.json; prints the summary.
/// @throws InputError for a trial index that occurs twice.
int finish(std::vector<nlohmann::json> records, const std::string& dir, double wall, bool json) {
  std::sort(records.begin(), records.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["trial"].get<int>() < b["trial"].get<int>();
  });
  for (size_t i = 1; i < records.size(); ++i)
    if (records[i]["trial"] == records[i - 1]["trial"])
      throw InputError(fmt::format("trial {} occurs twice", records[i]["trial"].get<int>()));
  std::ofstream trials(dir + "/trials.jsonl");
  for (const nlohmann::json& r : records) trials << r.dump() << "\n";
  const nlohmann::json summary = campaign_summary(records, wall);
  std::ofstream(dir + "/summary.json") << summary.dump(2) << "\n";
  write_png(dir + "/success.png", campaign_plot(records));
  if (!trials) throw InputError(fmt::format("{}/trials.jsonl: cannot be written", dir));
  std::cout << (json ? summary.dump(2) + "\n" : summary_table(summary));
  return 0;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("campaign", "randomized trials of cutting and pouring, summarised");
  auto trials = std::make_shared<int>(100);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto jobs = std::make_shared<int>(2);
  auto shard = std::make_shared<std::string>("1/1");
  auto out_dir = std::make_shared<std::string>("campaign");
  auto json = std::make_shared<bool>(false);
  auto model_files = std::make_shared<ModelFiles>(default_model_files());
  sub->add_option("--trials", *trials, "number of trials")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  sub->add_option("--seed", *seed, "campaign seed")->check(kSeed)->capture_default_str();
  sub->add_option("--jobs", *jobs, "worker processes")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub->add_option("--shard", *shard, "run the I-th of K disjoint slices, I/K")
      ->capture_default_str();
  sub->add_option("--out", *out_dir, "directory for trials.jsonl and summary.json")
      ->capture_default_str();
  sub->add_flag("--json", *json, "print the summary as JSON");
  add_model_options(sub, *model_files);
  auto faults_path = add_faults_option(sub);
  auto plans_path = add_plans_option(sub);
  CLI::App* merge = sub->add_subcommand("merge", "one summary of the shards' directories");
  auto merge_dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  merge->add_option("dirs", *merge_dirs, "campaign directories (each with trials.jsonl)")
      ->required();
  merge->add_option("--out", *merge_out, "directory for the merged trials.jsonl and summary.json")
      ->required();
  merge->add_flag("--json", *json, "print the summary as JSON");
  return [=](const Globals& g) {
    const auto start = std::chrono::steady_clock::now();
    if (merge->parsed()) {
      std::vector<nlohmann::json> records;
      double wall = 0;
      for (const std::string& d : *merge_dirs) {
        for (nlohmann::json& r : read_records(d + "/trials.jsonl")) records.push_back(std::move(r));
        const std::string summary = d + "/summary.json";
        if (is_file(summary)) {
          const nlohmann::json s = nlohmann::json::parse(read_text_file(summary), nullptr, false);
          if (s.is_object() && s.contains("wall_time_s") && s["wall_time_s"].is_number())
            wall += s["wall_time_s"].get<double>();
        }
      }
      return finish(std::move(records), make_directory(*merge_out, "--out "), wall, *json);
    }
    int i = 0, k = 0;
    char rest = 0;
    if (std::sscanf(shard->c_str(), "%d/%d%c", &i, &k, &rest) != 2)
      throw InputError(fmt::format("--shard {}: must be I/K, e.g. 2/8", *shard));
    const std::vector<int> indices = shard_indices(*trials, i, k);
    const FaultSettings faults = read_faults(*faults_path);
    const PerformOptions options = read_plans(*plans_path);
    ModelFiles files = *model_files;
    files.robot = g.robot_path;
    const WorldModelPtr model = WorldModel::load(files);
    const std::string dir = make_directory(*out_dir, "--out ");
    std::vector<nlohmann::json> records =
        run_in_workers(static_cast<int>(indices.size()), *jobs, "campaign", [&](int t) {
          return run_trial(draw_trial(*seed, indices[t], model->kitchen()), model, faults, options);
        });
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return finish(std::move(records), dir, wall, *json);
  };
});

}  // namespace
}  // namespace cutpour::cli
