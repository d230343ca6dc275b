// Issue 8 end to end: verdicts taken from the settled world after the last motion, episodes
// that can be replayed, and motions that do what the log says.
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cutpour/designators/schema.hpp"
#include "cutpour/designators/sexpr.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "world/cut_checks.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

using test::expect_cut_where_it_lay;
using test::in;
using test::load_scene;
using test::scene_from_text;

struct Episode {
  Outcome outcome;
  std::vector<std::string> lines;
  std::vector<nlohmann::json> of(const std::string& kind) const {
    std::vector<nlohmann::json> out;
    for (const std::string& l : lines)
      if (auto j = nlohmann::json::parse(l); j["kind"] == kind) out.push_back(j);
    return out;
  }
};

Episode run(World& w, const std::string& designator, const RecordingOptions& recording = {}) {
  Episode e;
  EpisodeLog log([&](const std::string& line) { e.lines.push_back(line); });
  SimulatedRobot robot(w, log, recording);
  e.outcome = perform(parse_sexpr(designator), robot, log);
  return e;
}

TEST(WorldVerdict, ABystanderByTheKnifeIsAvoidedOrTheFailureIsNamed) {
  // As cut-bread-sink, a cup on the counter beside the knife's handle (right, left) and blade.
  for (const char* cup : {"[1.30, 0.36]", "[1.30, 0.54]", "[1.56, 0.35]"}) {
    World w = scene_from_text(std::string(R"(
robot: {base: {x: 0.73, y: 0.60, yaw: 0.0}, torso: 0.3}
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: -1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}
  - {name: cup-1, type: cup, position: )") +
                              cup + "}\n");
    w.settle();
    const Episode e =
        run(w, "(an action (type cutting) (object (an object (type bread))) (arm right))");
    const ObjectState& before = in(e.outcome.world_start, "cup-1");
    const ObjectState& after = in(e.outcome.world_end, "cup-1");
    const double moved = translation_distance(before.pose, after.pose);
    if (e.outcome.success)
      EXPECT_LT(moved, 0.01) << cup;  // never a silent success with the cup pushed
    else
      EXPECT_FALSE(e.outcome.failure.empty()) << cup;
    if (moved >= 0.01) {
      EXPECT_EQ(e.outcome.failure, "world-disturbed") << cup;
    }
  }
}

TEST(WorldVerdict, ASmallLoafIsHeldOnTheFoodAndCut) {
  World w = scene_from_text(R"(
robot: {base: {x: 0.73, y: 0.60, yaw: 0.0}, torso: 0.3}
objects:  # as cut-bread-sink, the loaf shorter
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: -1.5707963, size: [0.12, 0.097, 0.065]}
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}
)");
  w.settle();
  const Episode e = run(w, "(an action (type cutting) (object (an object (type bread))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  // The holding hand pressed on the food, not on air: its pads (0.012 m to either side of the
  // tool frame along the loaf) lie on the top of the 0.12 m loaf.
  const ObjectState& bread = in(e.outcome.world_start, "bread-1");
  const Vec3 hold =
      bread.pose.inverse() * e.outcome.action->segment(Phase::Hold)->poses[0].translation();
  EXPECT_LE(std::abs(hold.x()) + 0.012, 0.06);
  EXPECT_NEAR(hold.z(), 0.065 / 2 + 0.01, 1e-6);  // the pads reach 0.01 m past the tool frame
  EXPECT_EQ(bread.supported_by, "board-1");
  expect_cut_where_it_lay(bread, e.outcome.world_end, e.outcome.action->cut().slice_count,
                          "small loaf");
}

TEST(WorldVerdict, EveryResultCarriesTheWorldBeforeAndAfter) {
  World w = load_scene("pour-sink");
  w.settle();
  const Episode e = run(w,
                        "(an action (type pouring) (object (an object (name cup-2))) (source "
                        "(an object (name bottle-1))))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  const nlohmann::json j = e.outcome.to_json();
  ASSERT_EQ(j["world"]["start"].size(), 3u);
  ASSERT_EQ(j["world"]["end"].size(), 3u);
  for (const auto& entry : j["world"]["end"]) {
    for (const char* key :
         {"name", "type", "position", "orientation", "size", "supported_by", "held_by"})
      EXPECT_TRUE(entry.contains(key)) << key;
    EXPECT_EQ(entry["supported_by"], "sink-counter");
    EXPECT_EQ(entry["held_by"], "");
  }
  EXPECT_TRUE(j["violations"].empty());
}

TEST(WorldVerdict, EpisodesAreSampledForReplayAndByteIdentical) {
  std::vector<std::string> first;
  for (int i = 0; i < 2; ++i) {
    World w = load_scene("cut-weisswurst-sink");
    w.settle();
    const Episode e = run(w, "(an action (type cutting) (object (an object (type weisswurst))))");
    ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
    const auto samples = e.of("sample");
    const auto motions = e.of("motion");
    // 30 Hz of simulated time plus one at the end of every motion (some coincide).
    const double expected = e.outcome.sim_time * 30;
    EXPECT_GE(samples.size(), expected - 2);
    EXPECT_LE(samples.size(), expected + motions.size() + 2);
    const auto bodies = e.of("bodies");
    ASSERT_FALSE(bodies.empty());
    // The board, the weisswurst and the knife; every slice cut off is a new body, announced by
    // a new bodies record before the first sample that has it.
    EXPECT_EQ(bodies.front()["objects"].size(), 3u);
    const size_t slices = static_cast<size_t>(e.outcome.action->cut().slice_count);
    EXPECT_EQ(bodies.back()["objects"].size(), 3u + slices);
    EXPECT_EQ(bodies.back()["objects"].back()["name"],
              fmt::format("weisswurst-1-slice-{}", slices));
    size_t objects = 0;
    for (const std::string& l : e.lines) {
      const nlohmann::json j = nlohmann::json::parse(l);
      if (j["kind"] == "bodies") objects = j["objects"].size();
      if (j["kind"] != "sample") continue;
      ASSERT_EQ(j["poses"].size(), objects);
      ASSERT_EQ(j["q"].size(), bodies.front()["joints"].size());
    }
    if (i == 0)
      first = e.lines;
    else
      EXPECT_EQ(e.lines, first);
  }
  World w = load_scene("cut-weisswurst-sink");
  w.settle();
  RecordingOptions slow;
  slow.sample_rate_hz = 5;
  const Episode e =
      run(w, "(an action (type looking) (object (an object (type weisswurst))))", slow);
  EXPECT_LE(e.of("sample").size(), e.outcome.sim_time * 5 + e.of("motion").size() + 4);
}

TEST(WorldVerdict, AnEmptyPoseListLeavesThatArmWhereItIs) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  const Pose right_before = w.link_pose("r_gripper_tool_frame");
  const Pose left = w.link_pose("l_gripper_tool_frame") * make_pose(Vec3(0.05, 0, 0));
  const auto p = to_array(left);
  const Episode e =
      run(w, fmt::format("(an action (type approaching) (left-poses (({} {} {} {} {} {} "
                         "{}))) (right-poses ()))",
                         p[0], p[1], p[2], p[3], p[4], p[5], p[6]));
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  EXPECT_LT(translation_distance(w.link_pose("l_gripper_tool_frame"), left), 1e-3);
  EXPECT_LT(translation_distance(w.link_pose("r_gripper_tool_frame"), right_before), 1e-9);
  EXPECT_TRUE(
      run(w, "(an action (type approaching) (left-poses ()) (right-poses ()))").outcome.success);
}

TEST(WorldVerdict, BothArmsMoveTogetherPoseByPose) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  auto text = [](const Pose& p) {
    const auto a = to_array(p);
    return fmt::format("({} {} {} {} {} {} {})", a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
  };
  const Pose l0 = w.link_pose("l_gripper_tool_frame"), r0 = w.link_pose("r_gripper_tool_frame");
  const Pose l1 = l0 * make_pose(Vec3(0.04, 0, 0)), l2 = l0 * make_pose(Vec3(0.08, 0, 0));
  const Pose r1 = r0 * make_pose(Vec3(0.04, 0, 0)), r2 = r0 * make_pose(Vec3(0.08, 0, 0));
  const Episode e = run(w, "(an action (type approaching) (left-poses (" + text(l1) + " " +
                               text(l2) + ")) (right-poses (" + text(r1) + " " + text(r2) + ")))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.detail;
  int together = 0;
  for (const auto& m : e.of("motion")) together += m["motion"] == "move-arms";
  EXPECT_EQ(together, 1);
  EXPECT_LT(translation_distance(w.link_pose("l_gripper_tool_frame"), l2), 1e-3);
  EXPECT_LT(translation_distance(w.link_pose("r_gripper_tool_frame"), r2), 1e-3);
}

TEST(WorldVerdict, ARecoveryLineIsFollowedByTheNextAlternative) {
  // A knife that cannot be picked up from where it lies for the first alternatives: every
  // "next designator solution" must be followed by an "alternative" record.
  World w = load_scene("cut-bread-island");
  w.settle();
  const Episode e =
      run(w, "(an action (type cutting) (object (an object (type bread))) (arm right))");
  for (size_t i = 0; i < e.lines.size(); ++i) {
    const auto j = nlohmann::json::parse(e.lines[i]);
    if (j["kind"] != "recovery" || j["recovery"] != "next designator solution") continue;
    ASSERT_LT(i + 1, e.lines.size());
    EXPECT_EQ(nlohmann::json::parse(e.lines[i + 1])["event"], "alternative");
  }
}

TEST(Projection, TriesMotionsInACopyAndLeavesTheWorldAsItWas) {
  World w = load_scene("cut-bread-sink");
  w.settle();
  const WorldState before = w.state();
  // Resolved as if the robot stood 0.1 m nearer the counter, where the plan takes it: with
  // the knife on the board, from the scene's base pose no alternative reaches every pose.
  ResolveOptions nearer;
  nearer.base = planar_pose(0.83, 0.6, 0.0);
  const auto alternatives = resolve(
      parse_sexpr("(an action (type cutting) (object (an object (type bread))))"), w, nearer);
  Projection p(w);
  int reachable = 0;
  for (const ResolvedAction& a : alternatives) reachable += p.reachable(a, 0.3);
  EXPECT_GE(reachable, 1);
  ResolvedAction far = alternatives.front();
  far.map_T_base = planar_pose(-2.0, 0.6, 0.0);  // the poses cannot be reached from there
  EXPECT_FALSE(p.reachable(far, 0.3));
  EXPECT_FALSE(p.base_fits(planar_pose(1.4, 0.6, 0.0)));  // inside the counter
  EXPECT_TRUE(w.state() == before);                       // bit for bit
}

TEST(Projection, ThePlaceChosenSeesWhatThePlanDetects) {
  // A campaign trial (seed 1, trial 648): the bottle, cup-2 and cup-1 in a row along the
  // island. From the island's end, where every pose of the pour is reachable, the bottle hides
  // cup-2 from the camera, and the detection failed at every torso height.
  World w = test::scene_from_text(R"(robot:
  base: {x: -2.3763, y: -0.2708, yaw: 2.3238}
  torso: 0.3
objects:
  - {name: bottle-1, type: bottle, position: [-0.8532, 0.7779], yaw: -1.8949}
  - {name: cup-2, type: cup, position: [-0.8598, 0.9969], yaw: -2.0178, size: [0.0802, 0.0812, 0.0882], fill: 0}
  - {name: cup-1, type: cup, position: [-0.8559, 1.2381], yaw: -1.9703}
)");
  w.settle();
  const WorldState before = w.state();
  const Designator pour = validate(parse_sexpr(
      "(an action (type pouring) (source (an object (name bottle-1))) (object (an object (name "
      "cup-2))) (side right))"));
  ResolveOptions at_the_end;
  at_the_end.base = planar_pose(-0.797, 0.133, std::numbers::pi / 2);
  const auto hidden = resolve(pour, w, at_the_end);
  ASSERT_FALSE(hidden.empty());
  Projection p(w);
  EXPECT_TRUE(p.reachable(hidden.front(), 0.3));
  EXPECT_FALSE(p.sees(hidden.front(), 0.3));
  EXPECT_TRUE(w.state() == before);
  EpisodeLog log([](const std::string&) {});
  SimulatedRobot robot(w, log);
  const Placement chosen = choose_placement(pour, robot, log, PerformOptions{});
  ASSERT_FALSE(chosen.alternatives.empty());
  EXPECT_TRUE(p.sees(chosen.alternatives.front(), chosen.torso));
  // And the live world agrees once the robot stands there, looking at cup-2.
  w.set_base({chosen.base.translation().x(), chosen.base.translation().y(), yaw_of(chosen.base)});
  JointPositions q = w.model().with_posture(w.robot_state().joints, "park");
  q[robot.ik().torso_index()] = chosen.torso;
  w.set_joints(q);
  w.point_head_at(w.object_pose("cup-2").translation());
  EXPECT_EQ(w.detect({std::nullopt, std::string("cup-2")}).size(), 1u);
}

}  // namespace
}  // namespace cutpour
