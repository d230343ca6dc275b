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
/// A step taken before an action so that it can be done, or undone after it ("lay the knife at
/// an edge", "knife laid at an edge" with where it lies and on what).
struct Prepared {
  static constexpr std::string_view kind = "event", key = "event", name = "prepared";
  std::string step{}, object{};
  std::optional<std::vector<double>> pose{};  ///< x y z qx qy qz qw
  std::optional<std::string> on{};
  static void fields(auto& e, auto&& f) {
    f("step", e.step), f("object", e.object), f("pose", e.pose), f("on", e.on);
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

// ---- What the episode looked like (replayed, docs/render.md) --------------------------------
/// An object of a bodies record.
struct BodyObject {
  std::string name{}, type{}, shape{};
  std::vector<double> size{};
  /// Ellipsoids: the whole's diameters and the piece's span along x [wx, wy, wz, from, to].
  std::optional<std::vector<double>> piece{};
  static void fields(auto& e, auto&& f) {
    f("name", e.name), f("type", e.type), f("shape", e.shape), f("size", e.size),
        f("piece", e.piece);
  }
};
/// The joints (in the order of every sample's `q`) and objects (of every sample's `poses`), at
/// the start of an episode and whenever the objects change.
struct Bodies {
  static constexpr std::string_view kind = "bodies", key = "", name = "";
  std::vector<std::string> joints{};
  std::vector<BodyObject> objects{};
  static void fields(auto& e, auto&& f) { f("joints", e.joints), f("objects", e.objects); }
};
/// The robot's base [x, y, yaw] and joints, and every object's pose [x y z qx qy qz qw].
struct Sample {
  static constexpr std::string_view kind = "sample", key = "", name = "";
  std::vector<double> base{}, q{};
  std::vector<std::vector<double>> poses{};
  static void fields(auto& e, auto&& f) { f("base", e.base), f("q", e.q), f("poses", e.poses); }
};

// ---- Reading and writing -------------------------------------------------------------------
namespace detail {

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};
/// A struct of fields inside a record (a bodies record's object).
template <class T>
struct is_object : std::false_type {};
template <>
struct is_object<BodyObject> : std::true_type {};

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
  else if constexpr (is_object<T>::value)
    return "an object";
  else
    return "a list";
}

template <class T>
json value_json(const T& v);

template <class T>
void put(json& j, const char* k, const T& v, bool null_when_unset) {
  if constexpr (is_optional<T>::value) {
    if (v)
      j[k] = value_json(*v);
    else if (null_when_unset)
      j[k] = nullptr;
  } else {
    j[k] = value_json(v);
  }
}

template <class T>
json value_json(const T& v) {
  if constexpr (is_object<T>::value) {
    json j = json::object();
    T::fields(v, [&](const char* k, const auto& f, bool null_when_unset = false) {
      put(j, k, f, null_when_unset);
    });
    return j;
  } else if constexpr (is_vector<T>::value) {
    json a = json::array();
    for (const auto& x : v) a.push_back(value_json(x));
    return a;
  } else {
    return json(v);
  }
}

template <class T>
std::string get(const json& v, std::optional<T>& out);  // below; found by fields of objects
/// `v` read into `out`; what is wrong with it ("is not a finite number: \"x\""), "" if nothing.
template <class T>
std::string get(const json& v, T& out) {
  const auto not_a = [&] { return fmt::format("is not {}: {}", type_name<T>(), v.dump()); };
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) return not_a();
    out = v.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!v.is_number_integer() || (std::is_unsigned_v<T> && !v.is_number_unsigned()))
      return not_a();
    out = v.get<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) return fmt::format("is not a finite number: {}", v.dump());
    out = v.get<T>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) return not_a();
    out = v.get<std::string>();
  } else if constexpr (std::is_same_v<T, json>) {
    out = v;
  } else if constexpr (is_vector<T>::value) {
    if (!v.is_array()) return not_a();
    out.clear();
    for (const json& x : v) {
      typename T::value_type element{};
      if (std::string wrong = get(x, element); !wrong.empty()) return wrong;
      out.push_back(std::move(element));
    }
  } else {
    static_assert(is_object<T>::value);
    if (!v.is_object()) return not_a();
    std::string wrong;
    T::fields(out, [&](const char* k, auto& f, bool = false) {
      using F = std::decay_t<decltype(f)>;
      const auto it = v.find(k);
      if (!wrong.empty()) return;
      if (it == v.end()) {
        if (!is_optional<F>::value) wrong = fmt::format("has no '{}': {}", k, v.dump());
      } else if (std::string w = get(*it, f); !w.empty()) {
        wrong = fmt::format("'{}' {}", k, w);
      }
    });
    return wrong;
  }
  return "";
}

template <class T>
std::string get(const json& v, std::optional<T>& out) {
  T value{};
  std::string wrong = get(v, value);
  if (wrong.empty()) out = std::move(value);
  return wrong;
}

}  // namespace detail

/// The record of `e` (without seq, t and kind, which the log adds).
template <class E>
json to_json(const E& e) {
  json j = json::object();
  if (!E::key.empty()) j[std::string(E::key)] = E::name;
  E::fields(e, [&](const char* k, const auto& v, bool null_when_unset = false) {
    detail::put(j, k, v, null_when_unset);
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

/// `record` as an `E`, or none when it is not one. @throws InputError when it is one but a field
/// is missing or of another type: "slice event without an integer 'stroke'" for a single value,
/// "base is not a finite number: \"x\"" for an element of a list.
template <class E>
std::optional<E> read(const json& record) {
  if (!is<E>(record)) return std::nullopt;
  E e;
  const std::string what =
      E::name.empty() ? fmt::format("{} record", E::kind) : fmt::format("{} {}", E::name, E::kind);
  E::fields(e, [&](const char* k, auto& v, bool = false) {
    using T = std::decay_t<decltype(v)>;
    using V =
        typename std::conditional_t<detail::is_optional<T>::value, T, std::optional<T>>::value_type;
    const auto it = record.find(k);
    if (it == record.end() || it->is_null()) {
      if (detail::is_optional<T>::value) return;
      throw InputError(fmt::format("{} without {} '{}'", what, detail::type_name<V>(), k));
    }
    if (const std::string wrong = detail::get(*it, v); !wrong.empty()) {
      if (detail::is_vector<V>::value) throw InputError(fmt::format("{} {}", k, wrong));
      throw InputError(fmt::format("{} without {} '{}'", what, detail::type_name<V>(), k));
    }
  });
  return e;
}

}  // namespace cutpour::events
