// How a learner decides: the output for neuron j seeing `levels`, by LearnerParams::decision:
// - kBestLaw (the paper's rule): the applicable law with the highest estimate;
// - kOptimistic: the applicable law or base rule with the highest bound estimate + optimism * sd / sqrt(n)
//   (upper_bound_raw), a rule with fewer than 2 samples before any other, except one marked tried
//   (LearnerParams::retrial_samples), which decides only where nothing else applies. The base rules of length
//   < d0 are every output in every context up to d0 - 1 predicates, so this compares the outputs within the
//   neuron's context, including those no law speaks for yet; the bonus shrinks as a rule's support grows, so
//   with a large window it tends to the best law's choice.
// A rule must also have min_decision_length predicates and min_decision_inputs X predicates. Ties: kBestLaw,
// larger support, lower output index, smaller premise bytes; kOptimistic, the earlier rule in the table (whose
// order the search's insertions and removals shuffle, so no output is favoured; docs/learning.md). With no
// candidate, or with probability `exploration`, a uniformly random output. Draws one number for exploration
// and one more when the output is random. Cost: one pass over the table.
#pragma once

#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/counters.hpp"
#include "firmware/core/decision.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/rule.hpp"
#include "firmware/core/rule_table.hpp"
#include "firmware/core/sample.hpp"
#include "firmware/core/stats.hpp"

namespace vertebra::core {

// May rule e decide at all? kBestLaw: a law with samples; kOptimistic: a law or a base rule. Both: long enough,
// with enough input predicates.
template <class Cap>
bool may_decide(const RuleEntry<Cap>& e, const LearnerParams& params, bool optimistic) {
  const bool candidate = e.law() ? (optimistic || e.own.n > 0) : (optimistic && e.base());
  return candidate && e.length() >= params.min_decision_length && e.inputs() >= params.min_decision_inputs;
}

// kBestLaw's order: higher estimate, then larger support, then lower output, then smaller premise bytes.
template <class Cap>
bool better_law(const RuleEntry<Cap>& a, const RuleEntry<Cap>& b) {
  const int c = compare_means(a.own, b.own);
  if (c != 0) return c > 0;
  if (a.own.n != b.own.n) return a.own.n > b.own.n;
  if (a.output != b.output) return a.output < b.output;
  return a.key < b.key;
}

// The slot of the deciding rule for neuron j (its alphabet `outputs` outputs) seeing `levels`, or kNoRule.
template <class Cap>
std::uint16_t choose_rule(const RuleTable<Cap>& table, const LearnerParams& params, std::uint8_t j,
                          const Levels<Cap>& levels, std::uint8_t outputs) {
  const bool optimistic = params.decision == DecisionRule::kOptimistic;
  std::uint16_t best = kNoRule;
  bool best_untried = false;
  float best_bound = 0.0f;
  const bool marks = params.retrial_samples != 0;
  std::uint16_t passed_over = kNoRule;  // the first marked rule with fewer than 2 samples
  for (std::uint16_t i = 0; i < table.size(); ++i) {
    const RuleEntry<Cap>& e = table[i];
    if (!may_decide(e, params, optimistic) || !e.applies_to(j, levels, outputs)) continue;
    if (!optimistic) {
      if (best == kNoRule || better_law(e, table[best])) best = i;
      continue;
    }
    // Fewer than 2 samples: no spread to bound, so the rule is tried before any rule that has one. Among
    // equals the earlier rule stays.
    const bool untried = e.own.n < 2;
    if (untried && marks && e.tried()) {
      if (passed_over == kNoRule) passed_over = i;
      continue;
    }
    const float bound = untried ? 0.0f : upper_bound_raw(e.own, params.optimism);
    const bool wins = best == kNoRule || (untried ? !best_untried : (!best_untried && bound > best_bound));
    if (!wins) continue;
    best = i;
    best_untried = untried;
    best_bound = bound;
  }
  return best != kNoRule ? best : passed_over;
}

// The whole decision: exploration, the deciding rule or a random output, and the counts of each kind.
template <class Cap>
Decision<Cap> decide_by_rules(const RuleTable<Cap>& table, const LearnerParams& params,
                              std::uint32_t exploration_threshold, std::uint8_t j, std::uint8_t outputs,
                              const Levels<Cap>& levels, Rng& rng, Counters& counters) {
  Decision<Cap> d;
  d.valid = true;
  ++counters.decisions;
  if (rng.chance(exploration_threshold)) {
    d.output = static_cast<std::uint8_t>(rng.below(outputs));
    d.random = true;
    d.explored = true;
    ++counters.decisions_explored;
    return d;
  }
  const std::uint16_t best = choose_rule(table, params, j, levels, outputs);
  if (best == kNoRule) {
    d.output = static_cast<std::uint8_t>(rng.below(outputs));
    d.random = true;
    ++counters.decisions_no_rule;
    return d;
  }
  const RuleEntry<Cap>& e = table[best];
  d.output = e.output;
  d.rule = best;
  d.premise = e.premise();
  d.stats = e.own;
  d.specific = e.key[0] != kNone;
  d.law = e.law();
  if (d.specific) {
    ++counters.decisions_specific;
  } else {
    ++counters.decisions_common;
  }
  if (!d.law) ++counters.decisions_base;
  return d;
}

}  // namespace vertebra::core
