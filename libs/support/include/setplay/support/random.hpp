// Seeded randomness that gives the same numbers everywhere: the std engines are
// specified bit for bit, the std distributions are not, so the distributions are ours.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace setplay {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Standard normal by the Box-Muller transform (one value per call; no cached spare,
  // so the sequence does not depend on how calls interleave).
  double gaussian() {
    const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
    const double u2 = uniform();
    constexpr double two_pi = 6.283185307179586;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace setplay
