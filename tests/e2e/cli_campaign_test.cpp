// `cutpour campaign` end to end: worker processes, shards and their merge give the records and
// the summary of one run.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_data.hpp"

namespace cutpour {
namespace {

using namespace testing;

nlohmann::json summary_without_wall(const std::string& dir) {
  nlohmann::json s = nlohmann::json::parse(read_text(dir + "/summary.json"));
  s.erase("wall_time_s");
  return s;
}

TEST(CliCampaign, ShardsMergedEqualOneRunWithWorkers) {
  const TempDir dir("campaign");
  const std::string one = dir / "one", a = dir / "a", b = dir / "b", merged = dir / "merged";
  const std::string common = "campaign --trials 5 --seed 3 ";
  const CliResult r = run_cli(common + "--jobs 2 --json --out " + shell_quote(one));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["trials"], 5);
  ASSERT_EQ(run_cli(common + "--jobs 1 --shard 1/2 --out " + shell_quote(a)).exit_code, 0);
  ASSERT_EQ(run_cli(common + "--jobs 1 --shard 2/2 --out " + shell_quote(b)).exit_code, 0);
  EXPECT_EQ(read_lines(a + "/trials.jsonl").size(), 3u);
  const CliResult m = run_cli("campaign merge " + shell_quote(a) + " " + shell_quote(b) +
                              " --out " + shell_quote(merged));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("trials succeeded"), std::string::npos);
  EXPECT_EQ(read_text(merged + "/trials.jsonl"), read_text(one + "/trials.jsonl"));
  EXPECT_EQ(summary_without_wall(merged), summary_without_wall(one));
  // The same shard twice is refused: a trial would count twice.
  const CliResult twice = run_cli("campaign merge " + shell_quote(a) + " " + shell_quote(a) +
                                  " --out " + shell_quote(merged));
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("occurs twice"), std::string::npos) << twice.err;
}

}  // namespace
}  // namespace cutpour
