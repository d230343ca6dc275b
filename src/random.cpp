#include "cutpour/random.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cutpour {
namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) {
  return mix(x + kGolden);
}

std::uint64_t SplitMix64::next() {
  return mix(state_ += kGolden);
}

double SplitMix64::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double SplitMix64::uniform(double lo, double hi) {
  return lo + (hi - lo) * uniform();
}

int SplitMix64::pick(int n) {
  return static_cast<int>(next() % static_cast<std::uint64_t>(n));
}

double SplitMix64::normal() {
  const double u = std::max(uniform(), 1e-300), v = uniform();
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
}

}  // namespace cutpour
