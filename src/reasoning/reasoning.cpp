#include "cutpour/reasoning/reasoning.hpp"

#include <cmath>

#include "cutpour/designators/schema.hpp"
#include "grounding.hpp"

namespace cutpour {

using namespace grounding;

namespace {

using Resolver = void (*)(const Designator&, const WorldView&, const Pose&, Why&,
                          std::vector<ResolvedAction>&);

/// One entry per action type: its name and its grounding rule.
struct ActionEntry {
  ActionType type;
  std::string_view name;
  Resolver resolve;
  bool atomic = false;
};

const std::vector<ActionEntry>& registry() {
  static const std::vector<ActionEntry> entries{
      {ActionType::Cutting, "cutting", resolve_cutting},
      {ActionType::Pouring, "pouring", resolve_pouring},
      {ActionType::PickingUp, "picking-up", resolve_picking_up},
      {ActionType::Placing, "placing", resolve_placing},
      {ActionType::Holding, "holding", resolve_holding},
      {ActionType::Detecting, "detecting", resolve_detecting},
      {ActionType::Looking, "looking", resolve_looking},
      {ActionType::Navigating, "navigating", resolve_navigating},
      {ActionType::Parking, "parking", resolve_parking},
      {ActionType::Approaching, "approaching", resolve_atomic, true},
      {ActionType::Slicing, "slicing", resolve_atomic, true},
      {ActionType::Tilting, "tilting", resolve_atomic, true},
      {ActionType::TiltingBack, "tilting-back", resolve_atomic, true},
      {ActionType::Retracting, "retracting", resolve_atomic, true},
  };
  return entries;
}

const ActionEntry& entry(ActionType type) {
  for (const ActionEntry& e : registry())
    if (e.type == type) return e;
  CUTPOUR_ASSERT(false);
}

nlohmann::json pose_json(const Pose& p) {
  nlohmann::json j = nlohmann::json::array();
  for (double v : to_array(p)) j.push_back(std::round(v * 1e6) / 1e6);
  return j;
}

template <class D>
const D& details_of(const ResolvedAction& a) {
  const D* d = std::get_if<D>(&a.details);
  CUTPOUR_ASSERT(d != nullptr);
  return *d;
}

}  // namespace

std::string_view action_type_name(ActionType type) {
  return entry(type).name;
}

ActionType parse_action_type(std::string_view name) {
  for (const ActionEntry& e : registry())
    if (e.name == name) return e.type;
  throw InputError(fmt::format("unknown action type '{}'", name));
}

bool is_atomic(ActionType type) {
  return entry(type).atomic;
}

std::string_view hold_mode_name(HoldMode mode) {
  return mode == HoldMode::Press ? "press" : mode == HoldMode::Grasp ? "grasp" : "none";
}

const CutDetails& ResolvedAction::cut() const {
  return details_of<CutDetails>(*this);
}
const PourDetails& ResolvedAction::pour() const {
  return details_of<PourDetails>(*this);
}
const HoldDetails& ResolvedAction::holding() const {
  return details_of<HoldDetails>(*this);
}
const LookDetails& ResolvedAction::look() const {
  return details_of<LookDetails>(*this);
}
const NavigateDetails& ResolvedAction::navigate() const {
  return details_of<NavigateDetails>(*this);
}
const AtomicDetails& ResolvedAction::atomic() const {
  return details_of<AtomicDetails>(*this);
}

std::vector<ResolvedAction> resolve(const Designator& action, const World& world,
                                    const ResolveOptions& options) {
  const WorldState state = world.state();
  return resolve(action, WorldView(world.model(), state), options);
}

std::vector<ObjectState> matching_objects(const Designator& object, const World& world) {
  const WorldState state = world.state();
  return matching_objects(object, WorldView(world.model(), state));
}

std::optional<KnifeLaying> knife_laying(const Designator& cutting, const World& world) {
  const WorldState state = world.state();
  return knife_laying(cutting, WorldView(world.model(), state));
}

std::optional<Pose> nearer_place(const World& world, const std::string& food, double far_in,
                                 double near_in) {
  const WorldState state = world.state();
  return nearer_place(WorldView(world.model(), state), food, far_in, near_in);
}

std::optional<Pose> off_board_place(const World& world, const std::string& food, double near_in) {
  const WorldState state = world.state();
  return off_board_place(WorldView(world.model(), state), food, near_in);
}

std::vector<FoodPush> food_pushes(const World& world, const std::string& food, double enough_deg,
                                  double far_in, double near_in,
                                  const std::optional<Vec3>& edge_in) {
  const WorldState state = world.state();
  return food_pushes(WorldView(world.model(), state), food, enough_deg, far_in, near_in, edge_in);
}

std::vector<ResolvedAction> resolve(const Designator& action, const WorldView& world,
                                    const ResolveOptions& options) {
  const Designator d = validate(action);
  if (d.kind() != Kind::Action)
    throw InputError(fmt::format("{}an action designator is needed, not {} designator",
                                 error_prefix(d.pos()), kind_name(d.kind())));
  const Pose base = options.base ? *options.base : base_pose(world);
  std::vector<ResolvedAction> out;
  Why why;
  entry(parse_action_type(d.type())).resolve(d, world, base, why, out);
  if (out.empty())
    why.raise(FailureKind::DesignatorUnresolvable,
              fmt::format("no way to carry out {} in this world", describe(d)));
  if (static_cast<int>(out.size()) > options.max_alternatives) out.resize(options.max_alternatives);
  return out;
}

const TrajectorySegment* ResolvedAction::segment(Phase phase, SegmentRole role,
                                                 std::optional<Arm> of_arm) const {
  for (const TrajectorySegment& s : segments)
    if (s.phase == phase && s.role == role && (!of_arm || s.arm == *of_arm)) return &s;
  return nullptr;
}

nlohmann::json ResolvedAction::to_json(bool with_poses) const {
  nlohmann::json j;
  j["type"] = action_type_name(type);
  auto opt = [&](const char* key, const std::string& v) {
    j[key] = v.empty() ? nlohmann::json() : nlohmann::json(v);
  };
  opt("object", object);
  opt("object_type", object_type);
  opt("tool", tool);
  opt("grasp", grasp);
  j["arm"] = arm ? nlohmann::json(arm_name(*arm)) : nlohmann::json();
  std::visit(
      [&](const auto& d) {
        using D = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<D, CutDetails>) {
          j["technique"] = cut_technique_name(d.technique);
          j["stroke"] = cut_stroke_name(d.stroke);
          j["saw_amplitude"] = std::round(d.saw.amplitude * 1e6) / 1e6;
          j["saw_passes"] = d.saw.passes;
          j["holding_arm"] = arm_name(d.holding_arm);
          j["hold"] = hold_mode_name(d.hold);
          j["slice_thickness"] = std::round(d.slice_thickness * 1e6) / 1e6;
          j["slice_count"] = d.slice_count;
          j["thesis_slices"] = d.thesis_slices;
          j["tip"] = d.tip_away ? "away" : "toward";
        } else if constexpr (std::is_same_v<D, PourDetails>) {
          j["source"] = tool;
          j["side"] = pour_side_name(d.side);
          j["tilt_angle"] = d.tilt_angle_deg;
          j["duration"] = d.duration;
          if (d.second_arm) j["second_arm"] = arm_name(*d.second_arm);
        } else if constexpr (std::is_same_v<D, HoldDetails>) {
          j["hold"] = hold_mode_name(d.hold);
        } else if constexpr (std::is_same_v<D, LookDetails>) {
          j["look_point"] = {d.look_point.x(), d.look_point.y(), d.look_point.z()};
        } else if constexpr (std::is_same_v<D, NavigateDetails>) {
          j["target_pose"] = pose_json(d.target);
          if (d.torso) j["torso"] = std::round(*d.torso * 1e6) / 1e6;
          if (!d.sees.empty()) j["sees"] = d.sees;
        } else if constexpr (std::is_same_v<D, AtomicDetails>) {
          j["collision_mode"] = collision_mode_name(d.collision);
        }
      },
      details);
  j["base"] = pose_json(map_T_base);
  nlohmann::json segs = nlohmann::json::array();
  for (const TrajectorySegment& s : segments) {
    nlohmann::json sj = {{"label", s.label}, {"arm", arm_name(s.arm)}};
    if (with_poses) {
      sj["poses"] = nlohmann::json::array();
      for (const Pose& p : s.poses) sj["poses"].push_back(pose_json(p));
    } else {
      sj["pose_count"] = s.poses.size();
    }
    segs.push_back(sj);
  }
  j["segments"] = segs;
  return j;
}

}  // namespace cutpour
