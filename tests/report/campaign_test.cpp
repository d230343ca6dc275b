// Campaigns: trials drawn from a seed are the same every time, shards are disjoint and cover the
// campaign, the summary's numbers follow from the records.
#include "cutpour/report/campaign.hpp"

#include <set>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/world/scene.hpp"
#include "cutpour/world/world.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

TEST(Campaign, TrialsAreTheSameForASeedAndDifferAcrossSeedsAndIndices) {
  const CampaignTrial a = draw_trial(7, 3, test::kitchen()), b = draw_trial(7, 3, test::kitchen());
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.designator, b.designator);
  EXPECT_EQ(a.factors, b.factors);
  EXPECT_NE(draw_trial(8, 3, test::kitchen()).scene, a.scene);
  EXPECT_NE(draw_trial(7, 4, test::kitchen()).scene, a.scene);
  EXPECT_THROW(draw_trial(7, -1, test::kitchen()), InputError);
}

TEST(Campaign, EveryKindAndPlaceIsDrawnAndEverySceneLoads) {
  // 100 trials of one seed: all four kinds, both counters and both starts occur, and the world
  // accepts every drawn scene (the robot and everything else inside nothing, everything on a
  // surface).
  std::set<std::string> kinds, places, starts;
  const WorldModelPtr model = WorldModel::load(default_model_files());
  for (int i = 0; i < 100; ++i) {
    const CampaignTrial t = draw_trial(1, i, test::kitchen());
    kinds.insert(t.kind);
    places.insert(t.location);
    starts.insert(t.factors["start"]);
    EXPECT_NO_THROW(World::from_scene(model, Scene::from_yaml_string(t.scene, "trial")))
        << i << "\n"
        << t.scene;
    const double yaw = t.factors["yaw_deg"];
    EXPECT_LE(std::abs(yaw), 180.0);
  }
  EXPECT_EQ(kinds.size(), 4u);
  EXPECT_EQ(places.size(), 2u);
  EXPECT_EQ(starts, (std::set<std::string>{"anywhere", "near"}));
}

TEST(Campaign, EveryArrangementIsDrawnAndJudgedInTheSummary) {
  // The knife flat on the counter or with its handle over an edge, the food on a board or on the
  // counter, the pour's source on the target's counter or the other: each is drawn in 200
  // trials, and the summary breaks the rate down by it.
  std::set<std::string> knives, foods, sources;
  std::vector<nlohmann::json> records;
  for (int i = 0; i < 200; ++i) {
    const CampaignTrial t = draw_trial(1, i, test::kitchen());
    if (t.kind.starts_with("cut")) {
      knives.insert(t.factors["knife"]);
      foods.insert(t.factors["food_on"]);
      EXPECT_EQ(t.scene.find("board-1") != std::string::npos, t.factors["food_on"] == "board");
    } else {
      sources.insert(t.factors["source_on"]);
    }
    records.push_back({{"kind", t.kind},
                       {"location", t.location},
                       {"factors", t.factors},
                       {"success", i % 3 != 0},
                       {"failure", "object-unreachable"}});
  }
  EXPECT_EQ(knives,
            (std::set<std::string>{"flat on the counter", "handle over an edge", "in a block"}));
  EXPECT_EQ(foods, (std::set<std::string>{"board", "counter"}));
  EXPECT_EQ(sources, (std::set<std::string>{"the same counter", "the other counter"}));
  const nlohmann::json by = campaign_summary(records, 1.0).at("by").at("arrangement");
  int trials = 0;
  for (const auto& [arrangement, cell] : by.items()) trials += cell.at("trials").get<int>();
  EXPECT_EQ(trials, 200);
  EXPECT_TRUE(by.contains("knife flat on the counter, food on counter"));
  EXPECT_TRUE(by.contains("source on the other counter"));
}

// Every food type and technique and every container a pour can go between are drawn in 400
// trials, at the knowledge's sizes scaled as the factors say; the summary bins them.
TEST(Campaign, EveryTypeAndTechniqueIsDrawnAtItsKnowledgeSize) {
  const WorldModelPtr model = WorldModel::load(default_model_files());
  std::set<std::string> cut, pour;
  std::vector<nlohmann::json> records;
  for (int i = 0; i < 1000; ++i) {
    const CampaignTrial t = draw_trial(1, i, test::kitchen());
    const nlohmann::json& f = t.factors;
    if (t.kind.starts_with("cut")) {
      const std::string food = f["food"];
      cut.insert(food + " " + f.value("technique", "inferred"));
      if (food == "baguette") {
        EXPECT_EQ(f["food_on"], "counter");
      }
      const World w = World::from_scene(model, Scene::from_yaml_string(t.scene, "trial"));
      const Vec3 size = w.object(food + "-1").size;
      const Vec3 known = *model->knowledge().type(food).size;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(size[k], known[k] * f["size_scale"][k].get<double>(), 6e-4 * known[k] + 1e-4)
            << i << " " << k;  // the scale is rounded to 1e-3
      EXPECT_NE(t.designator.find("(type " + food + ")"), std::string::npos);
    } else {
      if (f["source_type"] == "pitcher") {
        EXPECT_EQ(f["target_type"], "bowl");
      }
      pour.insert(f["source_type"].get<std::string>() + " into " +
                  f["target_type"].get<std::string>());
      EXPECT_NE(t.designator.find("(name " + f["target_type"].get<std::string>() + "-2)"),
                std::string::npos);
    }
    records.push_back(
        {{"kind", t.kind}, {"location", t.location}, {"factors", f}, {"success", true}});
  }
  EXPECT_EQ(cut,
            (std::set<std::string>{
                "bread inferred",   "baguette inferred", "weisswurst inferred", "cucumber inferred",
                "cucumber slicing", "cucumber halving",  "cucumber quartering", "carrot inferred",
                "carrot slicing",   "carrot halving",    "apple inferred",      "apple slicing",
                "apple halving",    "apple quartering",  "tomato inferred",     "tomato slicing",
                "tomato halving",   "tomato quartering", "onion inferred",      "onion slicing",
                "onion halving",    "onion quartering"}));
  for (const char* p : {"cup into cup", "cup into glass", "cup into bowl", "cup into mug",
                        "glass into cup", "glass into glass", "glass into bowl", "glass into mug",
                        "mug into cup", "mug into bowl", "pitcher into bowl", "bottle into cup",
                        "bottle into glass", "bottle into bowl", "bottle into mug"})
    EXPECT_TRUE(pour.contains(p)) << p;
  const nlohmann::json by = campaign_summary(records, 1.0).at("by").at("objects");
  EXPECT_TRUE(by.contains("cucumber quartering"));
  EXPECT_TRUE(by.contains("baguette"));
  EXPECT_TRUE(by.contains("glass into bowl"));
}

TEST(Campaign, ShardsAreDisjointAndCoverTheCampaign) {
  std::set<int> all;
  size_t count = 0;
  for (int shard = 1; shard <= 3; ++shard)
    for (int i : shard_indices(10, shard, 3)) {
      all.insert(i);
      ++count;
    }
  EXPECT_EQ(count, 10u);
  EXPECT_EQ(all.size(), 10u);
  EXPECT_EQ(*all.rbegin(), 9);
  EXPECT_EQ(shard_indices(10, 2, 3), (std::vector<int>{1, 4, 7}));
  EXPECT_THROW(shard_indices(10, 0, 3), InputError);
  EXPECT_THROW(shard_indices(10, 4, 3), InputError);
}

TEST(Campaign, WilsonIntervalMatchesHandValues) {
  const auto a = wilson_interval(95, 100);  // 0.8883 to 0.9785
  EXPECT_NEAR(a[0], 0.8883, 1e-4);
  EXPECT_NEAR(a[1], 0.9785, 1e-4);
  const auto none = wilson_interval(0, 10);
  EXPECT_EQ(none[0], 0.0);
  EXPECT_NEAR(none[1], 0.2775, 1e-4);
  EXPECT_EQ(wilson_interval(0, 0)[1], 1.0);
}

TEST(Campaign, SummaryCountsWhatTheRecordsSay) {
  const auto record = [](int i, bool ok, const char* failure, double yaw) {
    return nlohmann::json{
        {"trial", i},         {"kind", "pour-cup"},
        {"location", "sink"}, {"success", ok},
        {"failure", failure}, {"factors", {{"yaw_deg", yaw}, {"start_along_m", 0.15}}}};
  };
  const nlohmann::json s =
      campaign_summary({record(0, true, "", 10), record(1, false, "object-unreachable", -50),
                        record(2, false, "object-unreachable", 100), record(3, true, "", 170)},
                       12.5);
  EXPECT_EQ(s["trials"], 4);
  EXPECT_EQ(s["succeeded"], 2);
  EXPECT_EQ(s["success_rate"], 0.5);
  EXPECT_EQ(s["failures"]["object-unreachable"], 2);
  EXPECT_EQ(s["by"]["yaw"]["45-90 deg"]["trials"], 1);
  EXPECT_EQ(s["by"]["start along"]["0.1-0.2 m along"]["succeeded"], 2);
  EXPECT_EQ(s["by"]["start"]["near"]["trials"], 4);  // records without a start are near
  EXPECT_EQ(s["wall_time_s"], 12.5);
  EXPECT_NE(summary_table(s).find("2 of 4 trials succeeded"), std::string::npos);
}

TEST(Campaign, ThePlotShowsTheSuccessRateAsBars) {
  const auto record = [](const std::string& kind, double yaw, bool ok) {
    return nlohmann::json{
        {"kind", kind}, {"success", ok}, {"factors", {{"yaw_deg", yaw}, {"work_along_m", 0.0}}}};
  };
  // Cutting always succeeds at 10 degrees; pouring never at 100.
  const Image plot = campaign_plot({record("cut-bread", 10, true), record("cut-bread", 20, true),
                                    record("pour-cup", 100, false)});
  ASSERT_EQ(plot.width, 960);
  int cut_bar = 0, pour_bar = 0, pour_line = 0;
  for (int y = 40; y < 360; ++y)
    for (int x = 20; x < 460; ++x) {  // the yaw panel, bars only (labels lie below)
      cut_bar += plot.at(x, y) == Rgb8{230, 140, 40};
      (y < 358 ? pour_bar : pour_line) += plot.at(x, y) == Rgb8{70, 150, 230};
    }
  EXPECT_GT(cut_bar, 10 * 300);  // a full-height bar in the 0 to 30 degree bin
  EXPECT_EQ(pour_bar, 0);        // no success at all: no bar ...
  EXPECT_GT(pour_line, 0);       // ... but a line that says it was tried
}

TEST(Campaign, ATrialRecordIsTheSameWhenRunAgain) {
  const WorldModelPtr model = WorldModel::load(default_model_files());
  // The first pour of seed 1 (a cutting trial would be as good; pours exercise the liquid).
  int i = 0;
  while (draw_trial(1, i, test::kitchen()).kind != "pour-cup") ++i;
  const CampaignTrial t = draw_trial(1, i, test::kitchen());
  const nlohmann::json a = run_trial(t, model), b = run_trial(t, model);
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(a["trial"], i);
  EXPECT_TRUE(a.contains("result")) << a.dump();
}

TEST(Campaign, ATrialWithFaultsIsTheSameWhenRunAgain) {
  const WorldModelPtr model = WorldModel::load(default_model_files());
  int i = 0;
  while (draw_trial(1, i, test::kitchen()).kind != "cut-weisswurst") ++i;
  const CampaignTrial t = draw_trial(1, i, test::kitchen());
  const FaultSettings faults = FaultSettings::from_yaml_string(
      "perception_miss: 0.2\nik_failure: 0.2\ngrasp_slip: 0.05\nseed: 4\n", "faults.yaml");
  const nlohmann::json a = run_trial(t, model, faults), b = run_trial(t, model, faults);
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_GT(a["result"]["retries"].get<int>(), 0) << a.dump();
}

}  // namespace
}  // namespace cutpour
