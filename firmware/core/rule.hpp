// A rule as the learner stores it: its premise as attribute bytes plus the exact statistics of the window
// samples it covers and of those covered by each immediate sub-rule (the rule with one P or X predicate
// removed; Y always stays). One pass over a sample updates all of them: count the premise predicates the
// sample fails; none -> the rule and every sub-rule cover it; exactly one -> only the sub-rule without that
// predicate does; two or more -> none does.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/premise.hpp"
#include "firmware/core/sample.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/window.hpp"
#include "firmware/core/work_units.hpp"

namespace vertebra::core {

// A base rule is one the brute-force part of the search keeps whatever its law status: every rule shorter than d0,
// and the roots (y=c), which are base rules even with d0 = 1. (The search's candidates are refinements, of length
// 2 or more, so for them this is length < d0.)
constexpr bool is_base_rule(std::uint8_t length, std::uint8_t d0) { return length < d0 || length == 1; }

// A rule too long for depth d_max: a root never is, so a learner always keeps its roots.
constexpr bool exceeds_depth(std::uint8_t length, std::uint8_t d_max) { return length > d_max && length > 1; }

template <class Cap>
struct RuleEntry {
  static constexpr std::uint8_t kLaw = 0x01;   // passed its last law test
  static constexpr std::uint8_t kBase = 0x02;  // brute-force rule (length < d0, or a root (y=c)): never dropped
  // Had 2 samples or more when a sample was added to it, or when it entered the table, since the marks were last
  // cleared (LearnerParams::retrial_samples; set only when that is not 0).
  static constexpr std::uint8_t kTried = 0x04;

  Stats own;
  std::array<Stats, Cap::kSubRules> sub{};  // in the order of the premise's removable predicates (P, x1, x2..)
  std::array<std::uint8_t, Cap::kAttributes> key = none_key();  // [0] neuron, [1 + k] input k; kNone = none
  std::uint8_t output = 0;
  std::uint8_t flags = 0;

  static constexpr std::array<std::uint8_t, Cap::kAttributes> none_key() {
    std::array<std::uint8_t, Cap::kAttributes> k{};
    k.fill(kNone);
    return k;
  }

  constexpr bool law() const { return (flags & kLaw) != 0; }
  constexpr bool base() const { return (flags & kBase) != 0; }
  constexpr bool tried() const { return (flags & kTried) != 0; }
  // With `mark` (LearnerParams::retrial_samples != 0), a rule with 2 samples or more has been tried: the one
  // place that sets kTried, for a sample added to the rule and for a rule entering the table.
  constexpr void mark_if_tried(bool mark) {
    if (mark && own.n >= 2) flags = static_cast<std::uint8_t>(flags | kTried);
  }

  // Removable predicates (P and X), i.e. length - 1.
  constexpr std::uint8_t removable() const {
    std::uint8_t count = 0;
    for (std::uint8_t v : key) count = static_cast<std::uint8_t>(count + (v != kNone ? 1u : 0u));
    return count;
  }
  constexpr std::uint8_t length() const { return static_cast<std::uint8_t>(removable() + 1u); }
  // Input (X) predicates: the removable ones other than P.
  constexpr std::uint8_t inputs() const {
    return static_cast<std::uint8_t>(removable() - (key[0] != kNone ? 1u : 0u));
  }

  constexpr bool same_premise(const RuleEntry& other) const {
    return output == other.output && key == other.key;
  }

  // Does the rule apply to neuron j seeing `levels`: Y in j's alphabet (`outputs` outputs), and P and every X true.
  constexpr bool applies_to(std::uint8_t j, const Levels<Cap>& levels, std::uint8_t outputs) const {
    if (output >= outputs || !holds(key[0], j)) return false;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (!holds(key[1 + k], levels[k])) return false;
    }
    return true;
  }

  // Adds (Sign = +1) or removes (Sign = -1) one window sample from the statistics it belongs to; with `mark`, an
  // added sample that leaves the rule with 2 samples or more marks it tried. Returns the work in units
  // (work_units.hpp): Y rejecting the sample, or the predicate check plus each update.
  template <int Sign>
  constexpr std::uint32_t apply(const typename Window<Cap>::Slot& s, bool is_high, bool mark = false) {
    static_assert(Sign == 1 || Sign == -1);
    if (s.output != output) return kUnitsRejectedByY;
    std::uint8_t fails = 0;
    std::uint8_t failed = 0;
    std::uint8_t index = 0;
    for (std::size_t a = 0; a < Cap::kAttributes; ++a) {
      const std::uint8_t v = key[a];
      if (v == kNone) continue;  // no predicate: nothing to fail, and no sub-rule without it
      if (!holds(v, s.key[a])) {
        if (++fails > 1) return kUnitsPredicateCheck;
        failed = index;
      }
      ++index;
    }
    if (fails == 0) {
      update<Sign>(own, s.reward, is_high);
      if (Sign > 0) mark_if_tried(mark);
      for (std::uint8_t i = 0; i < index; ++i) update<Sign>(sub[i], s.reward, is_high);
      return kUnitsPredicateCheck + kUnitsPerStatsUpdate * (1u + index);
    }
    update<Sign>(sub[failed], s.reward, is_high);
    return kUnitsPredicateCheck + kUnitsPerStatsUpdate;
  }

  constexpr Premise<Cap> premise() const {
    Premise<Cap> p;
    p.neuron = key[0];
    for (std::size_t k = 0; k < Cap::kInputs; ++k) p.levels[k] = key[1 + k];
    p.output = output;
    return p;
  }

  static constexpr RuleEntry from_premise(const Premise<Cap>& p) {
    RuleEntry e;
    e.key[0] = p.neuron;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) e.key[1 + k] = p.levels[k];
    e.output = p.output;
    return e;
  }

 private:
  template <int Sign>
  static constexpr void update(Stats& s, std::int16_t r, bool is_high) {
    if constexpr (Sign > 0) {
      s.add(r, is_high);
    } else {
      s.remove(r, is_high);
    }
  }
};

// Applies a sample to `count` entries (the table, or the search's batch). Y is tested here, before the call,
// because it rejects most rules.
template <int Sign, class Cap>
constexpr std::uint32_t apply_to_all(RuleEntry<Cap>* entries, std::size_t count,
                                     const typename Window<Cap>::Slot& slot, bool is_high, bool mark = false) {
  std::uint32_t units = 0;
  const std::uint8_t output = slot.output;
  for (RuleEntry<Cap>* e = entries; e != entries + count; ++e) {
    units += e->output != output ? kUnitsRejectedByY : e->template apply<Sign>(slot, is_high, mark);
  }
  return units;
}

// What the API shows of a stored rule.
template <class Cap>
struct RuleInfo {
  Premise<Cap> premise;
  Stats stats;        // the samples the rule covers (estimate = stats.sum / stats.n raw units)
  bool law = false;   // passed its last law test
  bool base = false;  // brute-force base rule (kept whatever its status)
  std::uint8_t length = 1;
};

}  // namespace vertebra::core
