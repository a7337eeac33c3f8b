// The runtime description of a robot's neurons (NetworkConfig) and the learner's parameters (LearnerParams).
// Both are plain values: a module can keep them in flash, a host can build them from a file.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "firmware/core/config_error.hpp"
#include "firmware/core/quantizer.hpp"
#include "protocol/learner_limits.hpp"

namespace vertebra::core {

template <class Cap>
struct NeuronSpec {
  std::array<Quantizer<Cap::kLevels>, Cap::kInputs> inputs{};  // absent by default
  std::uint8_t outputs = 0;                                     // output alphabet size y_0..y_{outputs-1}
};

// What the learner keeps of a network: per neuron its output count and the number of levels of each input (0 for
// an input it lacks). A few bytes per neuron, where the quantizers behind them take tens: a module builds this on
// its small stack (RobotProfile::shape()) rather than a whole NetworkConfig.
template <class Cap>
struct NeuronShape {
  std::uint8_t outputs = 0;
  std::array<std::uint8_t, Cap::kInputs> levels{};
};

template <class Cap>
struct NetworkShape {
  std::uint8_t neurons = 0;
  std::array<NeuronShape<Cap>, Cap::kNeurons> neuron{};
  float reward_scale = 1e-4f;

  [[nodiscard]] constexpr ConfigStatus validate() const {
    if (neurons == 0) return {ConfigError::kNoNeurons};
    if (neurons > Cap::kNeurons) return {ConfigError::kTooManyNeurons};
    if (!(reward_scale > 0.0f) || !(reward_scale <= std::numeric_limits<float>::max())) {
      return {ConfigError::kBadRewardScale};
    }
    for (std::uint8_t j = 0; j < neurons; ++j) {
      if (neuron[j].outputs == 0) return {ConfigError::kNoOutputs, j};
      if (neuron[j].outputs > Cap::kOutputs) return {ConfigError::kTooManyOutputs, j};
      for (std::uint8_t k = 0; k < Cap::kInputs; ++k) {
        if (neuron[j].levels[k] > Cap::kLevels) return {ConfigError::kTooManyLevels, j, k};
      }
    }
    return {};
  }
};

template <class Cap>
struct NetworkConfig {
  std::uint8_t neurons = 0;
  std::array<NeuronSpec<Cap>, Cap::kNeurons> neuron{};
  // real reward = raw * reward_scale (the protocol's REWARD carries 1e-4 m/s per unit).
  float reward_scale = 1e-4f;

  // Every quantizer's checks, then the shape's (outputs, reward scale, levels against the capacity).
  [[nodiscard]] constexpr ConfigStatus validate() const {
    const NetworkShape<Cap> s = shape();
    if (s.neurons == 0 || s.neurons > Cap::kNeurons) return s.validate();
    for (std::uint8_t j = 0; j < neurons; ++j) {
      for (std::uint8_t k = 0; k < Cap::kInputs; ++k) {
        const ConfigError e = neuron[j].inputs[k].validate();
        if (e != ConfigError::kOk) return {e, j, k};
      }
    }
    return s.validate();
  }

  constexpr NetworkShape<Cap> shape() const {
    NetworkShape<Cap> s;
    s.neurons = neurons;
    s.reward_scale = reward_scale;
    for (std::size_t j = 0; j < Cap::kNeurons; ++j) {
      s.neuron[j].outputs = neuron[j].outputs;
      for (std::size_t k = 0; k < Cap::kInputs; ++k) s.neuron[j].levels[k] = neuron[j].inputs[k].levels();
    }
    return s;
  }
};

enum class TestKind : std::uint8_t {
  kWelch,   // one-sided Welch t-test on the reward means (default: uses the real-valued reward as it is)
  kFisher,  // one-sided Fisher exact test on the reward binarised at the window mean
};

// How decide() picks among the rules that apply (docs/learner.md, "Decision"). "The paper" here and in the rest of
// the firmware is "Adaptive Locomotion Control System for Modular Robots", whose learner this is.
enum class DecisionRule : std::uint8_t {
  kBestLaw,     // the paper's: the applicable law with the highest estimate
  kOptimistic,  // the applicable law or base rule with the highest bound estimate + optimism * sd / sqrt(n)
};

struct LearnerParams {
  // The writable parameters' ranges are the protocol's (protocol/learner_limits.hpp), which service requests use.
  static constexpr std::uint32_t kMaxSliceBudget = protocol::LearnerLimits::kMaxSliceBudget;
  static constexpr float kMaxOptimism = protocol::LearnerLimits::kMaxOptimism;

  float alpha = 0.05f;                 // significance level of every one-sided comparison
  std::uint16_t min_support = 5;       // samples required in R and in S \ R for every sub-rule S
  std::uint8_t d0 = 2;                 // rules shorter than d0 are refined whatever their status
  std::uint8_t d_max = 4;              // longest premise (Y included) the search builds
  TestKind test = TestKind::kWelch;
  float exploration = 0.05f;           // probability of a random output even when a rule applies
  // Shortest premise (Y included) a rule needs to decide. 1 (the paper) lets a root law "(y=c)" decide wherever
  // nothing more specific applies; 2 makes every decision depend on the neuron's inputs or identity, so a
  // momentary preference for one output cannot freeze every module in the same pose (docs/learner.md).
  std::uint8_t min_decision_length = 1;
  // Input (X) predicates a rule needs to decide. 0 (the paper) lets "(i=j) & (y=c)" be a neuron's default action;
  // 1 makes every decision depend on what the neuron sees.
  std::uint8_t min_decision_inputs = 0;
  DecisionRule decision = DecisionRule::kBestLaw;
  // kOptimistic's bonus, in standard deviations of the rule's own rewards over sqrt(n): the fewer samples a rule
  // has, the more its estimate is allowed to be too low, so outputs a context has rarely tried are tried again.
  float optimism = 1.0f;
  std::uint32_t slice_budget = 8192;   // work units per control cycle for learning (docs/learner.md)
  // The slice gets slice_budget less what add_sample() spent since the previous slice (at least a quarter).
  bool sample_work_in_budget = true;
  std::uint32_t window = 0;            // samples kept, 0 = the capacity
  // Fisher binarisation: a sample is "high" when its raw reward is above the window mean at the moment it
  // enters (the default), or above `threshold` when `fixed_threshold` is set (rulemine uses the data's mean).
  bool fixed_threshold = false;
  std::int16_t threshold = 0;
  // kOptimistic: how soon a rule that has had 2 samples may be taken as untried again, in samples added to the
  // window. 0: as soon as its samples have left the window, so once a window. N: a rule is marked when it reaches
  // 2 samples, every mark is cleared once N samples have been added, and a marked rule with fewer than 2 samples
  // is passed over while another rule applies. A pooled window spans less time the more modules fill it, and each
  // re-trial is every module taking the untried rule at once (docs/learning.md, "A long body re-tries more
  // often"); N sets the re-trials apart by the same time whatever the module count.
  std::uint32_t retrial_samples = 0;
  // The output whose root "(y=first_root)" enters the table first; the other roots follow in output order. Among
  // rules with fewer than 2 samples kOptimistic takes the earliest in the table, so a fresh learner tries this
  // output first, and a body whose start-up is not learned from (RobotProfile::warmup_cycles) runs it all
  // through the start-up: a long snake's is its fast wave (docs/learning.md, "A long snake starts on its fast
  // wave"). Must be below the capacity's outputs; a neuron with fewer outputs has no root for it and starts at 0.
  std::uint8_t first_root = 0;
};

template <class Cap>
[[nodiscard]] constexpr ConfigStatus validate(const LearnerParams& p) {
  if (!(p.alpha >= protocol::LearnerLimits::kMinAlpha && p.alpha <= protocol::LearnerLimits::kMaxAlpha)) {
    return {ConfigError::kBadAlpha};
  }
  if (p.test != TestKind::kWelch && p.test != TestKind::kFisher) return {ConfigError::kBadTest};
  const std::uint32_t window = p.window == 0 ? static_cast<std::uint32_t>(Cap::kWindow) : p.window;
  if (window < 2 || window > Cap::kWindow) return {ConfigError::kBadWindow};
  if (p.min_support < 2 || p.min_support > window) return {ConfigError::kBadMinSupport};
  if (p.d0 < 1 || p.d0 > p.d_max || p.d_max > Cap::kPremise) return {ConfigError::kBadDepth};
  if (!(p.exploration >= 0.0f && p.exploration <= protocol::LearnerLimits::kMaxExploration)) {
    return {ConfigError::kBadExploration};
  }
  if (p.min_decision_length < 1 || p.min_decision_length > p.d_max) return {ConfigError::kBadDepth};
  if (p.min_decision_inputs > Cap::kInputs || p.min_decision_inputs >= p.d_max) return {ConfigError::kBadDepth};
  if (p.decision != DecisionRule::kBestLaw && p.decision != DecisionRule::kOptimistic) {
    return {ConfigError::kBadDecision};
  }
  if (!(p.optimism >= 0.0f && p.optimism <= LearnerParams::kMaxOptimism)) return {ConfigError::kBadOptimism};
  if (p.slice_budget == 0 || p.slice_budget > LearnerParams::kMaxSliceBudget) {
    return {ConfigError::kBadSliceBudget};
  }
  if (p.first_root >= Cap::kOutputs) return {ConfigError::kBadFirstRoot};
  return {};
}

}  // namespace vertebra::core
