#include "cutpour/world/scene.hpp"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cutpour/errors.hpp"
#include "world_fixture.hpp"

namespace cutpour {
namespace {

/// The InputError message of building a world from `text`, or "no error".
std::string scene_error(const std::string& text) {
  try {
    test::scene_from_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

#define EXPECT_MESSAGE(text, part1, part2)            \
  do {                                                \
    const std::string m = scene_error(text);          \
    EXPECT_NE(m.find(part1), std::string::npos) << m; \
    EXPECT_NE(m.find(part2), std::string::npos) << m; \
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;  \
  } while (0)

const char* kIssueExample =
    "# metres and radians, map frame\n"
    "robot:\n"
    "  base: {x: 0.73, y: 0.6, yaw: 0.0}      # optional; default: the robot's start pose\n"
    "  torso: 0.3                             # optional\n"
    "objects:\n"
    "  - {name: bread-1, type: bread, position: [1.40, 0.60], yaw: 0.0}\n"
    "  - {name: big-knife-1, type: big-knife, position: [1.50, 0.65, 0.86], yaw: 1.57}\n"
    "  - {name: cup-2, type: cup, position: [1.40, 0.60], size: [0.08, 0.08, 0.10]}\n";

TEST(Scene, TheIssueExampleParses) {
  const Scene s = Scene::from_yaml_string(kIssueExample, "scene.yaml");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_FALSE(s.objects[0].z);
  EXPECT_DOUBLE_EQ(*s.objects[1].z, 0.86);
  EXPECT_DOUBLE_EQ(s.objects[1].yaw, 1.57);
  EXPECT_EQ(s.objects[1].where, "scene.yaml:7");
  EXPECT_DOUBLE_EQ(s.objects[2].size->z(), 0.10);
  EXPECT_DOUBLE_EQ(*s.torso, 0.3);
  EXPECT_DOUBLE_EQ(s.base->x, 0.73);
  // As a world it is refused: the knife at (1.50, 0.65), turned along map y, lies across the
  // bread (and cup-2 would stand inside bread-1). The knife (0.003 m thick, centre at z 0.86)
  // reaches up to 0.8615 inside the loaf standing on the counter from z 0.85: the shortest way
  // out is 0.8615 - 0.85 = 0.0115 m down (across x it would be 1.531 - 1.4825 = 0.0485 m).
  const std::string m = scene_error(kIssueExample);
  EXPECT_NE(m.find("scene.yaml:7: 'big-knife-1' overlaps 'bread-1' by 0.0115 m"), std::string::npos)
      << m;
}

TEST(Scene, TwoAndThreeNumberPositions) {
  World w = test::scene_from_text(
      "objects:\n"
      "  - {name: bread-1, type: bread, position: [1.40, 0.60], yaw: 0.0}\n"
      "  - {name: big-knife-1, type: big-knife, position: [1.60, 0.85, 0.87], yaw: 1.57}\n"
      "  - {name: cup-2, type: cup, position: [1.60, 0.30], size: [0.08, 0.08, 0.10]}\n");
  EXPECT_NEAR(w.object("bread-1").pose.translation().z(), 0.85 + 0.0325, 1e-12);
  EXPECT_NEAR(w.object("big-knife-1").pose.translation().z(), 0.87, 1e-12);
  EXPECT_DOUBLE_EQ(w.object("cup-2").size.z(), 0.10);
  w.settle();
  EXPECT_NEAR(test::bottom_of(w.object("cup-2")), 0.85, 0.003);
  EXPECT_NEAR(test::bottom_of(w.object("big-knife-1")), 0.85, 0.003);
  EXPECT_NEAR(yaw_of(w.object("big-knife-1").pose), 1.57, 0.01);
}

TEST(Scene, ATwoNumberPositionOverABoardRestsOnTheBoard) {
  World w = test::scene_from_text(
      "objects:\n"
      "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n"
      "  - {name: bread-1, type: bread, position: [1.50, 0.62], yaw: 1.4}\n"
      "  - {name: cup-1, type: cup, position: [1.70, 0.60]}\n");
  // The board's top is at 0.85 + 0.025; the cup beside it stands on the counter.
  EXPECT_NEAR(w.object("bread-1").pose.translation().z(), 0.875 + 0.0325, 1e-9);
  EXPECT_NEAR(w.object("cup-1").pose.translation().z(), 0.85 + 0.044, 1e-9);
  w.settle();
  EXPECT_NEAR(test::bottom_of(w.object("bread-1")), 0.875, 0.003);
  EXPECT_EQ(w.object("bread-1").supported_by, "board-1");
}

TEST(Scene, DefaultsToTheStartPose) {
  const World w = test::scene_from_text("objects: []\n");
  EXPECT_DOUBLE_EQ(w.robot_state().base.x, 0.73);
  EXPECT_DOUBLE_EQ(w.robot_state().base.y, 0.60);
  EXPECT_DOUBLE_EQ(w.robot_state().base.yaw, 0.0);
  EXPECT_TRUE(w.objects().empty());
}

TEST(Scene, BadInputNamesFileLineAndValue) {
  const std::string head = "objects:\n";
  EXPECT_MESSAGE(head + "  - {name: a, type: spaceship, position: [1.4, 0.6]}\n",
                 "scene.yaml:2:", "'spaceship'");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6]}\n" +
                     "  - {name: a, type: cup, position: [1.6, 0.2]}\n",
                 "scene.yaml:3:", "duplicate object name 'a'");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [0.0, 0.0]}\n",
                 "scene.yaml:2:", "no surface below");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [0.0, 0.0, 1.0]}\n",
                 "scene.yaml:2:", "in the air");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6]}\n" +
                     "  - {name: b, type: bread, position: [1.4, 0.6]}\n",
                 "scene.yaml:3:", "'b' overlaps 'a'");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6, 0.8]}\n",
                 "scene.yaml:2:", "overlaps 'sink-counter'");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.0, 0.6]}\n",  // beside the base
                 "scene.yaml:2:", "no surface below");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6]\n",
                 "scene.yaml:", "malformed YAML");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [.nan, 0.6]}\n",
                 "scene.yaml:2:", ".nan");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6], yaw: .inf}\n",
                 "scene.yaml:2:", ".inf");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1000, 0.6]}\n",
                 "scene.yaml:2:", "1000");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6], size: [0.1, 0, 0.1]}\n",
                 "scene.yaml:2:", "size 0");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6], size: [0.1, 6, 0.1]}\n",
                 "scene.yaml:2:", "size 6");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4, 0.6], colour: red}\n",
                 "scene.yaml:2:", "unknown key 'colour'");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [1.4]}\n",
                 "scene.yaml:2:", "position of 'a'");
  EXPECT_MESSAGE(head + "  - {name: a, type: cup, position: [one, 0.6]}\n",
                 "scene.yaml:2:", "'one'");
  EXPECT_MESSAGE(head + "  - {name: a, type: food, position: [1.4, 0.6]}\n",
                 "scene.yaml:2:", "no size");
  EXPECT_MESSAGE("robot:\n  torso: 0.5\n", "scene.yaml:2:", "torso = 0.5");
  EXPECT_MESSAGE("robot:\n  base: {x: 0.7, y: 0.6, z: 1}\n", "scene.yaml:2:", "unknown key 'z'");
  EXPECT_MESSAGE("robots: {}\n", "scene.yaml:1:", "unknown key 'robots'");
  EXPECT_MESSAGE("objects:\n  - {name: a, name: b, type: cup, position: [1.4, 0.6]}\n",
                 "scene.yaml:2:", "duplicate key 'name'");
  EXPECT_MESSAGE("", "scene.yaml", "must be a mapping");
  EXPECT_THROW(Scene::from_yaml_file("/nonexistent/scene.yaml"), InputError);
}

TEST(Kitchen, BadKitchenFiles) {
  auto error = [](const std::string& text) {
    try {
      Kitchen::from_yaml_string(text, "k.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      error("name: k\nbodies:\n  - {name: a, min: [0, 0, 0], max: [1, 1, 0]}\n").find("k.yaml:3:"),
      std::string::npos);
  EXPECT_NE(error("name: k\nbodies:\n  - {name: a, min: [0, 0, 0], max: [1, 1, 1], top: 1}\n")
                .find("unknown key 'top'"),
            std::string::npos);
}

// The CLI: exit code 2 and one line for bad input; JSON for a good scene.
int run(const std::string& args, std::string* out) {
  const std::string cmd = std::string(CUTPOUR_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  out->clear();
  while (size_t n = fread(buf, 1, sizeof buf, p)) out->append(buf, n);
  return WEXITSTATUS(pclose(p));
}

TEST(SceneCli, PrintsSettledObjectsAsJson) {
  std::string out;
  ASSERT_EQ(run("scene --json " + test::scene_path("cut-bread-island"), &out), 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  // The board, the bread on it and the knife on it, in the scene's order.
  ASSERT_EQ(j["objects"].size(), 3u);
  EXPECT_EQ(j["objects"][0]["name"], "board-1");
  EXPECT_EQ(j["objects"][0]["type"], "cutting-board");
  EXPECT_EQ(j["objects"][0]["supported_by"], "kitchen-island");
  EXPECT_NEAR(j["objects"][0]["position"][2].get<double>(), 0.851 + 0.0125, 0.003);
  EXPECT_EQ(j["objects"][1]["name"], "bread-1");
  EXPECT_EQ(j["objects"][1]["type"], "bread");
  EXPECT_EQ(j["objects"][1]["supported_by"], "board-1");
  EXPECT_NEAR(j["objects"][1]["position"][2].get<double>(), 0.851 + 0.025 + 0.0325, 0.003);
  EXPECT_DOUBLE_EQ(j["objects"][1]["size"][0].get<double>(), 0.262);
  EXPECT_EQ(j["objects"][2]["name"], "big-knife-1");
  EXPECT_EQ(j["objects"][2]["supported_by"], "board-1");
}

TEST(SceneCli, BadSceneExitsTwoWithOneLine) {
  const std::string path = testing::TempDir() + "bad_scene.yaml";
  std::ofstream(path) << "objects:\n  - {name: a, type: spaceship, position: [1.4, 0.6]}\n";
  std::string out;
  EXPECT_EQ(run("scene " + path, &out), 2);
  EXPECT_NE(out.find(path + ":2:"), std::string::npos) << out;
  EXPECT_NE(out.find("spaceship"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace cutpour

namespace cutpour {
namespace {

// Found by fuzz/yaml_files_fuzz.cpp: a missing required key used to escape as a yaml-cpp
// exception instead of an InputError.
TEST(Scene, MissingRequiredKeysNameTheEntrysLine) {
  for (const char* text :
       {"objects:\n  - {name: b3}\n", "objects:\n  - {type: bread, position: [1, 2]}\n",
        "objects:\n  - {name: a, type: bread}\n", "robot:\n  base: {x: 1}\n"}) {
    try {
      Scene::from_yaml_string(text, "s.yaml");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("s.yaml:2: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is missing"), std::string::npos) << e.what();
    }
  }
  try {
    Kitchen::from_yaml_string("name: k\nbodies:\n  - {name: table}\n", "k.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'min' is missing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cutpour

namespace cutpour {
namespace {

const char* kKitchenWithCamera =
    "name: k\nbodies:\n  - {name: a, min: [0, 0, 0], max: [1, 1, 1], surface: true}\n"
    "cameras:\n";

std::string kitchen_error(const std::string& cameras) {
  try {
    Kitchen::from_yaml_string(kKitchenWithCamera + cameras, "k.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Kitchen, NamedCamerasAreReadStrictly) {
  const Kitchen k = Kitchen::from_yaml_string(
      std::string(kKitchenWithCamera) +
          "  - {name: top, eye: [2, 0, 3], target: [0.5, 0.5, 1], fov: 45}\n"
          "  - {name: side, eye: [3, 3, 1], target: [0, 0, 1]}\n",
      "k.yaml");
  ASSERT_EQ(k.cameras.size(), 2u);
  EXPECT_EQ(k.cameras[0].name, "top");
  EXPECT_EQ(k.cameras[0].eye, Vec3(2, 0, 3));
  EXPECT_EQ(k.cameras[0].target, Vec3(0.5, 0.5, 1));
  EXPECT_EQ(k.cameras[0].fov_deg, 45);
  EXPECT_EQ(k.cameras[1].fov_deg, 60);  // the default
  const std::pair<const char*, const char*> bad[] = {
      {"  - {name: c, eye: [0, 0, 2], target: [1, 1, 1], up: [0, 0, 1]}\n", "unknown key 'up'"},
      {"  - {name: head, eye: [0, 0, 2], target: [1, 1, 1]}\n", "reserved camera name 'head'"},
      {"  - {name: c, eye: [0, 0, 2], target: [1, 1, 1]}\n"
       "  - {name: c, eye: [0, 0, 3], target: [1, 1, 1]}\n",
       "duplicate"},
      {"  - {name: c, eye: [1, 1, 1], target: [1, 1, 1]}\n", "target at its eye"},
      {"  - {name: c, eye: [1, 1, 3], target: [1, 1, 1]}\n", "straight up or down"},
      {"  - {name: c, eye: [0, 0, 2], target: [1, 1, 1], fov: 200}\n", "fov = 200"},
      {"  - {name: c, eye: [0, 0, 2]}\n", "'target' is missing"},
      {"  - {name: c, eye: [0, 0, .nan], target: [1, 1, 1]}\n", "eye"},
  };
  for (const auto& [text, part] : bad) {
    const std::string m = kitchen_error(text);
    EXPECT_NE(m.find("k.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find(part), std::string::npos) << m;
  }
  EXPECT_GE(Kitchen::from_yaml_file(default_kitchen_path()).cameras.size(), 4u);
}

}  // namespace
}  // namespace cutpour
