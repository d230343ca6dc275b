// `cutpour resolve` end to end: the JSON of the inferred action, rotated scenes, knowledge
// added at run time.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_data.hpp"

namespace cutpour {
namespace {

using namespace testing;

nlohmann::json resolve_json(const std::string& scene, const std::string& designator,
                            const std::string& extra = "--json") {
  const CliResult r = resolve_cli(scene, designator, extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

const nlohmann::json* segment(const nlohmann::json& action, const std::string& label) {
  for (const nlohmann::json& s : action["segments"])
    if (s["label"] == label) return &s;
  return nullptr;
}

TEST(CliResolve, BreadAtTheSinkIsFullySpecified) {
  const nlohmann::json j = resolve_json(shipped_scene("cut-bread-sink"), kCutBread);
  ASSERT_TRUE(j.is_object());
  const nlohmann::json& a = j["action"];
  EXPECT_EQ(a["type"], "cutting");
  EXPECT_EQ(a["object"], "bread-1");
  EXPECT_EQ(a["tool"], "big-knife-1");
  ASSERT_TRUE(a["arm"].is_string());
  ASSERT_TRUE(a["holding_arm"].is_string());
  EXPECT_NE(a["arm"], a["holding_arm"]);
  EXPECT_GT(a["slice_thickness"].get<double>(), 0.01);
  EXPECT_LT(a["slice_thickness"].get<double>(), 0.03);
  const int slices = a["slice_count"].get<int>();
  EXPECT_GE(slices, 1);
  for (const char* label : {"slice-up", "slice-down"}) {
    const nlohmann::json* s = segment(a, label);
    ASSERT_NE(s, nullptr) << label;
    EXPECT_EQ((*s)["poses"].size(), static_cast<size_t>(slices)) << label;
    EXPECT_EQ((*s)["poses"][0].size(), 7u) << label;
  }
  EXPECT_FALSE(j["explanations"].empty());
  EXPECT_GE(j["alternatives"].get<int>(), 2);
}

TEST(CliResolve, AllPrintsEveryAlternative) {
  const nlohmann::json j = resolve_json(shipped_scene("cut-bread-sink"), kCutBread, "--json --all");
  ASSERT_TRUE(j.contains("alternatives"));
  ASSERT_GE(j["alternatives"].size(), 2u);
  std::set<std::string> arms;
  for (const nlohmann::json& alt : j["alternatives"]) {
    EXPECT_EQ(alt["action"]["type"], "cutting");
    EXPECT_FALSE(alt["explanations"].empty());
    arms.insert(alt["action"]["arm"].get<std::string>());
  }
  EXPECT_EQ(arms.size(), 2u);  // both arm assignments are among them
}

TEST(CliResolve, JsonDesignatorGivesTheSameAction) {
  const std::string json_form =
      R"({"an": "action", "type": "cutting", "object": {"an": "object", "type": "bread"}})";
  const nlohmann::json a = resolve_json(shipped_scene("cut-bread-sink"), json_form);
  const nlohmann::json b = resolve_json(shipped_scene("cut-bread-sink"), kCutBread);
  EXPECT_EQ(a, b);
}

TEST(CliResolve, RotatedBreadIsCutAcrossItsLongAxis) {
  const TempDir dir("resolve_rotated");
  for (const double yaw_deg : {30.0, 90.0}) {
    const double yaw = yaw_deg * M_PI / 180;
    const std::string scene = dir.write("bread.yaml", bread_at_sink(yaw));
    const nlohmann::json a = resolve_json(scene, kCutBread)["action"];
    ASSERT_TRUE(a.is_object()) << yaw_deg;
    const nlohmann::json* up = segment(a, "slice-up");
    ASSERT_NE(up, nullptr);
    const nlohmann::json& poses = (*up)["poses"];
    ASSERT_GE(poses.size(), 2u) << yaw_deg;
    const double thickness = a["slice_thickness"].get<double>();
    for (size_t i = 1; i < poses.size(); ++i) {
      const double dx = poses[i][0].get<double>() - poses[i - 1][0].get<double>();
      const double dy = poses[i][1].get<double>() - poses[i - 1][1].get<double>();
      const double along = dx * std::cos(yaw) + dy * std::sin(yaw);
      const double across = -dx * std::sin(yaw) + dy * std::cos(yaw);
      EXPECT_NEAR(std::abs(along), thickness, 0.002) << yaw_deg << " deg, slice " << i;
      EXPECT_NEAR(across, 0.0, 0.002) << yaw_deg << " deg, slice " << i;
    }
  }
}

TEST(CliResolve, TypeAddedAsKnowledgeIsCutWithoutCodeChanges) {
  const TempDir dir("resolve_zucchini");
  const std::string knowledge = dir.write("zucchini.yaml", R"(types:
  zucchini:
    is-a: food
    size: [0.20, 0.04, 0.04]
    manipulation:
      hold: {offset: 0.05, mode: grasp}
      cut: {tools: [knife]}
)");
  const std::string scene = dir.write(
      "scene.yaml",
      sink_scene(kSinkBoard +  // on the board, the knife as in cut-weisswurst-sink
                 "  - {name: zucchini-1, type: zucchini, position: [1.50, 0.62, 0.95], yaw: "
                 "-1.5707963}\n  - {name: knife-1, type: knife, position: [1.39, 0.48, 0.878], "
                 "yaw: 0.0}\n"));
  const std::string cut = "(an action (type cutting) (object (an object (type zucchini))))";
  const nlohmann::json a =
      resolve_json(scene, cut, "--json --knowledge " + shell_quote(knowledge))["action"];
  EXPECT_EQ(a["type"], "cutting");
  EXPECT_EQ(a["object"], "zucchini-1");
  EXPECT_EQ(a["tool"], "knife-1");
  EXPECT_EQ(a["hold"], "grasp");
  EXPECT_GE(a["slice_count"].get<int>(), 1);
  // Without the knowledge file the type is unknown: bad input.
  EXPECT_EQ(resolve_cli(scene, cut).exit_code, 2);
  // --knowledge takes one file each time: the designator after it, and options after that,
  // are read as such (the designator was taken for a second file before).
  for (const char* command : {"resolve", "perform --dry-run"}) {
    const CliResult r =
        run_cli(std::string(command) + " --scene " + shell_quote(scene) + " --knowledge " +
                shell_quote(knowledge) + " " + shell_quote(cut) + " --json");
    EXPECT_NE(r.exit_code, 2) << command << ": " << r.err;  // read, then resolved or tried
    EXPECT_NE(r.out.find("zucchini-1"), std::string::npos) << command << ": " << r.out;
  }
}

}  // namespace
}  // namespace cutpour
