#pragma once
// Runs the cutpour binary for end-to-end tests and captures its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cutpour::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `cutpour ARGS` (ARGS is shell-quoted by the caller) with stderr captured separately.
inline CliResult run_cli(const std::string& args) {
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / ("cutpour_cli_" + std::to_string(::getpid()) + ".err");
  const std::string cmd = std::string(CUTPOUR_BINARY) + " " + args + " 2>" + err_file.string();
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream s;
  s << in.rdbuf();
  r.err = s.str();
  std::filesystem::remove(err_file);
  return r;
}

/// Number of lines in a text (a trailing newline does not start a new line).
inline int line_count(const std::string& s) {
  int lines = 0;
  for (char c : s) lines += c == '\n';
  return lines + (!s.empty() && s.back() != '\n');
}

}  // namespace cutpour::testing
