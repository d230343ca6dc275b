// `cutpour bench ik`, `resolve`, `render`, `pour` and `place`: benchmarks print JSON
// numbers; speed targets are checked from them.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/report/world_drawing.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "cutpour/world/world_model.hpp"
#include "ik_bench.hpp"
#include "kitchen_pour_bench.hpp"
#include "placement_bench.hpp"
#include "render_bench.hpp"
#include "resolve_bench.hpp"
#include "run_context.hpp"

namespace cutpour::cli {
namespace {

/// A benchmark's result as --json prints it (the numbers speed targets are checked from), with
/// where, how and when it ran (`run`).
int print_json(nlohmann::json result) {
  result["run"] = bench::run_context();
  std::cout << result.dump(2) << "\n";
  return 0;
}

int print_ik_bench(const Globals& g, const bench::IkBenchOptions& options, bool json) {
  const RobotModel model =
      RobotModel::from_urdf_file(RobotConfig::from_yaml_file(g.robot_path).urdf);
  const nlohmann::json r = bench::run_ik_bench(model, options);
  if (json) return print_json(r);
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

int print_resolve_bench(const Globals& g, bench::ResolveBenchOptions options, bool json) {
  options.robot = g.robot_path;
  const nlohmann::json r = bench::run_resolve_bench(options);
  if (json) return print_json(r);
  std::cout << fmt::format(
      "resolve benchmark, bread cutting at the sink, {} samples, {} alternatives\n"
      "  median {:.1f} us  mean {:.1f} us  p95 {:.1f} us\n",
      r["samples"].get<int>(), r["alternatives"].get<int>(), r["median_us"].get<double>(),
      r["mean_us"].get<double>(), r["p95_us"].get<double>());
  return 0;
}

int print_placement_bench(const Globals& g, bench::PlacementBenchOptions options, bool json) {
  options.robot = g.robot_path;
  const nlohmann::json r = bench::run_placement_bench(options);
  if (json) return print_json(r);
  std::cout << fmt::format(
      "placement benchmark, the demo's {} placements\n"
      "  median {:.1f} ms  mean {:.1f} ms  p95 {:.1f} ms  max {:.1f} ms  failed {}\n",
      r["placements"].get<int>(), r["median_ms"].get<double>(), r["mean_ms"].get<double>(),
      r["p95_ms"].get<double>(), r["max_ms"].get<double>(), r["failed"].get<int>());
  return 0;
}

int print_pour_bench(const Globals& g, bench::KitchenPourBenchOptions options, bool json) {
  options.robot = g.robot_path;
  const nlohmann::json r = bench::run_kitchen_pour_bench(options);
  if (json) return print_json(r);
  std::cout << "pour benchmark, the cup at the sink (pour-cup-sink-front), one thread\n";
  for (const nlohmann::json& run : r["runs"])
    std::cout << fmt::format(
        "  {:5} particles: {:5.1f}x real time (best {:.1f}, CPU {:.1f}), poured {:.3f}, spilled "
        "{:.3f}, onset {} deg (ideal {:.1f}), {}\n",
        run["particles"].get<int>(), run["real_time_factor"].get<double>(),
        run["best_real_time_factor"].get<double>(), run["cpu_real_time_factor"].get<double>(),
        run["poured_fraction"].get<double>(), run["spilled_fraction"].get<double>(),
        run["onset_angle_deg"].is_null() ? std::string("-") : run["onset_angle_deg"].dump(),
        run["ideal_onset_angle_deg"].get<double>(),
        run["success"].get<bool>() ? "success" : "FAILED");
  return 0;
}

int print_render_bench(const Globals& g, bench::RenderBenchOptions options, const std::string& size,
                       bool json) {
  std::tie(options.width, options.height) = parse_image_size(size);
  options.robot = g.robot_path;
  const nlohmann::json r = bench::run_render_bench(options);
  if (json) return print_json(r);
  std::cout << fmt::format(
      "render benchmark, {} frames of {} at {} x {}, {} drawables, LP_NUM_THREADS={}\n"
      "  wall median {:.1f} ms  p95 {:.1f} ms   CPU median {:.1f} ms   PNG median {:.1f} ms\n",
      r["frames"].get<int>(), r["setup"].get<std::string>(), r["width"].get<int>(),
      r["height"].get<int>(), r["drawables"].get<int>(), r["lp_num_threads"].get<std::string>(),
      r["wall_ms"]["median"].get<double>(), r["wall_ms"]["p95"].get<double>(),
      r["cpu_ms"]["median"].get<double>(), r["png_ms"]["median"].get<double>());
  return 0;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("bench", "benchmarks that print numbers (JSON with --json)");
  sub->require_subcommand(1);
  CLI::App* ik =
      sub->add_subcommand("ik", "analytic IK against KDL on the same poses (TRAC-IK method)");
  auto options = std::make_shared<bench::IkBenchOptions>();
  auto json = std::make_shared<bool>(false);
  auto no_kdl = std::make_shared<bool>(false);
  ik->add_option("--samples", options->samples, "number of random poses")->capture_default_str();
  ik->add_option("--seed", options->seed, "random seed")->check(kSeed)->capture_default_str();
  ik->add_flag("--no-kdl", *no_kdl, "skip the KDL baseline");
  ik->add_flag("--json", *json, "print JSON");
  CLI::App* res = sub->add_subcommand(
      "resolve", "resolving the bread cutting designator at the sink, trajectories included");
  auto resolve_options = std::make_shared<bench::ResolveBenchOptions>();
  res->add_option("--samples", resolve_options->samples, "number of resolves")
      ->capture_default_str();
  res->add_flag("--json", *json, "print JSON");
  CLI::App* ren = sub->add_subcommand(
      "render", "rendering frames of a real episode (the bread cut at the sink) on one core");
  auto render_options = std::make_shared<bench::RenderBenchOptions>();
  auto render_size = std::make_shared<std::string>("640x480");
  ren->add_option("--frames", render_options->frames, "timed frames")->capture_default_str();
  ren->add_option("--size", *render_size, "image size WIDTHxHEIGHT")->capture_default_str();
  ren->add_option("--setup", render_options->setup, "a demo setup")->capture_default_str();
  ren->add_flag("--json", *json, "print JSON");
  CLI::App* pour = sub->add_subcommand(
      "pour", "the demo's cup pour at the sink with the robot, 300 and 1000 particles");
  auto pour_options = std::make_shared<bench::KitchenPourBenchOptions>();
  pour->add_option("--particles", pour_options->particles, "particle counts")
      ->capture_default_str();
  pour->add_option("--repeat", pour_options->repeat, "runs per particle count (median reported)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  pour->add_flag("--json", *json, "print JSON");
  CLI::App* place = sub->add_subcommand(
      "place", "choosing where to stand (base and torso) for every setup of the demo");
  auto place_options = std::make_shared<bench::PlacementBenchOptions>();
  place->add_option("--repeat", place_options->repeat, "placements per setup")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  place->add_flag("--json", *json, "print JSON");
  return [=](const Globals& g) {
    if (place->parsed()) return print_placement_bench(g, *place_options, *json);
    if (pour->parsed()) return print_pour_bench(g, *pour_options, *json);
    if (res->parsed()) return print_resolve_bench(g, *resolve_options, *json);
    if (ren->parsed()) return print_render_bench(g, *render_options, *render_size, *json);
    if (ik->parsed()) {
      options->run_kdl = !*no_kdl;
      return print_ik_bench(g, *options, *json);
    }
    return 2;
  };
});

}  // namespace
}  // namespace cutpour::cli
