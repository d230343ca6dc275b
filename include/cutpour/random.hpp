#pragma once
/// splitmix64 (Steele, Lea and Flood 2014): a small random generator whose stream is the same on
/// every platform and compiler (no std distributions), for campaigns and injected faults.
#include <cstdint>

namespace cutpour {

/// The output of splitmix64 for the state `x`: x advanced by one step and mixed.
std::uint64_t splitmix64(std::uint64_t x);

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state = 0) : state_(state) {}
  std::uint64_t next();
  double uniform();                      ///< in [0, 1), 53 bits
  double uniform(double lo, double hi);  ///< in [lo, hi)
  int pick(int n);                       ///< in [0, n), for n >= 1
  double normal();                       ///< standard normal (Box-Muller, two draws)

 private:
  std::uint64_t state_;
};

}  // namespace cutpour
