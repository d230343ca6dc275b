#include "workers.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/progress.hpp"

namespace cutpour::cli {
namespace {

constexpr int kInputErrorExit = 2;  // a worker's exit code for an InputError

/// A new private directory under the system's temporary directory.
std::string temporary_directory() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "cutpour-workers-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error(fmt::format("cannot create a directory like {}", pattern));
  return pattern;
}

long lines_in(const std::string& path) {
  std::ifstream in(path);
  return std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
}

}  // namespace

std::vector<nlohmann::json> run_in_workers(int count, int jobs, const std::string& label,
                                           const std::function<nlohmann::json(int)>& task) {
  jobs = std::max(1, std::min(jobs, count));
  const std::string dir = temporary_directory();
  std::vector<pid_t> workers;
  std::vector<std::string> parts;
  for (int w = 0; w < jobs; ++w) {
    parts.push_back(fmt::format("{}/worker-{}.jsonl", dir, w));
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(fmt::format("{}: fork failed", label));
    if (pid == 0) {
      int code = 0;
      try {
        std::ofstream out(parts.back());
        for (int k = w; k < count; k += jobs) out << task(k).dump() << "\n" << std::flush;
      } catch (const std::exception& e) {
        code = dynamic_cast<const InputError*>(&e) != nullptr ? kInputErrorExit : 3;
        std::ofstream(parts.back() + ".error") << e.what();
      }
      std::_Exit(code);
    }
    workers.push_back(pid);
  }
  Progress progress(label, count);
  const auto done = [&] {
    long n = 0;
    for (const std::string& p : parts) n += lines_in(p);
    return n;
  };
  size_t running = workers.size();
  std::vector<int> exit_codes(workers.size(), 0);
  while (running > 0) {
    for (size_t w = 0; w < workers.size(); ++w) {
      int status = 0;
      if (workers[w] == 0 || waitpid(workers[w], &status, WNOHANG) != workers[w]) continue;
      exit_codes[w] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      workers[w] = 0;
      --running;
    }
    progress.update(done());
    if (running > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  progress.clear();
  // The first failed worker's error, as it was thrown: bad input stays bad input (exit 2).
  for (int w = 0; w < jobs; ++w) {
    if (exit_codes[w] == 0) continue;
    std::ifstream in(parts[w] + ".error");
    const std::string what{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::filesystem::remove_all(dir);
    if (exit_codes[w] == kInputErrorExit) throw InputError(what);
    throw std::runtime_error(fmt::format("{} worker {} (exit {}): {}", label, w, exit_codes[w],
                                         what.empty() ? "no message" : what));
  }
  bool failed = false;
  std::vector<nlohmann::json> records(static_cast<size_t>(count));
  for (int w = 0; w < jobs && !failed; ++w) {
    std::ifstream in(parts[w]);
    std::string line;
    for (int k = w; k < count && !failed; k += jobs) {
      failed = !std::getline(in, line);
      if (!failed) records[k] = nlohmann::json::parse(line, nullptr, false);
      failed = failed || records[k].is_discarded();
    }
  }
  std::filesystem::remove_all(dir);
  if (failed) throw std::runtime_error(label + ": a worker's records are incomplete");
  return records;
}

}  // namespace cutpour::cli
