#include "firmware/core/config_error.hpp"

namespace vertebra::core {

const char* describe(ConfigError error) {
  switch (error) {
    case ConfigError::kOk: return "ok";
    case ConfigError::kNotConfigured: return "not configured";
    case ConfigError::kNoNeurons: return "network has no neurons";
    case ConfigError::kTooManyNeurons: return "more neurons than the capacity";
    case ConfigError::kNoOutputs: return "neuron has no outputs";
    case ConfigError::kTooManyOutputs: return "more outputs than the capacity";
    case ConfigError::kTooManyLevels: return "more quantizer levels than the capacity";
    case ConfigError::kNoLevels: return "uniform quantizer with 0 levels";
    case ConfigError::kBadRange: return "quantizer range not finite or lo >= hi";
    case ConfigError::kThresholdsNotSorted: return "thresholds not finite or not strictly increasing";
    case ConfigError::kBadRewardScale: return "reward scale not finite and positive";
    case ConfigError::kBadAlpha: return "alpha outside [1e-6, 0.5]";
    case ConfigError::kBadMinSupport: return "min support below 2 or above the window";
    case ConfigError::kBadDepth: return "depths not 1 <= d0 <= d_max <= premise capacity";
    case ConfigError::kBadExploration: return "exploration rate outside [0, 1]";
    case ConfigError::kBadSliceBudget: return "slice budget 0 or too large";
    case ConfigError::kBadWindow: return "window size outside 2..capacity";
    case ConfigError::kBadNeuron: return "neuron index outside the network";
    case ConfigError::kBadTest: return "unknown test kind";
    case ConfigError::kTableTooSmall: return "rule table too small for the brute-force rules below d0";
    case ConfigError::kBadDecision: return "unknown decision rule";
    case ConfigError::kBadOptimism: return "optimism outside [0, 100]";
    case ConfigError::kBadFirstRoot: return "first root outside the output capacity";
  }
  return "unknown error";
}

}  // namespace vertebra::core
