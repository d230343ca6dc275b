#pragma once
/// Fault injection (docs/faults.md): the simulated robot's perception, IK, grippers, motions and
/// liquid sensing fail some of the time, drawn from a seeded stream, so that the plans'
/// recoveries can be tried and measured. Off unless a faults file is given.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "cutpour/random.hpp"

namespace cutpour {

enum class Fault {
  PerceptionMiss,  ///< a detection finds nothing (per detection)
  IkFailure,       ///< an arm motion finds no IK solution (per arm motion)
  GraspSlip,       ///< a grasped object slips out of the hand during the next motion (per grasp)
  MotionShort,     ///< an arm motion stops partway (per arm motion)
};
inline constexpr std::array kFaults = {Fault::PerceptionMiss, Fault::IkFailure, Fault::GraspSlip,
                                       Fault::MotionShort};
/// "perception-miss", "ik-failure", "grasp-slip", "motion-short".
std::string_view fault_name(Fault fault);

/// What a faults file says: a probability per fault (0 to 1), the noise of the liquid sensing
/// and the seed of the stream.
struct FaultSettings {
  std::array<double, kFaults.size()> probability{};  ///< indexed by Fault
  double flow_noise = 0;  ///< ml: standard deviation of each measurement of the poured volume
  std::uint64_t seed = 1;

  double of(Fault f) const { return probability[static_cast<size_t>(f)]; }
  bool any() const;

  /// The YAML map `{perception_miss: 0.2, ik_failure: 0.1, grasp_slip: 0.05, motion_short: 0,
  /// flow_noise: 0.5, seed: 1}` (every key optional). @throws InputError "source:line: ..."
  /// naming an unknown key or a value out of range.
  static FaultSettings from_yaml_string(const std::string& text, const std::string& source);
  static FaultSettings from_yaml_file(const std::string& path);
};

/// A seed from a name (FNV-1a): the same on every machine, e.g. one fault stream per demo setup.
std::uint64_t seed_of(std::string_view name);

/// The seeded stream the faults are drawn from: the same settings and episode seed give the
/// same faults at the same calls.
class FaultInjector {
 public:
  FaultInjector() = default;  ///< injects nothing
  FaultInjector(const FaultSettings& settings, std::uint64_t episode_seed);

  /// Whether `fault` happens at this call (one draw whenever its probability is above 0).
  bool happens(Fault fault);
  double uniform() { return stream_.uniform(); }  ///< in [0, 1)
  double normal() { return stream_.normal(); }    ///< standard normal
  const FaultSettings& settings() const { return settings_; }
  int injected(Fault fault) const { return injected_[static_cast<size_t>(fault)]; }

 private:
  FaultSettings settings_;
  SplitMix64 stream_;
  std::array<int, kFaults.size()> injected_{};
};

}  // namespace cutpour
