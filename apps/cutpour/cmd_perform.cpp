// `cutpour perform --scene FILE DESIGNATOR [--out DIR] [--json] [--seed N] [--render DIR]
// [--export FILE.glb] [--faults FILE] [--dry-run]`: resolve and execute; pictures of the episode
// from its log. A dry run carries the plan out on the kinematic DryRunRobot instead.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/designators/parse.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/dry_run_robot.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/report/pictures.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

/// The kinematic robot of a dry run, else the simulated one with the faults injected.
std::unique_ptr<RobotInterface> make_robot(bool dry_run, World& world, EpisodeLog& log,
                                           const FaultSettings& faults, std::uint64_t seed) {
  if (dry_run) return std::make_unique<DryRunRobot>(world, log);
  auto simulated = std::make_unique<SimulatedRobot>(world, log);
  if (faults.any()) simulated->inject_faults(faults, seed);
  return simulated;
}

/// The key frames (in render_dir/perform) and the .glb (export_path) of the episode, each if
/// asked for; what was written, one line each.
std::vector<std::string> pictures(const EpisodeLog& log, const WorldModel& models,
                                  const std::string& out_dir, const std::string& render_dir,
                                  const std::string& export_path) {
  std::vector<std::string> written;
  if (render_dir.empty() && export_path.empty()) return written;
  const Episode episode =
      episode_from_records(log.records(), out_dir.empty() ? "episode" : out_dir + "/episode.jsonl");
  if (!render_dir.empty()) {
    Renderer renderer;
    const std::string dir = render_dir + "/perform";
    written.push_back(fmt::format("{}: {} key frames and {}", dir,
                                  write_key_frames(renderer, models, episode, dir).size(),
                                  kContactSheet));
  }
  if (!export_path.empty()) {
    write_glb(export_path, episode_gltf(models, episode));
    written.push_back(fmt::format("{}: {} frames", export_path, episode.frames.size()));
  }
  return written;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("perform",
                           "resolve a designator and carry it out in the simulated kitchen");
  auto files = add_world_options(sub);
  auto text = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto seed = std::make_shared<std::uint64_t>(0);
  auto render_dir = std::make_shared<std::string>();
  auto export_path = std::make_shared<std::string>();
  auto dry_run = std::make_shared<bool>(false);
  auto faults_path = add_faults_option(sub);
  auto plans_path = add_plans_option(sub);
  sub->add_option("designator", *text, "action designator, S-expression or JSON")->required();
  sub->add_option("--out", *out_dir, "directory for episode.jsonl");
  sub->add_option("--seed", *seed, "random seed")->check(kSeed)->capture_default_str();
  sub->add_flag("--json", *json, "print JSON");
  sub->add_flag("--dry-run", *dry_run,
                "check the plan kinematically, in milliseconds: no physics, no collisions, "
                "nothing judged");
  sub->add_option("--render", *render_dir, "write key frames and a contact sheet to DIR/perform");
  sub->add_option("--export", *export_path, "write the episode as an animated glTF binary (.glb)");
  return [=](const Globals& g) {
    const Designator d = parse_designator(*text);
    const FaultSettings faults = read_faults(*faults_path);
    const PerformOptions options = read_plans(*plans_path, *seed);
    if (*dry_run && faults.any())
      throw InputError("--dry-run: a dry run injects no faults; leave out --faults");
    files->model.robot = g.robot_path;
    const auto start = std::chrono::steady_clock::now();
    World world = load_world(*files);
    EpisodeLog log(episode_sink(*out_dir));
    const std::unique_ptr<RobotInterface> robot =
        make_robot(*dry_run, world, log, faults, options.seed);
    const Outcome outcome = perform(d, *robot, log, options);
    const std::vector<std::string> written =  // pictures of the episode, from its log
        pictures(log, world.model(), *out_dir, *render_dir, *export_path);
    if (*json) {
      // The record of one demo setup (docs/results.md), without the setup's name and location.
      nlohmann::json j = outcome.to_json();
      j["wall_time_s"] =
          std::round(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() *
              1e4) /
          1e4;
      std::cout << j.dump(2) << "\n";
    } else {
      const std::string succeeded =
          outcome.judged ? "succeeded" : "every step carried out (dry run: not judged)";
      std::cout << fmt::format("{}: {}{}\n",
                               outcome.action ? std::string(action_type_name(outcome.action->type))
                                              : std::string(d.type()),
                               outcome.success ? succeeded : "failed: " + outcome.failure,
                               outcome.success ? "" : " (" + outcome.detail + ")");
      std::cout << fmt::format(
          "  checks {}\n  {} alternative(s) tried, {} retries, {:.1f} s simulated\n",
          outcome.checks.to_json().dump(), outcome.alternatives_tried, outcome.retries,
          outcome.sim_time);
      for (const std::string& w : written) std::cout << "  wrote " << w << "\n";
    }
    if (!outcome.success && !*json) std::cerr << "cutpour: failed: " << outcome.failure << "\n";
    return outcome.success ? 0 : 1;
  };
});

}  // namespace
}  // namespace cutpour::cli
