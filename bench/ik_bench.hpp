#pragma once
/// The IK benchmark of `cutpour bench ik`: the TRAC-IK method (FACTS.md section 8) on the chain
/// torso_lift_link -> r_wrist_roll_link, cutpour's analytic solver against KDL's
/// ChainIkSolverPos_NR_JL on the same poses, in one run.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "cutpour/robot/robot_model.hpp"

namespace cutpour::bench {

struct IkBenchOptions {
  int samples = 10000;
  std::uint64_t seed = 42;
  double tolerance = 1e-5;
  double timeout_s = 0.005;  ///< per solve, both solvers
  bool run_kdl = true;
};

/// Runs the benchmark and returns the JSON record (samples, tolerance, ours, kdl).
nlohmann::json run_ik_bench(const RobotModel& model, const IkBenchOptions& options);

}  // namespace cutpour::bench
