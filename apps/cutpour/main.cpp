// cutpour: the command-line program. Thin: parses flags, calls the library, prints results.
// Exit codes: 0 success, 1 the action failed (failure name printed), 2 bad input.
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "ik_bench.hpp"

namespace {

using namespace cutpour;

int run_bench_ik(const std::string& robot_path, const bench::IkBenchOptions& options, bool json) {
  const RobotModel model = RobotModel::from_urdf_file(robot_path);
  const nlohmann::json r = bench::run_ik_bench(model, options);
  if (json) {
    std::cout << r.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("IK benchmark, {} samples, chain {}, tolerance {}\n", options.samples,
                           r["chain"].get<std::string>(), options.tolerance);
  for (const char* who : {"ours", "kdl"}) {
    if (!r.contains(who)) continue;
    const auto& s = r[who];
    std::cout << fmt::format("  {:5} success {:.4f}  mean {:9.2f} us  median {:9.2f} us\n", who,
                             s["success_rate"].get<double>(), s["mean_us"].get<double>(),
                             s["median_us"].get<double>());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cutpour: underdetermined cutting and pouring for a simulated PR2"};
  app.require_subcommand(1);
  std::string robot_path = default_robot_path();
  app.add_option("--robot", robot_path, "robot description (URDF)");

  CLI::App* bench = app.add_subcommand("bench", "benchmarks that print numbers");
  bench->require_subcommand(1);
  CLI::App* bench_ik = bench->add_subcommand("ik", "analytic IK against KDL (TRAC-IK method)");
  bench::IkBenchOptions ik_options;
  bool json = false;
  bool no_kdl = false;
  bench_ik->add_option("--samples", ik_options.samples, "number of random poses")->capture_default_str();
  bench_ik->add_option("--seed", ik_options.seed, "random seed")->capture_default_str();
  bench_ik->add_flag("--no-kdl", no_kdl, "skip the KDL baseline");
  bench_ik->add_flag("--json", json, "print JSON");

  CLI::App* demo = app.add_subcommand("demo", "the thesis' evaluation (chapter 6)");
  demo->add_flag("--json", json, "print JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cutpour: error: " << e.what() << "\n";
    return 2;
  }

  try {
    if (*bench_ik) {
      ik_options.run_kdl = !no_kdl;
      return run_bench_ik(robot_path, ik_options, json);
    }
    if (*demo) {
      // Placeholder until the demo issue lands: the IK benchmark is the main job for now.
      std::cout << "cutpour demo: the kitchen demo is not built yet; running the IK benchmark instead.\n";
      ik_options.samples = 2000;
      return run_bench_ik(robot_path, ik_options, json);
    }
  } catch (const InputError& e) {
    std::cerr << "cutpour: error: " << e.what() << "\n";
    return 2;
  } catch (const Failure& e) {
    std::cerr << "cutpour: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
