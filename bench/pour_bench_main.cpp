// Prints the pour benchmark's JSON (docs/fluid.md): cutpour_pour_bench [particles...]
#include <cstdio>
#include <exception>
#include <string>

#include "cutpour/errors.hpp"
#include "pour_bench.hpp"
#include "run_context.hpp"

int main(int argc, char** argv) {
  std::vector<int> counts;
  try {
    for (int i = 1; i < argc; ++i) {
      size_t used = 0;
      const int n = std::stoi(argv[i], &used);
      if (used != std::string(argv[i]).size() || n < 1 || n > 100000)
        throw cutpour::InputError(std::string("particle count '") + argv[i] + "'");
      counts.push_back(n);
    }
    if (counts.empty()) counts = {300, 1000};
    nlohmann::json result = cutpour::bench::pour_benchmark(counts);
    result["run"] = cutpour::bench::run_context();
    std::printf("%s\n", result.dump(2).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cutpour_pour_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
