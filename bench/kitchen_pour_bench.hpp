#pragma once
/// The pour of `cutpour bench pour`: the demo's cup pour at the sink (pour-cup-sink-front, the
/// bottle left out so that only the source holds liquid) with the robot in the full kitchen, the
/// source filled with about N particles (the liquid's spacing chosen for N), one thread.
/// Everything else as `cutpour perform` runs it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cutpour/paths.hpp"

namespace cutpour::bench {

struct KitchenPourBenchOptions {
  std::vector<int> particles{300, 1000};
  int repeat = 3;  ///< runs per particle count
  std::string robot = default_robot_path();
};

/// {"runs": [{"particles", "real_time_factor", "best_real_time_factor", "cpu_real_time_factor",
/// "repeat", "poured_fraction", "spilled_fraction", "onset_angle_deg", "ideal_onset_angle_deg",
/// "success", "sim_time_s", "wall_time_s", "setup_wall_time_s"}, ...]}: wall_time_s is the pour
/// episode's (of sim_time_s), the median of `repeat` runs (the factor from it; best: from the
/// fastest run; cpu: from the median process CPU time); setup is the filling and settling before;
/// fractions of the liquid in the source at the start; real-time factor = simulated seconds of
/// the whole episode (carrying and putting back included) / wall seconds (steady clock); the
/// onset as the plan measures it (the tilt at which 2 ml had left), the ideal one from the
/// source's fill and cavity. @throws InputError for a count outside [10, 100000].
nlohmann::json run_kitchen_pour_bench(const KitchenPourBenchOptions& options);

}  // namespace cutpour::bench
