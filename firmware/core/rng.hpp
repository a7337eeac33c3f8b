// The engine's only source of randomness: xoshiro128** (Blackman & Vigna), seeded through splitmix64. 32-bit
// arithmetic suits a Cortex-M4; the state is the object's own, so two generators with one seed agree.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::core {

class Rng {
 public:
  constexpr explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  constexpr void reseed(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (std::size_t i = 0; i < 2; ++i) {
      const std::uint64_t word = splitmix64(z);
      state_[2 * i] = static_cast<std::uint32_t>(word);
      state_[2 * i + 1] = static_cast<std::uint32_t>(word >> 32);
    }
    // The all-zero state is the generator's one fixed point.
    if ((state_[0] | state_[1] | state_[2] | state_[3]) == 0u) state_[0] = 1u;
  }

  constexpr std::uint32_t next() {
    const std::uint32_t result = rotl(state_[1] * 5u, 7) * 9u;
    const std::uint32_t t = state_[1] << 9;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 11);
    return result;
  }

  // Uniform in [0, bound) without modulo bias (Lemire's multiply-and-reject); bound 0 returns 0. The rejection
  // loop runs again with probability below bound / 2^32.
  constexpr std::uint32_t below(std::uint32_t bound) {
    if (bound == 0u) return 0u;
    std::uint64_t m = static_cast<std::uint64_t>(next()) * bound;
    auto low = static_cast<std::uint32_t>(m);
    if (low < bound) {
      const std::uint32_t floor = (0u - bound) % bound;
      while (low < floor) {
        m = static_cast<std::uint64_t>(next()) * bound;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  // True with probability threshold / 2^32 (see probability_threshold).
  constexpr bool chance(std::uint32_t threshold) { return next() < threshold; }

  // The threshold for probability p: p <= 0 -> never, p >= 1 -> always except with probability 2^-32.
  static constexpr std::uint32_t probability_threshold(float p) {
    if (!(p > 0.0f)) return 0u;
    if (p >= 1.0f) return 0xFFFFFFFFu;
    const double scaled = static_cast<double>(p) * 4294967296.0;
    return scaled >= 4294967295.0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(scaled);
  }

 private:
  static constexpr std::uint32_t rotl(std::uint32_t x, int k) {
    return (x << k) | (x >> (32 - k));
  }
  static constexpr std::uint64_t splitmix64(std::uint64_t& z) {
    z += 0x9E3779B97F4A7C15ull;
    std::uint64_t r = z;
    r = (r ^ (r >> 30)) * 0xBF58476D1CE4E5B9ull;
    r = (r ^ (r >> 27)) * 0x94D049BB133111EBull;
    return r ^ (r >> 31);
  }

  std::uint32_t state_[4] = {};
};

}  // namespace vertebra::core
