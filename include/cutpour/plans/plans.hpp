#pragma once
/// Plans: a designator is resolved, a base pose and torso height are chosen from which every
/// pose of an alternative is reachable, and the alternative is carried out through the robot
/// interface; a failure is answered by the recovery table (recovery.hpp), the next alternative
/// among others (bounded). Success is judged from the world afterwards, never from the plan
/// having run (docs/plans.md).
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cutpour/designators/designator.hpp"
#include "cutpour/log/episode_log.hpp"
#include "cutpour/plans/robot_interface.hpp"
#include "cutpour/plans/verdict.hpp"
#include "cutpour/reasoning/reasoning.hpp"

namespace cutpour {

/// The plans' tuning below the choice of alternatives: retries of single motions, the pour's
/// pacing, distances and tolerances. The defaults here are the values cutpour is measured with.
struct PlanParams {
  int motion_retries = 2;            ///< an arm motion ending short of its goal is tried again
  int tilt_tries = 5;                ///< pour steps in a row whose tilt fails: the tilt is limited
  double back_off = 0.06;            ///< m an empty hand backs away when it cannot park
  double nearby = 0.05;              ///< m: an atomic action this near its first pose goes straight
  double place_drop = 0.005;         ///< m above its place an object is let go
  double pour_step = 1.0 / 30;       ///< s between the pour's flow measurements
  double slow_before_onset_deg = 5;  ///< the tilt slows this far before the ideal onset
  double tilt_back_step_deg = 2;     ///< the tilt back goes about the lip in steps this large
  double max_pour_time = 60;         ///< s of pouring at most
  double drip_time = 0.5;            ///< s upright over the target after tilting back
  double full_fraction = 0.9;        ///< a target is full at this share of its cavity
  double cut_through = 0.001;        ///< m: an edge this near the bottom has cut through
  double reach_ahead = 0.57;         ///< m from the base to the food ahead (FACTS.md 3)
  double base_search_step = 0.1;     ///< m between the base poses tried around the start (2 rings)
  double torso_step = 0.05;          ///< m between the torso heights tried
};

struct PerformOptions {
  int max_alternatives = 6;  ///< alternatives tried before giving up
  int detect_attempts = 5;   ///< as the thesis' demo
  bool choose_base = true;   ///< navigate to a base pose from which the poses are reachable
  double settle_time = 1.0;  ///< s the world settles after the last motion, before the verdict
  VerdictRules rules;
  PlanParams plan;
  std::uint64_t seed = 0;  ///< recorded in the log; with injected faults it seeds their stream
  /// The watchdog: an episode longer than this (simulated or wall-clock seconds) ends with
  /// episode-timeout at its next motion.
  double max_sim_time = 900, max_wall_time = 900;

  /// The options a plans file sets (docs/formats.md: kebab-case keys, any subset, `verdict:` for
  /// the rules), the others as here. @throws InputError "source:line: ..." naming the key or value.
  static PerformOptions from_yaml_string(const std::string& text, const std::string& source);
  static PerformOptions from_yaml_file(const std::string& path);
};

/// What the action's own criteria measured, besides the whole-world verdict (docs/plans.md).
struct Checks {
  bool ok = false;
  struct Cut {
    int slices_planned = 0;
    int strokes_through = 0;  ///< strokes whose edge went through the food across its width
  };
  struct Pour {
    double tilt_reached_deg = 0;      ///< the source's largest tilt
    std::optional<double> onset_deg;  ///< the tilt at which the liquid began to flow
  };
  std::optional<Cut> cut;
  std::optional<CutOutcome> cut_outcome;  ///< measured in the world at the end
  std::optional<Pour> pour;
  std::optional<PourOutcome> pour_outcome;  ///< measured in the world at the end
  std::vector<std::string> detected;        ///< detecting: what was seen
  /// {"ok", and the fields of the parts that are set: "slices_planned", ...}
  nlohmann::json to_json() const;
};

/// What happened, judged from the world after the episode has ended and settled.
struct Outcome {
  bool success = false;
  std::string failure;                   ///< failure name, "" on success
  std::string detail;                    ///< the failure's message
  std::optional<ResolvedAction> action;  ///< the alternative carried out (or tried last)
  int alternatives_tried = 0;
  int retries = 0;      ///< recoveries: further alternatives, repeated detections
  Checks checks;        ///< the action's own criteria
  double sim_time = 0;  ///< simulated seconds from start to end
  std::vector<ObjectState> world_start, world_end;  ///< every object before and after
  std::vector<Violation> violations;                ///< whole-world rules the end breaks
  /// False after a dry run: the world at the end is not physical, so the verdict was not taken
  /// (success then says only that every step was carried out).
  bool judged = true;
  /// {"action", "object", "tool", "arm", "side", "success", "failure", "slices_planned", ...,
  /// "violations": [...], "world": {"start": [...], "end": [...]}} (docs/formats.md); with
  /// "judged": false after a dry run.
  nlohmann::json to_json() const;
};

/// Projection ("what if"): the plan's own motions of an alternative tried in a copy of a world
/// (docs/plans.md), which never changes the world it was made from.
class Projection {
 public:
  /// Copies `live`'s state; what is tried later never touches `live`.
  explicit Projection(const World& live);
  /// The alternative's motions can be made from its base pose at this torso height: IK for
  /// every pose, straight legs without joint jumps, no collision its phases forbid.
  bool reachable(const ResolvedAction& a, double torso);
  /// The robot's base and torso collide with nothing at this base pose.
  bool base_fits(const Pose& map_T_base);
  /// The head camera, pointed at each, sees the alternative's object and its tool (unless
  /// held) as detection must (World::detect), from its base at this torso height, arms parked.
  bool sees(const ResolvedAction& a, double torso);
  /// The same for `objects` (names; empty ones and held objects are skipped) from `map_T_base`.
  bool sees(const Pose& map_T_base, double torso, const std::vector<std::string>& objects);

 private:
  /// The scratch world with the robot as it started, its base at `map_T_base`.
  World& stand_at(const Pose& map_T_base);
  RobotState start_;
  World scratch_;
  BodyIk ik_;
};

/// Where to stand for an action: a base pose and torso height from which its alternative's
/// every pose is reachable (docs/plans.md, "Choosing where to stand").
struct Placement {
  Pose base;
  double torso = 0;
  /// resolved as the robot will stand once it has moved to `base`, the reachable one first
  std::vector<ResolvedAction> alternatives;
};

/// The placement for `action` (validated) in the robot's world as it is: the current base, the
/// poses 0.1 and 0.2 m around it and those facing the action's work, each torso height, tried
/// in a projection; the robot does not move. Of the places that reach every pose, the first from
/// which the camera sees what the plan detects (Projection::sees) is taken, else the first
/// (within 100 more probes). Logs the chosen one (event "placement", with "sees").
/// @throws Failure object-unreachable (or the resolution's failure when nothing resolves).
Placement choose_placement(const Designator& action, RobotInterface& robot, EpisodeLog& log,
                           const PerformOptions& options = {});
/// The same for motions given in the map (a push of the food): every place tries them as they
/// are, standing there.
Placement choose_placement(const ResolvedAction& motions, RobotInterface& robot, EpisodeLog& log,
                           const PerformOptions& options = {});

/// Resolves and executes `action` with the robot. Never throws Failure: failures end in the
/// outcome (and the log). @throws InputError for an invalid designator.
Outcome perform(const Designator& action, RobotInterface& robot, EpisodeLog& log,
                const PerformOptions& options = {});

}  // namespace cutpour
