// The logical neuron of the seed: at each discrete time t = 0, 1, 2, ... it takes its k real inputs, quantizes
// them, asks the learner for an output and returns it with the levels (which the caller publishes as the
// sample, together with the reward that comes back for the cycle).
#pragma once

#include <array>
#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/decision.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/sample.hpp"

namespace vertebra::core {

template <class Cap>
struct NeuronStep {
  std::uint32_t t = 0;            // the neuron's time of this step
  Levels<Cap> levels = absent_levels<Cap>();
  Decision<Cap> decision;         // decision.output is the neuron's output
};

template <class Cap>
class Neuron {
 public:
  using Inputs = std::array<float, Cap::kInputs>;

  ConfigStatus configure(const NetworkConfig<Cap>& net, std::uint8_t index) {
    configured_ = false;
    const ConfigStatus status = net.validate();
    if (!status.ok()) return status;
    if (index >= net.neurons) return {ConfigError::kBadNeuron, index};
    index_ = index;
    spec_ = net.neuron[index];
    t_ = 0;
    nan_inputs_ = 0;
    configured_ = true;
    return {};
  }

  bool configured() const { return configured_; }
  std::uint8_t index() const { return index_; }
  std::uint8_t outputs() const { return spec_.outputs; }
  std::uint32_t time() const { return t_; }
  // Present inputs that were NaN (quantized to kAbsent, so no X predicate matched them).
  std::uint32_t nan_inputs() const { return nan_inputs_; }

  // Levels of the inputs; kAbsent for inputs the neuron does not have.
  Levels<Cap> quantize(const Inputs& inputs) const {
    Levels<Cap> levels = absent_levels<Cap>();
    for (std::size_t k = 0; k < Cap::kInputs; ++k) levels[k] = spec_.inputs[k].quantize(inputs[k]);
    return levels;
  }

  // One step at time t: quantize, decide, advance t.
  NeuronStep<Cap> step(Learner<Cap>& learner, const Inputs& inputs, Rng& rng) {
    NeuronStep<Cap> out;
    if (!configured_) return out;
    out.t = t_++;
    out.levels = quantize(inputs);
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (spec_.inputs[k].present() && out.levels[k] == kAbsent) ++nan_inputs_;
    }
    out.decision = learner.decide(index_, out.levels, rng);
    return out;
  }

  // The sample this step produces once its reward (raw units) is known.
  Sample<Cap> sample(const NeuronStep<Cap>& step, std::int16_t reward) const {
    Sample<Cap> s;
    s.neuron = index_;
    s.output = step.decision.output;
    s.reward = reward;
    s.levels = step.levels;
    return s;
  }

 private:
  bool configured_ = false;
  std::uint8_t index_ = 0;
  NeuronSpec<Cap> spec_{};
  std::uint32_t t_ = 0;
  std::uint32_t nan_inputs_ = 0;
};

}  // namespace vertebra::core
