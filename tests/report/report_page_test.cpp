// The demo's report page as text: rows, measured fields, figures, escaping.
#include "cutpour/report/report_page.hpp"

#include <gtest/gtest.h>

namespace cutpour {
namespace {

using nlohmann::json;

json report() {
  json ok = {{"name", "cut-a"},
             {"success", true},
             {"failure", nullptr},
             {"arm", "right"},
             {"side", nullptr},
             {"slices_planned", 3},
             {"retries", 0},
             {"sim_time_s", 12.5},
             {"wall_time_s", 0.1},
             {"checks", {{"slices_reached", 3}, {"ok", true}}},
             {"violations", json::array()},
             {"poured_ml", 41.5}};
  json bad = ok;
  bad["name"] = "pour-<b>";
  bad["success"] = false;
  bad["failure"] = "world-disturbed";
  bad["detail"] = "bread-1 moved 0.3 m & fell";
  bad["world"] = {{"end", {{{"name", "bread-1"}, {"supported_by", "floor"}, {"held_by", ""}}}}};
  return {{"setups", {ok, bad}},
          {"summary",
           {{"setups", 2},
            {"succeeded", 1},
            {"sim_time_s", 25.0},
            {"wall_time_s", 0.2},
            {"real_time_factor", 125.0}}}};
}

TEST(ReportPage, TableRowsMeasuredFieldsAndFigures) {
  const std::string page =
      demo_page(report(), {{"cut-a", {{"cut-a/00-start.png", "00 start (0.3 s)"}}}});
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("1 of 2 setups succeeded"), std::string::npos);
  EXPECT_NE(page.find("<tr class=\"ok\"><td><a href=\"#cut-a\">cut-a</a></td>"), std::string::npos);
  EXPECT_NE(page.find("<tr class=\"failed\">"), std::string::npos);
  EXPECT_NE(page.find("world-disturbed"), std::string::npos);
  // Checks and fields the table has no column for (measured outcomes of later issues).
  EXPECT_NE(page.find("ok yes, slices_reached 3, poured_ml 41.5, violations none"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("<img src=\"cut-a/00-start.png\" alt=\"00 start (0.3 s)\">"),
            std::string::npos);
  EXPECT_NE(page.find("No key frames"), std::string::npos);  // the second setup has none
  EXPECT_NE(page.find("At the end: bread-1 on floor."), std::string::npos);
  EXPECT_NE(page.find("pour-&lt;b&gt;"), std::string::npos);
  EXPECT_EQ(page.find("pour-<b>"), std::string::npos);
  EXPECT_NE(page.find("moved 0.3 m &amp; fell"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http"), std::string::npos);
}

TEST(ReportPage, Escapes) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

}  // namespace
}  // namespace cutpour
