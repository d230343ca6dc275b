#include "cutpour/errors.hpp"

#include "cutpour/enum_names.hpp"

namespace cutpour {

namespace {

constexpr auto kFailureNames = enum_names<FailureKind::EpisodeTimeout>({
    {FailureKind::PerceptionObjectNotFound, "perception-object-not-found"},
    {FailureKind::ObjectNowhereToBeFound, "object-nowhere-to-be-found"},
    {FailureKind::ManipulationPoseUnreachable, "manipulation-pose-unreachable"},
    {FailureKind::ManipulationLowLevelFailure, "manipulation-low-level-failure"},
    {FailureKind::ManipulationGoalNotReached, "manipulation-goal-not-reached"},
    {FailureKind::GripperClosedCompletely, "gripper-closed-completely"},
    {FailureKind::NavigationPoseUnreachable, "navigation-pose-unreachable"},
    {FailureKind::TorsoGoalNotReached, "torso-goal-not-reached"},
    {FailureKind::ObjectUnreachable, "object-unreachable"},
    {FailureKind::NoFreeHand, "no-free-hand"},
    {FailureKind::NoSuitableTool, "no-suitable-tool"},
    {FailureKind::DesignatorUnresolvable, "designator-unresolvable"},
    {FailureKind::WorldDisturbed, "world-disturbed"},
    {FailureKind::OutcomeNotMet, "outcome-not-met"},
    {FailureKind::EpisodeTimeout, "episode-timeout"},
});
static_assert(kFailureNames.complete());

}  // namespace

std::string_view failure_name(FailureKind kind) {
  return kFailureNames.name(kind);
}

std::optional<FailureKind> failure_kind(std::string_view name) {
  return kFailureNames.value(name);
}

}  // namespace cutpour
