// Why a configuration was refused. Configuration never asserts: every check returns one of these, with the
// neuron and input it concerns, so a bad robot description is reported instead of crashing the module.
#pragma once

#include <cstdint>

namespace vertebra::core {

enum class ConfigError : std::uint8_t {
  kOk = 0,
  kNotConfigured,          // the object was used before a successful configure()
  kNoNeurons,              // NetworkConfig::neurons is 0
  kTooManyNeurons,         // more neurons than the capacity holds
  kNoOutputs,              // a neuron has an empty output alphabet
  kTooManyOutputs,         // a neuron has more outputs than the capacity holds
  kTooManyLevels,          // a quantizer has more levels than the capacity holds
  kNoLevels,               // a uniform quantizer with 0 levels
  kBadRange,               // uniform quantizer: lo/hi not finite or lo >= hi
  kThresholdsNotSorted,    // explicit thresholds not finite or not strictly increasing
  kBadRewardScale,         // reward scale not finite or not positive
  kBadAlpha,               // alpha outside [1e-6, 0.5]
  kBadMinSupport,          // min support below 2 or above the window
  kBadDepth,               // not 1 <= d0 <= d_max <= Premise capacity
  kBadExploration,         // exploration rate outside [0, 1]
  kBadSliceBudget,         // slice budget 0 or above kMaxSliceBudget
  kBadWindow,              // window size not 0 (= capacity) or 2..capacity
  kBadNeuron,              // own neuron index outside the network (and not kAllNeurons)
  kBadTest,                // unknown test kind
  kTableTooSmall,          // the brute-force rules of length < d0 alone would fill the rule table
  kBadDecision,            // unknown decision rule
  kBadOptimism,            // optimism not finite or outside [0, LearnerParams::kMaxOptimism]
  kBadFirstRoot,           // LearnerParams::first_root not below the capacity's outputs
};

// Where a configuration error is: neuron and input index (0-based), kNoIndex when not applicable.
struct ConfigStatus {
  static constexpr std::uint8_t kNoIndex = 0xFF;
  ConfigError error = ConfigError::kOk;
  std::uint8_t neuron = kNoIndex;
  std::uint8_t input = kNoIndex;
  constexpr bool ok() const { return error == ConfigError::kOk; }
};

// A short English name of the error, e.g. "thresholds not strictly increasing".
const char* describe(ConfigError error);

}  // namespace vertebra::core
