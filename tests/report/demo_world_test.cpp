// No false success: the whole demo is run and every setup's world.end is checked here from the
// report's JSON alone, independently of the verdict code (plans/verdict.cpp).
#include <array>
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

/// `p` in the frame of a box at `position` turned by the unit quaternion `q` [qx, qy, qz, qw].
std::array<double, 3> in_frame(const nlohmann::json& p, const nlohmann::json& position,
                               const nlohmann::json& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  std::array<double, 3> d, out{};
  for (int i = 0; i < 3; ++i) d[i] = p[i].get<double>() - position[i].get<double>();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out[i] += r[k][i] * d[k];  // R^T d
  return out;
}

const nlohmann::json* named(const nlohmann::json& world, const std::string& name) {
  for (const nlohmann::json& o : world)
    if (o["name"] == name) return &o;
  return nullptr;
}

TEST(DemoWorld, EverySuccessLeavesTheWorldAsTheRulesSay) {
  std::vector<nlohmann::json> results;
  for (const DemoSetup& s : load_demo_setups(data_dir() + "/demo/setups.yaml"))
    results.push_back(run_setup(s, "", WorldModel::load()).to_json());
  int successes = 0;
  for (const nlohmann::json& r : results) {
    if (!r["success"].get<bool>()) continue;
    ++successes;
    const std::string name = r["name"];
    const auto& start = r["world"]["start"];
    const auto& end = r["world"]["end"];
    // A cut splits the food: the remainder keeps its name and each planned slice is a new
    // object, <food>-slice-k. Nothing else is new and nothing is gone.
    const bool cutting = r["action"] == "cutting";
    const size_t slices = cutting ? r["slices_planned"].get<size_t>() : 0;
    ASSERT_EQ(end.size(), start.size() + slices) << name;
    for (size_t k = 1; k <= slices; ++k) {
      const std::string slice = r["object"].get<std::string>() + "-slice-" + std::to_string(k);
      ASSERT_TRUE(named(end, slice)) << name << ": " << slice;
      ASSERT_FALSE(named(start, slice)) << name << ": " << slice;
    }
    std::vector<const nlohmann::json*> pieces;  // the food's remainder and slices at the end
    for (const nlohmann::json& e : end)
      if (cutting && (e["name"] == r["object"] || !named(start, e["name"]))) pieces.push_back(&e);
    for (const nlohmann::json& b : start) {
      const std::string object = b["name"];
      ASSERT_TRUE(named(end, object)) << name << ": " << object;
      const nlohmann::json& e = *named(end, object);
      EXPECT_EQ(e["held_by"], "") << name << ": " << object;
      EXPECT_NE(e["supported_by"], "") << name << ": " << object;
      EXPECT_NE(e["supported_by"], "floor") << name << ": " << object;
      const bool food = r["action"] == "cutting" && object == r["object"];
      const bool taken_up = object == r["tool"];  // the knife or the source
      if (taken_up) {
        EXPECT_LT(tilt_deg(e["orientation"]), 5.0) << name << ": " << object;
      } else if (food) {
        // The remainder's centre moves as slices come off: it and every slice rest where the
        // food lay, on what it lay on, each centre within 1 cm of the food's box at the start.
        // A round food's half falls over on its curved side (cut face up or down), rolling by
        // up to a quarter turn: within its radius of the box; a wedge, a half cut again where
        // it lay, within half its height more.
        ASSERT_EQ(pieces.size(), slices + 1) << name;
        for (const nlohmann::json* piece : pieces) {
          const bool wedge = (*piece).contains("piece") && (*piece)["piece"].contains("z_from");
          const double margin = !b.contains("piece") ? 0.01
                                : wedge
                                    ? (b["size"][0].get<double>() + b["size"][2].get<double>()) / 2
                                    : b["size"][0].get<double>() / 2;
          const std::string what = name + ": " + (*piece)["name"].get<std::string>();
          EXPECT_EQ((*piece)["held_by"], "") << what;
          EXPECT_EQ((*piece)["supported_by"], b["supported_by"]) << what;
          const auto c = in_frame((*piece)["position"], b["position"], b["orientation"]);
          for (int i = 0; i < 3; ++i)
            EXPECT_LE(std::abs(c[i]), b["size"][i].get<double>() / 2 + margin) << what << " " << i;
        }
      } else {
        EXPECT_LE(distance(b["position"], e["position"]), 0.01) << name << ": " << object;
        EXPECT_LE(turn_deg(b["orientation"], e["orientation"]), 5.0) << name;
      }
    }
  }
  EXPECT_EQ(successes, 30);  // docs/results.md: all 30 demo setups, by these rules
}

}  // namespace
}  // namespace cutpour
