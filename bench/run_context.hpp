#pragma once
/// Where, how and when a benchmark ran, printed with its numbers (`"run"` in every benchmark's
/// JSON) so that results from different machines, builds and days are told apart.
#include <nlohmann/json.hpp>

namespace cutpour::bench {

/// {"machine": {"cpu", "cpus", "kernel"}, "build": {"type", "compiler"}, "date"}: the CPU's model
/// name (/proc/cpuinfo), the logical CPUs this process may use, the kernel's release (uname),
/// the CMake build type and the compiler this was built with, and the UTC time now (ISO 8601).
nlohmann::json run_context();

}  // namespace cutpour::bench
