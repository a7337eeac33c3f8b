// A seeded stand-in for a 6-module robot, so target images can run the learner through real control cycles
// before the module app and the simulator exist on the target.
//
// Neurons j = 0..5 (as in the paper's multiped) each have
//   x1: the joint angle of the predecessor's previous output (neuron 0: its own), 5 uniform levels on +/-1.25 rad;
//   x2: its own previous angle, 3 levels;
//   y:  one of 5 target angles, (y - 2) * 0.5 rad.
// The planted law is a travelling wave: every neuron that outputs (x1 + 1) mod 5 adds 600 raw reward units
// (0.06 m/s); uniform noise of +/-400 units is added. So the common rules (x1=L) & (y=(L+1) mod 5) are the
// ones to learn, from every neuron's samples.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/sample.hpp"

namespace vertebra::board::synthetic {

using Cap = core::ModuleCapacity;

inline constexpr std::uint8_t kNeurons = 6;
inline constexpr std::uint8_t kWaveLevels = 5;
inline constexpr std::uint8_t kOwnLevels = 3;
inline constexpr std::uint8_t kOutputs = 5;
inline constexpr std::int16_t kRewardPerNeuronOnWave = 600;
inline constexpr std::int16_t kRewardNoise = 400;

// The robot description (a constant: it lives in flash).
constexpr core::NetworkConfig<Cap> robot_config() {
  core::NetworkConfig<Cap> config;
  config.neurons = kNeurons;
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    config.neuron[j].inputs[0] = core::Quantizer<Cap::kLevels>::uniform(-1.25f, 1.25f, kWaveLevels);
    config.neuron[j].inputs[1] = core::Quantizer<Cap::kLevels>::uniform(-1.25f, 1.25f, kOwnLevels);
    config.neuron[j].outputs = kOutputs;
  }
  return config;
}

// The one copy of it every image uses (an inline variable: one definition in flash however many files use it).
inline constexpr core::NetworkConfig<Cap> kRobotConfig = robot_config();

// The learner's parameters: the core's defaults with the full 1,024-sample window.
constexpr core::LearnerParams learner_params() {
  core::LearnerParams params;
  params.window = 1024;
  return params;
}

// The output on the planted wave for a neuron whose x1 level is `level`.
constexpr std::uint8_t wave_output(std::uint8_t level) { return static_cast<std::uint8_t>((level + 1u) % kOutputs); }

class SyntheticRobot {
 public:
  using Inputs = std::array<float, Cap::kInputs>;
  using Outputs = std::array<std::uint8_t, kNeurons>;

  explicit SyntheticRobot(std::uint64_t seed) : rng_(seed) { previous_.fill(2u); }

  // The real inputs neuron j sees this cycle (absent inputs are NaN; the quantizers make them kAbsent).
  Inputs inputs(std::uint8_t j);

  // What a scripted module (one whose learner does not run in this image) outputs: the wave with probability
  // 0.6, a uniformly random output otherwise.
  std::uint8_t scripted_output(const core::Levels<Cap>& levels);

  // Applies this cycle's outputs; returns the reward for the cycle (raw units).
  std::int16_t step(const Outputs& outputs, const std::array<core::Levels<Cap>, kNeurons>& levels);

 private:
  static float angle_of(std::uint8_t output) { return (static_cast<float>(output) - 2.0f) * 0.5f; }
  float jitter();  // uniform in [-0.1, 0.1] rad: stays inside the 0.5 rad bins around each angle

  core::Rng rng_;
  Outputs previous_{};
};

}  // namespace vertebra::board::synthetic
