#include "cutpour/log/episode_log.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

TEST(EpisodeLog, LinesCarrySequenceAndSimTimeOnly) {
  std::vector<std::string> lines;
  EpisodeLog log([&](const std::string& l) { lines.push_back(l); });
  log.record("action", 0.0, {{"action", "cutting"}, {"event", "start"}});
  log.record("failure", 1.2345678, {{"failure", "manipulation-pose-unreachable"}});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1],
            R"({"failure":"manipulation-pose-unreachable","kind":"failure","seq":1,"t":1.234568})");
  EXPECT_EQ(log.of_kind("failure").size(), 1u);
  EXPECT_EQ(log.records()[0]["seq"], 0);
}

TEST(EpisodeLog, FileSinkKeepsEveryLineAsItHappens) {
  const auto path = std::filesystem::temp_directory_path() / "cutpour_episode_test.jsonl";
  {
    EpisodeLog log(file_sink(path.string()));
    log.record("event", 0.5, {{"what", "settled"}});
    std::ifstream in(path);  // readable before the log is closed
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(nlohmann::json::parse(line)["what"], "settled");
  }
  std::filesystem::remove(path);
  EXPECT_THROW(file_sink("/nonexistent-dir/episode.jsonl"), InputError);
}

}  // namespace
}  // namespace cutpour
