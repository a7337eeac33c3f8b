// What a learner may learn about: the neurons, inputs, levels and outputs of the network as configure() found
// them, and whose rules it keeps. A learner made for neuron j keeps only the rules that can apply to j (no P, or
// P = j; every X on an input j has, with a level j's quantizer produces; Y in j's alphabet); one made for
// kAllNeurons (rulemine) keeps every rule that can apply to some neuron. Samples come from every neuron either way.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/premise.hpp"
#include "firmware/core/rule.hpp"
#include "firmware/core/sample.hpp"

namespace vertebra::core {

inline constexpr std::uint8_t kAllNeurons = 0xFF;

enum class SampleStatus : std::uint8_t {
  kOk,
  kNotConfigured,
  kBadNeuron,   // neuron index outside the network
  kBadOutput,   // output outside the neuron's alphabet
  kBadLevel,    // a level outside its quantizer's range, or a level for an input the neuron does not have
};

template <class Cap>
class LearnerScope {
 public:
  using Entry = RuleEntry<Cap>;
  using Shape = NeuronShape<Cap>;  // levels 0 = the neuron lacks this input

  // The network's shape (validated by the caller) and the learner's own neuron (kAllNeurons: every neuron).
  constexpr void set(const NetworkShape<Cap>& net, std::uint8_t own_neuron) {
    own_ = own_neuron;
    neurons_ = net.neurons;
    reward_scale_ = net.reward_scale;
    max_outputs_ = 0;
    max_levels_.fill(0);
    for (std::uint8_t j = 0; j < neurons_; ++j) {
      shape_[j].outputs = net.neuron[j].outputs;
      for (std::size_t k = 0; k < Cap::kInputs; ++k) {
        shape_[j].levels[k] = net.neuron[j].levels[k];
        if (module() && j != own_) continue;
        if (shape_[j].levels[k] > max_levels_[k]) max_levels_[k] = shape_[j].levels[k];
      }
      if ((!module() || j == own_) && shape_[j].outputs > max_outputs_) max_outputs_ = shape_[j].outputs;
    }
  }

  // Makes neuron `own` (a neuron of the network set) the one whose rules are kept; the shapes stay.
  constexpr void set_own(std::uint8_t own) {
    own_ = own;
    max_outputs_ = 0;
    max_levels_.fill(0);
    for (std::uint8_t j = 0; j < neurons_; ++j) {
      if (module() && j != own_) continue;
      for (std::size_t k = 0; k < Cap::kInputs; ++k) {
        if (shape_[j].levels[k] > max_levels_[k]) max_levels_[k] = shape_[j].levels[k];
      }
      if (shape_[j].outputs > max_outputs_) max_outputs_ = shape_[j].outputs;
    }
  }

  // A module's learner (one neuron's rules), as opposed to rulemine's learner of all neurons.
  constexpr bool module() const { return own_ != kAllNeurons; }
  constexpr std::uint8_t own() const { return own_; }
  constexpr std::uint8_t neurons() const { return neurons_; }
  constexpr float reward_scale() const { return reward_scale_; }
  // The largest alphabet among the neurons whose rules are kept: the roots are (y=0) .. (y=max_outputs()-1).
  constexpr std::uint8_t max_outputs() const { return max_outputs_; }
  constexpr const Shape& shape(std::uint8_t j) const { return shape_[j]; }

  constexpr SampleStatus check_sample(const Sample<Cap>& s) const {
    if (s.neuron >= neurons_) return SampleStatus::kBadNeuron;
    const Shape& shape = shape_[s.neuron];
    if (s.output >= shape.outputs) return SampleStatus::kBadOutput;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (s.levels[k] != kAbsent && s.levels[k] >= shape.levels[k]) return SampleStatus::kBadLevel;
    }
    return SampleStatus::kOk;
  }

  // Can rule e apply to neuron j in any situation: its Y in j's alphabet, P absent or j, every X level one of j's
  // quantizer produces. (Whether it applies in a given situation is RuleEntry::applies_to.)
  constexpr bool can_apply(const Entry& e, std::uint8_t j) const {
    const Shape& shape = shape_[j];
    if (e.output >= shape.outputs || !holds(e.key[0], j)) return false;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      const std::uint8_t v = e.key[1 + k];
      if (v != kNone && v >= shape.levels[k]) return false;
    }
    return true;
  }

  // Must the learner keep rule e: can it apply to its own neuron (or, for kAllNeurons, to any)?
  constexpr bool keeps(const Entry& e) const {
    if (module()) return can_apply(e, own_);
    for (std::uint8_t j = 0; j < neurons_; ++j) {
      if (can_apply(e, j)) return true;
    }
    return false;
  }

  // The values a refinement of p may give attribute `attr` (0 = P, 1 + k = input k) are 0 .. value_limit - 1.
  constexpr std::uint8_t value_limit(const Entry& p, std::uint8_t attr) const {
    if (attr == 0) return module() ? 1 : neurons_;
    const std::size_t k = attr - 1u;
    std::uint8_t neuron = p.key[0];
    if (neuron == kNone && module()) neuron = own_;
    return neuron != kNone ? shape_[neuron].levels[k] : max_levels_[k];
  }

  // An upper bound on the rules of length < d0 (besides the roots) the table must hold.
  constexpr std::size_t base_rule_bound(std::uint8_t d0) const {
    // e[i]: premises with i predicates over the attributes (elementary symmetric sums of their value counts).
    std::array<std::uint64_t, Cap::kPremise + 1> e{};
    e[0] = 1;
    auto include = [&e](std::uint64_t values) {
      for (std::size_t i = Cap::kPremise; i > 0; --i) {
        e[i] += e[i - 1] * values;
        if (e[i] > Cap::kRules * 4ull) e[i] = Cap::kRules * 4ull;  // saturate: only "too many" matters
      }
    };
    include(module() ? 1u : neurons_);
    for (std::size_t k = 0; k < Cap::kInputs; ++k) include(max_levels_[k]);
    std::uint64_t per_output = 0;
    const std::size_t removable = d0 >= 2 ? d0 - 2u : 0u;  // length < d0 -> predicates <= d0-2
    for (std::size_t i = 0; i <= removable && i <= Cap::kPremise; ++i) per_output += e[i];
    const std::uint64_t total = per_output * max_outputs_;
    return total > Cap::kRules * 4ull ? Cap::kRules * 4u : static_cast<std::size_t>(total);
  }

 private:
  std::uint8_t own_ = kAllNeurons;
  std::uint8_t neurons_ = 0;
  std::uint8_t max_outputs_ = 0;
  std::array<std::uint8_t, Cap::kInputs> max_levels_{};
  std::array<Shape, Cap::kNeurons> shape_{};
  float reward_scale_ = 1.0f;
};

}  // namespace vertebra::core
