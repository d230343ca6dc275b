// `cutpour run TASK.yaml [--out DIR] [--json] [--seed N] [--faults FILE]`: a task's steps in one
// persistent world.
#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/report/task.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("run", "carry out a task's steps one after another in one world");
  auto task_path = std::make_shared<std::string>();
  auto model = std::make_shared<ModelFiles>(default_model_files());
  auto out_dir = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto seed = std::make_shared<std::uint64_t>(0);
  sub->add_option("task", *task_path, "task file (YAML): {scene: FILE, steps: [...]}")->required();
  add_model_options(sub, *model);
  sub->add_option("--out", *out_dir, "directory for episode.jsonl (all steps in one log)");
  sub->add_option("--seed", *seed, "random seed")->check(kSeed)->capture_default_str();
  sub->add_flag("--json", *json, "print JSON");
  auto faults_path = add_faults_option(sub);
  auto plans_path = add_plans_option(sub);
  return [=](const Globals& g) {
    const auto start = std::chrono::steady_clock::now();
    const Task task = load_task(*task_path);
    const FaultSettings faults = read_faults(*faults_path);
    const PerformOptions options = read_plans(*plans_path, *seed);
    ModelFiles files = *model;
    files.robot = g.robot_path;
    World world = load_world(WorldModel::load(files), task.scene);
    EpisodeLog log(episode_sink(*out_dir));
    SimulatedRobot robot(world, log);
    if (faults.any()) robot.inject_faults(faults, options.seed);  // one stream for every step
    const TaskResult r = run_task(task, robot, log, options);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (*json) {
      nlohmann::json j = r.to_json();
      j["wall_time_s"] = std::round(wall * 1e4) / 1e4;
      std::cout << j.dump(2) << "\n";
    } else {
      for (const StepResult& s : r.steps)
        std::cout << fmt::format("step {}: {}{}\n", s.step,
                                 s.outcome.success ? "succeeded" : "failed: " + s.outcome.failure,
                                 s.outcome.success ? "" : " (" + s.outcome.detail + ")");
      if (r.skipped > 0) std::cout << fmt::format("{} step(s) not run\n", r.skipped);
      std::cout << fmt::format(
          "task {}: {} of {} steps succeeded, {:.1f} s simulated in {:.1f} s\n",
          r.success ? "succeeded" : "failed", r.succeeded(), task.steps.size(), r.sim_time, wall);
    }
    if (!r.success && !*json) std::cerr << "cutpour: failed: task\n";
    return r.success ? 0 : 1;
  };
});

}  // namespace
}  // namespace cutpour::cli
