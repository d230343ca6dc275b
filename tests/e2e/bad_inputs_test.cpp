// The bad-input suite (issue 13): hand-written wrong inputs of every kind the program reads,
// each run through the binary. Every one must end in exit code 2 and exactly one stderr line
// that names where the problem is (file:line, the designator's line:column or the flag) and
// the offending value.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "e2e_data.hpp"

namespace cutpour {
namespace {

using namespace testing;

struct Bad {
  std::string text;   ///< the file's text, the designator or the arguments
  std::string where;  ///< what follows the file's path: ":2:", a designator's "1:61", a flag
  std::string value;  ///< a piece of the message naming the value
};

/// Runs every case and checks exit code, line count and message. `command` turns a case's
/// text into arguments; `prefix` is what every message's position starts with.
template <typename Command>
void expect_refused(const std::vector<Bad>& cases, Command command, const std::string& prefix) {
  for (const Bad& c : cases) {
    const CliResult r = run_cli(command(c.text));
    SCOPED_TRACE(c.text);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(prefix + c.where), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.value), std::string::npos) << r.err;
  }
}

/// Cases of a YAML file: each is written to `file` and given to the command `args` makes of
/// its path.
template <typename Args>
void expect_file_refused(const std::string& file, const std::vector<Bad>& cases, Args args) {
  const TempDir dir("bad_" + file);
  const std::string path = dir / file;
  expect_refused(
      cases, [&](const std::string& text) { return args(dir.write(file, text)); }, path);
}

const std::string kPlace = "{name: a, type: cup, position: [1.4, 0.6]";  // closed by the case

TEST(BadInputs, Scenes) {
  const std::string o = "objects:\n  - ";
  const std::vector<Bad> cases = {
      {"robot:\n  base: {x: 1.4, y: 0.6, yaw: 0}\nobjects: []\n", ":2:", "'sink-counter'"},
      {"robot:\n  base: {x: 1.0, y: 0.6, yaw: 0}\nobjects: []\n", ":2:", "(x 1, y 0.6"},
      {"robot:\n  base: {x: -1.0, y: 1.0, yaw: 0}\nobjects: []\n", ":2:", "'kitchen-island'"},
      {"robot:\n  base: {x: .nan, y: 0.6, yaw: 0}\n", ":2:", ".nan"},
      {"robot:\n  base: {x: 0.7, y: 0.6, yaw: .inf}\n", ":2:", ".inf"},
      {"robot:\n  base: {x: 0.7, y: 1e300, yaw: 0}\n", ":2:", "1e300"},
      {"robot:\n  base: {x: 0.7, y: 0.6, z: 1}\n", ":2:", "'z'"},
      {"robot:\n  base: {x: 0.7}\n", ":2:", "'y' is missing"},
      {"robot:\n  torso: -1\n", ":2:", "torso = -1"},
      {"robot:\n  torso: tall\n", ":2:", "'tall'"},
      {"robot:\n  torso: 0.3\n  torso: 0.2\n", ":3:", "duplicate key 'torso'"},
      {"robot:\n  joints: {no_such_joint: 0.1}\n", ":2:", "'no_such_joint'"},
      {"robot:\n  joints: {r_elbow_flex_joint: 1e300}\n", ":2:", "1e300"},
      {"robot: [1]\n", ":1:", "robot must be a mapping"},
      {"robots: {}\n", ":1:", "'robots'"},
      {o + "{name: a, type: spaceship, position: [1.4, 0.6]}\n", ":2:", "'spaceship'"},
      {o + "{name: a, type: counter-top, position: [1.4, 0.6]}\n", ":2:", "'counter-top'"},
      {o + "{name: a, type: food, position: [1.4, 0.6]}\n", ":2:", "'food'"},
      {o + "{name: \"\", type: cup, position: [1.4, 0.6]}\n", ":2:", "name must be"},
      {o + "{name: a, type: \"\", position: [1.4, 0.6]}\n", ":2:", "type must be"},
      {o + "{name: [a], type: cup, position: [1.4, 0.6]}\n", ":2:", "name must be"},
      {o + "{name: sink-counter, type: cup, position: [1.4, 0.6]}\n", ":2:", "'sink-counter'"},
      {o + kPlace + "}\n  - " + kPlace + "}\n", ":3:", "duplicate object name 'a'"},
      {o + "{name: a, name: b, type: cup, position: [1.4, 0.6]}\n", ":2:", "'name'"},
      {o + kPlace + ", colour: red}\n", ":2:", "'colour'"},
      {o + "{name: a, type: cup}\n", ":2:", "'position' is missing"},
      {o + "{name: a, type: cup, position: [1.4]}\n", ":2:", "position of 'a'"},
      {o + "{name: a, type: cup, position: [1.4, 0.6, 0.9, 1]}\n", ":2:", "position of 'a'"},
      {o + "{name: a, type: cup, position: [[[[[[[[1]]]]]]]]}\n", ":2:", "position of 'a'"},
      {o + "{name: a, type: cup, position: [one, 0.6]}\n", ":2:", "'one'"},
      {o + "{name: a, type: cup, position: [.nan, 0.6]}\n", ":2:", ".nan"},
      {o + "{name: a, type: cup, position: [1000, 0.6]}\n", ":2:", "1000"},
      {o + "{name: a, type: cup, position: [0.0, 0.0]}\n", ":2:", "(0, 0)"},
      {o + "{name: a, type: cup, position: [0.73, 0.6]}\n", ":2:", "(0.73, 0.6)"},
      {o + "{name: a, type: cup, position: [0.0, 0.0, 1.0]}\n", ":2:", "(0, 0, 1)"},
      {o + "{name: a, type: cup, position: [1.4, 0.6, 0.8]}\n", ":2:", "'sink-counter'"},
      {o + kPlace + "}\n  - {name: b, type: bread, position: [1.4, 0.6]}\n",
       ":3:", "'b' overlaps 'a'"},
      {o + "{name: k, type: knife, in: block-1}\n", ":2:", "'block-1', which is not an object"},
      {o + kPlace + "}\n  - {name: k, type: knife, in: a}\n", ":3:", "'a', which has no slots"},
      {o + "{name: b, type: knife-block, position: [1.4, 0.2]}\n  - {name: k, type: knife, in: b, "
           "position: [1.4, 0.2]}\n",
       ":3:", "its slot gives its position"},
      {o + "{name: b, type: knife-block, position: [1.4, 0.2]}\n  - {name: k, type: bread, in: "
           "b}\n",
       ":3:", "fits no free slot of 'b'"},
      {o + kPlace + ", yaw: .inf}\n", ":2:", ".inf"},
      {o + kPlace + ", yaw: 1e400}\n", ":2:", "'1e400'"},
      {o + kPlace + ", yaw: 0x10}\n", ":2:", "'0x10'"},
      {o + kPlace + ", size: [0.1, 0, 0.1]}\n", ":2:", "size 0"},
      {o + kPlace + ", size: [0.1, 0.1, -0.1]}\n", ":2:", "size -0.1"},
      {o + kPlace + ", size: [0.1, 6, 0.1]}\n", ":2:", "size 6"},
      {o + kPlace + ", size: [0.1, 0.1, 1e308]}\n", ":2:", "1e308"},
      {o + kPlace + ", orientation: [1, 0, 0]}\n", ":2:", "orientation"},
      {o + kPlace + ", orientation: [0, 0, 0, 0]}\n", ":2:", "orientation"},
      {o + kPlace + ", held-by: nose}\n", ":2:", "'nose'"},
      {o + "[1, 2]\n", ":2:", "object must be a mapping"},
      {"objects: {a: 1}\n", ":1:", "objects must be a list"},
      {o + kPlace + "\n", ":3:", "malformed YAML"},
      {"objects: [\n", ":2:", "malformed YAML"},
      {o + kPlace + "}}\n", ":2:47:", "malformed YAML"},
      {"\"a scalar\n", ":1:", "scene file must be a mapping"},
  };
  const std::string extra = ", type: can, position: [1.5, 0.3], size: [0.06, 0.1, 0.12]}\n";
  const std::vector<Bad> round = {{o + "{name: c" + extra, ":2:", "[0.06, 0.1, 0.12]"}};
  const auto resolve = [](const std::string& path) {
    return "resolve --scene " + shell_quote(path) + " " + shell_quote(kCutBread);
  };
  expect_file_refused("scene.yaml", cases, resolve);
  // A cylinder's size from the scene must be round too (can: a cylinder of extra knowledge).
  const TempDir dir("bad_scene_can");
  const std::string can = dir.write(
      "can.yaml", "types:\n  can: {is-a: thing, shape: cylinder, size: [0.06, 0.06, 0.12]}\n");
  expect_file_refused("scene.yaml", round, [&](const std::string& path) {
    return resolve(path) + " --knowledge " + shell_quote(can);
  });
}

TEST(BadInputs, KnowledgeFiles) {
  const std::string t = "types:\n  toast: ";
  const std::vector<Bad> cases = {
      {t + "{is-a: food, size: [0.1, 0.1, 0.02], manipulation: {cut: {tools: [spoon]}}}\n",
       ":2:", "'spoon'"},
      {t + "{is-a: food, manipulation: {cut: {tools: [bread]}}}\n", ":2:", "'bread' of 'toast'"},
      {t + "{is-a: food, manipulation: {cut: {tools: knife}}}\n", ":2:", "tools must be a list"},
      {t + "{is-a: food, manipulation: {cut: {tools: []}}}\n", ":2:", "at least one tool"},
      {t + "{is-a: food, manipulation: {cut: {thickness: -1}}}\n", ":2:", "thickness = -1"},
      {t + "{is-a: food, manipulation: {hold: {mode: squeeze}}}\n", ":2:", "'squeeze'"},
      {t + "{is-a: food, manipulation: {opening: 5}}\n", ":2:", "opening = 5"},
      {t + "{is-a: food, manipulation: {flavour: 1}}\n", ":2:", "'flavour'"},
      {t + "{is-a: food, manipulation: {grasps: {top: {position: [0, 0], approach: [0, 0, -1], "
           "up: [1, 0, 0]}}}}\n",
       ":2:", "position must be"},
      {t + "{is-a: food, manipulation: {grasps: {top: {position: [0, 0, 0], approach: [0, 0, 0], "
           "up: [1, 0, 0]}}}}\n",
       ":2:", "(0, 0, 0)"},
      {"types:\n  can: {is-a: thing, shape: cylinder, size: [0.1, 0.05, 0.2]}\n",
       ":2:", "[0.1, 0.05, 0.2]"},
      {"types:\n  can: {is-a: thing, shape: cylinder, size: [0.1, 0.1, 0.2]}\n  tin: {is-a: can, "
       "size: [0.2, 0.1, 0.1]}\n",
       ":3:", "type 'tin'"},
      {"types:\n  can: {is-a: thing, shape: sphere, size: [0.1, 0.1, 0.2]}\n", ":2:", "'sphere'"},
      {t + "{is-a: food, shape: 3}\n", ":2:", "'3'"},
      {t + "{is-a: unicorn}\n", ":2:", "'unicorn'"},
      {"types:\n  bread: {is-a: food}\n", ":2:", "'bread' is already defined"},
      {"types:\n  a: {is-a: b}\n  b: {is-a: a}\n", ":2:", "is-a cycle"},
      {"types:\n  \"\": {is-a: food}\n", ":2:", "type name must be"},
      {t + "{is-a: food, size: [0.1, .nan, 0.02]}\n", ":2:", ".nan"},
      {t + "{is-a: food, size: [0.1, 0.1, -0.02]}\n", ":2:", "size -0.02"},
      {t + "{is-a: food, size: [0.1, 0.1, 100]}\n", ":2:", "size 100"},
      {t + "{is-a: food, size: [0.1, 0.1]}\n", ":2:", "size"},
      {t + "{is-a: food, mass: 0}\n", ":2:", "mass = 0"},
      {t + "{is-a: food, mass: .inf}\n", ":2:", "mass = .inf"},
      {t + "{is-a: food, colour: [1, 0, 0]}\n", ":2:", "colour must be"},
      {t + "{is-a: food, colour: [2, 0, 0, 1]}\n", ":2:", "colour = 2"},
      {t + "{is-a: food, flavour: sweet}\n", ":2:", "'flavour'"},
      {"types:\n  cup2: {is-a: thing, shape: container, size: [0.05, 0.05, 0.1], "
       "wall-thickness: 0.03}\n",
       ":2:", "wall-thickness 0.03"},
      {t + "{is-a: food}\n  toast: {is-a: food}\n", ":3:", "duplicate key 'toast'"},
      {t + "{is-a: thing, slots: [[0.01, 0.1]]}\n", ":2:", "slots go with shape slotted"},
      {t + "{is-a: thing, shape: slotted, size: [0.1, 0.1, 0.2]}\n", ":2:", "needs them"},
      {t + "{is-a: thing, shape: slotted, size: [0.1, 0.1, 0.2], slots: [[0.05, 0.1], [0.05, "
           "0.1]]}\n",
       ":2:", "leave walls under"},
      {t + "{is-a: thing, shape: slotted, size: [0.1, 0.1, 0.2], slots: [[0.01, 0.3]]}\n",
       ":2:", "0.3 m deep"},
      {t + "{is-a: thing, shape: slotted, size: [0.1, 0.1, 0.2], slots: [[0.01]]}\n",
       ":2:", "slot [width, depth]"},
      {t + "{is-a: thing, shape: slotted, size: [0.1, 0.1, 0.2], slots: [[0.01, .nan]]}\n",
       ":2:", ".nan"},
      {"types: []\n", ":1:", "types must be a mapping"},
      {"kinds: {}\n", ":1:", "'kinds'"},
      {t + "{is-a: food, size: [0.1, 0.1, 0.02]\n", ":3:", "malformed YAML"},
  };
  expect_file_refused("knowledge.yaml", cases, [](const std::string& path) {
    // --knowledge takes one file: the designator after it is the designator.
    return "resolve --scene " + shell_quote(shipped_scene("cut-bread-sink")) + " --knowledge " +
           shell_quote(path) + " " + shell_quote(kCutBread);
  });
}

TEST(BadInputs, KitchenFiles) {
  const std::string k = "name: k\nbodies:\n  - ";
  const std::string box = "{name: a, min: [1, 1, 0], max: [2, 2, 1]";
  const std::vector<Bad> cases = {
      {k + "{name: a, min: [0, 0, 0], max: [1, 1, .nan]}\n", ":3:", ".nan"},
      {k + "{name: a, min: [0, 0, 0], max: [1e9, 1, 1]}\n", ":3:", "1e9"},
      {k + "{name: a, min: [0, 0, 0], max: [1, 1, 0]}\n", ":3:", "'a'"},
      {k + box + "}\n  - " + box + "}\n", ":4:", "duplicate body name 'a'"},
      {k + box + ", type: unicorn}\n", ":3:", "'unicorn'"},
      {k + box + ", surface: maybe}\n", ":3:", "surface must be"},
      {k + box + ", top: 1}\n", ":3:", "'top'"},
      {k + "{name: table}\n", ":3:", "'min' is missing"},
      {"name: k\nbodies: {}\n", ":2:", "bodies must be a list"},
      {"name: \"\"\nbodies: []\n", ":1:", "name must be"},
      {"bodies: []\n", ":1:", "'name' is missing"},
      {k + box + "}\ncameras:\n  - {name: c, eye: [0, 0, 1], target: [0, 0, 1], fov: 60}\n",
       ":5:", "'c'"},
      {k + box + "}\ncameras:\n  - {name: c, eye: [0, 0, 1], target: [1, 0, 1], fov: 0}\n",
       ":5:", "fov = 0"},
      {k + box + "\n", ":4:", "malformed YAML"},
  };
  const TempDir dir("bad_kitchen_scene");
  const std::string scene = dir.write("empty.yaml", "objects: []\n");
  expect_file_refused("kitchen.yaml", cases, [&](const std::string& path) {
    return "scene " + shell_quote(scene) + " --kitchen " + shell_quote(path);
  });
}

TEST(BadInputs, RobotAndSetupsFiles) {
  const std::vector<Bad> robots = {
      {"urdf: pr2.urdf\n", ":1:", "'arms' is missing"},
      {"urdf: [1]\n", ":1:", "urdf must be"},
  };
  const TempDir dir("bad_robot_scene");
  const std::string scene = dir.write("empty.yaml", "objects: []\n");
  expect_file_refused("robot.yaml", robots, [&](const std::string& path) {
    return "--robot " + shell_quote(path) + " scene " + shell_quote(scene);
  });
  const std::string s = "setups:\n  - {name: a, location: sink, scene: scenes/pour-sink.yaml, ";
  const std::string pour =
      "designator: \"(an action (type pouring) (object (an object (type "
      "cup) (name cup-2))))\"}\n";
  const std::vector<Bad> setups = {
      {"setups: []\n", ":1:", "setups is empty"},
      {s + "designator: \"(an action (type cutting)\"}\n", ":2:", "missing ')'"},
      {"setups:\n  - {name: a, location: moon, scene: scenes/pour-sink.yaml, " + pour,
       ":2:", "'moon'"},
      {"setups:\n  - {name: a, location: sink, scene: scenes/none.yaml, " + pour,
       ":2:", "scenes/none.yaml"},
      {s + pour + "  - {name: a, location: sink, scene: scenes/pour-sink.yaml, " + pour,
       ":3:", "duplicate setup name 'a'"},
  };
  expect_file_refused("setups.yaml", setups, [&](const std::string& path) {
    return "demo --setups " + shell_quote(path) + " --out " + shell_quote(dir / "out");
  });
}

TEST(BadInputs, TaskFiles) {
  const std::string scene = "scene: " + shipped_scene("cut-bread-sink") + "\n";
  const std::string cut = "(an action (type cutting) (object (an object (type bread))))";
  const std::vector<Bad> cases = {
      {"steps: [\"" + cut + "\"]\n", ":1:", "'scene' is missing"},
      {scene, ":1:", "'steps' is missing"},
      {scene + "steps: []\n", ":2:", "steps is empty"},
      {scene + "steps: {a: 1}\n", ":2:", "steps"},
      {"scene: nowhere.yaml\nsteps: [\"" + cut + "\"]\n", ":1:", "nowhere.yaml"},
      {"scene: \"\"\nsteps: [\"" + cut + "\"]\n", ":1:", "scene must be a non-empty"},
      {scene + "steps:\n  - \"(an action (type cutting)\"\n", ":3:", "missing ')'"},
      {scene + "steps:\n  - \"\"\n", ":3:", "designator must be a non-empty"},
      {scene + "steps:\n  - {designator: \"" + cut + "\", on_failure: retry}\n", ":3:", "'retry'"},
      {scene + "steps:\n  - {on_failure: stop}\n", ":3:", "'designator' is missing"},
      {scene + "steps:\n  - {designator: \"" + cut + "\", then: x}\n", ":3:", "'then'"},
      {scene + "steps:\n  - [1, 2]\n", ":3:", "designator"},
      {scene + "steps: [\"" + cut + "\"]\nrepeat: 2\n", ":3:", "'repeat'"},
      {scene + "steps: [\"(an action (type cutting) (slice-count -3) (object (an object (type "
               "bread))))\"]\n",
       ":2:", "-3"},
  };
  expect_file_refused("task.yaml", cases,
                      [](const std::string& path) { return "run " + shell_quote(path); });
}

TEST(BadInputs, FaultsFiles) {
  const std::vector<Bad> cases = {
      {"ik_failure: 0.1\ncolour: red\n", ":2:", "'colour'"},
      {"grasp_slip: 1.5\n", ":1:", "1.5"},
      {"perception_miss: -0.2\n", ":1:", "-0.2"},
      {"perception_miss: .nan\n", ":1:", ".nan"},
      {"motion_short: .inf\n", ":1:", ".inf"},
      {"ik_failure: high\n", ":1:", "high"},
      {"flow_noise: -1\n", ":1:", "-1"},
      {"seed: 2.5\n", ":1:", "2.5"},
      {"seed: -1\n", ":1:", "-1"},
      {"ik_failure: 0.1\nik_failure: 0.2\n", ":2:", "duplicate"},
      {"[0.1, 0.2]\n", ":1:", "faults file"},
      {"ik_failure: [0.1\n", ":", "malformed YAML"},
  };
  const std::string scene = shipped_scene("cut-bread-sink");
  expect_file_refused("faults.yaml", cases, [&](const std::string& path) {
    return "perform --scene " + shell_quote(scene) + " --faults " + shell_quote(path) +
           " '(an action (type cutting) (object (an object (type bread))))'";
  });
}

TEST(BadInputs, PlansFiles) {
  const std::vector<Bad> cases = {
      {"tilt-tries: 3\ncolour: red\n", ":2:", "'colour'"},
      {"motion-retries: 2.5\n", ":1:", "2.5"},
      {"max-alternatives: 0\n", ":1:", "max-alternatives"},
      {"max-wall-time: .nan\n", ":1:", ".nan"},
      {"pour-step: -0.1\n", ":1:", "-0.1"},
      {"choose-base: maybe\n", ":1:", "choose-base"},
      {"verdict:\n  move-tolerance: .inf\n", ":2:", ".inf"},
      {"verdict:\n  speed: 1\n", ":2:", "'speed'"},
      {"verdict: 0.01\n", ":1:", "verdict"},
      {"nearby: 0.1\nnearby: 0.2\n", ":2:", "duplicate"},
      {"[1, 2]\n", ":1:", "plans file"},
  };
  const std::string scene = shipped_scene("cut-bread-sink");
  expect_file_refused("plans.yaml", cases, [&](const std::string& path) {
    return "perform --scene " + shell_quote(scene) + " --plans " + shell_quote(path) +
           " '(an action (type cutting) (object (an object (type bread))))'";
  });
}

TEST(BadInputs, Designators) {
  const std::string cut = "(an action (type cutting) (object (an object (type bread)))";
  const std::string pour = "(an action (type pouring) (object (an object (type cup)))";
  const std::string json = R"({"an": "action", "type": "cutting", )"
                           R"("object": {"an": "object", "type": "bread"}, )";
  const std::vector<Bad> cases = {
      {"", "1:1:", "empty input"},
      {"   ", "1:4:", "empty input"},
      {"(an action", "1:11:", "missing ')'"},
      {"(an action (type cutting)))", "1:27:", "unexpected ')'"},
      {"(an action (type frobbing))", "1:", "'frobbing'"},
      {"(an actions (type cutting))", "1:5:", "'actions'"},
      {"(a action (type cutting))", "1:1:", "cutting needs (object ...)"},
      {"(an action (type cutting) (object (an object (type unicorn))))", "1:", "'unicorn'"},
      {"(an action (type cutting) (object (an object (type \"\"))))", "1:52:", "\"\""},
      {"(an action (type cutting) (object (a location (on (an object (type bread))))))",
       "1:35:", "location designator"},
      {cut + " (slice-count -1))", "1:74:", "-1"},
      {cut + " (slice-count 1e9))", "1:74:", "1000000000"},
      {cut + " (slice-count 2.5))", "1:74:", "2.5"},
      {cut + " (slice-thickness inf))", "1:78:", "inf"},
      {cut + " (slice-thickness nan))", "1:78:", "nan"},
      {cut + " (slice-thickness 0))", "1:78:", "got 0"},
      {cut + " (arm))", "1:65:", "'arm' has no value"},
      {cut + " (arm 3))", "1:", "3"},
      {cut + " (arm left) (arm right))", "1:73:", "duplicate property 'arm'"},
      {cut + " (colour red))", "1:", "'colour'"},
      {cut + " (arm left) (holding-arm left))", "1:", "holding-arm"},
      {"(an action (type cutting) (object (an object (type bread) (name \"a\\\"b))))",
       "1:65:", "unterminated"},
      {cut + " ; comment", "1:70:", "missing ')'"},
      {pour + " (tilt-angle 400))", "1:71:", "400"},
      {pour + " (side up))", "1:65:", "up"},
      {pour + " (amount -1))", "1:67:", "got -1"},
      {pour + " (volume 5))", "1:59:", "'volume'"},
      {std::string(100000, '('), "1:2:", "'('"},
      {[] {
         std::string deep;
         for (int i = 0; i < 300; ++i) deep += "(an action (type cutting) (object ";
         return deep + std::string(600, ')');
       }(),
       "1:", "deeper than 64"},
      {"[1,2,3]", "1:1:", "[1,2,3]"},
      {"\"cutting\"", "1:1:", "\"cutting\""},
      {R"({"an": "action", "type": "cutting")", "1:35:", "expected '}'"},
      {R"({"an": "action", "type": "cutting", "type": "pouring"})", " ", "duplicate key \"type\""},
      {R"({"an": "action", "type": 3})", " $.type: ", "type must be a symbol"},
      {json + R"("slice-count": "many"})", " $.slice-count: ", "many"},
      {json + R"("slice-thickness": 1e999})", "1:101:", "1e999"},
      {"{}", " $: ", "\"an\""},
  };
  expect_refused(
      cases,
      [](const std::string& text) {
        return "resolve --scene " + shell_quote(shipped_scene("cut-bread-sink")) + " " +
               shell_quote(text);
      },
      "designator:");
}

TEST(BadInputs, Flags) {
  const std::string scene = shell_quote(shipped_scene("cut-bread-sink"));
  const std::vector<Bad> cases = {
      {"perform --scene " + scene + " --seed abc '(x)'", "--seed", "abc"},
      {"perform --scene " + scene + " --seed -5 '(an action (type parking))'", "--seed", "-5"},
      {"bench ik --seed -1", "--seed", "-1"},
      {"scene " + scene + " --settle-time -1", "--settle-time", "-1"},
      {"scene " + scene + " --settle-time nan", "--settle-time", "nan"},
      {"scene " + scene + " --settle-time 1e9", "--settle-time", "1000000000"},
      {"render --scene " + scene + " --out x.png --size 0x0", "--size", "0x0"},
      {"render --scene " + scene + " --out x.png --size 100000x100000", "--size", "100000x100000"},
      {"render --scene " + scene + " --out x.png --camera nowhere", "--camera", "nowhere"},
      {"bench ik --samples -1", "--samples", "-1"},
      {"bench ik --samples 0", "--samples", "0"},
      {"bench render --size axb", "--size", "axb"},
      {"resolve --frobnicate --scene " + scene + " '(x)'", "--frobnicate", "frobnicate"},
      {"demo --only", "--only", "missing"},
      {"demo --only no-such-setup", "", "no-such-setup"},
      {"run", "task", "required"},
      {"run no-such-task.yaml", "no-such-task.yaml", "no-such-task.yaml"},
      {"run " + scene + " --seed x", "--seed", "x"},
      {"campaign --trials 0", "--trials", "0"},
      {"campaign --trials 5 --shard 3/2", "--shard", "3/2"},
      {"campaign --trials 5 --shard 1-2", "--shard", "1-2"},
      {"campaign --jobs 0", "--jobs", "0"},
      {"campaign --seed -1", "--seed", "-1"},
      {"campaign merge /no/such/dir --out /tmp/x", "/no/such/dir", "cannot be read"},
      {"frobnicate", "", "unknown command 'frobnicate'"},
      {"--robot " + shell_quote(data_dir() + "/robots/pr2.yaml") + " perfrom", "",
       "unknown command 'perfrom'"},
      {"demo --faults /no/such/faults.yaml", "/no/such/faults.yaml", "cannot"},
  };
  expect_refused(
      cases, [](const std::string& args) { return args; }, "");
}

}  // namespace
}  // namespace cutpour
