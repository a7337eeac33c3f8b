// A rule's premise in the readable form the API exchanges: optional P (i = neuron), at most one X per input
// (input_k = level), exactly one Y (output = y). kNone marks an unconstrained attribute.
//
// Length counts every predicate, Y included: "(y=2) -> r" has length 1, "(i=1)&(x1=0)&(y=2) -> r" length 3.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/sample.hpp"

namespace vertebra::core {

// The truth of one P or X predicate, the one definition every rule test uses (Premise::covers, the decision's
// RuleEntry::applies_to, the statistics' RuleEntry::apply): `condition` is the level (or neuron) the predicate
// requires, kNone for no predicate, which always holds. A value the sample lacks (kAbsent) equals no level, so
// an X predicate on it is false.
constexpr bool holds(std::uint8_t condition, std::uint8_t value) { return condition == kNone || condition == value; }

template <class Cap>
struct Premise {
  std::uint8_t neuron = kNone;               // P: 0-based neuron index, or kNone for a common rule
  Levels<Cap> levels = absent_levels<Cap>();  // X: per input the required level, or kNone
  std::uint8_t output = 0;                    // Y

  constexpr bool specific() const { return neuron != kNone; }

  constexpr std::size_t length() const {
    std::size_t length = 1 + (neuron != kNone ? 1u : 0u);
    for (std::uint8_t level : levels) length += level != kNone ? 1u : 0u;
    return length;
  }

  // The predicates' truth on a sample: P is (sample.neuron == neuron); an X on an input the sample lacks
  // (kAbsent) is false; Y is (sample.output == output).
  constexpr bool covers(const Sample<Cap>& s) const {
    if (s.output != output || !holds(neuron, s.neuron)) return false;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (!holds(levels[k], s.levels[k])) return false;
    }
    return true;
  }

  friend constexpr bool operator==(const Premise&, const Premise&) = default;
};

}  // namespace vertebra::core
