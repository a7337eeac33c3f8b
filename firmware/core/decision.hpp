// The outcome of one decision: the output, and how it was reached, so the caller can log the share of random
// outputs and of common vs specific rule use.
#pragma once

#include <cstdint>

#include "firmware/core/premise.hpp"
#include "firmware/core/stats.hpp"

namespace vertebra::core {

inline constexpr std::uint16_t kNoRule = 0xFFFF;

template <class Cap>
struct Decision {
  std::uint8_t output = 0;
  bool valid = false;             // false: learner not configured or neuron out of range (output is 0)
  bool random = false;            // output drawn uniformly (no applicable law, or exploration)
  bool explored = false;          // random because of the exploration rate
  bool specific = false;          // the deciding rule has a P predicate (specific to this neuron)
  bool law = false;               // the deciding rule is a law (kOptimistic may also decide by a base rule)
  std::uint16_t rule = kNoRule;   // table index of the deciding rule (until the table next changes)
  Premise<Cap> premise;           // the deciding rule's premise (a copy)
  Stats stats;                    // its statistics when the decision was taken
};

}  // namespace vertebra::core
