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
  EXPECT_EQ(does(S::ParkAtTheEnd, {}, F::ManipulationLowLevelFailure),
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
