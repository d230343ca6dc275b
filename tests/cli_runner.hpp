#pragma once
// Runs the cutpour binary for end-to-end tests and captures its exit code and output.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cutpour::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `cutpour ARGS` (ARGS is shell-quoted by the caller) with stderr captured separately.
inline CliResult run_cli(const std::string& args) {
  const std::filesystem::path err_file = std::filesystem::temp_directory_path() /
                                         ("cutpour_cli_" + std::to_string(::getpid()) + ".err");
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

/// `text` single-quoted for the shell.
inline std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// A fresh directory under the system's temporary directory, removed with everything in it
/// when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("cutpour_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// The path of `file` in the directory.
  std::string operator/(const std::string& file) const { return (path_ / file).string(); }
  /// Writes `text` to `file` in the directory and returns its path.
  std::string write(const std::string& file, const std::string& text) const {
    std::ofstream(path_ / file) << text;
    return *this / file;
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

/// The lines of a text file.
inline std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The whole content of a file.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Number of lines in a text (a trailing newline does not start a new line).
inline int line_count(const std::string& s) {
  int lines = 0;
  for (char c : s) lines += c == '\n';
  return lines + (!s.empty() && s.back() != '\n');
}

}  // namespace cutpour::testing
