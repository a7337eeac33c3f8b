// hal::Entropy for the mps2-an386. QEMU models no hardware random source, and test images must repeat exactly, so
// the seeds are a deterministic sequence derived from a base seed (splitmix64 over base + call index). A real
// module board would mix its MCU's unique ID and ADC noise here instead.
#pragma once

#include <cstdint>

#include "hal/entropy.hpp"

namespace vertebra::board {

class BoardEntropy {
 public:
  constexpr explicit BoardEntropy(std::uint64_t base_seed = 0x5645525445425241ull) : state_(base_seed) {}

  constexpr std::uint64_t seed() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30u)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27u)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31u);
  }

 private:
  std::uint64_t state_;
};

static_assert(hal::Entropy<BoardEntropy>);

}  // namespace vertebra::board
