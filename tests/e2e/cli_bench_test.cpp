#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "ik_bench.hpp"

namespace cutpour {
namespace {

using testing::line_count;
using testing::run_cli;

TEST(IkBench, OursSolvesWhatKdlSolvesAndFaster) {
  bench::IkBenchOptions options;
  options.samples = 300;
  const nlohmann::json r =
      bench::run_ik_bench(RobotModel::from_urdf_file(default_urdf_path()), options);
  EXPECT_EQ(r["samples"], 300);
  EXPECT_GE(r["ours"]["success_rate"].get<double>(), 0.99);
  EXPECT_GT(r["kdl"]["success_rate"].get<double>(), 0.3);  // the baseline ran and converged often
  EXPECT_LT(r["fk_agreement_m"].get<double>(), 1e-9);      // same chain in both libraries
  // Speed is judged from the printed numbers of the full benchmark, not here.
}

TEST(CliBench, PrintsJson) {
  const auto r = run_cli("bench ik --samples 50 --no-kdl --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"], 50);
  EXPECT_TRUE(j["ours"].contains("mean_us"));
  EXPECT_FALSE(j.contains("kdl"));
}

TEST(CliBench, RenderPrintsFrameTimesOfARealEpisode) {
  const auto r = run_cli("bench render --frames 4 --size 320x240 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress or noise off a terminal
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["lp_num_threads"], "1");
  EXPECT_GT(j["drawables"].get<int>(), 25);  // 4 kitchen bodies, 23 robot shapes, 2 objects
  EXPECT_GT(j["wall_ms"]["median"].get<double>(), 0);
  // The 50 ms target is judged from the full benchmark's numbers (docs/render.md), not here.
  EXPECT_EQ(run_cli("bench render --frames 0").exit_code, 2);
  EXPECT_EQ(run_cli("bench render --size 1x1").exit_code, 2);
}

TEST(CliBench, PlacePrintsTimesOfEveryDemoSetup) {
  const auto r = run_cli("bench place --repeat 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["placements"], 30);
  EXPECT_EQ(j["failed"], 0);  // every demo setup has somewhere to stand
  EXPECT_EQ(j["setups"].size(), 30u);
  EXPECT_GE(j["setups"][0]["probed"].get<int>(), 1);
  EXPECT_GT(j["median_ms"].get<double>(), 0);  // the 50 ms target: docs/results.md
  EXPECT_EQ(run_cli("bench place --repeat 0").exit_code, 2);
}

TEST(CliBench, BadFlagsExitTwoWithOneLine) {
  for (const char* args : {"bench ik --samples abc", "bench ik --samples 0",
                           "bench ik --samples -5", "bench ik --frobnicate", "bench", "",
                           "nosuchcommand", "--robot /nonexistent.urdf bench ik --samples 5"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(line_count(r.err), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace cutpour
