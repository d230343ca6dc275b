#include "run_context.hpp"

#include <sched.h>
#include <sys/utsname.h>

#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#ifndef CUTPOUR_BUILD_TYPE
#define CUTPOUR_BUILD_TYPE "unknown"
#endif

namespace cutpour::bench {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  const std::string key = "model name";
  for (std::string line; std::getline(in, line);)
    if (line.compare(0, key.size(), key) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

/// The CPUs the scheduler lets this process use (a container's limit), else the machine's.
int usable_cpus() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return CPU_COUNT(&set);
  return static_cast<int>(std::thread::hardware_concurrency());
}

std::string kernel() {
  utsname u{};
  return uname(&u) == 0 ? std::string(u.sysname) + " " + u.release : "unknown";
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string compiler() {
#if defined(__clang__)
  return "clang " __clang_version__;
#elif defined(__GNUC__)
  return "gcc " __VERSION__;
#else
  return "unknown";
#endif
}

}  // namespace

nlohmann::json run_context() {
  return {{"machine", {{"cpu", cpu_model()}, {"cpus", usable_cpus()}, {"kernel", kernel()}}},
          {"build", {{"type", CUTPOUR_BUILD_TYPE}, {"compiler", compiler()}}},
          {"date", utc_now()}};
}

}  // namespace cutpour::bench
