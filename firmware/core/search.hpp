// The SPI rule search: a resumable generator over the rule table, a batch of candidate rules and its backfill
// scan of the window, run in bounded slices.
//
// The table starts with the roots (y=c). The generator walks the table for ever; at each rule it first re-tests
// it (a stored rule that is no longer a law is dropped, unless it is a base rule) and then, if the rule is
// refinable (length < d0, or a law of length < d_max), enumerates its refinements, one per step: the rule plus one
// P or X predicate it lacks. A refinement already in the table is skipped (it is re-tested at its own place); an
// unseen one joins the batch. A full batch is evaluated by a backfill scan of the window, oldest first, while the
// learner's add_sample() keeps the batch exact (samples entering during the scan are added, samples leaving are
// subtracted if the scan had counted them, and skipped otherwise: sample_entered(), sample_leaving()). After the
// scan each candidate is tested; laws and rules shorter than d0 are stored. A full pass of the generator over the
// table is a cycle; a cycle that changed nothing sets converged().
//
// Every step is charged in work units (work_units.hpp); run() stops as soon as it has spent its budget, so it
// spends less than budget + max_step_units().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/counters.hpp"
#include "firmware/core/law_test.hpp"
#include "firmware/core/learner_scope.hpp"
#include "firmware/core/rule.hpp"
#include "firmware/core/rule_table.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/window.hpp"
#include "firmware/core/work_units.hpp"

namespace vertebra::core {

// What one slice of the search works on: the learner's table, which it changes, and the rest, which it reads.
template <class Cap>
struct SearchContext {
  RuleTable<Cap>& table;
  Counters& counters;
  const LearnerScope<Cap>& scope;
  const LearnerParams& params;
  const LawTest& law;
  const Window<Cap>& window;
  const Stats& global;  // the whole window's statistics (the empty rule's)
};

// Runs the law test on a rule's current statistics: R against S \ R for every immediate sub-rule S (for a root,
// against the rest of the window).
template <class Cap>
bool passes_law_test(const RuleEntry<Cap>& e, const LawTest& law, const Stats& global, std::uint32_t& units) {
  const std::uint8_t count = e.removable();
  if (count == 0) return law.beats(e.own, minus(global, e.own), units);
  for (std::uint8_t i = 0; i < count; ++i) {
    if (!law.beats(e.own, minus(e.sub[i], e.own), units)) return false;
  }
  return true;
}

template <class Cap>
class Search {
 public:
  using Entry = RuleEntry<Cap>;
  using Slot = typename Window<Cap>::Slot;
  using Context = SearchContext<Cap>;

  // Back to the start of a generator cycle with no batch. `changes` > 0: the table may have changed, so no
  // convergence before a further full cycle.
  constexpr void restart(std::uint32_t changes) {
    batch_size_ = 0;
    finalize_index_ = 0;
    phase_ = Phase::kGenerating;
    cycle_end_pending_ = false;
    gen_slot_ = 0;
    gen_visited_ = false;
    changes_ = changes;
    converged_ = false;
  }

  // A change to the table from outside the search (a restored rule).
  constexpr void note_change() {
    ++changes_;
    converged_ = false;
  }

  // A full generator cycle ended without any change to the table (reset by the next change).
  constexpr bool converged() const { return converged_; }
  // Candidates waiting in (or being scanned for) the batch.
  constexpr std::size_t batch_pending() const { return batch_size_ - finalize_index_; }

  // A sample entered the window: every sample entering after a scan started is past its end, so the candidates
  // count it now. Returns the work in units.
  std::uint32_t sample_entered(const Slot& slot, bool is_high) {
    if (!batch_live()) return 0;
    return apply_to_all<+1>(live_batch(), batch_pending(), slot, is_high);
  }

  // The sample with sequence number `seq` is about to leave the window: the candidates lose it if the scan had
  // counted it; otherwise the scan moves past it.
  std::uint32_t sample_leaving(std::uint32_t seq, const Slot& slot, bool is_high) {
    if (!batch_live()) return 0;
    const bool counted = static_cast<std::int32_t>(seq - scan_next_) < 0 ||
                         static_cast<std::int32_t>(seq - scan_end_) >= 0;
    if (!counted) {
      scan_next_ = seq + 1u;  // the scan had not reached it: it simply never counts
      return 0;
    }
    return apply_to_all<-1>(live_batch(), batch_pending(), slot, is_high);
  }

  // Searches until `budget` units are spent; returns the units spent (< budget + max_step_units()).
  std::uint32_t run(const Context& c, std::uint32_t budget) {
    std::uint32_t units = 0;
    while (units < budget) {
      if (phase_ == Phase::kScanning) {
        scan(c, units, budget);
        continue;
      }
      if (phase_ == Phase::kFinalizing) {
        if (finalize_index_ < batch_size_) {
          finalize(c, batch_[finalize_index_], units);
          ++finalize_index_;
        } else {
          batch_size_ = 0;
          finalize_index_ = 0;
          phase_ = Phase::kGenerating;
          units += kUnitsPerPhaseStep;
        }
        continue;
      }
      if (cycle_end_pending_) {
        close_cycle(c, units);
        continue;
      }
      Entry candidate;
      switch (generator_step(c, candidate, units)) {
        case Step::kCandidate: queue(c, candidate, units); break;
        case Step::kWrapped:
          if (batch_size_ > 0) {
            start_scan(c);
            cycle_end_pending_ = true;
          } else {
            close_cycle(c, units);
          }
          break;
        case Step::kBusy: break;
      }
    }
    return units;
  }

  // The largest single step run() can take, in units (its overshoot of the budget is below this).
  static std::uint32_t max_step_units(const LawTest& law, const LearnerScope<Cap>& scope) {
    const auto rules = static_cast<std::uint32_t>(Cap::kRules);
    const auto batch = static_cast<std::uint32_t>(Cap::kBatch);
    const std::uint32_t lookup = kUnitsPerLookup + 3u * rules / 2u + 2u * batch;
    const std::uint32_t test = law.max_comparison_units() * static_cast<std::uint32_t>(Cap::kSubRules > 0 ? Cap::kSubRules : 1);
    const std::uint32_t finalize_step = test + kUnitsPerVictimCheck * rules;  // test, then a full table's victim search
    const std::uint32_t generator = kUnitsPerGeneratorStep + test + (scope.module() ? 0u : scope.neurons());
    const std::uint32_t scan_step =
        kUnitsPerScannedSample + batch * (kUnitsPredicateCheck + kUnitsPerStatsUpdate * static_cast<std::uint32_t>(Cap::kPremise));
    std::uint32_t worst = finalize_step > generator ? finalize_step : generator;
    worst = worst > lookup + kUnitsPerGeneratorStep ? worst : lookup + kUnitsPerGeneratorStep;
    return worst > scan_step ? worst : scan_step;
  }

 private:
  enum class Phase : std::uint8_t { kGenerating, kScanning, kFinalizing };
  enum class Step : std::uint8_t { kBusy, kCandidate, kWrapped };

  bool batch_live() const { return phase_ != Phase::kGenerating; }
  Entry* live_batch() { return batch_.data() + finalize_index_; }

  static bool refinable(const Entry& e, const LearnerParams& params) {
    const std::uint8_t length = e.length();
    return length < params.d_max && (length < params.d0 || e.law());
  }

  // Re-tests the rule at `slot`; returns false when it was removed (a non-base rule that is no longer a law).
  bool revalidate(const Context& c, std::uint16_t slot, std::uint32_t& units) {
    Entry& e = c.table[slot];
    ++c.counters.revalidations;
    const bool law = passes_law_test(e, c.law, c.global, units);
    if (law == e.law()) return true;
    if (!e.base() && !law) {
      c.table.remove(slot);
      ++c.counters.laws_dropped;
      ++changes_;
      return false;
    }
    e.flags = static_cast<std::uint8_t>(law ? (e.flags | Entry::kLaw) : (e.flags & ~Entry::kLaw));
    ++c.counters.base_status_changes;
    ++changes_;
    return true;
  }

  Step generator_step(const Context& c, Entry& candidate, std::uint32_t& units) {
    units += kUnitsPerGeneratorStep;
    ++c.counters.generator_steps;
    if (gen_slot_ >= c.table.size()) {
      gen_slot_ = 0;
      gen_visited_ = false;
      return Step::kWrapped;
    }
    const Entry& p = c.table[gen_slot_];
    if (!gen_visited_ || !(p.key == gen_key_ && p.output == gen_output_)) {
      gen_key_ = p.key;
      gen_output_ = p.output;
      gen_attr_ = 0;
      gen_value_ = 0;
      gen_visited_ = true;
      if (!revalidate(c, gen_slot_, units)) {
        gen_visited_ = false;  // another rule moved into this slot: visit it next
        return Step::kBusy;
      }
      if (!refinable(c.table[gen_slot_], c.params)) advance_generator();
      return Step::kBusy;
    }
    const bool module = c.scope.module();
    while (gen_attr_ < Cap::kAttributes) {
      if (p.key[gen_attr_] != kNone) {
        ++gen_attr_;
        gen_value_ = 0;
        continue;
      }
      const std::uint8_t limit = c.scope.value_limit(p, gen_attr_);
      if (gen_value_ >= limit) {
        ++gen_attr_;
        gen_value_ = 0;
        continue;
      }
      const std::uint8_t value = (gen_attr_ == 0 && module) ? c.scope.own() : gen_value_;
      ++gen_value_;
      candidate = Entry{};
      candidate.key = p.key;
      candidate.key[gen_attr_] = value;
      candidate.output = p.output;
      if (!module) units += c.scope.neurons();
      if (!c.scope.keeps(candidate)) return Step::kBusy;
      return Step::kCandidate;
    }
    advance_generator();
    return Step::kBusy;
  }

  void advance_generator() {
    ++gen_slot_;
    gen_visited_ = false;
  }

  void queue(const Context& c, const Entry& candidate, std::uint32_t& units) {
    units += kUnitsPerLookup + 3u * c.table.size() / 2u + 2u * batch_size_;
    bool duplicate = c.table.find(candidate) != kNoRule;
    for (std::uint8_t b = 0; b < batch_size_ && !duplicate; ++b) duplicate = batch_[b].same_premise(candidate);
    if (duplicate) {
      ++c.counters.candidates_duplicate;
      return;
    }
    batch_[batch_size_++] = candidate;
    ++c.counters.candidates_generated;
    if (batch_size_ == Cap::kBatch) start_scan(c);
  }

  void start_scan(const Context& c) {
    phase_ = Phase::kScanning;
    finalize_index_ = 0;
    scan_next_ = c.window.oldest_seq();
    scan_end_ = c.window.end_seq();
  }

  void scan(const Context& c, std::uint32_t& units, std::uint32_t budget) {
    while (units < budget && scan_next_ != scan_end_) {
      const std::uint32_t position = c.window.position(scan_next_);
      const Slot& slot = c.window.slot_at(position);
      const bool is_high = c.window.high_at(position);
      units += kUnitsPerScannedSample + apply_to_all<+1>(batch_.data(), batch_size_, slot, is_high);
      ++scan_next_;
      ++c.counters.scanned_samples;
    }
    if (scan_next_ == scan_end_) phase_ = Phase::kFinalizing;
  }

  void finalize(const Context& c, Entry& candidate, std::uint32_t& units) {
    ++c.counters.candidates_evaluated;
    const bool law = passes_law_test(candidate, c.law, c.global, units);
    const bool base = is_base_rule(candidate.length(), c.params.d0);
    if (!law && !base) return;
    candidate.flags = static_cast<std::uint8_t>((law ? Entry::kLaw : 0u) | (base ? Entry::kBase : 0u));
    candidate.mark_if_tried(c.params.retrial_samples != 0);  // a rule entering with 2 samples has been tried
    if (c.table.store(candidate, units, c.counters)) {
      ++changes_;
      if (law) ++c.counters.laws_accepted;
    }
  }

  void close_cycle(const Context& c, std::uint32_t& units) {
    units += kUnitsPerPhaseStep;
    ++c.counters.generator_cycles;
    converged_ = changes_ == 0;
    changes_ = 0;
    cycle_end_pending_ = false;
  }

  // The batch and its backfill scan over [scan_next_, scan_end_).
  std::array<Entry, Cap::kBatch> batch_{};
  std::uint8_t batch_size_ = 0;
  std::uint8_t finalize_index_ = 0;
  Phase phase_ = Phase::kGenerating;
  std::uint32_t scan_next_ = 0;
  std::uint32_t scan_end_ = 0;

  // The generator's position: the rule at gen_slot_ (identified by its premise) and its next refinement.
  std::uint16_t gen_slot_ = 0;
  bool gen_visited_ = false;
  std::uint8_t gen_attr_ = 0;
  std::uint8_t gen_value_ = 0;
  std::array<std::uint8_t, Cap::kAttributes> gen_key_{};
  std::uint8_t gen_output_ = 0;
  bool cycle_end_pending_ = false;
  std::uint32_t changes_ = 0;
  bool converged_ = false;
};

}  // namespace vertebra::core
