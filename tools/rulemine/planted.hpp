// A seeded synthetic world with planted rules, shared by the core's tests and by rulemine's demo dataset.
//
// Four neurons, five outputs. Input x1 (5 levels) every neuron has; input x2 (4 levels) only neurons 1 and 2
// (1-based). Each sample draws its levels and its output uniformly; its reward (raw units) is
//   noise                          sum of 4 uniform integers in [-kNoise, kNoise] (sd = 1.155 kNoise)
//   + kBonus when y = (x1 + 1) mod 5                      planted common rules (x1=a) & (y=a+1), a = 0..4
//   + kBonus when neuron 1, x2 = 2 and y = 3              planted specific rule (i=1) & (x2=2) & (y=3)
// The null world has the same inputs and outputs and only the noise.
#pragma once

#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/premise.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/sample.hpp"

namespace vertebra::core::mine {

class PlantedWorld {
 public:
  static constexpr std::uint8_t kNeurons = 4;
  static constexpr std::uint8_t kX1Levels = 5;
  static constexpr std::uint8_t kX2Levels = 4;
  static constexpr std::uint8_t kOutputs = 5;
  static constexpr std::int16_t kBonus = 1500;
  static constexpr std::int16_t kNoise = 800;
  static constexpr std::uint8_t kSpecificNeuron = 0;  // 0-based: "i=1" in text
  static constexpr std::uint8_t kSpecificX2 = 2;
  static constexpr std::uint8_t kSpecificOutput = 3;

  explicit PlantedWorld(std::uint64_t seed, bool null_world = false) : rng_(seed), null_(null_world) {}

  template <class Cap>
  static NetworkConfig<Cap> network() {
    NetworkConfig<Cap> net;
    net.neurons = kNeurons;
    net.reward_scale = 1e-4f;
    for (std::uint8_t j = 0; j < kNeurons; ++j) {
      net.neuron[j].outputs = kOutputs;
      net.neuron[j].inputs[0] = Quantizer<Cap::kLevels>::uniform(0.0f, static_cast<float>(kX1Levels), kX1Levels);
      if (has_x2(j)) {
        net.neuron[j].inputs[1] =
            Quantizer<Cap::kLevels>::uniform(0.0f, static_cast<float>(kX2Levels), kX2Levels);
      }
    }
    return net;
  }

  static constexpr bool has_x2(std::uint8_t neuron) { return neuron < 2; }

  template <class Cap>
  Sample<Cap> sample(std::uint8_t neuron) {
    Sample<Cap> s;
    s.neuron = neuron;
    s.levels[0] = static_cast<std::uint8_t>(rng_.below(kX1Levels));
    if (has_x2(neuron)) s.levels[1] = static_cast<std::uint8_t>(rng_.below(kX2Levels));
    s.output = static_cast<std::uint8_t>(rng_.below(kOutputs));
    int reward = 0;
    for (int i = 0; i < 4; ++i) reward += static_cast<int>(rng_.below(2u * kNoise + 1u)) - kNoise;
    if (!null_) {
      if (s.output == (s.levels[0] + 1) % kOutputs) reward += kBonus;
      if (neuron == kSpecificNeuron && s.levels[1] == kSpecificX2 && s.output == kSpecificOutput) reward += kBonus;
    }
    s.reward = static_cast<std::int16_t>(reward);
    return s;
  }

  // The planted common rule (x1=a) & (y=a+1).
  template <class Cap>
  static Premise<Cap> common_rule(std::uint8_t a) {
    Premise<Cap> p;
    p.levels[0] = a;
    p.output = static_cast<std::uint8_t>((a + 1) % kOutputs);
    return p;
  }
  // The planted specific rule (i=1) & (x2=2) & (y=3).
  template <class Cap>
  static Premise<Cap> specific_rule() {
    Premise<Cap> p;
    p.neuron = kSpecificNeuron;
    p.levels[1] = kSpecificX2;
    p.output = kSpecificOutput;
    return p;
  }

 private:
  Rng rng_;
  bool null_;
};

}  // namespace vertebra::core::mine
