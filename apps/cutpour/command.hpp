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

/// A seed: digits only (CLI11 would wrap "-5" round into a huge unsigned number).
inline const CLI::Validator kSeed(
    [](std::string& s) {
      return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos
                 ? std::string()
                 : "must be a non-negative integer, got " + s;
    },
    "UINT");

/// Called from a static initialiser in each cmd_*.cpp.
bool register_command(Registration registration);
std::vector<Registration>& registrations();

}  // namespace cutpour::cli
