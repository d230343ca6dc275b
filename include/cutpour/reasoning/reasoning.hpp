#pragma once
/// Grounding: a partial action designator resolved against the world and the object knowledge
/// into fully specified, ranked alternatives, each with the reason for every inferred property
/// (docs/reasoning.md). Pure: reads a model and a state (a WorldView), changes nothing, needs
/// no physics.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/designators/designator.hpp"
#include "cutpour/geometry/aabb.hpp"
#include "cutpour/reasoning/action.hpp"
#include "cutpour/trajectories/trajectories.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

struct ResolveOptions {
  int max_alternatives = 32;
  std::optional<Pose> base;  ///< resolve as if the robot stood here (map); default: where it is
};

/// The ranked alternatives for `action` (validated first), best first.
/// @throws InputError for an invalid designator (syntax and validation have exit code 2);
/// Failure when this world has no solution: object-nowhere-to-be-found (no object matches),
/// no-suitable-tool, no-free-hand, designator-unresolvable (e.g. the food cannot be cut, no
/// slice fits).
std::vector<ResolvedAction> resolve(const Designator& action, const WorldView& world,
                                    const ResolveOptions& options = {});
/// resolve() of the world's current state.
std::vector<ResolvedAction> resolve(const Designator& action, const World& world,
                                    const ResolveOptions& options = {});

/// The world objects an object designator describes, nearest the robot first; empty if none.
/// Every property constrains the match (docs/designators.md): type (with its subtypes), name,
/// pose (the point lies in the object's box grown by 5 cm), location (its pose likewise, or
/// `on`: resting on what that object designator describes, a kitchen body or an object,
/// directly or on something resting on it) and colour (the nearest colour name).
/// @throws InputError for an unknown type.
std::vector<ObjectState> matching_objects(const Designator& object, const WorldView& world);
std::vector<ObjectState> matching_objects(const Designator& object, const World& world);

/// The names of the kitchen bodies and objects an object designator describes (kitchen bodies
/// only when it gives no pose, location or colour). @throws InputError for an unknown type.
std::set<std::string> matching_places(const Designator& d, const WorldView& world);

/// The footprint of the kitchen body or object `name`: its box in the map frame (an object's
/// turned box bounded).
AABB footprint(const WorldView& world, const std::string& name);

/// How to make a knife that lies where none of the grasps it cuts in can be made (flat on a
/// counter with no edge under its handle), or that stands in a knife block, ready to cut with:
/// taken up with the first of `grasps` that a place reaches (its other grasps that can be made
/// where it lies, in the knowledge's order: the handle's pinch, then the blade's) and laid at one
/// of `places` (best first), on a counter with its handle over the counter's edge, where a grasp it
/// cuts in can be made.
struct KnifeLaying {
  std::string knife;
  std::vector<std::string> grasps;
  std::vector<Pose> places;
};
/// The laying of the knife a cutting designator would cut with (its first tool), or nothing when
/// that knife is in a hand, can be taken to cut with where it lies, or cannot be taken up at
/// all.
std::optional<KnifeLaying> knife_laying(const Designator& cutting, const WorldView& world);
std::optional<KnifeLaying> knife_laying(const Designator& cutting, const World& world);

/// Where `food` lying on a counter farther than `far_in` (m) from the nearest edge the robot can
/// stand at is laid to be cut there within reach: on the same counter, its centre `near_in` in
/// from that edge, its length along it, clear of the other objects. Nothing when it lies near
/// enough, on something else (a board), or no such place is free.
std::optional<Pose> nearer_place(const WorldView& world, const std::string& food, double far_in,
                                 double near_in);
std::optional<Pose> nearer_place(const World& world, const std::string& food, double far_in,
                                 double near_in);

/// Where `food` lying across a cutting board shorter than it is (a baguette on a 0.4 m board:
/// what is cut off beyond the board would fall off it) is laid on the counter under the board to
/// be cut there: beside the board, along the counter's nearest edge, its centre `near_in` in
/// from it, clear of the other objects. Nothing when it lies on no such board or no place is
/// free.
std::optional<Pose> off_board_place(const WorldView& world, const std::string& food,
                                    double near_in);
std::optional<Pose> off_board_place(const World& world, const std::string& food, double near_in);

/// One push of food that no hand can take up (a loaf wider than the gripper opens) on what it
/// lies on, toward lying along and near the nearest edge the robot can stand at: the closed
/// fingers, pointing down, go down beside it and push it, sideways at one end to turn it, toward
/// the edge at its far side to bring it nearer.
struct FoodPush {
  Arm arm;                  ///< the hand on the side it pushes from
  std::vector<Pose> poses;  ///< above the start, the start, the push's way, above its end
  double off_deg;           ///< how far the food's length is from along the edge now
  bool turns;               ///< a push that turns it (else one that brings it nearer)
  Vec3 edge_in;             ///< the edge's direction into the counter
  /// The other hand as a post that the food turns about (above it, then at it, beside the end
  /// nearer the edge), when the push turns it at its middle: a far-in loaf's far end is out of
  /// reach, and pushed at its near end alone it turns about its far end, going farther in.
  std::vector<Pose> post;
};
/// The next push, the ways it can be made in the order to try them: ones that turn it while its
/// length is more than `enough_deg` from along that edge (at its far end first, then at its near
/// end), then one that brings it nearer while its centre is farther in than `far_in` (m), to
/// `near_in`. `edge_in` keeps to the edge of an earlier push (its FoodPush::edge_in). None when
/// it lies so already, on something other than a counter (a board), or where a push would shove
/// it into something else.
std::vector<FoodPush> food_pushes(const WorldView& world, const std::string& food,
                                  double enough_deg, double far_in, double near_in,
                                  const std::optional<Vec3>& edge_in = std::nullopt);
std::vector<FoodPush> food_pushes(const World& world, const std::string& food, double enough_deg,
                                  double far_in, double near_in,
                                  const std::optional<Vec3>& edge_in = std::nullopt);

/// The `name` of a designator, given as a symbol or a string.
std::optional<std::string> designated_name(const Designator& d);

/// The object held in an arm's gripper, if any.
std::optional<std::string> held_object(const WorldView& world, Arm arm);

}  // namespace cutpour
