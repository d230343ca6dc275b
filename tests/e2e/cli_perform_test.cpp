// `cutpour perform` and `cutpour demo` end to end: success judged from the world, the episode
// log on disk, determinism, and the demo's report.
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_data.hpp"

namespace cutpour {
namespace {

using namespace testing;

const std::string kCutBreadRight =
    "(an action (type cutting) (object (an object (type bread))) (arm right))";

CliResult perform_cli(const std::string& scene, const std::string& designator,
                      const std::string& out_dir) {
  return run_cli("perform --json --scene " + shell_quote(scene) + " " + shell_quote(designator) +
                 " --out " + shell_quote(out_dir));
}

TEST(CliPerform, CuttingAtTheSinkSucceedsAndLogsTheEpisode) {
  const TempDir dir("perform_cut");
  const CliResult r = perform_cli(shipped_scene("cut-bread-sink"), kCutBreadRight, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["success"], true);
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_GE(j["slices_planned"].get<int>(), 1);
  EXPECT_EQ(j["checks"]["strokes_through"], j["slices_planned"]);
  const std::vector<std::string> lines = read_lines(dir / "episode.jsonl");
  ASSERT_GE(lines.size(), 2u);
  const nlohmann::json first = nlohmann::json::parse(lines.front());
  const nlohmann::json last = nlohmann::json::parse(lines.back());
  EXPECT_EQ(first["event"], "start");
  EXPECT_EQ(first["seq"], 0);
  EXPECT_EQ(last["event"], "end");
  EXPECT_EQ(last["success"], true);
  EXPECT_EQ(last["seq"].get<size_t>(), lines.size() - 1);
}

// A dry run checks the plan kinematically: every step carried out (exit 0), nothing judged, the
// episode logged and replayable (the .glb of it has frames); with faults it is bad input.
TEST(CliPerform, ADryRunCarriesThePlanOutAndJudgesNothing) {
  const TempDir dir("perform_dry");
  const std::string glb = dir / "dry.glb";
  const CliResult r =
      run_cli("perform --json --dry-run --scene " + shell_quote(shipped_scene("cut-bread-sink")) +
              " " + shell_quote(kCutBreadRight) + " --out " + shell_quote(dir.path()) +
              " --export " + shell_quote(glb));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["judged"], false);
  EXPECT_EQ(j["checks"]["strokes_through"], j["slices_planned"]);
  EXPECT_FALSE(j["checks"].contains("slices_made"));  // nothing measured in a world not physical
  EXPECT_GT(std::filesystem::file_size(glb), 1000u);
  const CliResult with_faults = run_cli(
      "perform --dry-run --faults " + shell_quote(data_dir() + "/faults/demo.yaml") + " --scene " +
      shell_quote(shipped_scene("cut-bread-sink")) + " " + shell_quote(kCutBreadRight));
  EXPECT_EQ(with_faults.exit_code, 2) << with_faults.err;
  EXPECT_NE(with_faults.err.find("--dry-run"), std::string::npos) << with_faults.err;
}

// Same scene, designator and seed: the same episode log byte for byte, and the same world at
// the end down to the last bit of every number (JSON prints doubles round-trip exactly).
TEST(CliPerform, SameInputGivesByteIdenticalEpisodeLogsAndWorlds) {
  const std::vector<std::pair<std::string, std::string>> actions = {
      {"cut-bread-sink", kCutBreadRight},
      {"pour-sink",
       "(an action (type pouring) (object (an object (type cup) (name cup-2))) "
       "(side back))"}};
  for (const auto& [scene, designator] : actions) {
    SCOPED_TRACE(designator);
    const TempDir a("perform_det_a"), b("perform_det_b");
    const CliResult ra = perform_cli(shipped_scene(scene), designator, a.path());
    const CliResult rb = perform_cli(shipped_scene(scene), designator, b.path());
    ASSERT_EQ(ra.exit_code, 0) << ra.err;
    ASSERT_EQ(rb.exit_code, 0) << rb.err;
    const std::string log = read_text(a / "episode.jsonl");
    EXPECT_GT(log.size(), 1000u);
    EXPECT_EQ(log, read_text(b / "episode.jsonl"));
    const nlohmann::json end = nlohmann::json::parse(ra.out)["world"]["end"];
    EXPECT_FALSE(end.empty());
    EXPECT_EQ(end.dump(), nlohmann::json::parse(rb.out)["world"]["end"].dump());
  }
}

TEST(CliPerform, FailureExitsOneAndIsLogged) {
  const TempDir dir("perform_fail");
  const std::string scene = dir.write("bread-only.yaml", bread_at_sink(-M_PI / 2, false));
  const CliResult r = perform_cli(scene, kCutBread, dir / "out");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["failure"], "no-suitable-tool");
  const std::vector<std::string> lines = read_lines(dir / "out/episode.jsonl");
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(nlohmann::json::parse(lines.front())["event"], "start");
  bool failure_logged = false;
  for (const std::string& line : lines) {
    const nlohmann::json record = nlohmann::json::parse(line);
    failure_logged =
        failure_logged || (record["kind"] == "failure" && record["failure"] == "no-suitable-tool");
  }
  EXPECT_TRUE(failure_logged);
  const nlohmann::json last = nlohmann::json::parse(lines.back());
  EXPECT_EQ(last["event"], "end");
  EXPECT_EQ(last["failure"], "no-suitable-tool");
}

TEST(CliDemo, OneSetupWritesItsReportAndEpisode) {
  const TempDir dir("demo_one");
  const CliResult r = run_cli("demo --only cut-bread-sink-right --json --out " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "report.json"));
  ASSERT_EQ(report["setups"].size(), 1u);
  const nlohmann::json& s = report["setups"][0];
  EXPECT_EQ(s["name"], "cut-bread-sink-right");
  EXPECT_EQ(s["location"], "sink");
  EXPECT_EQ(s["action"], "cutting");
  EXPECT_EQ(s["object"], "bread-1");
  EXPECT_EQ(s["tool"], "big-knife-1");
  EXPECT_EQ(s["arm"], "right");
  EXPECT_EQ(s["success"], true);
  EXPECT_GT(s["wall_time_s"].get<double>(), 0.0);
  EXPECT_EQ(report["summary"]["setups"], 1);
  EXPECT_EQ(report["summary"]["succeeded"], 1);
  EXPECT_EQ(printed["setups"][0]["name"], "cut-bread-sink-right");
  const std::vector<std::string> episode = read_lines(dir / "cut-bread-sink-right/episode.jsonl");
  ASSERT_GE(episode.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(episode.back())["event"], "end");
  EXPECT_EQ(read_text(dir / "cut-bread-sink-right/episode.jsonl").find("wall"), std::string::npos);
}

TEST(CliDemo, TheRecordsDoNotDependOnHowTheSetupsAreDealtOut) {
  // Each setup runs in a fresh world in one of the worker processes: one worker or three, the
  // same records in the setups' order; only the wall times differ.
  const std::string only =
      "--only cut-weisswurst-sink-left --only cut-bread-sink-right --only "
      "cut-weisswurst-island-right";
  const CliResult one = run_cli("demo --json --jobs 1 " + only);
  const CliResult three = run_cli("demo --json --jobs 3 " + only);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(three.exit_code, 0) << three.err;
  nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(three.out);
  EXPECT_EQ(a["summary"]["jobs"], 1);
  EXPECT_EQ(b["summary"]["jobs"], 3);
  ASSERT_EQ(a["setups"].size(), 3u);
  EXPECT_EQ(a["setups"][0]["name"], "cut-bread-sink-right");  // the file's order
  for (nlohmann::json* r : {&a, &b})
    for (nlohmann::json& s : (*r)["setups"]) s.erase("wall_time_s");
  EXPECT_EQ(a["setups"], b["setups"]);
}

TEST(CliDemo, ABadSceneInAWorkerIsABadInputError) {
  const TempDir dir("demo_bad_scene");
  const std::string scene = dir.write("bad.yaml",
                                      "robot: {base: {x: 0.73, y: 0.6}}\nobjects:\n"
                                      "  - {name: x-1, type: anvil, position: [1.4, 0.6]}\n");
  const std::string setups =
      dir.write("setups.yaml", "setups:\n  - {name: a, location: sink, scene: " + scene +
                                   ", designator: \"" + kCutBread + "\"}\n");
  const CliResult r = run_cli("demo --jobs 2 --setups " + shell_quote(setups));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("anvil"), std::string::npos) << r.err;
}

TEST(CliBenchResolve, PrintsJson) {
  const CliResult r = run_cli("bench resolve --samples 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"], 20);
  // Where, how and when it ran, as every benchmark prints it (bench/run_context.hpp).
  const nlohmann::json& run = j["run"];
  EXPECT_GE(run["machine"]["cpus"].get<int>(), 1);
  EXPECT_FALSE(run["machine"]["cpu"].get<std::string>().empty());
  EXPECT_EQ(run["machine"]["kernel"].get<std::string>().rfind("Linux ", 0), 0u);
  EXPECT_FALSE(run["build"]["type"].get<std::string>().empty());
  EXPECT_NE(run["build"]["type"], "unknown");
  const std::string date = run["date"];
  ASSERT_EQ(date.size(), 20u) << date;  // 2026-12-25T10:53:47Z
  EXPECT_EQ(date.substr(0, 2), "20");
  EXPECT_EQ(date[10], 'T');
  EXPECT_EQ(date.back(), 'Z');
  EXPECT_GE(j["alternatives"].get<int>(), 2);
  EXPECT_GT(j["median_us"].get<double>(), 0.0);
  EXPECT_LE(j["median_us"].get<double>(), j["p95_us"].get<double>());
}

}  // namespace
}  // namespace cutpour
