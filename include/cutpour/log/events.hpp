#pragma once
/// The episode log's records, one struct per kind of event (docs/formats.md, "Episode logs"),
/// written (events::write) and read back (events::read) by the same code: each struct names its
/// record's `kind`, the key and value that tell its event from the others of that kind (an
/// action's "event", a motion's "motion", ...), and lists its fields once, in `fields`. An
/// optional field that is not set is left out of the record.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cutpour/errors.hpp"
#include "cutpour/log/episode_log.hpp"

namespace cutpour::events {

using nlohmann::json;

// ---- Actions -------------------------------------------------------------------------------
struct ActionStart {
  static constexpr std::string_view kind = "action", key = "event", name = "start";
  std::string designator{};
  std::uint64_t seed = 0;
  static void fields(auto& e, auto&& f) { f("designator", e.designator), f("seed", e.seed); }
};
struct AlternativeChosen {
  static constexpr std::string_view kind = "action", key = "event", name = "alternative";
  int index = 0;
  json resolved;  ///< ResolvedAction::to_json(false)
  static void fields(auto& e, auto&& f) { f("index", e.index), f("resolved", e.resolved); }
};
struct ActionEnd {
  static constexpr std::string_view kind = "action", key = "event", name = "end";
  bool success = false;
  std::string failure{};
  json checks{};
  static void fields(auto& e, auto&& f) {
    f("success", e.success), f("failure", e.failure), f("checks", e.checks);
  }
};

// ---- Recoveries and failures ---------------------------------------------------------------
/// A recovery, by its name in the recovery table (or the step it took), and what it concerned.
struct Recovery {
  static constexpr std::string_view kind = "recovery", key = "", name = "";
  std::string recovery{};
  std::optional<std::string> motion{}, object{}, arm{}, after{};
  std::optional<int> attempt{}, index{};
  std::optional<double> hold_offset{};
  std::optional<std::vector<double>> pose{};
  static void fields(auto& e, auto&& f) {
    f("recovery", e.recovery), f("motion", e.motion), f("object", e.object), f("arm", e.arm);
    f("after", e.after), f("attempt", e.attempt), f("index", e.index);
    f("hold_offset", e.hold_offset), f("pose", e.pose);
  }
};
struct FailureRecord {
  static constexpr std::string_view kind = "failure", key = "", name = "";
  std::string failure{}, detail{};
  std::optional<std::string> during{};
  std::optional<int> attempt{};
  static void fields(auto& e, auto&& f) {
    f("failure", e.failure), f("detail", e.detail), f("during", e.during), f("attempt", e.attempt);
  }
};

// ---- Events of the plans -------------------------------------------------------------------
struct PlacementChosen {
  static constexpr std::string_view kind = "event", key = "event", name = "placement";
  std::vector<double> base{};  ///< x y z qx qy qz qw
  double torso = 0;
  int alternative = 0, probed = 0;
  bool sees = false;
  static void fields(auto& e, auto&& f) {
    f("base", e.base), f("torso", e.torso), f("alternative", e.alternative);
    f("probed", e.probed), f("sees", e.sees);
  }
};
struct KnifeInHand {
  static constexpr std::string_view kind = "event", key = "event", name = "knife in hand";
  double off_plan_m = 0;
  static void fields(auto& e, auto&& f) { f("off_plan_m", e.off_plan_m); }
};
struct Slice {
  static constexpr std::string_view kind = "event", key = "event", name = "slice";
  int stroke = 0;
  bool knife_in_hand = false;
  std::string piece{};
  double edge_over_bottom_m = 0, uncovered_m = 0;
  std::optional<std::string> slice{};  ///< the slice cut off, when the stroke went through
  static void fields(auto& e, auto&& f) {
    f("stroke", e.stroke), f("knife_in_hand", e.knife_in_hand), f("piece", e.piece);
    f("edge_over_bottom_m", e.edge_over_bottom_m), f("uncovered_m", e.uncovered_m);
    f("slice", e.slice);
  }
};
/// A measured angle in degrees, null when there is none.
using Degrees = std::optional<double>;
struct Poured {
  static constexpr std::string_view kind = "event", key = "event", name = "poured";
  Degrees most_tilt_deg{}, flow_start_deg{};
  double left_source_ml = 0;
  static void fields(auto& e, auto&& f) {
    f("most_tilt_deg", e.most_tilt_deg, true), f("flow_start_deg", e.flow_start_deg, true);
    f("left_source_ml", e.left_source_ml);
  }
};
struct TiltLimited {
  static constexpr std::string_view kind = "event", key = "event", name = "tilt-limited";
  double tilt_deg = 0;
  std::string detail{};
  static void fields(auto& e, auto&& f) { f("tilt_deg", e.tilt_deg), f("detail", e.detail); }
};
struct PourOnset {
  static constexpr std::string_view kind = "event", key = "event", name = "pour-onset";
  Degrees onset_deg{};
  static void fields(auto& e, auto&& f) { f("onset_deg", e.onset_deg, true); }
};
struct Verdict {
  static constexpr std::string_view kind = "event", key = "event", name = "verdict";
  std::optional<std::vector<std::string>> violations{};  ///< not after a dry run
  std::optional<std::string> outcome_shortfall{};
  std::optional<bool> judged{};  ///< false after a dry run
  static void fields(auto& e, auto&& f) {
    f("violations", e.violations), f("outcome_shortfall", e.outcome_shortfall);
    f("judged", e.judged);
  }
};
struct NoFurtherAlternative {
  static constexpr std::string_view kind = "event", key = "event", name = "no further alternative";
  int tried = 0;
  static void fields(auto& e, auto&& f) { f("tried", e.tried); }
};
struct TaskStep {
  static constexpr std::string_view kind = "event", key = "event", name = "task-step";
  int step = 0;
  std::string designator{};
  static void fields(auto& e, auto&& f) { f("step", e.step), f("designator", e.designator); }
};

// ---- What the robot did ----------------------------------------------------------------------
struct MoveArm {
  static constexpr std::string_view kind = "motion", key = "motion", name = "move-arm";
  std::string label{}, arm{};
  std::size_t waypoints = 0;
  std::optional<std::size_t> steps{};  ///< the simulated robot's: joint steps, mode, seconds
  std::optional<std::string> collision_mode{};
  std::optional<double> duration{};
  static void fields(auto& e, auto&& f) {
    f("label", e.label), f("arm", e.arm), f("waypoints", e.waypoints), f("steps", e.steps);
    f("collision_mode", e.collision_mode), f("duration", e.duration);
  }
};
struct MoveArms {
  static constexpr std::string_view kind = "motion", key = "motion", name = "move-arms";
  std::string label{};
  std::vector<std::size_t> waypoints{};  ///< left, right
  std::size_t steps = 0;
  std::string collision_mode{};
  double duration = 0;
  static void fields(auto& e, auto&& f) {
    f("label", e.label), f("waypoints", e.waypoints), f("steps", e.steps);
    f("collision_mode", e.collision_mode), f("duration", e.duration);
  }
};
struct MoveArmsInSequence {
  static constexpr std::string_view kind = "motion", key = "motion", name = "move-arms-in-sequence";
  std::string action{};
  static void fields(auto& e, auto&& f) { f("action", e.action); }
};
struct ParkArms {
  static constexpr std::string_view kind = "motion", key = "motion", name = "park-arms";
  std::string arm{};  ///< "left", "right" or "both"
  std::optional<int> steps{};
  static void fields(auto& e, auto&& f) { f("arm", e.arm), f("steps", e.steps); }
};
struct OpenGripper {
  static constexpr std::string_view kind = "motion", key = "motion", name = "open-gripper";
  std::string arm{};
  double opening = 0;
  static void fields(auto& e, auto&& f) { f("arm", e.arm), f("opening", e.opening); }
};
struct CloseGripper {
  static constexpr std::string_view kind = "motion", key = "motion", name = "close-gripper";
  std::string arm{}, object{};
  std::optional<double> opening{};  ///< m, the object's width across the fingers
  double effort = 0;
  static void fields(auto& e, auto&& f) {
    f("arm", e.arm), f("object", e.object), f("opening", e.opening), f("effort", e.effort);
  }
};
struct MoveTorso {
  static constexpr std::string_view kind = "motion", key = "motion", name = "move-torso";
  double height = 0;
  static void fields(auto& e, auto&& f) { f("height", e.height); }
};
struct LookAt {
  static constexpr std::string_view kind = "motion", key = "motion", name = "look-at";
  std::vector<double> point{};
  std::optional<bool> within_limits{};
  static void fields(auto& e, auto&& f) {
    f("point", e.point), f("within_limits", e.within_limits);
  }
};
struct MoveBase {
  static constexpr std::string_view kind = "motion", key = "motion", name = "move-base";
  double x = 0, y = 0, yaw = 0;
  std::optional<std::vector<std::vector<double>>> route{};  ///< planned corners after the start
  static void fields(auto& e, auto&& f) {
    f("x", e.x), f("y", e.y), f("yaw", e.yaw), f("route", e.route);
  }
};
struct Detected {
  static constexpr std::string_view kind = "event", key = "event", name = "detected";
  std::vector<std::string> objects{};
  static void fields(auto& e, auto&& f) { f("objects", e.objects); }
};
struct Released {
  static constexpr std::string_view kind = "event", key = "event", name = "released";
  std::string arm{}, object{};
  static void fields(auto& e, auto&& f) { f("arm", e.arm), f("object", e.object); }
};
/// An injected fault (docs/faults.md).
struct FaultRecord {
  static constexpr std::string_view kind = "fault", key = "", name = "";
  std::string fault{}, during{};
  std::optional<std::string> arm{}, object{};
  static void fields(auto& e, auto&& f) {
    f("fault", e.fault), f("during", e.during), f("arm", e.arm), f("object", e.object);
  }
};
/// A robot part that touched a free object during a motion.
struct Contact {
  static constexpr std::string_view kind = "contact", key = "", name = "";
  std::string motion{}, part{}, object{};
  static void fields(auto& e, auto&& f) {
    f("motion", e.motion), f("part", e.part), f("object", e.object);
  }
};

// ---- Reading and writing -------------------------------------------------------------------
namespace detail {

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <class T>
std::string_view type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "a boolean";
  else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else if constexpr (std::is_same_v<T, std::string>)
    return "a string";
  else if constexpr (std::is_same_v<T, json>)
    return "a value";
  else
    return "a list";
}

template <class T>
bool has_type(const json& v) {
  if constexpr (std::is_same_v<T, bool>)
    return v.is_boolean();
  else if constexpr (std::is_integral_v<T>)
    return v.is_number_integer();
  else if constexpr (std::is_floating_point_v<T>)
    return v.is_number();
  else if constexpr (std::is_same_v<T, std::string>)
    return v.is_string();
  else if constexpr (std::is_same_v<T, json>)
    return true;
  else
    return v.is_array();
}

}  // namespace detail

/// The record of `e` (without seq, t and kind, which the log adds).
template <class E>
json to_json(const E& e) {
  json j = json::object();
  if (!E::key.empty()) j[std::string(E::key)] = E::name;
  E::fields(e, [&](const char* k, const auto& v, bool null_when_unset = false) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (detail::is_optional<T>::value) {
      if (v)
        j[k] = *v;
      else if (null_when_unset)
        j[k] = nullptr;
    } else {
      j[k] = v;
    }
  });
  return j;
}

template <class E>
void write(EpisodeLog& log, double t, const E& e) {
  log.record(std::string(E::kind), t, to_json(e));
}

/// Whether `record` is an `E`.
template <class E>
bool is(const json& record) {
  if (!record.is_object() || record.value("kind", "") != E::kind) return false;
  return E::key.empty() || record.value(std::string(E::key), "") == E::name;
}

/// `record` as an `E`, or none when it is not one. @throws InputError "<name> event without an
/// integer 'stroke'" (the field and its type) when it is one but a field is missing or of
/// another type.
template <class E>
std::optional<E> read(const json& record) {
  if (!is<E>(record)) return std::nullopt;
  E e;
  const std::string what(E::name.empty() ? E::kind : E::name);
  E::fields(e, [&](const char* k, auto& v, bool = false) {
    using T = std::decay_t<decltype(v)>;
    const auto it = record.find(k);
    if constexpr (detail::is_optional<T>::value) {
      using V = typename T::value_type;
      if (it == record.end() || it->is_null()) return;
      if (!detail::has_type<V>(*it))
        throw InputError(
            fmt::format("{} {} without {} '{}'", what, E::kind, detail::type_name<V>(), k));
      v = it->template get<V>();
    } else {
      if (it == record.end() || !detail::has_type<T>(*it))
        throw InputError(
            fmt::format("{} {} without {} '{}'", what, E::kind, detail::type_name<T>(), k));
      v = it->template get<T>();
    }
  });
  return e;
}

}  // namespace cutpour::events
