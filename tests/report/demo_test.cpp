#include "cutpour/report/demo.hpp"

#include <string>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

const std::string kCut = "(an action (type cutting) (object (an object (type bread))))";

/// A setups file of one entry whose lines after the name are `rest`.
std::string one_setup(const std::string& rest) {
  return "setups:\n  - name: a\n" + rest;
}

const std::string kGood =
    "    location: sink\n    scene: scenes/cut-bread-sink.yaml\n    designator: " + kCut + "\n";

/// The message of the InputError that reading `text` throws, or "" if none.
std::string error_of(const std::string& text) {
  try {
    read_demo_setups(text, "setups.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DemoSetups, ShippedFileHoldsTheThesisSetupsAndTheNewTypes) {
  const std::vector<DemoSetup> setups = load_demo_setups(data_dir() + "/demo/setups.yaml");
  ASSERT_EQ(setups.size(),
            30u);  // the thesis' extended to 24, then apple, tomato, cucumber, bowl, pot, pitcher
  int cutting = 0, island = 0;
  for (const DemoSetup& s : setups) {
    cutting += s.designator.type() == "cutting";
    island += s.location == "island";
  }
  EXPECT_EQ(cutting, 11);
  EXPECT_EQ(island, 13);
  EXPECT_EQ(setups.front().name, "cut-bread-island-right");
  EXPECT_EQ(setups.front().designator.symbol("arm"), "right");
}

TEST(DemoSetups, ReadsAnEntry) {
  const std::vector<DemoSetup> setups = read_demo_setups(one_setup(kGood), "setups.yaml");
  ASSERT_EQ(setups.size(), 1u);
  EXPECT_EQ(setups[0].name, "a");
  EXPECT_EQ(setups[0].location, "sink");
  EXPECT_EQ(setups[0].scene, data_dir() + "/scenes/cut-bread-sink.yaml");
  EXPECT_EQ(setups[0].designator.type(), "cutting");
}

TEST(DemoSetups, BadInputNamesFileAndLine) {
  EXPECT_EQ(error_of(one_setup(kGood + "    colour: red\n")),
            "setups.yaml:6: unknown key 'colour' in setup");
  EXPECT_EQ(error_of(one_setup("    location: sink\n    scene: scenes/cut-bread-sink.yaml\n")),
            "setups.yaml:2: setup: 'designator' is missing");
  EXPECT_EQ(error_of(one_setup("    location: attic\n    scene: scenes/cut-bread-sink.yaml\n"
                               "    designator: " +
                               kCut + "\n")),
            "setups.yaml:3: location must be island or sink, got 'attic'");
  EXPECT_EQ(error_of(one_setup("    location: sink\n    scene: scenes/nowhere.yaml\n"
                               "    designator: " +
                               kCut + "\n"))
                .rfind("setups.yaml:4: scene file ", 0),
            0u);
  // A name longer than the file system allows is no file, not a crash (found by the fuzzer).
  EXPECT_EQ(error_of(one_setup("    location: sink\n    scene: " + std::string(5000, 'x') +
                               "\n    designator: " + kCut + "\n"))
                .rfind("setups.yaml:4: scene file ", 0),
            0u);
  const std::string bad_designator = error_of(one_setup(
      "    location: sink\n    scene: scenes/cut-bread-sink.yaml\n    designator: (an action\n"));
  EXPECT_EQ(bad_designator.rfind("setups.yaml:5: designator:1:", 0), 0u) << bad_designator;
  const std::string invalid = error_of(one_setup(
      "    location: sink\n    scene: scenes/cut-bread-sink.yaml\n    designator: (an action "
      "(type frobbing))\n"));
  EXPECT_NE(invalid.find("setups.yaml:5: "), std::string::npos) << invalid;
  EXPECT_NE(invalid.find("frobbing"), std::string::npos) << invalid;
  EXPECT_EQ(error_of(one_setup(kGood) + "  - name: a\n" + kGood),
            "setups.yaml:6: duplicate setup name 'a'");
  EXPECT_EQ(error_of("setup: []\n"), "setups.yaml:1: unknown key 'setup' in setups file");
  EXPECT_NE(error_of("setups: [\n").find("malformed YAML"), std::string::npos);
}

TEST(DemoSetups, SelectsByNameInFileOrder) {
  const std::vector<DemoSetup> all = load_demo_setups(data_dir() + "/demo/setups.yaml");
  const std::vector<DemoSetup> two =
      select_demo_setups(all, {"pour-bottle-sink-front", "cut-bread-sink-left"});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].name, "cut-bread-sink-left");
  EXPECT_EQ(select_demo_setups(all, {}).size(), all.size());
  EXPECT_THROW(select_demo_setups(all, {"no-such-setup"}), InputError);
}

TEST(DemoReport, SummarisesResults) {
  const std::vector<DemoSetup> all = load_demo_setups(data_dir() + "/demo/setups.yaml");
  DemoResult ok{all[0], {}, 0.5, {}}, failed{all[1], {}, 0.25, {}};
  ok.outcome.success = true;
  ok.outcome.sim_time = 10;
  failed.outcome.failure = "no-free-hand";
  failed.outcome.sim_time = 5;
  const nlohmann::json r = demo_report({ok.to_json(), failed.to_json()}, 0.5, 2);
  ASSERT_EQ(r["setups"].size(), 2u);
  EXPECT_EQ(r["setups"][0]["name"], all[0].name);
  EXPECT_EQ(r["setups"][1]["failure"], "no-free-hand");
  EXPECT_EQ(r["setups"][1]["location"], all[1].location);
  EXPECT_DOUBLE_EQ(r["setups"][1]["wall_time_s"].get<double>(), 0.25);
  const nlohmann::json& s = r["summary"];
  EXPECT_EQ(s["setups"], 2);
  EXPECT_EQ(s["succeeded"], 1);
  EXPECT_EQ(s["failed"], nlohmann::json::array({all[1].name}));
  EXPECT_EQ(s["jobs"], 2);
  EXPECT_DOUBLE_EQ(s["wall_time_s"].get<double>(), 0.5);  // elapsed, both setups at once
  EXPECT_DOUBLE_EQ(s["setups_wall_time_s"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(s["real_time_factor"].get<double>(), 30.0);
}

}  // namespace
}  // namespace cutpour
