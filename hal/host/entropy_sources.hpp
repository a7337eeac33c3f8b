// Host implementations of hal::Entropy.
#pragma once

#include <cstdint>
#include <random>

#include "hal/entropy.hpp"

namespace vertebra::hal {

// A fixed sequence from a seed (splitmix64), so a run with the same seed repeats exactly. Module j of a run
// with seed S can use SeededEntropy(S ^ j) or one shared source drawn in a fixed order.
class SeededEntropy {
 public:
  explicit SeededEntropy(std::uint64_t seed) : state_(seed) {}
  std::uint64_t seed() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

// The operating system's entropy (std::random_device): for node processes that should differ run to run.
class SystemEntropy {
 public:
  std::uint64_t seed() { return (std::uint64_t{device_()} << 32) | device_(); }

 private:
  std::random_device device_;
};

static_assert(Entropy<SeededEntropy>);
static_assert(Entropy<SystemEntropy>);

}  // namespace vertebra::hal
