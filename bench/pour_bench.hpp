#pragma once
/// The scripted cup pour of the fluid (docs/fluid.md): a source cup filled with particles is
/// carried over a target cup standing on a counter box on a floor, tilted about its lip under
/// the flow controller until the goal is reached, tilted back, and the liquid counted.
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/fluid/fluid.hpp"

namespace cutpour::bench {

struct PourScenario {
  int particles = 300;
  double fill = 0.6;        ///< of the source's inner volume
  fluid::Container source;  ///< the cup of the knowledge (0.080 x 0.081 x 0.088, 5 mm walls)
  fluid::Container target;  ///< likewise
  fluid::PourGoal goal = fluid::PourGoal::until_empty();
  /// Builds the goal from the source content (ml) when set: e.g. half of it.
  double goal_fraction_of_content = 0;
  /// Target capacity in ml for an UntilFull goal (0: 80 % of its inner volume).
  double target_capacity_ml = 0;
  double beyond_lip = 0.03;      ///< m from the source's lip to the target's centre, horizontally
  double lip_over_rim = 0.021;   ///< m from the target's rim up to the source's lip
  double carry_distance = 0.25;  ///< m the source travels (and 0.1 m down) to its pour pose
  double carry_time = 1.0;       ///< s
  double settle_time = 1.0;      ///< s to settle the filled source before carrying
  double hold_time = 1.0;        ///< s after tilting back, for the liquid in flight to land
  double max_pour_time = 15;     ///< s the controller may take
  double frame = 1.0 / 60;       ///< s per fluid step and control step
  /// rad before the ideal onset at which the controller's approach slows to control.slow_rate
  /// (sets control.slow_from; negative: control.slow_from as given).
  double slow_before_ideal = 5 * 3.14159265358979323846 / 180;
  fluid::FluidParams params;
  fluid::FlowControllerParams control;
};

struct PourOutcome {
  double initial_ml = 0;
  double goal_ml = 0;         ///< the controller's goal in ml (0 for UntilEmpty)
  double left_source_ml = 0;  ///< initial - in the source at the end
  double in_target_ml = 0;
  double in_source_ml = 0;
  double elsewhere_ml = 0;  ///< spilled (nothing is in flight after the hold)
  /// rad at which the first particle that left the source for good crossed its rim plane (its
  /// centre left the cavity, no tolerance, and was not back in it at the end), the first of 1 %
  /// of the particles that left within 5 degrees (fluid::pour_onset: not an isolated stray);
  /// -1 never.
  double onset_angle = -1;
  /// rad at which 1 % of the liquid had left the source (count() with its 1 mm tolerance, the
  /// definition of the first measurements); -1 never.
  double onset_1pct_angle = -1;
  double ideal_onset_angle = 0;  ///< rad
  /// rad at which the particles' centres can first reach the rim when the surface is the ideal
  /// one (fluid::particle_onset_angle: the particle size's share of the lag)
  double particle_onset_angle = 0;
  double max_tilt = 0;  ///< rad reached
  bool controller_done = false;
  double sim_time = 0;   ///< s simulated, filling included
  double wall_time = 0;  ///< s of wall clock (steady clock, one thread)
  double cpu_time = 0;   ///< s of this process's CPU time (std::clock)
  int particles = 0;
};

/// Runs the scenario. @throws InputError for bad values.
PourOutcome run_pour(const PourScenario& scenario);

/// The default scenario (until empty) for each particle count: {"runs": [{"particles",
/// "real_time_factor" (wall clock), "cpu_real_time_factor" (process CPU time), "poured_fraction",
/// "spilled_fraction", "left_fraction", "onset_angle_deg", "onset_1pct_angle_deg",
/// "ideal_onset_angle_deg", "particle_onset_angle_deg", "sim_time_s", "wall_time_s"}, ...]};
/// fractions of the initial liquid, poured = in the target, left = what left the source; angles
/// as in PourOutcome.
nlohmann::json pour_benchmark(const std::vector<int>& particle_counts);

}  // namespace cutpour::bench
