#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself here at static
// initialisation: it adds its CLI11 subcommand and returns the function that runs it.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace cutpour::cli {

/// Options every command sees.
struct Globals {
  std::string robot_path;
};

/// Runs a parsed subcommand and returns the process exit code; throws InputError / Failure.
using Runner = std::function<int(const Globals&)>;
/// Adds a subcommand to `app` and returns its runner.
using Registration = std::function<Runner(CLI::App& app, CLI::App*& subcommand)>;

/// Called from a static initialiser in each cmd_*.cpp.
bool register_command(Registration registration);
std::vector<Registration>& registrations();

}  // namespace cutpour::cli
