#include "cutpour/report/task.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/designators/schema.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/log/events.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/text_file.hpp"
#include "cutpour/world/world_entries.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {
namespace {

TaskStep read_step(const YamlInput& in, const YAML::Node& node) {
  bool go_on = false;
  if (node.IsMap()) {
    in.require_map(node, "step", {"designator", "on_failure"});
    if (const YAML::Node policy = node["on_failure"]; policy.IsDefined()) {
      const std::string p = in.string(policy, "on_failure");
      if (p != "stop" && p != "continue")
        in.fail(policy, fmt::format("on_failure must be stop or continue, got '{}'", p));
      go_on = p == "continue";
    }
  }
  // (A YAML::Node assigned to another changes the node it refers to: no reassignment here.)
  const YAML::Node text = node.IsMap() ? in.required(node, "designator", "step") : node;
  const std::string designator = in.string(text, "designator");
  try {
    return {designator, validate(parse_designator(designator)), go_on};
  } catch (const InputError& e) {
    in.fail(text, e.what());
  }
}

Task read(const YamlInput& in, const std::string& base_dir) {
  in.require_map(in.root(), "task file", {"scene", "steps"});
  Task task;
  const YAML::Node scene = in.required(in.root(), "scene", "task file");
  const std::string name = in.string(scene, "scene");
  task.scene = (std::filesystem::path(base_dir) / name).lexically_normal().string();
  if (!is_file(task.scene)) in.fail(scene, fmt::format("scene file {} does not exist", task.scene));
  const YAML::Node steps = in.required(in.root(), "steps", "task file");
  in.require_sequence(steps, "steps");
  for (const YAML::Node& s : steps) task.steps.push_back(read_step(in, s));
  if (task.steps.empty()) in.fail(steps, "steps is empty");
  return task;
}

}  // namespace

Task read_task(const std::string& text, const std::string& source, const std::string& base_dir) {
  return read(YamlInput(text, source), base_dir);
}

Task load_task(const std::string& path) {
  return read(YamlInput::from_file(path), std::filesystem::path(path).parent_path().string());
}

int TaskResult::succeeded() const {
  int n = 0;
  for (const StepResult& s : steps) n += s.outcome.success;
  return n;
}

nlohmann::json TaskResult::to_json() const {
  nlohmann::json records = nlohmann::json::array();
  for (const StepResult& s : steps) {
    nlohmann::json j = s.outcome.to_json();
    j["step"] = s.step;
    j["designator"] = s.designator;
    records.push_back(std::move(j));
  }
  return {{"success", success},
          {"steps", records},
          {"succeeded", succeeded()},
          {"skipped", skipped},
          {"sim_time_s", std::round(sim_time * 1e3) / 1e3},
          {"world", {{"start", world_entries(world_start)}, {"end", world_entries(world_end)}}}};
}

TaskResult run_task(const Task& task, SimulatedRobot& robot, EpisodeLog& log,
                    const PerformOptions& options) {
  TaskResult r;
  r.world_start = robot.world().objects();
  r.success = true;
  for (size_t i = 0; i < task.steps.size(); ++i) {
    const TaskStep& step = task.steps[i];
    events::write(log, robot.time(), events::TaskStep{static_cast<int>(i + 1), step.text});
    r.steps.push_back(
        {static_cast<int>(i + 1), step.text, perform(step.designator, robot, log, options)});
    const Outcome& o = r.steps.back().outcome;
    r.sim_time += o.sim_time;
    if (o.success) continue;
    r.success = false;
    if (!step.continue_on_failure) {
      r.skipped = static_cast<int>(task.steps.size() - i - 1);
      break;
    }
  }
  r.world_end = robot.world().objects();
  return r;
}

}  // namespace cutpour
