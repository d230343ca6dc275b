// `cutpour demo [--out DIR] [--json] [--only NAME]... [--setups FILE] [--render DIR] [--jobs J]`:
// the thesis' twelve configurations (chapter 6) extended to 24 setups: every setup of
// data/demo/setups.yaml in a fresh world, in J worker processes; a table, report.json and
// index.html; key frames of every setup with --render.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/faults.hpp"
#include "cutpour/report/demo.hpp"
#include "cutpour/report/pictures.hpp"
#include "cutpour/report/report_page.hpp"
#include "cutpour/text_file.hpp"
#include "workers.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

struct DemoOptions {
  std::string setups = data_dir() + "/demo/setups.yaml";
  std::string out_dir, render_dir, faults, plans;
  std::vector<std::string> only;
  bool json = false;
  int jobs = 2;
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
  const auto start = std::chrono::steady_clock::now();
  const std::vector<DemoSetup> setups = select_demo_setups(load_demo_setups(o.setups), o.only);
  const FaultSettings faults = read_faults(o.faults);
  const PerformOptions options = read_plans(o.plans);
  ModelFiles files = default_model_files();
  files.robot = g.robot_path;
  const WorldModelPtr model = WorldModel::load(files);  // parsed once for every setup
  if (!o.out_dir.empty()) make_directory(o.out_dir, "--out ");
  const int jobs = std::max(1, std::min(o.jobs, static_cast<int>(setups.size())));
  std::optional<Renderer> renderer;  // one per worker, made on its first setup
  // Each setup in a fresh world, in a worker: its record, its figures and their drawing time.
  const std::vector<nlohmann::json> done =
      run_in_workers(static_cast<int>(setups.size()), jobs, "demo", [&](int k) {
        const DemoResult result = run_setup(setups[k], o.out_dir, model, faults, options);
        nlohmann::json figures = nlohmann::json::array();
        double render_s = 0;
        if (!o.render_dir.empty()) {
          const auto drawn = std::chrono::steady_clock::now();
          if (!renderer) renderer.emplace();
          for (const PageFigure& f : render_setup(*renderer, *model, result, o))
            figures.push_back({{"src", f.src}, {"caption", f.caption}});
          render_s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - drawn).count();
        }
        return nlohmann::json{
            {"result", result.to_json()}, {"figures", figures}, {"render_s", render_s}};
      });
  if (!o.json)
    std::cout << fmt::format("{:28} {:7} {:32} {:5} {:5} {:>6} {:>7} {:>8} {:>7}\n", "setup",
                             "success", "failure", "arm", "side", "slices", "retries", "sim s",
                             "wall s");
  std::vector<nlohmann::json> results;
  std::map<std::string, std::vector<PageFigure>> figures;
  double render_s = 0;
  for (const nlohmann::json& d : done) {
    results.push_back(d["result"]);
    if (!o.json) print_row(results.back());
    for (const nlohmann::json& f : d["figures"])
      figures[results.back()["name"]].push_back({f["src"], f["caption"]});
    render_s += d["render_s"].get<double>();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json report = demo_report(results, wall, jobs);
  if (!o.out_dir.empty()) {
    write_report(o.out_dir, report);
    write_demo_page(o.out_dir + "/index.html", report, figures);
  }
  const nlohmann::json& summary = report["summary"];
  if (o.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << fmt::format(
        "{} of {} setups succeeded; {:.1f} s simulated in {:.2f} s wall ({:.0f}x real time; "
        "{} processes, the setups {:.2f} s together)\n",
        summary["succeeded"].get<int>(), summary["setups"].get<int>(),
        summary["sim_time_s"].get<double>(), summary["wall_time_s"].get<double>(),
        summary["real_time_factor"].get<double>(), summary["jobs"].get<int>(),
        summary["setups_wall_time_s"].get<double>());
    if (!o.render_dir.empty())
      std::cout << fmt::format("key frames of {} setups in {}/ in {:.2f} s (the workers' time)\n",
                               results.size(), o.render_dir, render_s);
  }
  if (summary["failed"].empty()) return 0;
  std::vector<std::string> failed = summary["failed"];
  std::cerr << fmt::format("cutpour: failed: {} setup(s): {}\n", failed.size(),
                           fmt::join(failed, ", "));
  return 1;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("demo",
                           "every setup (data/demo/setups.yaml: 24, extending the twelve "
                           "configurations of the thesis' chapter 6), a table and a report");
  auto o = std::make_shared<DemoOptions>();
  sub->add_option("--out", o->out_dir,
                  "directory for report.json, index.html and <setup>/episode.jsonl");
  sub->add_option("--render", o->render_dir,
                  "directory for key frames and a contact sheet of every setup (<setup>/*.png)");
  sub->add_option("--only", o->only, "run only the setup of this name (repeatable)");
  sub->add_option("--setups", o->setups, "setups file (YAML)")->capture_default_str();
  sub->add_flag("--json", o->json, "print the report as JSON");
  sub->add_option("--jobs", o->jobs, "worker processes (the setups dealt out among them)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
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
