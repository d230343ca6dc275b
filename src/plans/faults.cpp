#include "cutpour/plans/faults.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "cutpour/enum_names.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {

constexpr auto kFaultNames = enum_names<Fault::MotionShort>({
    {Fault::PerceptionMiss, "perception-miss"},
    {Fault::IkFailure, "ik-failure"},
    {Fault::GraspSlip, "grasp-slip"},
    {Fault::MotionShort, "motion-short"},
});
static_assert(kFaultNames.complete());

std::string_view fault_name(Fault fault) {
  return kFaultNames.name(fault);
}

bool FaultSettings::any() const {
  for (double p : probability)
    if (p > 0) return true;
  return flow_noise > 0;
}

namespace {

/// The file's key of a fault: its name with underscores ("perception_miss").
std::string key_of(Fault f) {
  std::string k(fault_name(f));
  for (char& c : k)
    if (c == '-') c = '_';
  return k;
}

FaultSettings read(const YamlInput& in) {
  const YAML::Node& root = in.root();
  in.require_map(
      root, "faults file",
      {"perception_miss", "ik_failure", "grasp_slip", "motion_short", "flow_noise", "seed"});
  FaultSettings s;
  for (Fault f : kFaults)
    if (const YAML::Node v = root[key_of(f)]; v.IsDefined())
      s.probability[static_cast<size_t>(f)] = in.number(v, key_of(f), 0, 1);
  if (const YAML::Node v = root["flow_noise"]; v.IsDefined())
    s.flow_noise = in.number(v, "flow_noise", 0, 1000);
  if (const YAML::Node v = root["seed"]; v.IsDefined()) {
    s.seed = static_cast<std::uint64_t>(in.whole_number(v, "seed", 0, 4294967295.0));
  }
  return s;
}

}  // namespace

FaultSettings FaultSettings::from_yaml_string(const std::string& text, const std::string& source) {
  return read(YamlInput(text, source));
}

FaultSettings FaultSettings::from_yaml_file(const std::string& path) {
  return read(YamlInput::from_file(path));
}

std::uint64_t seed_of(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// (The state is one step ahead: the stream the measured results of docs/faults.md came from.)
FaultInjector::FaultInjector(const FaultSettings& settings, std::uint64_t episode_seed)
    : settings_(settings),
      stream_((splitmix64(settings.seed) ^ splitmix64(~episode_seed)) + 0x9E3779B97F4A7C15ull) {}

bool FaultInjector::happens(Fault fault) {
  const double p = settings_.of(fault);
  if (!(p > 0)) return false;
  const bool yes = uniform() < p;
  injected_[static_cast<size_t>(fault)] += yes;
  return yes;
}

}  // namespace cutpour
