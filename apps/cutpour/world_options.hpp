#pragma once
// The options every world-using command shares: --scene, --knowledge, --kitchen.
#include <memory>

#include "command.hpp"
#include "cutpour/world/world_files.hpp"

namespace cutpour::cli {

/// Adds --scene (required), --knowledge (repeatable) and --kitchen to `sub`.
inline std::shared_ptr<WorldFiles> add_world_options(CLI::App* sub) {
  auto files = std::make_shared<WorldFiles>();
  sub->add_option("--scene", files->scene, "scene file (YAML)")->required();
  sub->add_option("--knowledge", files->model.extra_knowledge,
                  "extra knowledge file adding object types (repeatable, one per --knowledge)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--kitchen", files->model.kitchen, "kitchen file (YAML)")->capture_default_str();
  return files;
}

}  // namespace cutpour::cli
