#include "firmware/boards/mps2_an386/synthetic/synthetic_robot.hpp"

#include <limits>

namespace vertebra::board::synthetic {

float SyntheticRobot::jitter() {
  return (static_cast<float>(rng_.below(2001u)) - 1000.0f) * 1e-4f;
}

SyntheticRobot::Inputs SyntheticRobot::inputs(std::uint8_t j) {
  Inputs x;
  x.fill(std::numeric_limits<float>::quiet_NaN());
  const std::uint8_t predecessor = j == 0u ? 0u : static_cast<std::uint8_t>(j - 1u);
  x[0] = angle_of(previous_[predecessor]) + jitter();
  x[1] = angle_of(previous_[j]) + jitter();
  return x;
}

std::uint8_t SyntheticRobot::scripted_output(const core::Levels<Cap>& levels) {
  if (levels[0] != core::kAbsent && rng_.below(10u) < 6u) {
    return wave_output(levels[0]);
  }
  return static_cast<std::uint8_t>(rng_.below(kOutputs));
}

std::int16_t SyntheticRobot::step(const Outputs& outputs, const std::array<core::Levels<Cap>, kNeurons>& levels) {
  std::int32_t reward = 0;
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    if (levels[j][0] != core::kAbsent && outputs[j] == wave_output(levels[j][0])) {
      reward += kRewardPerNeuronOnWave;
    }
  }
  reward += static_cast<std::int32_t>(rng_.below(2u * kRewardNoise + 1u)) - kRewardNoise;
  previous_ = outputs;
  return static_cast<std::int16_t>(reward);
}

}  // namespace vertebra::board::synthetic
