// Injected faults (docs/faults.md): the settings file, the seeded stream, and the plans'
// recoveries and failures by name with faults on.
#include "cutpour/plans/faults.hpp"

#include <optional>

#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::load_scene;

std::string error_of(const std::string& text) {
  try {
    FaultSettings::from_yaml_string(text, "faults.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Faults, ReadsTheSettings) {
  const FaultSettings s = FaultSettings::from_yaml_string(
      "perception_miss: 0.2\nik_failure: 0.1\ngrasp_slip: 0.05\nflow_noise: 0.5\nseed: 7\n",
      "faults.yaml");
  EXPECT_DOUBLE_EQ(s.of(Fault::PerceptionMiss), 0.2);
  EXPECT_DOUBLE_EQ(s.of(Fault::IkFailure), 0.1);
  EXPECT_DOUBLE_EQ(s.of(Fault::GraspSlip), 0.05);
  EXPECT_DOUBLE_EQ(s.of(Fault::MotionShort), 0.0);
  EXPECT_DOUBLE_EQ(s.flow_noise, 0.5);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_TRUE(s.any());
  EXPECT_FALSE(FaultSettings::from_yaml_string("seed: 3\n", "faults.yaml").any());
}

TEST(Faults, BadSettingsNameFileLineAndValue) {
  EXPECT_EQ(error_of("ik_failure: 0.1\ncolour: red\n"),
            "faults.yaml:2: unknown key 'colour' in faults file");
  EXPECT_NE(error_of("grasp_slip: 1.5\n").find("faults.yaml:1:"), std::string::npos);
  EXPECT_NE(error_of("grasp_slip: 1.5\n").find("1.5"), std::string::npos);
  EXPECT_NE(error_of("perception_miss: .nan\n").find("faults.yaml:1:"), std::string::npos);
  EXPECT_NE(error_of("ik_failure: -0.1\n").find("faults.yaml:1:"), std::string::npos);
  EXPECT_NE(error_of("seed: 1.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(error_of("ik_failure: [0.1]\n").find("faults.yaml:1:"), std::string::npos);
  EXPECT_NE(error_of("ik_failure: 0.1\nik_failure: 0.2\n").find("duplicate"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]\n").find("faults.yaml:1:"), std::string::npos);
}

TEST(Faults, TheStreamIsSeeded) {
  FaultSettings s;
  s.probability[static_cast<size_t>(Fault::IkFailure)] = 0.5;
  auto draws = [&](std::uint64_t episode) {
    FaultInjector f(s, episode);
    std::string out;
    for (int i = 0; i < 64; ++i) out += f.happens(Fault::IkFailure) ? '1' : '0';
    return out;
  };
  EXPECT_EQ(draws(3), draws(3));
  EXPECT_NE(draws(3), draws(4));
  FaultInjector f(s, 3);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(f.happens(Fault::GraspSlip));  // probability 0
  EXPECT_EQ(f.injected(Fault::GraspSlip), 0);
  EXPECT_EQ(seed_of("cut-bread-sink-left"), seed_of("cut-bread-sink-left"));
  EXPECT_NE(seed_of("cut-bread-sink-left"), seed_of("cut-bread-sink-right"));
}

struct FaultyRun {
  Outcome outcome;
  std::vector<std::string> lines;
  int of_kind(const std::string& kind, const std::string& key = "",
              const std::string& value = "") const {
    int n = 0;
    for (const std::string& l : lines) {
      const nlohmann::json r = nlohmann::json::parse(l);
      n += r["kind"] == kind && (key.empty() || r.value(key, "") == value);
    }
    return n;
  }
};

FaultyRun run(const std::string& scene, const std::string& designator, const std::string& faults,
              PerformOptions options = {}) {
  World w = load_scene(scene);
  w.settle();
  FaultyRun r;
  EpisodeLog log([&](const std::string& line) { r.lines.push_back(line); });
  SimulatedRobot robot(w, log);
  robot.inject_faults(FaultSettings::from_yaml_string(faults, "faults.yaml"), options.seed);
  r.outcome = perform(parse_sexpr(designator), robot, log, options);
  return r;
}

const std::string kCut = "(an action (type cutting) (object (an object (type bread))))";

TEST(Faults, PlansRetryInjectedIkFailuresAndTheLogIsTheSameEveryTime) {
  const std::string faults = "ik_failure: 0.2\nperception_miss: 0.3\nseed: 2\n";
  const FaultyRun a = run("cut-bread-sink", kCut, faults), b = run("cut-bread-sink", kCut, faults);
  ASSERT_TRUE(a.outcome.success) << a.outcome.failure << ": " << a.outcome.detail;
  EXPECT_GT(a.of_kind("fault", "fault", "ik-failure"), 0);
  EXPECT_GT(a.of_kind("recovery", "recovery", "retry the motion"), 0);
  EXPECT_GT(a.outcome.retries, 0);
  EXPECT_EQ(a.lines, b.lines);  // byte for byte
  PerformOptions other;
  other.seed = 5;
  EXPECT_NE(run("cut-bread-sink", kCut, faults, other).lines, a.lines);
  // The plans' tuning decides: with no motion retries the same faults are not retried.
  const PerformOptions no_retries = PerformOptions::from_yaml_string("motion-retries: 0\n", "p");
  EXPECT_EQ(run("cut-bread-sink", kCut, faults, no_retries)
                .of_kind("recovery", "recovery", "retry the motion"),
            0);
}

TEST(Faults, APourWithFaultsAndNoisySensingIsTheSameEveryTime) {
  const std::string pour =
      "(an action (type pouring) (source (an object (name cup-1))) (object (an object (name "
      "cup-2))))";
  const std::string faults = "ik_failure: 0.1\nflow_noise: 0.5\nseed: 3\n";
  const FaultyRun a = run("pour-sink", pour, faults), b = run("pour-sink", pour, faults);
  EXPECT_TRUE(a.outcome.success) << a.outcome.failure << ": " << a.outcome.detail;
  EXPECT_GT(a.of_kind("fault", "fault", "ik-failure"), 0);
  EXPECT_EQ(a.lines, b.lines);
}

TEST(Faults, ThePourOnsetIsWhatTheLiquidDidNotWhatTheRobotSensed) {
  // Noisy sensing (3 ml per measurement) makes the robot sense a flow start at once, long
  // before the liquid can reach the lip (the ideal onset is 43.5 degrees for this fill); the
  // onset reported is measured from the world's particles.
  const FaultyRun r = run("pour-sink",
                          "(an action (type pouring) (source (an object (name cup-1))) (object (an "
                          "object (name cup-2))))",
                          "flow_noise: 3\nseed: 5\n");
  std::optional<double> flow_start, onset;
  for (const std::string& l : r.lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    if (j.value("event", "") == "poured" && j["flow_start_deg"].is_number())
      flow_start = j["flow_start_deg"].get<double>();
    if (j.value("event", "") == "pour-onset" && j["onset_deg"].is_number())
      onset = j["onset_deg"].get<double>();
  }
  ASSERT_TRUE(flow_start && onset);
  EXPECT_LT(*flow_start, 40);
  EXPECT_GT(*onset, 45);
  ASSERT_TRUE(r.outcome.checks.pour && r.outcome.checks.pour->onset_deg);
  EXPECT_NEAR(*r.outcome.checks.pour->onset_deg, *onset, 0.05);
}

TEST(Faults, AlwaysMissingPerceptionFailsByNameAfterItsRetries) {
  const FaultyRun r = run("cut-bread-sink", kCut, "perception_miss: 1\n");
  EXPECT_FALSE(r.outcome.success);
  EXPECT_EQ(r.outcome.failure, "perception-object-not-found");
  // Each alternative looks detect_attempts times, from other torso heights; no more.
  EXPECT_EQ(r.of_kind("recovery", "recovery", "detect again from another torso height"),
            (PerformOptions{}.detect_attempts - 1) * r.outcome.alternatives_tried);
  EXPECT_LE(r.outcome.alternatives_tried, PerformOptions{}.max_alternatives);
}

TEST(Faults, AGraspThatAlwaysSlipsFailsByNameWithinTheAlternatives) {
  const FaultyRun r = run("pour-sink",
                          "(an action (type pouring) (source (an object (name cup-1))) (object (an "
                          "object (name cup-2))))",
                          "grasp_slip: 1\n");
  EXPECT_FALSE(r.outcome.success);
  EXPECT_EQ(r.outcome.failure, "gripper-closed-completely");
  EXPECT_GE(r.of_kind("fault", "fault", "grasp-slip"), 2);  // taken up again after a slip
  EXPECT_LE(r.outcome.alternatives_tried, PerformOptions{}.max_alternatives);
}

TEST(Faults, TheWatchdogEndsALongEpisode) {
  PerformOptions options;
  options.max_sim_time = 1.0;
  const FaultyRun r = run("cut-bread-sink", kCut, "seed: 1\n", options);
  EXPECT_FALSE(r.outcome.success);
  EXPECT_EQ(r.outcome.failure, "episode-timeout");
  EXPECT_LT(r.outcome.sim_time, 30.0);
}

}  // namespace
}  // namespace cutpour
