// The seam between the plans and a robot: the same plans on the simulated robot and on the
// kinematic dry-run robot, and the recovery table the plans consult.
#include <gtest/gtest.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/plans/dry_run_robot.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/recovery.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "world/world_fixture.hpp"

namespace cutpour {
namespace {

struct Episode {
  Outcome outcome;
  /// The labels of the arm motions in order, a label repeated in a row once (a pour's tilt
  /// steps are as many as its liquid takes).
  std::vector<std::string> motions;
};

Episode run_plan(RobotInterface& robot, EpisodeLog& log, const std::string& designator) {
  Episode r;
  r.outcome = perform(parse_sexpr(designator), robot, log);
  for (const nlohmann::json& m : log.of_kind("motion")) {
    if (m.value("motion", "") != "move-arm") continue;
    const std::string label = m.value("label", "");
    if (r.motions.empty() || r.motions.back() != label) r.motions.push_back(label);
  }
  return r;
}

Episode simulated(const std::string& scene, const std::string& designator) {
  World w = test::load_scene(scene);
  w.settle();
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  return run_plan(robot, log, designator);
}

Episode dry(const std::string& scene, const std::string& designator) {
  World w = test::load_scene(scene);
  w.settle();
  EpisodeLog log;
  DryRunRobot robot(w, log);
  return run_plan(robot, log, designator);
}

void expect_the_same_plan(const std::string& scene, const std::string& designator) {
  const Episode sim = simulated(scene, designator), kinematic = dry(scene, designator);
  ASSERT_TRUE(sim.outcome.success) << sim.outcome.detail;
  EXPECT_TRUE(sim.outcome.judged);
  ASSERT_TRUE(kinematic.outcome.success) << kinematic.outcome.detail;
  EXPECT_FALSE(kinematic.outcome.judged);
  EXPECT_EQ(kinematic.outcome.to_json().value("judged", true), false);
  ASSERT_TRUE(sim.outcome.action && kinematic.outcome.action);
  EXPECT_EQ(kinematic.outcome.action->to_json(false), sim.outcome.action->to_json(false));
  EXPECT_EQ(kinematic.motions, sim.motions);
  EXPECT_GT(sim.motions.size(), 5u);
}

TEST(Robots, TheSameCutRunsOnTheDryRunAndTheSimulatedRobot) {
  expect_the_same_plan("cut-bread-sink",
                       "(an action (type cutting) (object (an object (type bread))))");
}

TEST(Robots, TheSamePourRunsOnTheDryRunAndTheSimulatedRobot) {
  expect_the_same_plan(
      "pour-sink",
      "(an action (type pouring) (object (an object (type cup) (name cup-2))) (side back))");
}

TEST(Robots, ADryRunCutsTheFoodKinematicallyAndJudgesNothing) {
  const Episode r =
      dry("cut-bread-sink", "(an action (type cutting) (object (an object (type bread))))");
  ASSERT_TRUE(r.outcome.success) << r.outcome.detail;
  ASSERT_TRUE(r.outcome.checks.cut.has_value());
  EXPECT_EQ(r.outcome.checks.cut->strokes_through, r.outcome.checks.cut->slices_planned);
  EXPECT_FALSE(r.outcome.checks.cut_outcome.has_value());  // not measured: nothing settled
  EXPECT_TRUE(r.outcome.violations.empty());
  int slices = 0;
  for (const ObjectState& o : r.outcome.world_end) slices += o.name.starts_with("bread-1-slice-");
  EXPECT_EQ(slices, r.outcome.checks.cut->slices_planned);
}

TEST(Robots, ADryRunPourTiltsToItsMost) {
  const Episode r =
      dry("pour-sink",
          "(an action (type pouring) (object (an object (type cup) (name cup-2))) (side back))");
  ASSERT_TRUE(r.outcome.success) << r.outcome.detail;
  ASSERT_TRUE(r.outcome.checks.pour.has_value());
  EXPECT_NEAR(r.outcome.checks.pour->tilt_reached_deg, r.outcome.action->pour().tilt_angle_deg,
              1e-6);
}

TEST(Robots, ADryRunFailsByNameWhereTheArmCannotReach) {
  World w = test::load_scene("cut-bread-sink");
  w.settle();
  EpisodeLog log;
  DryRunRobot robot(w, log);
  ArmMoveRequest r;
  r.label = "far away";
  r.straight = false;
  try {
    robot.move_arm(Arm::Right, {make_pose(Vec3(5, 5, 2))}, r);
    FAIL() << "a pose 5 m away was reached";
  } catch (const Failure& f) {
    EXPECT_EQ(f.kind(), FailureKind::ManipulationPoseUnreachable) << f.what();
  }
}

TEST(Robots, TheBaseGoesRoundACornerItsRouteWouldGraze) {
  // Campaign trial 773 (seed 1): from behind the island to its front-right corner, the straight
  // way passes the island's corner within the route's 2 cm check, the moving base's own finer
  // steps touched it. The route is planned again clear of it.
  World w =
      test::scene_from_text("robot:\n  base: {x: 0.094, y: 2.4517, yaw: -0.5064}\nobjects: []\n");
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  const Pose goal = planar_pose(-0.7313, 0.1180, M_PI / 2);
  ASSERT_NO_THROW(robot.move_base(goal));
  EXPECT_LT(translation_distance(robot.base(), goal), 1e-9);
}

// Fault seeds 2 and 4 of the demo: a motion tried again stopped with the held knife 0.5 mm over
// the board, nearer than the 2 mm collision margin yet apart, and no route could start from
// there. Here the empty gripper is brought 0.5 to 1.5 mm over the counter: a free move away
// plans from it.
TEST(Robots, AFreeMoveStartsNearerThanTheMarginYetApart) {
  World w = test::scene_from_text(
      "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects: []\n");
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  Mat3 down;  // the tool's approach (x) pointing down
  down.col(0) = -Vec3::UnitZ(), down.col(1) = Vec3::UnitY(), down.col(2) = Vec3::UnitX();
  const auto at = [&](double z) {
    Pose p = Pose::Identity();
    p.linear() = down, p.translation() = Vec3(1.40, 0.45, z);
    return p;
  };
  const auto gap_to_counter = [&] {
    CollisionOptions far;
    far.margin = 0.05;
    far.only_arm = true;
    for (const CollisionPair& c :
         w.check_collisions(CollisionMode::AvoidAll, Arm::Right, far).pairs)
      if (c.b == "sink-counter") return c.distance;
    return 0.05;
  };
  ArmMoveRequest anyhow{.label = "down", .collision = CollisionMode::AllowAll, .straight = false};
  double z = 0.95, gap = 1;
  for (int k = 0; k < 8 && !(gap > 0.0005 && gap < 0.0015); ++k) {
    robot.move_arm(Arm::Right, {at(z)}, anyhow);
    gap = gap_to_counter();
    z -= gap - 0.001;
  }
  ASSERT_GT(gap, 0.0005);
  ASSERT_LT(gap, 0.0015);
  ArmMoveRequest away{.label = "away", .collision = CollisionMode::AvoidAll, .straight = false};
  EXPECT_NO_THROW(robot.move_arm(Arm::Right, {at(1.05)}, away));
  EXPECT_GT(gap_to_counter(), 0.05 - 1e-9);
}

TEST(Robots, AnEmptySourceTiltedBackGoesRoundAJointLimit) {
  // Campaign trial 372 (seed 1): the cup poured empty into cup-2 from its back side, the left
  // arm's first step back from 97 degrees would jump 0.62 rad across a joint limit.
  World w = test::scene_from_text(
      "robot:\n  base: {x: -0.2394, y: 0.9972, yaw: 3.1731}\n  torso: 0.3\nobjects:\n"
      "  - {name: cup-1, type: cup, position: [-0.7946, 0.5993], yaw: -1.9558, size: [0.0822, "
      "0.0832, 0.0904]}\n"
      "  - {name: cup-2, type: cup, position: [-0.8063, 0.8558], yaw: 2.1141, size: [0.0822, "
      "0.0832, 0.0904], fill: 0}\n"
      "  - {name: bottle-1, type: bottle, position: [-0.7981, 1.0754], yaw: -1.3004}\n");
  w.settle();
  EpisodeLog log;
  SimulatedRobot robot(w, log);
  const Episode e = run_plan(robot, log,
                             "(an action (type pouring) (source (an object (name cup-1))) (object "
                             "(an object (name cup-2))) (side back))");
  ASSERT_TRUE(e.outcome.success) << e.outcome.failure << " " << e.outcome.detail;
  ASSERT_TRUE(e.outcome.checks.pour_outcome.has_value());
  EXPECT_DOUBLE_EQ(e.outcome.checks.pour_outcome->spilled_ml, 0.0);
  EXPECT_DOUBLE_EQ(e.outcome.checks.pour_outcome->remaining_ml, 0.0);
  int round = 0;
  for (const nlohmann::json& r : log.of_kind("recovery"))
    round += r.value("recovery", "") == "a free move instead of the straight line" &&
             r.value("motion", "") == "tilt";
  EXPECT_GE(round, 1);
}

TEST(RecoveryTable, EachFailureHasTheRecoveriesItsRowsName) {
  using F = FailureKind;
  using S = RecoveryStage;
  const auto does = [](S stage, std::optional<ActionType> type, F failure) {
    std::vector<RecoveryAction> out;
    for (const RecoveryRule* r : recoveries_for(stage, type, failure)) out.push_back(r->does);
    return out;
  };
  using A = RecoveryAction;
  EXPECT_EQ(does(S::Motion, {}, F::ManipulationGoalNotReached), std::vector{A::RetryMotion});
  EXPECT_EQ(does(S::Motion, {}, F::ManipulationPoseUnreachable), std::vector{A::RetryMotion});
  EXPECT_TRUE(does(S::Motion, {}, F::ManipulationLowLevelFailure).empty());  // a collision
  EXPECT_EQ(does(S::Detection, {}, F::PerceptionObjectNotFound),
            std::vector{A::DetectFromAnotherHeight});
  EXPECT_EQ(does(S::Placement, ActionType::Cutting, F::ObjectUnreachable),
            (std::vector{A::FetchKnifeFirst, A::TurnFoodFirst, A::HoldAtMiddle}));
  EXPECT_EQ(does(S::Placement, ActionType::Pouring, F::ObjectUnreachable),
            std::vector{A::FetchSourceFirst});
  EXPECT_TRUE(does(S::Placement, ActionType::Cutting, F::DesignatorUnresolvable).empty());
  EXPECT_EQ(does(S::Arrival, ActionType::Pouring, F::ObjectUnreachable),
            std::vector{A::ChoosePlaceAgain});
  EXPECT_EQ(does(S::Alternative, ActionType::Pouring, F::GripperClosedCompletely).front(),
            A::SameAlternativeAgain);
  EXPECT_EQ(does(S::Alternative, ActionType::Cutting, F::ManipulationLowLevelFailure),
            std::vector{A::NextAlternative});
  EXPECT_TRUE(does(S::Alternative, ActionType::Cutting, F::EpisodeTimeout).empty());
  EXPECT_EQ(does(S::PutSourceBack, ActionType::Pouring, F::ManipulationLowLevelFailure),
            std::vector{A::PutBackFromParkedArm});
  EXPECT_TRUE(does(S::PutSourceBack, ActionType::Pouring, F::EpisodeTimeout).empty());
  EXPECT_EQ(does(S::ParkBetween, {}, F::ManipulationLowLevelFailure),
            std::vector{A::BackOffEmptyHands});
  EXPECT_EQ(does(S::ParkHolding, {}, F::ManipulationLowLevelFailure),
            std::vector{A::BackBaseAwayToPark});
}

TEST(RecoveryTable, EveryRecoveryHasOneRowAndTheNameTheLogGivesIt) {
  for (const RecoveryRule& r : recovery_table()) {
    EXPECT_EQ(&recovery_rule(r.stage, r.does), &r) << r.name;
    EXPECT_FALSE(r.name.empty());
  }
  EXPECT_EQ(recovery_rule(RecoveryStage::Motion, RecoveryAction::RetryMotion).name,
            "retry the motion");
  EXPECT_EQ(recovery_rule(RecoveryStage::Placement, RecoveryAction::FetchKnifeFirst).name,
            "take up the knife first");
}

}  // namespace
}  // namespace cutpour
