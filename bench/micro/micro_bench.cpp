// Micro benchmarks on Google Benchmark, one per hot path: the closed-form IK, forward
// kinematics, resolving the bread cutting at the sink (what `cutpour bench ik` and `cutpour
// bench resolve` time per call), one step of the liquid resting in a cup and one collision query
// of the robot in the kitchen, with Google Benchmark's repetitions, statistics and
// --benchmark_format=json.
//
//   build/cutpour_micro_bench [--benchmark_filter=Resolve] [--benchmark_repetitions=5]
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/fluid/fluid.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "cutpour/robot/arm_ik.hpp"
#include "cutpour/world/world_files.hpp"
#include "cutpour/world/world_model.hpp"

namespace cutpour {
namespace {

const RobotModel& robot() {
  static const RobotModel model =
      RobotModel::from_urdf_file(RobotConfig::from_yaml_file(default_robot_path()).urdf);
  return model;
}

/// Random reachable targets of the right arm (FK of configurations within limits), as
/// `cutpour bench ik` draws them, and the nominal seed.
struct IkProblem {
  ArmIk ik{robot(), Arm::Right, "r_wrist_roll_link"};
  std::vector<Pose> targets;
  ArmJoints nominal;
  IkProblem() {
    std::mt19937_64 rng(42);
    ArmJoints lo = ik.lower(), hi = ik.upper();
    for (int i = 0; i < 7; ++i) {
      if (!std::isfinite(lo[i])) lo[i] = -M_PI, hi[i] = M_PI;
      nominal[i] = (lo[i] + hi[i]) / 2;
    }
    for (int s = 0; s < 1000; ++s) {
      ArmJoints q;
      for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
      targets.push_back(ik.forward(q));
    }
  }
};

void ArmIkSolve(benchmark::State& state) {
  static const IkProblem p;
  size_t i = 0, solved = 0;
  for (auto _ : state) {
    const auto q = p.ik.solve(p.targets[i++ % p.targets.size()], p.nominal);
    solved += q.has_value();
    benchmark::DoNotOptimize(q);
  }
  state.counters["success_rate"] = double(solved) / state.iterations();
}
BENCHMARK(ArmIkSolve)->Unit(benchmark::kMicrosecond);

void ArmForward(benchmark::State& state) {
  static const IkProblem p;
  for (auto _ : state) benchmark::DoNotOptimize(p.ik.forward(p.nominal));
}
BENCHMARK(ArmForward);

void ResolveBreadCutting(benchmark::State& state) {
  WorldFiles files;
  files.scene = data_dir() + "/scenes/cut-bread-sink.yaml";
  const World world = load_world(files);
  const WorldState snapshot = world.state();
  const WorldView view(world.model(), snapshot);
  const Designator action =
      parse_designator("(an action (type cutting) (object (an object (type bread))))");
  for (auto _ : state) benchmark::DoNotOptimize(resolve(action, view));
}
BENCHMARK(ResolveBreadCutting)->Unit(benchmark::kMicrosecond);

/// One 1/60 s step of `state.range(0)` particles filling 60 % of a cup on a counter (at rest:
/// what every cup costs while a pour goes on elsewhere, issue 36).
void FluidStepInACup(benchmark::State& state) {
  const fluid::Container cup;
  Pose counter = Pose::Identity(), at = Pose::Identity();
  counter.translation() = Vec3(0, 0, 0.425);
  at.translation() = Vec3(0, 0, 0.85 + cup.size.z() / 2);
  const std::vector<fluid::Collider> colliders{fluid::Collider::box(Vec3(0.6, 0.6, 0.85), counter),
                                               fluid::Collider::container(cup, at)};
  fluid::Fluid liquid =
      fluid::fill(cup, at, static_cast<int>(state.range(0)), 0.6, {}, 0.5, {colliders[0]});
  for (auto _ : state) liquid.step(1.0 / 60, colliders);
  state.counters["particles"] = static_cast<double>(liquid.size());
}
BENCHMARK(FluidStepInACup)->Arg(720)->Arg(2000)->Unit(benchmark::kMicrosecond);

/// One collision query of the robot (the right arm and everything) in the kitchen at the sink,
/// the bread, knife and board around it: what every motion step and IK candidate asks.
void CollisionQuery(benchmark::State& state) {
  WorldFiles files;
  files.scene = data_dir() + "/scenes/cut-bread-sink.yaml";
  World world = load_world(files);
  size_t pairs = 0;
  for (auto _ : state)
    pairs += world.check_collisions(CollisionMode::AvoidAll, Arm::Right).pairs.size();
  benchmark::DoNotOptimize(pairs);
}
BENCHMARK(CollisionQuery)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cutpour

BENCHMARK_MAIN();
