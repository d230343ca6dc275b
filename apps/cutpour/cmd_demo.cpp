// `cutpour demo [--out DIR] [--json] [--only NAME]... [--setups FILE]`: the thesis' evaluation
// (chapter 6), every setup of data/demo/setups.yaml in a fresh world; a table and report.json.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/report/demo.hpp"

namespace cutpour::cli {
namespace {

struct DemoOptions {
  std::string setups = data_dir() + "/demo/setups.yaml";
  std::string out_dir;
  std::vector<std::string> only;
  bool json = false;
};

/// A JSON value as a table cell: strings bare, null as "-".
std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  return v.is_string() ? v.get<std::string>() : v.dump();
}

void print_row(const nlohmann::json& r) {
  std::cout << fmt::format("{:28} {:7} {:32} {:5} {:5} {:>6} {:>7} {:>8.1f} {:>7.2f}\n",
                           r["name"].get<std::string>(), r["success"] ? "yes" : "NO",
                           cell(r["failure"]), cell(r["arm"]), cell(r["side"]),
                           cell(r["slices_planned"]), r["retries"].get<int>(),
                           r["sim_time_s"].get<double>(), r["wall_time_s"].get<double>());
}

void write_report(const std::string& out_dir, const nlohmann::json& report) {
  const std::string path = out_dir + "/report.json";
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);  // a failure shows when writing
  std::ofstream out(path);
  if (!(out << report.dump(2) << "\n"))
    throw InputError(fmt::format("{}: cannot write the report", path));
}

int run_demo(const Globals& g, const DemoOptions& o) {
  const std::vector<DemoSetup> setups = select_demo_setups(load_demo_setups(o.setups), o.only);
  if (!o.json)
    std::cout << fmt::format("{:28} {:7} {:32} {:5} {:5} {:>6} {:>7} {:>8} {:>7}\n", "setup",
                             "success", "failure", "arm", "side", "slices", "retries", "sim s",
                             "wall s");
  ModelFiles files = default_model_files();
  files.robot = g.robot_path;
  const WorldModelPtr model = WorldModel::load(files);  // parsed once for every setup
  std::vector<DemoResult> results;
  for (const DemoSetup& s : setups) {
    results.push_back(run_setup(s, o.out_dir, model));
    if (!o.json) print_row(results.back().to_json());  // as it happens: a setup takes a while
  }
  const nlohmann::json report = demo_report(results);
  if (!o.out_dir.empty()) write_report(o.out_dir, report);
  const nlohmann::json& summary = report["summary"];
  if (o.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << fmt::format(
        "{} of {} setups succeeded; {:.1f} s simulated in {:.2f} s wall ({:.0f}x real time)\n",
        summary["succeeded"].get<int>(), summary["setups"].get<int>(),
        summary["sim_time_s"].get<double>(), summary["wall_time_s"].get<double>(),
        summary["real_time_factor"].get<double>());
  }
  if (summary["failed"].empty()) return 0;
  std::vector<std::string> failed = summary["failed"];
  std::cerr << fmt::format("cutpour: failed: {} setup(s): {}\n", failed.size(),
                           fmt::join(failed, ", "));
  return 1;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("demo",
                           "the thesis' evaluation (chapter 6): every setup, a table and a report");
  auto o = std::make_shared<DemoOptions>();
  sub->add_option("--out", o->out_dir, "directory for report.json and <setup>/episode.jsonl");
  sub->add_option("--only", o->only, "run only the setup of this name (repeatable)");
  sub->add_option("--setups", o->setups, "setups file (YAML)")->capture_default_str();
  sub->add_flag("--json", o->json, "print the report as JSON");
  return [o](const Globals& g) { return run_demo(g, *o); };
});

}  // namespace
}  // namespace cutpour::cli
