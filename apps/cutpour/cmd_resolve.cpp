// `cutpour resolve --scene FILE DESIGNATOR [--json] [--all]`: the fully specified action(s).
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/designators/parse.hpp"
#include "cutpour/reasoning/reasoning.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

void print_text(const ResolvedAction& a, int index) {
  const nlohmann::json j = a.to_json(false);
  std::cout << fmt::format("alternative {}: {}\n", index + 1, j["type"].get<std::string>());
  for (const auto& [key, value] : j.items())
    if (key != "segments" && key != "type" && !value.is_null())
      std::cout << fmt::format("  {:16} {}\n", key, value.dump());
  for (const TrajectorySegment& s : a.segments)
    std::cout << fmt::format("  segment {:16} {:5} arm, {} pose{}\n", s.label, arm_name(s.arm),
                             s.poses.size(), s.poses.size() == 1 ? "" : "s");
  for (const auto& [key, why] : a.explanations)
    std::cout << fmt::format("  why {:12} {}\n", key, why);
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("resolve", "infer everything a designator leaves out, in a scene");
  auto files = add_world_options(sub);
  auto text = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto all = std::make_shared<bool>(false);
  sub->add_option("designator", *text, "action designator, S-expression or JSON")->required();
  sub->add_flag("--json", *json, "print JSON");
  sub->add_flag("--all", *all, "print every alternative, not only the first");
  return [=](const Globals& g) {
    const Designator d = parse_designator(*text);  // syntax errors before any file is read
    files->model.robot = g.robot_path;
    const World world = load_world(*files);
    const std::vector<ResolvedAction> alternatives = resolve(d, world);
    if (*json) {
      nlohmann::json out;
      if (*all) {
        out["alternatives"] = nlohmann::json::array();
        for (const ResolvedAction& a : alternatives)
          out["alternatives"].push_back(
              {{"action", a.to_json()}, {"explanations", a.explanations}});
      } else {
        out = {{"action", alternatives.front().to_json()},
               {"explanations", alternatives.front().explanations},
               {"alternatives", alternatives.size()}};
      }
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    for (size_t i = 0; i < (*all ? alternatives.size() : 1); ++i)
      print_text(alternatives[i], static_cast<int>(i));
    if (!*all)
      std::cout << fmt::format("({} alternatives; --all prints them)\n", alternatives.size());
    return 0;
  };
});

}  // namespace
}  // namespace cutpour::cli
