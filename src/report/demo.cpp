#include "cutpour/report/demo.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/designators/schema.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/text_file.hpp"
#include "cutpour/world/world_files.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {
namespace {

/// The field `key` of a setup entry; a missing one is reported at the entry's line.
std::string field(const YamlInput& in, const YAML::Node& entry, const char* key) {
  return in.string(in.required(entry, key, "setup"), key);
}

/// `value` rounded to `decimals` decimal places (printed without float noise).
double round_to(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

DemoSetup read_setup(const YamlInput& in, const YAML::Node& entry, const std::string& data_root) {
  in.require_map(entry, "setup", {"name", "location", "scene", "designator"});
  const std::string name = field(in, entry, "name");
  const std::string location = field(in, entry, "location");
  if (location != "island" && location != "sink")
    in.fail(entry["location"], fmt::format("location must be island or sink, got '{}'", location));
  const std::string scene = (std::filesystem::path(data_root) / field(in, entry, "scene")).string();
  if (!is_file(scene)) in.fail(entry["scene"], fmt::format("scene file {} does not exist", scene));
  const std::string text = field(in, entry, "designator");
  try {
    return {name, location, scene, validate(parse_designator(text))};
  } catch (const InputError& e) {
    in.fail(entry["designator"], e.what());
  }
}

std::vector<DemoSetup> read_setups(const YamlInput& in, const std::string& data_root) {
  in.require_map(in.root(), "setups file", {"setups"});
  const YAML::Node list = in.root()["setups"];
  if (!list.IsDefined()) in.fail(in.root(), "setups file is missing 'setups'");
  in.require_sequence(list, "setups");
  std::vector<DemoSetup> setups;
  std::set<std::string> names;
  for (const YAML::Node& entry : list) {
    DemoSetup s = read_setup(in, entry, data_root);
    if (!names.insert(s.name).second)
      in.fail(entry["name"], fmt::format("duplicate setup name '{}'", s.name));
    setups.push_back(std::move(s));
  }
  if (setups.empty()) in.fail(list, "setups is empty");
  return setups;
}

}  // namespace

std::vector<DemoSetup> read_demo_setups(const std::string& text, const std::string& source,
                                        const std::string& data_root) {
  return read_setups(YamlInput(text, source), data_root);
}

std::vector<DemoSetup> load_demo_setups(const std::string& path, const std::string& data_root) {
  return read_setups(YamlInput::from_file(path), data_root);
}

std::vector<DemoSetup> select_demo_setups(const std::vector<DemoSetup>& setups,
                                          const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    bool known = false;
    for (const DemoSetup& s : setups) known = known || s.name == name;
    if (!known) throw InputError(fmt::format("--only {}: no setup has this name", name));
  }
  std::vector<DemoSetup> selected;
  for (const DemoSetup& s : setups)
    if (names.empty() || std::find(names.begin(), names.end(), s.name) != names.end())
      selected.push_back(s);
  return selected;
}

nlohmann::json DemoResult::to_json() const {
  nlohmann::json j = outcome.to_json();
  j["name"] = setup.name;
  j["location"] = setup.location;
  j["wall_time_s"] = round_to(wall_time_s, 4);
  return j;
}

DemoResult run_setup(const DemoSetup& setup, const std::string& out_dir, const WorldModelPtr& model,
                     const FaultSettings& faults, const PerformOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  EpisodeLog::Sink sink;
  if (!out_dir.empty())
    sink = file_sink(make_directory(out_dir + "/" + setup.name) + "/episode.jsonl");
  EpisodeLog log(sink);
  World world = load_world(model, setup.scene);
  SimulatedRobot simulated(world, log);
  if (faults.any()) simulated.inject_faults(faults, seed_of(setup.name));
  DemoResult r{setup, perform(setup.designator, simulated, log, options), 0, {}};
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.episode = episode_from_records(log.records(), setup.name + "/episode.jsonl");
  return r;
}

nlohmann::json demo_report(const std::vector<nlohmann::json>& setups, double wall_time_s,
                           int jobs) {
  nlohmann::json failed = nlohmann::json::array();
  double setups_wall = 0, sim = 0;
  for (const nlohmann::json& r : setups) {
    if (!r.at("success").get<bool>()) failed.push_back(r.at("name"));
    setups_wall += r.at("wall_time_s").get<double>();
    sim += r.at("sim_time_s").get<double>();
  }
  const nlohmann::json summary = {
      {"setups", setups.size()},
      {"succeeded", setups.size() - failed.size()},
      {"failed", failed},
      {"jobs", jobs},
      {"wall_time_s", round_to(wall_time_s, 4)},
      {"setups_wall_time_s", round_to(setups_wall, 4)},
      {"sim_time_s", round_to(sim, 3)},
      {"real_time_factor", wall_time_s > 0 ? round_to(sim / wall_time_s, 1) : 0.0}};
  return {{"setups", setups}, {"summary", summary}};
}

}  // namespace cutpour
