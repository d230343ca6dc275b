// `cutpour demo`: the thesis' evaluation. Until the demo issue lands it says so and runs the
// IK benchmark (the one piece of the pipeline that exists end to end).
#include <iostream>

#include "command.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "ik_bench.hpp"

namespace cutpour::cli {
namespace {

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("demo", "the thesis' evaluation (chapter 6)");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "print JSON");
  return [=](const Globals& g) {
    std::cerr << "cutpour demo: the kitchen demo is not built yet (issue 5); running the IK benchmark.\n";
    bench::IkBenchOptions options;
    options.samples = 2000;
    const nlohmann::json r = bench::run_ik_bench(RobotModel::from_urdf_file(g.robot_path), options);
    std::cout << r.dump(*json ? 2 : -1) << "\n";
    return 0;
  };
});

}  // namespace
}  // namespace cutpour::cli
