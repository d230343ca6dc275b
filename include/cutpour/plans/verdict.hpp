#pragma once
/// The whole-world verdict (docs/plans.md, "Verdict"): after an episode has ended and the world
/// has settled, every object is checked against where it started. An action succeeds only if,
/// besides its own criteria, nothing ended on the floor or off a support, every object it did
/// not manipulate stayed put, the food stayed on its surface where it was held, and what the
/// robot took up (tool, source) is back on a surface, upright. Pure: start and end states in,
/// violations out.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/world/world.hpp"

namespace cutpour {

/// How the action treated each object; every object not named here must not move.
struct ObjectRoles {
  std::optional<std::string> food;  ///< stays on its surface, within food_tolerance
  std::optional<Pose> food_laid;    ///< where the plan laid the food before cutting (turned)
  std::optional<std::string> food_laid_on;  ///< and on what, when it put it on a board
  std::vector<std::string> returned;        ///< taken up and put back: on a surface, upright, free
  std::map<std::string, Arm> held;          ///< must end in this hand
  std::vector<std::string> placed;          ///< put down: on a surface, upright, free
};

struct VerdictRules {
  double move_tolerance = 0.01;        ///< m an object the action did not manipulate may move
  double turn_tolerance_deg = 5.0;     ///< and turn
  double food_tolerance = 0.01;        ///< m the food may move from where it was held
  double upright_tolerance_deg = 5.0;  ///< returned and placed objects: z axis from vertical
};

struct Violation {
  std::string object;
  std::string rule;    ///< "on-floor", "unsupported", "moved", "food-moved", "not-upright",
                       ///< "still-held", "not-held", "vanished"
  double moved_m = 0;  ///< distance from its start
  double turned_deg = 0;
  std::string detail;  ///< one sentence naming the object, the numbers and the cause
};

/// The violations of the rules in the world `end` compared to `start` (objects matched by
/// name; an object that is new, such as a slice, must rest on a surface). The food is judged by
/// the end it is held at, which cutting leaves in place. `causes` gives, per object, the motion
/// that disturbed it (appended to the detail).
std::vector<Violation> judge_world(const std::vector<ObjectState>& start,
                                   const std::vector<ObjectState>& end, const ObjectRoles& roles,
                                   const std::map<std::string, std::string>& causes = {},
                                   const VerdictRules& rules = {});

/// What a cut made, counted in the world at the end: the slices are the objects named
/// `<food>-slice-<k>` that were not there at the start.
struct CutOutcome {
  int slices_planned = 0, slices_made = 0;
  double thickness_planned = 0;             ///< m
  double slice_thickness_mean = 0;          ///< m
  double slice_thickness_max_error = 0;     ///< m, the largest |thickness - planned|
  double mass_conserved = 0;                ///< relative error of the pieces' mass sum
  std::vector<std::string> not_on_support;  ///< slices not at rest on what the food lay on
  /// (heaviest - lightest) / mean mass of the pieces (the slices and what is left of the food).
  double piece_mass_spread = 0;
  /// Halving and quartering: the most the spread may be (0.10, 0.15); none for slicing.
  std::optional<double> equal_within;
  /// "" when every planned slice exists within `tolerance` (m) of the planned thickness, at
  /// rest on the food's support, and the mass is conserved; else what falls short.
  std::string shortfall(double tolerance = 0.001) const;
  nlohmann::json to_json() const;
};

/// What a pour did with the liquid, counted in the world at the end (ml).
struct PourOutcome {
  double liquid_ml = 0;     ///< in the source at the start
  double poured_ml = 0;     ///< gained by the target
  double spilled_ml = 0;    ///< lost by every container together (on the table, the floor)
  double remaining_ml = 0;  ///< in the source at the end
  std::optional<double> requested_ml;
  /// "" when something was poured, at least 95 % of what left the source is in the target, at
  /// most 2 % of the liquid spilled and a requested amount is met within 5 % of the liquid.
  std::string shortfall() const;
  nlohmann::json to_json() const;
};

PourOutcome measure_pour(const std::vector<ObjectState>& start, const std::vector<ObjectState>& end,
                         const std::string& source, const std::string& target,
                         std::optional<double> requested_ml);

/// The pour's onset measured in the world's liquid, never sensed (docs/fluid.md): each particle
/// of the source's liquid has the tilt at which its centre last left the cavity (across the rim
/// plane, no tolerance) while the pour tilted; one back in the source later has none. The onset
/// is fluid::pour_onset of those tilts, as the pour benchmark measures it. A measurement for the
/// checks: the plans never decide by it.
class OnsetMeter {
 public:
  /// The source's particles in `world` now; `world` must outlive the meter.
  OnsetMeter(const World& world, const std::string& source);
  /// Where the source's particles are now; those that have just left it take `tilt` (radians)
  /// when the pour is tilting (set), else none.
  void update(std::optional<double> tilt);
  /// The first departure that 1 % of the particles follow within 5 degrees (not a stray), rad.
  std::optional<double> onset() const;

 private:
  std::vector<bool> in_source() const;
  const World& world_;
  std::string source_;
  std::vector<std::pair<size_t, double>> left_;  // particle, tilt at which it left (-1: inside)
};

/// Still: moving slower than 1 cm/s and turning slower than 0.1 rad/s.
bool at_rest(const ObjectState& o);

/// `laid_on`: what the plan put the food on before cutting it, when it did (else the slices must
/// rest where the food lay at the start).
CutOutcome measure_cut(const std::vector<ObjectState>& start, const std::vector<ObjectState>& end,
                       const std::string& food, int slices_planned, double thickness,
                       const std::optional<std::string>& laid_on = std::nullopt);

}  // namespace cutpour
