// No false success: the whole demo is run and every setup's world.end is checked here from the
// report's JSON alone, independently of the verdict code (plans/verdict.cpp).
#include <cmath>

#include <gtest/gtest.h>

#include "cutpour/report/demo.hpp"

namespace cutpour {
namespace {

double distance(const nlohmann::json& a, const nlohmann::json& b) {
  double s = 0;
  for (int i = 0; i < 3; ++i) s += std::pow(a[i].get<double>() - b[i].get<double>(), 2);
  return std::sqrt(s);
}

/// Angle (deg) between two unit quaternions [qx, qy, qz, qw].
double turn_deg(const nlohmann::json& a, const nlohmann::json& b) {
  double dot = 0;
  for (int i = 0; i < 4; ++i) dot += a[i].get<double>() * b[i].get<double>();
  return 2 * std::acos(std::min(1.0, std::abs(dot))) * 180 / M_PI;
}

/// Angle (deg) of the object's z axis from vertical, from its quaternion.
double tilt_deg(const nlohmann::json& q) {
  const double x = q[0], y = q[1];
  return std::acos(std::clamp(1 - 2 * (x * x + y * y), -1.0, 1.0)) * 180 / M_PI;
}

TEST(DemoWorld, EverySuccessLeavesTheWorldAsTheRulesSay) {
  std::vector<DemoResult> results;
  for (const DemoSetup& s : load_demo_setups(data_dir() + "/demo/setups.yaml"))
    results.push_back(run_setup(s, "", WorldModel::load()));
  const nlohmann::json report = demo_report(results);
  int successes = 0;
  for (const nlohmann::json& r : report["setups"]) {
    if (!r["success"].get<bool>()) continue;
    ++successes;
    const std::string name = r["name"];
    const auto& start = r["world"]["start"];
    const auto& end = r["world"]["end"];
    ASSERT_EQ(start.size(), end.size()) << name;
    for (size_t i = 0; i < end.size(); ++i) {
      const auto& b = start[i];
      const auto& e = end[i];
      const std::string object = e["name"];
      ASSERT_EQ(b["name"], e["name"]);
      EXPECT_EQ(e["held_by"], "") << name << ": " << object;
      EXPECT_NE(e["supported_by"], "") << name << ": " << object;
      EXPECT_NE(e["supported_by"], "floor") << name << ": " << object;
      const bool food = r["action"] == "cutting" && object == r["object"];
      const bool taken_up = object == r["tool"];  // the knife or the source
      if (taken_up) {
        EXPECT_LT(tilt_deg(e["orientation"]), 5.0) << name << ": " << object;
      } else {
        EXPECT_LE(distance(b["position"], e["position"]), 0.01) << name << ": " << object;
        if (!food) {
          EXPECT_LE(turn_deg(b["orientation"], e["orientation"]), 5.0) << name;
        }
      }
    }
  }
  EXPECT_EQ(successes, 24);  // docs/results.md: all of the thesis' setups, by these rules
}

}  // namespace
}  // namespace cutpour
