// `cutpour demo [--out DIR] [--json] [--only NAME]... [--setups FILE] [--render DIR]`: the
// thesis' evaluation (chapter 6), every setup of data/demo/setups.yaml in a fresh world; a table,
// report.json and index.html; key frames of every setup with --render.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/progress.hpp"
#include "cutpour/report/demo.hpp"
#include "cutpour/report/pictures.hpp"
#include "cutpour/report/report_page.hpp"
#include "cutpour/text_file.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

struct DemoOptions {
  std::string setups = data_dir() + "/demo/setups.yaml";
  std::string out_dir, render_dir, faults, plans;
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

/// Key frames of one setup in render_dir/<setup>/, as figures linked from out_dir's page.
std::vector<PageFigure> render_setup(Renderer& renderer, const WorldModel& model,
                                     const DemoResult& result, const DemoOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(o.render_dir) / result.setup.name;
  std::vector<PageFigure> figures;
  for (const KeyFrame& k : write_key_frames(renderer, model, result.episode, dir))
    figures.push_back(
        {fs::relative(dir / k.file, o.out_dir.empty() ? "." : o.out_dir).generic_string(),
         k.caption()});
  return figures;
}

void write_report(const std::string& out_dir, const nlohmann::json& report) {
  const std::string path = out_dir + "/report.json";
  make_directory(out_dir, "--out ");
  std::ofstream out(path);
  if (!(out << report.dump(2) << "\n"))
    throw InputError(fmt::format("{}: cannot write the report", path));
}

int run_demo(const Globals& g, const DemoOptions& o) {
  const std::vector<DemoSetup> setups = select_demo_setups(load_demo_setups(o.setups), o.only);
  const FaultSettings faults = read_faults(o.faults);
  const PerformOptions options = read_plans(o.plans);
  if (!o.json)
    std::cout << fmt::format("{:28} {:7} {:32} {:5} {:5} {:>6} {:>7} {:>8} {:>7}\n", "setup",
                             "success", "failure", "arm", "side", "slices", "retries", "sim s",
                             "wall s");
  ModelFiles files = default_model_files();
  files.robot = g.robot_path;
  const WorldModelPtr model = WorldModel::load(files);  // parsed once for every setup
  std::vector<DemoResult> results;
  std::map<std::string, std::vector<PageFigure>> figures;
  std::optional<Renderer> renderer;
  double render_s = 0;
  Progress progress("demo", static_cast<long>(setups.size()));
  for (const DemoSetup& s : setups) {
    progress.update(static_cast<long>(results.size()), s.name);
    results.push_back(run_setup(s, o.out_dir, model, faults, options));
    if (!o.render_dir.empty()) {
      const auto start = std::chrono::steady_clock::now();
      if (!renderer) renderer.emplace();
      figures[s.name] = render_setup(*renderer, *model, results.back(), o);
      render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    results.back().episode = {};  // the frames are drawn: keep only the outcome
    progress.clear();
    if (!o.json) print_row(results.back().to_json());  // as it happens: a setup takes a while
  }
  const nlohmann::json report = demo_report(results);
  if (!o.out_dir.empty()) {
    write_report(o.out_dir, report);
    write_demo_page(o.out_dir + "/index.html", report, figures);
  }
  const nlohmann::json& summary = report["summary"];
  if (o.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << fmt::format(
        "{} of {} setups succeeded; {:.1f} s simulated in {:.2f} s wall ({:.0f}x real time)\n",
        summary["succeeded"].get<int>(), summary["setups"].get<int>(),
        summary["sim_time_s"].get<double>(), summary["wall_time_s"].get<double>(),
        summary["real_time_factor"].get<double>());
    if (!o.render_dir.empty())
      std::cout << fmt::format("key frames of {} setups in {}/ in {:.2f} s wall\n", results.size(),
                               o.render_dir, render_s);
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
  sub->add_option("--out", o->out_dir,
                  "directory for report.json, index.html and <setup>/episode.jsonl");
  sub->add_option("--render", o->render_dir,
                  "directory for key frames and a contact sheet of every setup (<setup>/*.png)");
  sub->add_option("--only", o->only, "run only the setup of this name (repeatable)");
  sub->add_option("--setups", o->setups, "setups file (YAML)")->capture_default_str();
  sub->add_flag("--json", o->json, "print the report as JSON");
  auto faults = add_faults_option(sub);
  auto plans = add_plans_option(sub);
  return [o, faults, plans](const Globals& g) {
    o->faults = *faults;
    o->plans = *plans;
    return run_demo(g, *o);
  };
});

}  // namespace
}  // namespace cutpour::cli
