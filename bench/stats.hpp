#pragma once
/// The benchmarks' timing and statistics, in one place: a steady-clock stopwatch and the summary
/// of a sample (median, mean, 95th percentile, maximum) that their JSON records report.
#include <algorithm>
#include <chrono>
#include <numeric>
#include <vector>

namespace cutpour::bench {

/// Elapsed steady-clock time since construction or the last restart().
class Stopwatch {
 public:
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double us() const { return seconds() * 1e6; }
  double ms() const { return seconds() * 1e3; }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct Summary {
  double median = 0, mean = 0, p95 = 0, max = 0;
};

/// The summary of `v` (the median of an even count is the mean of the middle two); all zero
/// when `v` is empty.
inline Summary summarize(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return {n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2,
          std::accumulate(v.begin(), v.end(), 0.0) / n, v[std::min(n - 1, n * 95 / 100)], v.back()};
}

}  // namespace cutpour::bench
