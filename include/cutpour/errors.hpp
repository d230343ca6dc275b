#pragma once
/// The three error channels of cutpour (docs/concepts.md):
///  1. programmer bugs: CUTPOUR_ASSERT, which aborts with the failed condition;
///  2. bad input (files, designators, flags, numbers): InputError, exit code 2;
///  3. expected outcomes of acting (not found, unreachable, ...): Failure, exit code 1.
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace cutpour {

/// Bad input: the message names the file or position and the offending value.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The named failures of acting (FACTS.md section 6, plus cutpour's own).
enum class FailureKind {
  PerceptionObjectNotFound,
  ObjectNowhereToBeFound,
  ManipulationPoseUnreachable,
  ManipulationLowLevelFailure,
  ManipulationGoalNotReached,
  GripperClosedCompletely,
  NavigationPoseUnreachable,
  TorsoGoalNotReached,
  ObjectUnreachable,
  NoFreeHand,
  NoSuitableTool,
  DesignatorUnresolvable,
  WorldDisturbed,  ///< the world at the end breaks the whole-world rules (docs/plans.md)
  OutcomeNotMet,   ///< the world at the end lacks what the action was to make (slices, liquid)
  EpisodeTimeout,  ///< the episode ran longer than the watchdog allows (sim or wall time)
};

/// The kebab-case name of a failure kind, e.g. "manipulation-pose-unreachable".
std::string_view failure_name(FailureKind kind);
/// The failure kind of a name failure_name() gives; none for another string.
std::optional<FailureKind> failure_kind(std::string_view name);

/// An expected failure of acting that plans catch and recover from.
class Failure : public std::runtime_error {
 public:
  Failure(FailureKind kind, const std::string& detail)
      : std::runtime_error(fmt::format("{}: {}", failure_name(kind), detail)), kind_(kind) {}
  FailureKind kind() const { return kind_; }
  std::string_view name() const { return failure_name(kind_); }

 private:
  FailureKind kind_;
};

}  // namespace cutpour

/// Programmer bug: the condition must hold whatever the input.
#define CUTPOUR_ASSERT(cond)                                                            \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (0)
