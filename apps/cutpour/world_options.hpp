#pragma once
// The options every world-using command shares: --scene, --knowledge, --kitchen, the episode
// log of --out, the injected faults of --faults and the tuning of --plans.
#include <memory>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/log/episode_log.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/text_file.hpp"
#include "cutpour/world/world_files.hpp"

namespace cutpour::cli {

/// Adds --knowledge FILE to `sub`, repeatable, one file each: the word after the file is never
/// taken as a second one (a designator after it stays the positional).
inline void add_knowledge_option(CLI::App* sub, std::vector<std::string>& files) {
  sub->add_option("--knowledge", files,
                  "extra knowledge file adding object types (repeatable, one per --knowledge)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

/// Adds --knowledge (repeatable) and --kitchen to `sub`.
inline void add_model_options(CLI::App* sub, ModelFiles& model) {
  add_knowledge_option(sub, model.extra_knowledge);
  sub->add_option("--kitchen", model.kitchen, "kitchen file (YAML)")->capture_default_str();
}

/// Adds --scene (required), --knowledge (repeatable) and --kitchen to `sub`.
inline std::shared_ptr<WorldFiles> add_world_options(CLI::App* sub) {
  auto files = std::make_shared<WorldFiles>();
  sub->add_option("--scene", files->scene, "scene file (YAML)")->required();
  add_model_options(sub, files->model);
  return files;
}

/// The episode log's sink: out_dir/episode.jsonl (the directory created), none for "".
/// @throws InputError naming --out when the directory cannot be created.
inline EpisodeLog::Sink episode_sink(const std::string& out_dir) {
  if (out_dir.empty()) return {};
  return file_sink(make_directory(out_dir, "--out ") + "/episode.jsonl");
}

/// Adds an option naming a file (`flag` FILE) to `sub`; the file is read when the command runs.
inline std::shared_ptr<std::string> add_file_option(CLI::App* sub, const std::string& flag,
                                                    const std::string& help) {
  auto path = std::make_shared<std::string>();
  sub->add_option(flag, *path, help);
  return path;
}

/// Adds --faults FILE (docs/faults.md) to `sub`.
inline std::shared_ptr<std::string> add_faults_option(CLI::App* sub) {
  return add_file_option(sub, "--faults",
                         "inject faults: YAML map of probabilities (perception_miss, ik_failure, "
                         "grasp_slip, motion_short), flow_noise and seed");
}

/// The settings of a --faults file; none injected for "". @throws InputError naming the file.
inline FaultSettings read_faults(const std::string& path) {
  return path.empty() ? FaultSettings{} : FaultSettings::from_yaml_file(path);
}

/// Adds --plans FILE (docs/formats.md, "Plans files") to `sub`.
inline std::shared_ptr<std::string> add_plans_option(CLI::App* sub) {
  return add_file_option(sub, "--plans",
                         "plans file: YAML map of the plans' tuning (retries, watchdog, pour "
                         "pacing, verdict tolerances); unset keys keep their defaults");
}

/// The options of a --plans file with the given seed; the defaults for "".
/// @throws InputError naming the file.
inline PerformOptions read_plans(const std::string& path, std::uint64_t seed = 0) {
  PerformOptions o = path.empty() ? PerformOptions{} : PerformOptions::from_yaml_file(path);
  o.seed = seed;
  return o;
}

}  // namespace cutpour::cli
