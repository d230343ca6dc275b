// cutpour: the command-line program. Thin: parses flags, calls the library, prints results.
// Exit codes: 0 success, 1 the action failed (failure name printed), 2 bad input.
#include <algorithm>
#include <iostream>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"

// OSMesa (render, --render) keeps a few hundred bytes of process-wide driver state until exit:
// not ours to free. LeakSanitizer reads these in sanitizer builds (and says nothing about the
// suppression, so that stderr stays one line); elsewhere they are unused.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0";
}

namespace cutpour::cli {

std::vector<Registration>& registrations() {
  static std::vector<Registration> all;
  return all;
}

bool register_command(Registration registration) {
  registrations().push_back(std::move(registration));
  return true;
}

}  // namespace cutpour::cli

int main(int argc, char** argv) {
  using namespace cutpour;
  CLI::App app{"cutpour: underdetermined cutting and pouring for a simulated PR2"};
  app.require_subcommand(1);
  cli::Globals globals{default_robot_path()};
  app.add_option("--robot", globals.robot_path,
                 "robot file (data/robots/pr2.yaml: its URDF, arms, postures)")
      ->capture_default_str();
  std::vector<std::pair<CLI::App*, cli::Runner>> commands;
  for (const cli::Registration& r : cli::registrations()) {
    CLI::App* sub = nullptr;
    cli::Runner run = r(app, sub);
    commands.emplace_back(sub, std::move(run));
  }
  // The first word that is not a global option names the command: an unknown one is named.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--robot") ++i;
    if (word.starts_with("-")) continue;
    std::vector<std::string> names;
    for (const auto& [sub, run] : commands) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      std::cerr << fmt::format("cutpour: error: unknown command '{}' (commands: {})\n", word,
                               fmt::join(names, ", "));
      return 2;
    }
    break;
  }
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
    for (auto& [sub, run] : commands)
      if (sub && sub->parsed()) return run(globals);
  } catch (const InputError& e) {
    std::cerr << "cutpour: error: " << e.what() << "\n";
    return 2;
  } catch (const Failure& e) {
    std::cerr << "cutpour: failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {  // a bug: say so, never crash silently
    std::cerr << "cutpour: internal error: " << e.what() << "\n";
    return 3;
  }
  std::cerr << "cutpour: error: no command given\n";
  return 2;
}
