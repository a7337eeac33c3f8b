// The baselines' random numbers: a splitmix64 stream with its own uniform and normal draws, so that a run
// depends on its seed alone (the standard library's distributions differ between implementations).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace vertebra::sim::baselines {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [0, n) for n >= 1.
  int below(int n) { return static_cast<int>(uniform() * n); }
  // +1 or -1 with equal probability (SPSA's Bernoulli perturbation).
  double sign() { return (next() >> 63) != 0 ? 1.0 : -1.0; }
  // Standard normal (Box-Muller; the second value of each pair is not kept, so a draw depends on no earlier one
  // beyond the stream's position).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]: log(u1) is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace vertebra::sim::baselines
