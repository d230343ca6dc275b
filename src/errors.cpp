#include "cutpour/errors.hpp"

namespace cutpour {

std::string_view failure_name(FailureKind kind) {
  switch (kind) {
    case FailureKind::PerceptionObjectNotFound:
      return "perception-object-not-found";
    case FailureKind::ObjectNowhereToBeFound:
      return "object-nowhere-to-be-found";
    case FailureKind::ManipulationPoseUnreachable:
      return "manipulation-pose-unreachable";
    case FailureKind::ManipulationLowLevelFailure:
      return "manipulation-low-level-failure";
    case FailureKind::ManipulationGoalNotReached:
      return "manipulation-goal-not-reached";
    case FailureKind::GripperClosedCompletely:
      return "gripper-closed-completely";
    case FailureKind::NavigationPoseUnreachable:
      return "navigation-pose-unreachable";
    case FailureKind::TorsoGoalNotReached:
      return "torso-goal-not-reached";
    case FailureKind::ObjectUnreachable:
      return "object-unreachable";
    case FailureKind::NoFreeHand:
      return "no-free-hand";
    case FailureKind::NoSuitableTool:
      return "no-suitable-tool";
    case FailureKind::WorldDisturbed:
      return "world-disturbed";
    case FailureKind::OutcomeNotMet:
      return "outcome-not-met";
    case FailureKind::DesignatorUnresolvable:
      return "designator-unresolvable";
    case FailureKind::EpisodeTimeout:
      return "episode-timeout";
  }
  return "unknown-failure";
}

}  // namespace cutpour
