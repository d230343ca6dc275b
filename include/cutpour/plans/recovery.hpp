#pragma once
/// The recovery table (docs/plans.md, "Recovery"): for a failure of a kind, at a stage of a plan,
/// in an action of a type, what the plans do about it, in order. The plans look a failure up
/// here and run what the table names; a failure the table does not answer ends the attempt (as
/// pycram's failure handling or MoveIt Task Constructor's Fallbacks container).
#include <optional>
#include <string_view>
#include <vector>

#include "cutpour/errors.hpp"
#include "cutpour/reasoning/action.hpp"

namespace cutpour {

/// Where in a plan a failure happens.
enum class RecoveryStage {
  Motion,         ///< an arm motion of a plan ends short of its goal
  Detection,      ///< detecting an object
  Placement,      ///< no place reaches the action
  Arrival,        ///< at the chosen place, no alternative is reachable
  Alternative,    ///< an alternative failed while it was carried out
  PutSourceBack,  ///< the poured source's way back
  ParkBetween,    ///< an arm cannot park between alternatives
  ParkHolding,    ///< a holding arm cannot park (the episode's end, a tool or source fetched)
};

/// What a recovery does.
enum class RecoveryAction {
  RetryMotion,              ///< the motion again from where the arm is (PlanParams::motion_retries)
  DetectFromAnotherHeight,  ///< look again from another torso height (detect-attempts)
  FetchKnifeFirst,          ///< take up the knife from a place of its own, cut with it in hand
  FetchSourceFirst,         ///< take up the source from a place of its own, pour with it in hand
  TurnFoodFirst,            ///< take up the food, lay it down turned across the robot's view
  HoldAtMiddle,             ///< hold the food at its middle (hold-offset 0): fewer slices
  ChoosePlaceAgain,         ///< choose the place once more, from where the robot arrived
  NextAlternative,          ///< put everything back, resolve again, the next alternative
  SameAlternativeAgain,     ///< put everything back, the same alternative from where it lies
  PutBackFromParkedArm,     ///< park holding the source, put it back from there
  BackOffEmptyHands,        ///< an empty hand backs away and up, then parks
  BackBaseAwayToPark,       ///< the base backs away, the arm holding something parks from there
};

struct RecoveryRule {
  RecoveryStage stage;
  std::optional<ActionType> action;  ///< nullopt: any action
  std::vector<FailureKind> on;       ///< the failures it answers; empty: any
  std::vector<FailureKind> except;   ///< failures it never answers
  RecoveryAction does;
  std::string_view name;  ///< as the episode log names it ("recovery": name)
};

/// Every rule, in the order they are tried.
const std::vector<RecoveryRule>& recovery_table();
/// The rules that answer `failure` at `stage` in an action of `type` (nullopt: of no type), in
/// order; empty when the failure stands.
std::vector<const RecoveryRule*> recoveries_for(RecoveryStage stage, std::optional<ActionType> type,
                                                FailureKind failure);
/// The first of recoveries_for(), or nullptr.
const RecoveryRule* recovery_for(RecoveryStage stage, std::optional<ActionType> type,
                                 FailureKind failure);
/// The rule of `stage` that does `does` (there is one).
const RecoveryRule& recovery_rule(RecoveryStage stage, RecoveryAction does);

}  // namespace cutpour
