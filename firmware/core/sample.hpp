// One experience sample as the learner stores it: which neuron acted, what it saw (quantized), what it did and
// the reward the whole robot got for that cycle. Eight bytes for four inputs.
#pragma once

#include <array>
#include <cstdint>

namespace vertebra::core {

// The byte meaning "no value": an input the neuron does not have (in a sample), or an attribute a premise does
// not constrain (in a rule). It never equals a real level, neuron or output index.
inline constexpr std::uint8_t kAbsent = 0xFF;
inline constexpr std::uint8_t kNone = kAbsent;

template <class Cap>
using Levels = std::array<std::uint8_t, Cap::kInputs>;

template <class Cap>
constexpr Levels<Cap> absent_levels() {
  Levels<Cap> levels{};
  for (auto& level : levels) level = kAbsent;
  return levels;
}

template <class Cap>
struct Sample {
  std::uint8_t neuron = 0;                  // 0-based neuron index (printed from 1)
  std::uint8_t output = 0;                  // output index, 0..outputs-1
  std::int16_t reward = 0;                  // raw reward; real = raw * NetworkConfig::reward_scale
  Levels<Cap> levels = absent_levels<Cap>();  // per input its level, or kAbsent
  friend constexpr bool operator==(const Sample&, const Sample&) = default;
};

}  // namespace vertebra::core
