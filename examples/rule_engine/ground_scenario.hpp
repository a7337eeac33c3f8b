// A rule-engine scenario: one module whose ground is grippy or slippery (its one input) chooses one of three
// gait steps (its outputs). On grippy ground step 2 pays best, on slippery ground step 0; the rewards are noisy.
// The module first tries steps at random while its learner (Vertebra::core) searches for rules, then it is
// asked, without exploration, which step it takes on each ground. Deterministic from the seed.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/capacity.hpp"
#include "firmware/core/decision.hpp"
#include "protocol/rule_record.hpp"

namespace ground_example {

// 1 neuron, 1 input of 2 levels, 3 outputs, 64 rules, 512 samples, premises up to (x1=a) & (y=c) plus P.
using Cap = vertebra::core::Capacity<1, 1, 2, 3, 64, 512, 3, 4>;

enum Ground : std::uint8_t { kGrippy = 0, kSlippery = 1 };
inline constexpr std::uint8_t kGrounds = 2;

struct Answer {
  vertebra::core::Decision<Cap> decision;  // the step chosen and the rule that chose it
  bool recorded = false;                   // the rule fits the bus's rule record (encode_rule_record accepted it)
  vertebra::protocol::RuleBytes record{};  // that rule as the module would send it over CAN (rule_record.hpp)
  std::uint32_t record_crc = 0;            // CRC-32 of the record (hal/crc32.hpp), as a stored image checks it
};

struct Outcome {
  bool configured = false;  // false: the learner refused the network or the parameters
  std::size_t rules = 0;    // rules in the learner's table after training
  Answer on[kGrounds];      // by Ground
};

// Trains for `cycles` control cycles with random steps, then asks on each ground. Uses one static learner:
// not reentrant.
Outcome train_and_ask(std::uint32_t cycles, std::uint64_t seed);

// The rule that chose the step, as text ("forall i: (x1=0) & (y=2) -> r=0.050 (n=170)") into `buffer`;
// returns the length the whole text needs.
std::size_t describe(const Answer& answer, char* buffer, std::size_t size);

}  // namespace ground_example
