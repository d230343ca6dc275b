#pragma once
/// Tasks: a sequence of action designators carried out one after another in one persistent
/// world (pick up, place, cut, pour, hold, ... in any order), each judged like a single
/// `perform` (docs/tasks.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/designators/designator.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"

namespace cutpour {

struct TaskStep {
  std::string text;  ///< the designator as written
  Designator designator;
  bool continue_on_failure = false;  ///< on_failure: continue (the default is stop)
};

/// `{scene: FILE, steps: [DESIGNATOR | {designator: DESIGNATOR, on_failure: stop|continue}]}`.
struct Task {
  std::string scene;  ///< path of the scene file, resolved against the task file's directory
  std::vector<TaskStep> steps;
};

/// The task in YAML `text` (`source` names it in messages), its scene path taken relative to
/// `base_dir`. @throws InputError "source:line: ..." for an unknown key, a missing or empty
/// field, an on_failure other than stop or continue, a scene file that does not exist or a bad
/// designator (syntax or validation).
Task read_task(const std::string& text, const std::string& source, const std::string& base_dir);
/// read_task() of the file at `path` (the scene relative to its directory).
Task load_task(const std::string& path);

struct StepResult {
  int step = 0;            ///< 1-based position in the task
  std::string designator;  ///< as written
  Outcome outcome;
};

/// What a task gave.
struct TaskResult {
  /// Every step ran and succeeded: a failed step fails the task also when the task went on.
  bool success = false;
  std::vector<StepResult> steps;  ///< of the steps that ran, in order
  int skipped = 0;                ///< steps not run because an earlier one failed and stopped
  std::vector<ObjectState> world_start,
      world_end;          ///< every object before the first and after the last
  double sim_time = 0;    ///< simulated seconds of all steps
  int succeeded() const;  ///< steps that succeeded
  /// {"success", "steps": [Outcome::to_json() with "step" (1-based) and "designator"],
  /// "skipped", "sim_time_s", "world": {"start": [...], "end": [...]}}
  nlohmann::json to_json() const;
};

/// Carries out the task's steps in `robot`'s world, in order, one log for all of them; stops
/// after a failed step unless it may continue. Never throws Failure.
TaskResult run_task(const Task& task, SimulatedRobot& robot, EpisodeLog& log,
                    const PerformOptions& options = {});

}  // namespace cutpour
