// Tasks: steps read from YAML and carried out one after another in one world.
#include "cutpour/report/task.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/report/replay.hpp"
#include "cutpour/world/world_files.hpp"

namespace cutpour {
namespace {

const std::string kScenes = data_dir() + "/scenes";

Task task_of(const std::string& steps, const std::string& scene = "cut-bread-sink.yaml") {
  return read_task("scene: " + scene + "\nsteps:\n" + steps, "task.yaml", kScenes);
}

TaskResult run(const Task& task, EpisodeLog& log, const FaultSettings& faults = {}) {
  World world = load_world(WorldModel::load(default_model_files()), task.scene);
  SimulatedRobot robot(world, log);
  if (faults.any()) robot.inject_faults(faults, 0);
  return run_task(task, robot, log);
}

const ObjectState* find(const std::vector<ObjectState>& objects, const std::string& name) {
  const auto it = std::find_if(objects.begin(), objects.end(),
                               [&](const ObjectState& o) { return o.name == name; });
  return it == objects.end() ? nullptr : &*it;
}

TEST(Task, ReadsPlainAndMappedSteps) {
  const Task t = task_of(
      "  - (an action (type parking))\n"
      "  - {designator: \"(an action (type parking) (arm left))\", on_failure: continue}\n"
      "  - {designator: \"(an action (type parking))\", on_failure: stop}\n");
  EXPECT_EQ(t.scene, kScenes + "/cut-bread-sink.yaml");
  ASSERT_EQ(t.steps.size(), 3u);
  EXPECT_EQ(t.steps[1].text, "(an action (type parking) (arm left))");
  EXPECT_FALSE(t.steps[0].continue_on_failure);
  EXPECT_TRUE(t.steps[1].continue_on_failure);
  EXPECT_FALSE(t.steps[2].continue_on_failure);
  EXPECT_THROW(task_of("  - (an action (type flying))\n"), InputError);
}

TEST(Task, ShippedTasksRead) {
  for (const char* name :
       {"cut-bread-then-weisswurst", "pour-cup-then-bottle-island", "pour-from-both-island",
        "pour-across-the-kitchen", "move-cup-to-the-island"})
    EXPECT_NO_THROW(load_task(data_dir() + "/tasks/" + name + ".yaml")) << name;
}

TEST(Task, StopsAtTheFirstFailureUnlessTheStepMayContinue) {
  // No weisswurst in this scene: the first step fails by name, the parking after it runs only
  // when the first may continue, and the task fails either way.
  const std::string missing = "(an action (type cutting) (object (an object (type weisswurst))))";
  for (const bool go_on : {false, true}) {
    EpisodeLog log;
    const TaskResult r = run(task_of("  - {designator: \"" + missing +
                                     "\", on_failure: " + (go_on ? "continue" : "stop") +
                                     "}\n  - (an action (type parking))\n"),
                             log);
    EXPECT_FALSE(r.success);
    ASSERT_EQ(r.steps.size(), go_on ? 2u : 1u);
    EXPECT_EQ(r.skipped, go_on ? 0 : 1);
    EXPECT_EQ(r.steps[0].outcome.failure, "object-nowhere-to-be-found");
    if (go_on) {
      EXPECT_TRUE(r.steps[1].outcome.success);
    }
    EXPECT_EQ(r.succeeded(), go_on ? 1 : 0);
    EXPECT_EQ(log.of_kind("event").front()["event"], "task-step");
    const nlohmann::json j = r.to_json();
    EXPECT_EQ(j["steps"][0]["step"], 1);
    EXPECT_EQ(j["steps"][0]["designator"], missing);
    EXPECT_EQ(j["skipped"], go_on ? 0 : 1);
  }
}

TEST(Task, WithFaultsTheLogIsTheSameEveryTime) {
  // One fault stream for every step of the task: the same settings give the same episode.
  const FaultSettings faults =
      FaultSettings::from_yaml_string("ik_failure: 0.5\nseed: 4\n", "faults.yaml");
  const Task task = task_of(
      "  - (an action (type picking-up) (object (an object (name big-knife-1))))\n"
      "  - (an action (type parking))\n");
  EpisodeLog a, b;
  const TaskResult ra = run(task, a, faults), rb = run(task, b, faults);
  EXPECT_EQ(a.records(), b.records());
  EXPECT_FALSE(a.of_kind("fault").empty());
  EXPECT_EQ(ra.to_json().dump(), rb.to_json().dump());
}

TEST(Task, CutsTheBreadThenTheWeisswurstOnAnotherBoardInOneWorld) {
  EpisodeLog log;
  const TaskResult r = run(load_task(data_dir() + "/tasks/cut-bread-then-weisswurst.yaml"), log);
  ASSERT_TRUE(r.success) << (r.steps.empty() ? "" : r.steps.back().outcome.detail);
  ASSERT_EQ(r.steps.size(), 2u);
  // The second board is 0.55 m along the island: the robot moved there.
  EXPECT_GT(r.steps[1].outcome.action->map_T_base.translation().y() -
                r.steps[0].outcome.action->map_T_base.translation().y(),
            0.3);
  // The end state holds both cuts' slices, each on its own board.
  const ObjectState* bread = find(r.world_end, "bread-1-slice-8");
  const ObjectState* wurst = find(r.world_end, "weisswurst-1-slice-3");
  ASSERT_NE(bread, nullptr);
  ASSERT_NE(wurst, nullptr);
  EXPECT_EQ(bread->supported_by, "board-1");
  EXPECT_EQ(wurst->supported_by, "board-2");
  // The first step's slices are still there at the end of the second.
  EXPECT_EQ(find(r.steps[0].outcome.world_end, "bread-1-slice-8")->supported_by, "board-1");
  EXPECT_EQ(find(r.world_start, "bread-1-slice-1"), nullptr);
}

TEST(Task, PicksUpBothContainersThenPoursFromEachAsTheThesisDemo) {
  // Both hands full: the cup and then the full bottle park (the bottle by a straight line that
  // keeps it upright), then each is poured from the hand, upright, into cup-2.
  EpisodeLog log;
  const TaskResult r = run(load_task(data_dir() + "/tasks/pour-from-both-island.yaml"), log);
  ASSERT_EQ(r.steps.size(), 4u);
  for (const StepResult& s : r.steps)
    EXPECT_TRUE(s.outcome.success) << s.step << ": " << s.outcome.detail;
  EXPECT_TRUE(r.success);
  const PourOutcome& cup = *r.steps[2].outcome.checks.pour_outcome;
  EXPECT_GE(cup.poured_ml, 0.95 * (cup.liquid_ml - cup.remaining_ml));
  EXPECT_LE(cup.spilled_ml, 0.02 * cup.liquid_ml);
  const ObjectState* target = find(r.world_end, "cup-2");
  ASSERT_NE(target, nullptr);
  EXPECT_GT(target->liquid_ml, cup.poured_ml + 50);  // the bottle added to it
  EXPECT_EQ(find(r.world_end, "cup-1")->held_by, Arm::Left);
  EXPECT_EQ(find(r.world_end, "bottle-1")->held_by, Arm::Right);
}

TEST(Task, TakesTheCupFromTheSinkAndPoursItIntoTheCupOnTheIsland) {
  // The cup is carried 2.3 m across the kitchen; the base eases in and out of each leg so that
  // the water stays in, and the pour then fills the cup on the island.
  EpisodeLog log;
  const TaskResult r = run(load_task(data_dir() + "/tasks/pour-across-the-kitchen.yaml"), log);
  ASSERT_EQ(r.steps.size(), 2u);
  for (const StepResult& s : r.steps)
    EXPECT_TRUE(s.outcome.success)
        << s.step << ": " << s.outcome.failure << " " << s.outcome.detail;
  const PourOutcome& pour = *r.steps[1].outcome.checks.pour_outcome;
  EXPECT_GE(pour.poured_ml, 0.95 * (pour.liquid_ml - pour.remaining_ml));
  EXPECT_LE(pour.spilled_ml, 0.02 * pour.liquid_ml);
  EXPECT_GT(find(r.world_end, "cup-2")->liquid_ml, 200.0);
  const ObjectState* source = find(r.world_end, "cup-1");
  EXPECT_TRUE(source->held_by.has_value());        // taken up by the task: still in hand
  EXPECT_LT(source->pose.translation().x(), 0.0);  // at the island, not the sink
}

TEST(Task, GoesWhereItReachesTheCupAndPutsItDownBesideTheOtherAcrossTheKitchen) {
  // Every location designator in one world: reachable-for, on and near, visible-for, and
  // objects within reach. The log of the whole task replays (each step's first sample is the
  // instant the step before ended).
  std::string lines;
  EpisodeLog log([&](const std::string& line) { lines += line + "\n"; });
  const TaskResult r = run(load_task(data_dir() + "/tasks/move-cup-to-the-island.yaml"), log);
  ASSERT_EQ(r.steps.size(), 5u);
  for (const StepResult& s : r.steps)
    EXPECT_TRUE(s.outcome.success)
        << s.step << ": " << s.outcome.failure << " " << s.outcome.detail;
  const ObjectState* cup = find(r.world_end, "cup-1");
  EXPECT_EQ(cup->supported_by, "kitchen-island");
  EXPECT_FALSE(cup->held_by.has_value());
  EXPECT_NEAR(cup->liquid_ml, find(r.world_start, "cup-1")->liquid_ml, 1e-9);
  const Vec3 other = find(r.world_end, "cup-2")->pose.translation();
  EXPECT_LT((cup->pose.translation() - other).head<2>().norm(), 0.3 + 0.08);
  EXPECT_EQ(r.steps[4].outcome.action->object, "cup-1");  // the cup within reach, seen
  EXPECT_GT(parse_episode(lines, "task.jsonl").frames.size(), 10u);
}

}  // namespace
}  // namespace cutpour
