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

#include "cutpour/world/world.hpp"

namespace cutpour {

/// How the action treated each object; every object not named here must not move.
struct ObjectRoles {
  std::optional<std::string> food;    ///< stays on its surface, within food_tolerance
  std::vector<std::string> returned;  ///< taken up and put back: on a surface, upright, free
  std::map<std::string, Arm> held;    ///< must end in this hand
  std::vector<std::string> placed;    ///< put down: on a surface, upright, free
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
/// name). `causes` gives, per object, the motion that disturbed it (appended to the detail).
std::vector<Violation> judge_world(const std::vector<ObjectState>& start,
                                   const std::vector<ObjectState>& end, const ObjectRoles& roles,
                                   const std::map<std::string, std::string>& causes = {},
                                   const VerdictRules& rules = {});

}  // namespace cutpour
